package javax.microedition.m3g;

/** Translation T, orientation R, scale S and general matrix M; composite T R S M. */
public abstract class Transformable extends Object3D {

    Transformable(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * Stores the whole local transform {@code T R S M} (translation, orientation, scale, then
     * the general matrix, applied to column vectors from the right) in {@code transform}.
     *
     * @param transform receives the matrix
     * @throws NullPointerException if {@code transform} is null
     */
    public void getCompositeTransform(Transform transform) {
        Native.transformableGetCompositeTransform(this, Transform.matrixOf(transform));
    }

    /**
     * Reads the orientation as an angle in degrees followed by a unit axis; for angle 0 the
     * axis is (0, 0, 1).
     *
     * @param angleAxis receives angle, ax, ay, az
     * @throws NullPointerException if {@code angleAxis} is null
     * @throws IllegalArgumentException if {@code angleAxis} has fewer than 4 elements
     */
    public void getOrientation(float[] angleAxis) {
        Native.transformableGetOrientation(this, angleAxis);
    }

    /**
     * Reads the scale factors.
     *
     * @param xyz receives sx, sy, sz
     * @throws NullPointerException if {@code xyz} is null
     * @throws IllegalArgumentException if {@code xyz} has fewer than 3 elements
     */
    public void getScale(float[] xyz) {
        Native.transformableGetScale(this, xyz);
    }

    /**
     * Stores the general matrix M (without translation, orientation and scale) in
     * {@code transform}.
     *
     * @param transform receives the matrix
     * @throws NullPointerException if {@code transform} is null
     */
    public void getTransform(Transform transform) {
        Native.transformableGetTransform(this, Transform.matrixOf(transform));
    }

    /**
     * Reads the translation.
     *
     * @param xyz receives tx, ty, tz
     * @throws NullPointerException if {@code xyz} is null
     * @throws IllegalArgumentException if {@code xyz} has fewer than 3 elements
     */
    public void getTranslation(float[] xyz) {
        Native.transformableGetTranslation(this, xyz);
    }

    /**
     * Multiplies the orientation by a rotation from the right: {@code R = R * rotation}.
     *
     * @param angle the angle in degrees
     * @param ax x of the axis (normalized here)
     * @param ay y of the axis
     * @param az z of the axis
     * @throws IllegalArgumentException if the angle is not 0 and the axis is (0, 0, 0)
     */
    public void postRotate(float angle, float ax, float ay, float az) {
        Native.transformablePostRotate(this, angle, ax, ay, az);
    }

    /**
     * Multiplies the orientation by a rotation from the left: {@code R = rotation * R}.
     *
     * @param angle the angle in degrees
     * @param ax x of the axis (normalized here)
     * @param ay y of the axis
     * @param az z of the axis
     * @throws IllegalArgumentException if the angle is not 0 and the axis is (0, 0, 0)
     */
    public void preRotate(float angle, float ax, float ay, float az) {
        Native.transformablePreRotate(this, angle, ax, ay, az);
    }

    /**
     * Multiplies the scale factors by the given ones.
     *
     * @param sx factor on x
     * @param sy factor on y
     * @param sz factor on z
     */
    public void scale(float sx, float sy, float sz) {
        Native.transformableScale(this, sx, sy, sz);
    }

    /**
     * Replaces the orientation with a rotation about an axis.
     *
     * @param angle the angle in degrees
     * @param ax x of the axis (normalized here)
     * @param ay y of the axis
     * @param az z of the axis
     * @throws IllegalArgumentException if the angle is not 0 and the axis is (0, 0, 0)
     */
    public void setOrientation(float angle, float ax, float ay, float az) {
        Native.transformableSetOrientation(this, angle, ax, ay, az);
    }

    /**
     * Replaces the scale factors.
     *
     * @param sx scale on x
     * @param sy scale on y
     * @param sz scale on z
     */
    public void setScale(float sx, float sy, float sz) {
        Native.transformableSetScale(this, sx, sy, sz);
    }

    /**
     * Replaces the general matrix M, applied before scale, orientation and translation.
     *
     * @param transform the matrix to copy, or null for the identity
     * @throws IllegalArgumentException if this is a Node and the matrix's bottom row is not
     *         (0, 0, 0, 1)
     */
    public void setTransform(Transform transform) {
        Native.transformableSetTransform(this, Transform.matrixOf(transform));
    }

    /**
     * Replaces the translation.
     *
     * @param tx translation on x
     * @param ty translation on y
     * @param tz translation on z
     */
    public void setTranslation(float tx, float ty, float tz) {
        Native.transformableSetTranslation(this, tx, ty, tz);
    }

    /**
     * Adds to the translation.
     *
     * @param tx added to x
     * @param ty added to y
     * @param tz added to z
     */
    public void translate(float tx, float ty, float tz) {
        Native.transformableTranslate(this, tx, ty, tz);
    }
}
