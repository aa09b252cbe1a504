package javax.microedition.m3g;

/** Blending, alpha test, depth offset and the depth test / write enables of an Appearance. */
public class CompositingMode extends Object3D {

    /** Blending: source over destination, weighted by the source alpha. */
    public static final int ALPHA = 64;
    /** Blending: the source times its alpha is added to the destination. */
    public static final int ALPHA_ADD = 65;
    /** Blending: the destination is multiplied by the source color. */
    public static final int MODULATE = 66;
    /** Blending: the destination is multiplied by twice the source color. */
    public static final int MODULATE_X2 = 67;
    /** Blending: the source replaces the destination. */
    public static final int REPLACE = 68;

    /**
     * Creates a mode with {@link #REPLACE} blending, alpha threshold 0, no depth offset, and
     * depth test, depth write, color write and alpha write all enabled.
     */
    public CompositingMode() {
        super(Native.compositingModeCreate(), true);
    }

    CompositingMode(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * The alpha below which fragments are discarded.
     *
     * @return the threshold, in [0, 1]
     */
    public float getAlphaThreshold() {
        return Native.compositingModeGetAlphaThreshold(this);
    }

    /**
     * How fragments are combined with the color buffer.
     *
     * @return one of the blending constants of this class
     */
    public int getBlending() {
        return Native.compositingModeGetBlending(this);
    }

    /**
     * The depth offset's factor, scaled by the polygon's depth slope.
     *
     * @return the factor
     */
    public float getDepthOffsetFactor() {
        return Native.compositingModeGetDepthOffsetFactor(this);
    }

    /**
     * The depth offset in units of the depth buffer's resolution.
     *
     * @return the units
     */
    public float getDepthOffsetUnits() {
        return Native.compositingModeGetDepthOffsetUnits(this);
    }

    /**
     * Whether the target's alpha channel is written (when it has one).
     *
     * @return the alpha write flag
     */
    public boolean isAlphaWriteEnabled() {
        return Native.compositingModeIsAlphaWriteEnabled(this);
    }

    /**
     * Whether the color channels are written.
     *
     * @return the color write flag
     */
    public boolean isColorWriteEnabled() {
        return Native.compositingModeIsColorWriteEnabled(this);
    }

    /**
     * Whether fragments are compared with the depth buffer (and dropped when farther).
     *
     * @return the depth test flag
     */
    public boolean isDepthTestEnabled() {
        return Native.compositingModeIsDepthTestEnabled(this);
    }

    /**
     * Whether fragments that pass write their depth.
     *
     * @return the depth write flag
     */
    public boolean isDepthWriteEnabled() {
        return Native.compositingModeIsDepthWriteEnabled(this);
    }

    /**
     * Sets the alpha test: fragments whose alpha is below the threshold are discarded (0
     * keeps all).
     *
     * @param threshold the threshold, in [0, 1]
     * @throws IllegalArgumentException if {@code threshold} is outside [0, 1] or NaN
     */
    public void setAlphaThreshold(float threshold) {
        Native.compositingModeSetAlphaThreshold(this, threshold);
    }

    /**
     * Enables or disables writing the target's alpha channel.
     *
     * @param enable the alpha write flag
     */
    public void setAlphaWriteEnable(boolean enable) {
        Native.compositingModeSetAlphaWriteEnable(this, enable);
    }

    /**
     * Sets how fragments are combined with the color buffer.
     *
     * @param mode {@link #ALPHA}, {@link #ALPHA_ADD}, {@link #MODULATE}, {@link #MODULATE_X2}
     *        or {@link #REPLACE}
     * @throws IllegalArgumentException if {@code mode} is none of them
     */
    public void setBlending(int mode) {
        Native.compositingModeSetBlending(this, mode);
    }

    /**
     * Enables or disables writing the color channels.
     *
     * @param enable the color write flag
     */
    public void setColorWriteEnable(boolean enable) {
        Native.compositingModeSetColorWriteEnable(this, enable);
    }

    /**
     * Sets the offset added to each fragment's depth before the depth test:
     * {@code factor * slope + units * resolution} (as glPolygonOffset), to keep coplanar
     * surfaces apart.
     *
     * @param factor scaled by the polygon's depth slope
     * @param units scaled by the smallest depth difference the buffer resolves
     */
    public void setDepthOffset(float factor, float units) {
        Native.compositingModeSetDepthOffset(this, factor, units);
    }

    /**
     * Enables or disables the depth test.
     *
     * @param enable the depth test flag
     */
    public void setDepthTestEnable(boolean enable) {
        Native.compositingModeSetDepthTestEnable(this, enable);
    }

    /**
     * Enables or disables writing depth values.
     *
     * @param enable the depth write flag
     */
    public void setDepthWriteEnable(boolean enable) {
        Native.compositingModeSetDepthWriteEnable(this, enable);
    }
}
