package javax.microedition.m3g;

/** An ordered list of child nodes; picking. */
public class Group extends Node {

    public Group() {
        super(Native.groupCreate(), true);
    }

    Group(long handle, boolean created) {
        super(handle, created);
    }

    public void addChild(Node child) {
        Native.groupAddChild(this, child);
    }

    public Node getChild(int index) {
        return Native.groupGetChild(this, index);
    }

    public int getChildCount() {
        return Native.groupGetChildCount(this);
    }

    public boolean pick(int scope, float x, float y, Camera camera, RayIntersection ri) {
        return RayIntersection.hit(ri, Native.groupPickCamera(this, scope, x, y, camera,
                                                              RayIntersection.dataOf(ri)));
    }

    public boolean pick(int scope, float ox, float oy, float oz, float dx, float dy, float dz,
                        RayIntersection ri) {
        return RayIntersection.hit(ri, Native.groupPickRay(this, scope, ox, oy, oz, dx, dy, dz,
                                                           RayIntersection.dataOf(ri)));
    }

    public void removeChild(Node child) {
        Native.groupRemoveChild(this, child);
    }
}
