package javax.microedition.m3g;

/**
 * A general 4x4 float matrix. Not an Object3D: the matrix lives in this Java
 * object (in the C struct's layout) and each operation is done by the native
 * core on a copy, so a Transform owns no native memory.
 */
public class Transform {

    /** The m3g_transform matrix, column-major; only the JNI glue interprets it. */
    final float[] m = new float[16];

    public Transform() {
        Native.transformSetIdentity(m);
    }

    public Transform(Transform transform) {
        Native.transformSet(m, matrixOf(transform));
    }

    /** The matrix of t, or null (which the glue reports as NullPointerException). */
    static float[] matrixOf(Transform t) {
        return t == null ? null : t.m;
    }

    public void get(float[] matrix) {
        Native.transformGet(m, matrix);
    }

    public void invert() {
        Native.transformInvert(m);
    }

    public void postMultiply(Transform transform) {
        Native.transformPostMultiply(m, matrixOf(transform));
    }

    public void postRotate(float angle, float ax, float ay, float az) {
        Native.transformPostRotate(m, angle, ax, ay, az);
    }

    public void postRotateQuat(float qx, float qy, float qz, float qw) {
        Native.transformPostRotateQuat(m, qx, qy, qz, qw);
    }

    public void postScale(float sx, float sy, float sz) {
        Native.transformPostScale(m, sx, sy, sz);
    }

    public void postTranslate(float tx, float ty, float tz) {
        Native.transformPostTranslate(m, tx, ty, tz);
    }

    public void set(Transform transform) {
        Native.transformSet(m, matrixOf(transform));
    }

    public void set(float[] matrix) {
        Native.transformSetMatrix(m, matrix);
    }

    public void setIdentity() {
        Native.transformSetIdentity(m);
    }

    public void transform(VertexArray in, float[] out, boolean W) {
        Native.transformTransformVertexArray(m, in, out, W);
    }

    public void transform(float[] vectors) {
        Native.transformTransform(m, vectors);
    }

    public void transpose() {
        Native.transformTranspose(m);
    }
}
