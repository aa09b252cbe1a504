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

    public float getDistance() {
        return Native.rayIntersectionGetDistance(data);
    }

    public Node getIntersected() {
        return intersected;
    }

    public float getNormalX() {
        return Native.rayIntersectionGetNormal(data, 0);
    }

    public float getNormalY() {
        return Native.rayIntersectionGetNormal(data, 1);
    }

    public float getNormalZ() {
        return Native.rayIntersectionGetNormal(data, 2);
    }

    public void getRay(float[] ray) {
        Native.rayIntersectionGetRay(data, ray);
    }

    public int getSubmeshIndex() {
        return Native.rayIntersectionGetSubmeshIndex(data);
    }

    public float getTextureS(int index) {
        return Native.rayIntersectionGetTexture(data, index, false);
    }

    public float getTextureT(int index) {
        return Native.rayIntersectionGetTexture(data, index, true);
    }
}
