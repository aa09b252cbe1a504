package javax.microedition.m3g;

/** Exponential or linear fog; the color is 0x00RRGGBB (alpha ignored). */
public class Fog extends Object3D {

    public static final int EXPONENTIAL = 80;
    public static final int LINEAR = 81;

    public Fog() {
        super(Native.fogCreate(), true);
    }

    Fog(long handle, boolean created) {
        super(handle, created);
    }

    public int getColor() {
        return Native.fogGetColor(this);
    }

    public float getDensity() {
        return Native.fogGetDensity(this);
    }

    public float getFarDistance() {
        return Native.fogGetFarDistance(this);
    }

    public int getMode() {
        return Native.fogGetMode(this);
    }

    public float getNearDistance() {
        return Native.fogGetNearDistance(this);
    }

    public void setColor(int RGB) {
        Native.fogSetColor(this, RGB);
    }

    public void setDensity(float density) {
        Native.fogSetDensity(this, density);
    }

    public void setLinear(float near, float far) {
        Native.fogSetLinear(this, near, far);
    }

    public void setMode(int mode) {
        Native.fogSetMode(this, mode);
    }
}
