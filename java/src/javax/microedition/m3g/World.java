package javax.microedition.m3g;

/**
 * The root of a scene graph. The active camera and background accessors come
 * with the Camera and Background classes.
 */
public class World extends Group {

    public World() {
        super(Native.worldCreate(), true);
    }

    World(long handle, boolean created) {
        super(handle, created);
    }
}
