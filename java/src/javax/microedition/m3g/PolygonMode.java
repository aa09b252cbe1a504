package javax.microedition.m3g;

/** Culling, shading, winding and the lighting / perspective flags of an Appearance. */
public class PolygonMode extends Object3D {

    public static final int CULL_BACK = 160;
    public static final int CULL_FRONT = 161;
    public static final int CULL_NONE = 162;
    public static final int SHADE_FLAT = 164;
    public static final int SHADE_SMOOTH = 165;
    public static final int WINDING_CCW = 168;
    public static final int WINDING_CW = 169;

    public PolygonMode() {
        super(Native.polygonModeCreate(), true);
    }

    PolygonMode(long handle, boolean created) {
        super(handle, created);
    }

    public int getCulling() {
        return Native.polygonModeGetCulling(this);
    }

    public int getShading() {
        return Native.polygonModeGetShading(this);
    }

    public int getWinding() {
        return Native.polygonModeGetWinding(this);
    }

    public boolean isLocalCameraLightingEnabled() {
        return Native.polygonModeIsLocalCameraLightingEnabled(this);
    }

    public boolean isPerspectiveCorrectionEnabled() {
        return Native.polygonModeIsPerspectiveCorrectionEnabled(this);
    }

    public boolean isTwoSidedLightingEnabled() {
        return Native.polygonModeIsTwoSidedLightingEnabled(this);
    }

    public void setCulling(int mode) {
        Native.polygonModeSetCulling(this, mode);
    }

    public void setLocalCameraLightingEnable(boolean enable) {
        Native.polygonModeSetLocalCameraLightingEnable(this, enable);
    }

    public void setPerspectiveCorrectionEnable(boolean enable) {
        Native.polygonModeSetPerspectiveCorrectionEnable(this, enable);
    }

    public void setShading(int mode) {
        Native.polygonModeSetShading(this, mode);
    }

    public void setTwoSidedLightingEnable(boolean enable) {
        Native.polygonModeSetTwoSidedLightingEnable(this, enable);
    }

    public void setWinding(int mode) {
        Native.polygonModeSetWinding(this, mode);
    }
}
