package javax.microedition.m3g;

/** The root of a scene graph, with an active Camera and a Background. */
public class World extends Group {

    /** Creates an empty world with no camera and no background. */
    public World() {
        super(Native.worldCreate(), true);
    }

    World(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * The camera {@link Graphics3D#render(World)} draws the world with.
     *
     * @return the camera, or null when none is set
     */
    public Camera getActiveCamera() {
        return Native.worldGetActiveCamera(this);
    }

    /**
     * The background the world is cleared with before it is drawn.
     *
     * @return the background, or null (clear to black, alpha 0, depth to far)
     */
    public Background getBackground() {
        return Native.worldGetBackground(this);
    }

    /**
     * Sets the camera the world is drawn with; it must be in this world when rendering.
     *
     * @param camera the camera
     * @throws NullPointerException if {@code camera} is null
     */
    public void setActiveCamera(Camera camera) {
        Native.worldSetActiveCamera(this, camera);
    }

    /**
     * Sets the background the world is cleared with.
     *
     * @param background the background, or null for the default clear
     */
    public void setBackground(Background background) {
        Native.worldSetBackground(this, background);
    }
}
