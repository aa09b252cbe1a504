package javax.microedition.m3g;

/** Blending, alpha test, depth offset and the depth test / write enables of an Appearance. */
public class CompositingMode extends Object3D {

    public static final int ALPHA = 64;
    public static final int ALPHA_ADD = 65;
    public static final int MODULATE = 66;
    public static final int MODULATE_X2 = 67;
    public static final int REPLACE = 68;

    public CompositingMode() {
        super(Native.compositingModeCreate(), true);
    }

    CompositingMode(long handle, boolean created) {
        super(handle, created);
    }

    public float getAlphaThreshold() {
        return Native.compositingModeGetAlphaThreshold(this);
    }

    public int getBlending() {
        return Native.compositingModeGetBlending(this);
    }

    public float getDepthOffsetFactor() {
        return Native.compositingModeGetDepthOffsetFactor(this);
    }

    public float getDepthOffsetUnits() {
        return Native.compositingModeGetDepthOffsetUnits(this);
    }

    public boolean isAlphaWriteEnabled() {
        return Native.compositingModeIsAlphaWriteEnabled(this);
    }

    public boolean isColorWriteEnabled() {
        return Native.compositingModeIsColorWriteEnabled(this);
    }

    public boolean isDepthTestEnabled() {
        return Native.compositingModeIsDepthTestEnabled(this);
    }

    public boolean isDepthWriteEnabled() {
        return Native.compositingModeIsDepthWriteEnabled(this);
    }

    public void setAlphaThreshold(float threshold) {
        Native.compositingModeSetAlphaThreshold(this, threshold);
    }

    public void setAlphaWriteEnable(boolean enable) {
        Native.compositingModeSetAlphaWriteEnable(this, enable);
    }

    public void setBlending(int mode) {
        Native.compositingModeSetBlending(this, mode);
    }

    public void setColorWriteEnable(boolean enable) {
        Native.compositingModeSetColorWriteEnable(this, enable);
    }

    public void setDepthOffset(float factor, float units) {
        Native.compositingModeSetDepthOffset(this, factor, units);
    }

    public void setDepthTestEnable(boolean enable) {
        Native.compositingModeSetDepthTestEnable(this, enable);
    }

    public void setDepthWriteEnable(boolean enable) {
        Native.compositingModeSetDepthWriteEnable(this, enable);
    }
}
