package javax.microedition.m3g;

/** Translation T, orientation R, scale S and general matrix M; composite T R S M. */
public abstract class Transformable extends Object3D {

    Transformable(long handle, boolean created) {
        super(handle, created);
    }

    public void getCompositeTransform(Transform transform) {
        Native.transformableGetCompositeTransform(this, Transform.matrixOf(transform));
    }

    public void getOrientation(float[] angleAxis) {
        Native.transformableGetOrientation(this, angleAxis);
    }

    public void getScale(float[] xyz) {
        Native.transformableGetScale(this, xyz);
    }

    public void getTransform(Transform transform) {
        Native.transformableGetTransform(this, Transform.matrixOf(transform));
    }

    public void getTranslation(float[] xyz) {
        Native.transformableGetTranslation(this, xyz);
    }

    public void postRotate(float angle, float ax, float ay, float az) {
        Native.transformablePostRotate(this, angle, ax, ay, az);
    }

    public void preRotate(float angle, float ax, float ay, float az) {
        Native.transformablePreRotate(this, angle, ax, ay, az);
    }

    public void scale(float sx, float sy, float sz) {
        Native.transformableScale(this, sx, sy, sz);
    }

    public void setOrientation(float angle, float ax, float ay, float az) {
        Native.transformableSetOrientation(this, angle, ax, ay, az);
    }

    public void setScale(float sx, float sy, float sz) {
        Native.transformableSetScale(this, sx, sy, sz);
    }

    public void setTransform(Transform transform) {
        Native.transformableSetTransform(this, Transform.matrixOf(transform));
    }

    public void setTranslation(float tx, float ty, float tz) {
        Native.transformableSetTranslation(this, tx, ty, tz);
    }

    public void translate(float tx, float ty, float tz) {
        Native.transformableTranslate(this, tx, ty, tz);
    }
}
