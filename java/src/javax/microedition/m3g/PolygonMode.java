package javax.microedition.m3g;

/** Culling, shading, winding and the lighting / perspective flags of an Appearance. */
public class PolygonMode extends Object3D {

    /** Culling: back-facing polygons are not drawn. */
    public static final int CULL_BACK = 160;
    /** Culling: front-facing polygons are not drawn. */
    public static final int CULL_FRONT = 161;
    /** Culling: both faces are drawn. */
    public static final int CULL_NONE = 162;
    /** Shading: one color per polygon. */
    public static final int SHADE_FLAT = 164;
    /** Shading: colors interpolated across the polygon. */
    public static final int SHADE_SMOOTH = 165;
    /** Winding: polygons whose vertices run counter-clockwise on screen face the viewer. */
    public static final int WINDING_CCW = 168;
    /** Winding: polygons whose vertices run clockwise on screen face the viewer. */
    public static final int WINDING_CW = 169;

    /**
     * Creates a mode with {@link #CULL_BACK}, {@link #SHADE_SMOOTH} and {@link #WINDING_CCW},
     * two-sided lighting, local camera lighting and perspective correction disabled.
     */
    public PolygonMode() {
        super(Native.polygonModeCreate(), true);
    }

    PolygonMode(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * Which faces are not drawn.
     *
     * @return {@link #CULL_BACK}, {@link #CULL_FRONT} or {@link #CULL_NONE}
     */
    public int getCulling() {
        return Native.polygonModeGetCulling(this);
    }

    /**
     * How colors vary across a polygon.
     *
     * @return {@link #SHADE_FLAT} or {@link #SHADE_SMOOTH}
     */
    public int getShading() {
        return Native.polygonModeGetShading(this);
    }

    /**
     * Which vertex order makes a polygon front-facing.
     *
     * @return {@link #WINDING_CCW} or {@link #WINDING_CW}
     */
    public int getWinding() {
        return Native.polygonModeGetWinding(this);
    }

    /**
     * Whether specular lighting uses the true direction to the camera rather than a fixed
     * viewing direction (a hint).
     *
     * @return the local camera lighting flag
     */
    public boolean isLocalCameraLightingEnabled() {
        return Native.polygonModeIsLocalCameraLightingEnabled(this);
    }

    /**
     * Whether texture coordinates and colors are interpolated with perspective correction (a
     * hint).
     *
     * @return the perspective correction flag
     */
    public boolean isPerspectiveCorrectionEnabled() {
        return Native.polygonModeIsPerspectiveCorrectionEnabled(this);
    }

    /**
     * Whether back faces are lit with reversed normals.
     *
     * @return the two-sided lighting flag
     */
    public boolean isTwoSidedLightingEnabled() {
        return Native.polygonModeIsTwoSidedLightingEnabled(this);
    }

    /**
     * Sets which faces are not drawn.
     *
     * @param mode {@link #CULL_BACK}, {@link #CULL_FRONT} or {@link #CULL_NONE}
     * @throws IllegalArgumentException if {@code mode} is none of them
     */
    public void setCulling(int mode) {
        Native.polygonModeSetCulling(this, mode);
    }

    /**
     * Enables or disables lighting with the true direction to the camera (a hint).
     *
     * @param enable the local camera lighting flag
     */
    public void setLocalCameraLightingEnable(boolean enable) {
        Native.polygonModeSetLocalCameraLightingEnable(this, enable);
    }

    /**
     * Enables or disables perspective-correct interpolation (a hint).
     *
     * @param enable the perspective correction flag
     */
    public void setPerspectiveCorrectionEnable(boolean enable) {
        Native.polygonModeSetPerspectiveCorrectionEnable(this, enable);
    }

    /**
     * Sets how colors vary across a polygon.
     *
     * @param mode {@link #SHADE_FLAT} or {@link #SHADE_SMOOTH}
     * @throws IllegalArgumentException if {@code mode} is neither
     */
    public void setShading(int mode) {
        Native.polygonModeSetShading(this, mode);
    }

    /**
     * Enables or disables lighting back faces with reversed normals (otherwise they are lit as
     * the front face).
     *
     * @param enable the two-sided lighting flag
     */
    public void setTwoSidedLightingEnable(boolean enable) {
        Native.polygonModeSetTwoSidedLightingEnable(this, enable);
    }

    /**
     * Sets which vertex order makes a polygon front-facing.
     *
     * @param mode {@link #WINDING_CCW} or {@link #WINDING_CW}
     * @throws IllegalArgumentException if {@code mode} is neither
     */
    public void setWinding(int mode) {
        Native.polygonModeSetWinding(this, mode);
    }
}
