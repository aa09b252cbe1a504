package javax.microedition.m3g;

/**
 * What Group.pick reports about the closest hit. Not an Object3D: the values
 * live in this object (a float[] laid out by the JNI glue) and every read
 * goes through the native core; the intersected Node is kept here, so it is
 * the same peer the application knows.
 */
public class RayIntersection {

    /** The values, in the glue's layout (native/jni/nodes_jni.h). */
    final float[] data = new float[Native.rayIntersectionSize()];
    private Node intersected;

    /**
     * Creates an empty result: no node, distance 0, submesh 0, texture coordinates 0, normal
     * (0, 0, 1) and ray from (0, 0, 0) along (0, 0, 1).
     */
    public RayIntersection() {
        Native.rayIntersectionInit(data);
    }

    /** The values array of ri, or null. */
    static float[] dataOf(RayIntersection ri) {
        return ri == null ? null : ri.data;
    }

    /** Records a pick's result: true when something was hit (ri may be null). */
    static boolean hit(RayIntersection ri, Node node) {
        if (node != null && ri != null) {
            ri.intersected = node;
        }
        return node != null;
    }

    /**
     * Where along the ray the hit is: the hit point is origin + distance * direction, so for a
     * pick through a camera 0 is the near plane and 1 the far plane.
     *
     * @return the distance in units of the ray direction's length
     */
    public float getDistance() {
        return Native.rayIntersectionGetDistance(data);
    }

    /**
     * The Mesh or Sprite3D hit.
     *
     * @return the node, or null before any hit
     */
    public Node getIntersected() {
        return intersected;
    }

    /**
     * The x of the unit surface normal at the hit, in the hit node's coordinates.
     *
     * @return the normal's x
     */
    public float getNormalX() {
        return Native.rayIntersectionGetNormal(data, 0);
    }

    /**
     * The y of the unit surface normal at the hit.
     *
     * @return the normal's y
     */
    public float getNormalY() {
        return Native.rayIntersectionGetNormal(data, 1);
    }

    /**
     * The z of the unit surface normal at the hit ((0, 0, 1) without vertex normals).
     *
     * @return the normal's z
     */
    public float getNormalZ() {
        return Native.rayIntersectionGetNormal(data, 2);
    }

    /**
     * Copies out the pick ray in the picked group's coordinates.
     *
     * @param ray receives origin x, y, z, then direction x, y, z
     * @throws NullPointerException if {@code ray} is null
     * @throws IllegalArgumentException if {@code ray} is shorter than 6
     */
    public void getRay(float[] ray) {
        Native.rayIntersectionGetRay(data, ray);
    }

    /**
     * The submesh of the Mesh hit.
     *
     * @return the submesh index (0 for a sprite)
     */
    public int getSubmeshIndex() {
        return Native.rayIntersectionGetSubmeshIndex(data);
    }

    /**
     * The S texture coordinate of the hit for one texture unit.
     *
     * @param index the texture unit, in [0, numTextureUnits)
     * @return the coordinate (0 for a unit without coordinates)
     * @throws IndexOutOfBoundsException if {@code index} is outside [0, numTextureUnits)
     */
    public float getTextureS(int index) {
        return Native.rayIntersectionGetTexture(data, index, false);
    }

    /**
     * The T texture coordinate of the hit for one texture unit.
     *
     * @param index the texture unit, in [0, numTextureUnits)
     * @return the coordinate (0 for a unit without coordinates)
     * @throws IndexOutOfBoundsException if {@code index} is outside [0, numTextureUnits)
     */
    public float getTextureT(int index) {
        return Native.rayIntersectionGetTexture(data, index, true);
    }
}
