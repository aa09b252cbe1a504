package javax.microedition.m3g;

/**
 * An ordered list of child nodes. pick() comes with Camera and RayIntersection.
 */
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

    public void removeChild(Node child) {
        Native.groupRemoveChild(this, child);
    }
}
