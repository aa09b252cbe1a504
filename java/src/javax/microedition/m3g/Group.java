package javax.microedition.m3g;

/** An ordered list of child nodes; picking. */
public class Group extends Node {

    /** Creates an empty group. */
    public Group() {
        super(Native.groupCreate(), true);
    }

    Group(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * Appends a child; adding a node that is already a child of this group changes nothing.
     *
     * @param child the node
     * @throws NullPointerException if {@code child} is null
     * @throws IllegalArgumentException if {@code child} is this group, a World, an ancestor of
     *         this group, or already has another parent
     */
    public void addChild(Node child) {
        Native.groupAddChild(this, child);
    }

    /**
     * One child, in the order they were added.
     *
     * @param index the child's index
     * @return the child
     * @throws IndexOutOfBoundsException if {@code index} is outside [0, getChildCount())
     */
    public Node getChild(int index) {
        return Native.groupGetChild(this, index);
    }

    /**
     * The number of children.
     *
     * @return the child count
     */
    public int getChildCount() {
        return Native.groupGetChildCount(this);
    }

    /**
     * Casts a ray from the camera through a point of the viewport and finds the nearest
     * pickable Mesh or scaled Sprite3D under this group that it hits.
     *
     * @param scope only nodes whose scope shares a bit with this are tested
     * @param x the point's x in the viewport, 0 (left) to 1 (right)
     * @param y the point's y in the viewport, 0 (top) to 1 (bottom)
     * @param camera the camera whose projection and position make the ray
     * @param ri receives the hit, or null
     * @return true when something was hit
     * @throws NullPointerException if {@code camera} is null
     * @throws IllegalStateException if {@code camera} is not in the same scene graph as this group
     * @throws ArithmeticException if the camera's projection or transform cannot be inverted
     */
    public boolean pick(int scope, float x, float y, Camera camera, RayIntersection ri) {
        return RayIntersection.hit(ri, Native.groupPickCamera(this, scope, x, y, camera,
                                                              RayIntersection.dataOf(ri)));
    }

    /**
     * Casts a ray given in this group's coordinates and finds the nearest pickable Mesh under
     * this group that it hits (sprites are picked only through a camera).
     *
     * @param scope only nodes whose scope shares a bit with this are tested
     * @param ox x of the ray's origin
     * @param oy y of the ray's origin
     * @param oz z of the ray's origin
     * @param dx x of the ray's direction
     * @param dy y of the ray's direction
     * @param dz z of the ray's direction
     * @param ri receives the hit, or null
     * @return true when something was hit
     * @throws IllegalArgumentException if the direction is (0, 0, 0)
     */
    public boolean pick(int scope, float ox, float oy, float oz, float dx, float dy, float dz,
                        RayIntersection ri) {
        return RayIntersection.hit(ri, Native.groupPickRay(this, scope, ox, oy, oz, dx, dy, dz,
                                                           RayIntersection.dataOf(ri)));
    }

    /**
     * Removes a child; null or a node that is not a child is ignored.
     *
     * @param child the node
     * @throws IllegalArgumentException if {@code child} is, or holds, a bone of a SkinnedMesh
     */
    public void removeChild(Node child) {
        Native.groupRemoveChild(this, child);
    }
}
