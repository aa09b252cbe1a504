package javax.microedition.m3g;

/** Exponential or linear fog; the color is 0x00RRGGBB (alpha ignored). */
public class Fog extends Object3D {

    /** Fog mode: the fog's weight grows exponentially with distance, set by the density. */
    public static final int EXPONENTIAL = 80;
    /** Fog mode: the fog's weight grows linearly from the near to the far distance. */
    public static final int LINEAR = 81;

    /** Creates a linear fog from distance 0 to 1, with density 1 and black color. */
    public Fog() {
        super(Native.fogCreate(), true);
    }

    Fog(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * The fog's color.
     *
     * @return the color as 0x00RRGGBB
     */
    public int getColor() {
        return Native.fogGetColor(this);
    }

    /**
     * The density of exponential fog.
     *
     * @return the density, 0 or more
     */
    public float getDensity() {
        return Native.fogGetDensity(this);
    }

    /**
     * The distance at which linear fog hides everything.
     *
     * @return the far distance
     */
    public float getFarDistance() {
        return Native.fogGetFarDistance(this);
    }

    /**
     * How the fog grows with distance.
     *
     * @return {@link #EXPONENTIAL} or {@link #LINEAR}
     */
    public int getMode() {
        return Native.fogGetMode(this);
    }

    /**
     * The distance at which linear fog begins.
     *
     * @return the near distance
     */
    public float getNearDistance() {
        return Native.fogGetNearDistance(this);
    }

    /**
     * Sets the fog's color; the top byte is ignored.
     *
     * @param RGB the color as 0xRRGGBB
     */
    public void setColor(int RGB) {
        Native.fogSetColor(this, RGB);
    }

    /**
     * Sets the density of exponential fog: the fog's weight is {@code 1 - exp(-density * d)}
     * at eye distance d.
     *
     * @param density the density, 0 or more
     * @throws IllegalArgumentException if {@code density} is negative or NaN
     */
    public void setDensity(float density) {
        Native.fogSetDensity(this, density);
    }

    /**
     * Sets the span of linear fog: none at {@code near}, full at {@code far}; any values.
     *
     * @param near the distance where fog starts
     * @param far the distance where fog is complete
     */
    public void setLinear(float near, float far) {
        Native.fogSetLinear(this, near, far);
    }

    /**
     * Sets how the fog grows with distance.
     *
     * @param mode {@link #EXPONENTIAL} or {@link #LINEAR}
     * @throws IllegalArgumentException if {@code mode} is neither
     */
    public void setMode(int mode) {
        Native.fogSetMode(this, mode);
    }
}
