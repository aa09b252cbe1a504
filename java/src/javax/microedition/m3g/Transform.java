package javax.microedition.m3g;

/**
 * A general 4x4 float matrix. Not an Object3D: the matrix lives in this Java
 * object (in the C struct's layout) and each operation is done by the native
 * core on a copy, so a Transform owns no native memory.
 */
public class Transform {

    /** The m3g_transform matrix, column-major; only the JNI glue interprets it. */
    final float[] m = new float[16];

    /** Creates an identity matrix. */
    public Transform() {
        Native.transformSetIdentity(m);
    }

    /**
     * Creates a copy of another matrix.
     *
     * @param transform the matrix to copy
     * @throws NullPointerException if {@code transform} is null
     */
    public Transform(Transform transform) {
        Native.transformSet(m, matrixOf(transform));
    }

    /** The matrix of t, or null (which the glue reports as NullPointerException). */
    static float[] matrixOf(Transform t) {
        return t == null ? null : t.m;
    }

    /**
     * Copies the matrix out in row-major order: element (row r, column c) at {@code 4r + c}.
     *
     * @param matrix receives 16 values
     * @throws NullPointerException if {@code matrix} is null
     * @throws IllegalArgumentException if {@code matrix} has fewer than 16 elements
     */
    public void get(float[] matrix) {
        Native.transformGet(m, matrix);
    }

    /**
     * Replaces the matrix with its inverse.
     *
     * @throws ArithmeticException if the matrix is singular
     */
    public void invert() {
        Native.transformInvert(m);
    }

    /**
     * Multiplies from the right: {@code this = this * transform}.
     *
     * @param transform the right-hand factor
     * @throws NullPointerException if {@code transform} is null
     */
    public void postMultiply(Transform transform) {
        Native.transformPostMultiply(m, matrixOf(transform));
    }

    /**
     * Multiplies from the right by a rotation about an axis.
     *
     * @param angle the angle in degrees
     * @param ax x of the axis (normalized here)
     * @param ay y of the axis
     * @param az z of the axis
     * @throws IllegalArgumentException if the angle is not 0 and the axis is (0, 0, 0)
     */
    public void postRotate(float angle, float ax, float ay, float az) {
        Native.transformPostRotate(m, angle, ax, ay, az);
    }

    /**
     * Multiplies from the right by the rotation of a quaternion, normalized first.
     *
     * @param qx x of the quaternion
     * @param qy y
     * @param qz z
     * @param qw w
     * @throws IllegalArgumentException if the quaternion is (0, 0, 0, 0)
     */
    public void postRotateQuat(float qx, float qy, float qz, float qw) {
        Native.transformPostRotateQuat(m, qx, qy, qz, qw);
    }

    /**
     * Multiplies from the right by a scale.
     *
     * @param sx scale on x
     * @param sy scale on y
     * @param sz scale on z
     */
    public void postScale(float sx, float sy, float sz) {
        Native.transformPostScale(m, sx, sy, sz);
    }

    /**
     * Multiplies from the right by a translation.
     *
     * @param tx translation on x
     * @param ty translation on y
     * @param tz translation on z
     */
    public void postTranslate(float tx, float ty, float tz) {
        Native.transformPostTranslate(m, tx, ty, tz);
    }

    /**
     * Replaces the matrix with a copy of another.
     *
     * @param transform the matrix to copy
     * @throws NullPointerException if {@code transform} is null
     */
    public void set(Transform transform) {
        Native.transformSet(m, matrixOf(transform));
    }

    /**
     * Replaces the matrix with 16 values in row-major order (as {@link #get}).
     *
     * @param matrix the values
     * @throws NullPointerException if {@code matrix} is null
     * @throws IllegalArgumentException if {@code matrix} has fewer than 16 elements
     */
    public void set(float[] matrix) {
        Native.transformSetMatrix(m, matrix);
    }

    /** Replaces the matrix with the identity. */
    public void setIdentity() {
        Native.transformSetIdentity(m);
    }

    /**
     * Multiplies each vertex of a 2- or 3-component array, taken as (x, y, z or 0, W ? 1 : 0)
     * with its raw integer values (no scale or bias), by the matrix, writing 4 floats per vertex.
     *
     * @param in the vertices
     * @param out receives 4 floats per vertex
     * @param W whether the fourth coordinate is 1 (points) or 0 (directions)
     * @throws NullPointerException if {@code in} or {@code out} is null
     * @throws IllegalArgumentException if {@code out} is shorter than 4 floats per vertex, or
     *         {@code in} has 4 components
     */
    public void transform(VertexArray in, float[] out, boolean W) {
        Native.transformTransformVertexArray(m, in, out, W);
    }

    /**
     * Multiplies each consecutive 4-vector (x, y, z, w) of the array by the matrix, in place.
     *
     * @param vectors the vectors, 4 floats each
     * @throws NullPointerException if {@code vectors} is null
     * @throws IllegalArgumentException if the length is not a multiple of 4
     */
    public void transform(float[] vectors) {
        Native.transformTransform(m, vectors);
    }

    /** Replaces the matrix with its transpose. */
    public void transpose() {
        Native.transformTranspose(m);
    }
}
