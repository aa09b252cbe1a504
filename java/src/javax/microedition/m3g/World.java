package javax.microedition.m3g;

/** The root of a scene graph, with an active Camera and a Background. */
public class World extends Group {

    public World() {
        super(Native.worldCreate(), true);
    }

    World(long handle, boolean created) {
        super(handle, created);
    }

    public Camera getActiveCamera() {
        return Native.worldGetActiveCamera(this);
    }

    public Background getBackground() {
        return Native.worldGetBackground(this);
    }

    public void setActiveCamera(Camera camera) {
        Native.worldSetActiveCamera(this, camera);
    }

    public void setBackground(Background background) {
        Native.worldSetBackground(this, background);
    }
}
