package javax.microedition.m3g;

/** An ambient, directional, omnidirectional or spot light Node. */
public class Light extends Node {

    /** Light mode: lights every surface alike, from no direction. */
    public static final int AMBIENT = 128;
    /** Light mode: parallel rays along the light's -Z axis. */
    public static final int DIRECTIONAL = 129;
    /** Light mode: a point at the light's origin shining in every direction. */
    public static final int OMNI = 130;
    /** Light mode: a cone along the light's -Z axis from its origin. */
    public static final int SPOT = 131;

    /**
     * Creates a white directional light of intensity 1, with no attenuation (constant 1), a
     * 45 degree spot angle and spot exponent 0.
     */
    public Light() {
        super(Native.lightCreate(), true);
    }

    Light(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * The light's color.
     *
     * @return the color as 0x00RRGGBB
     */
    public int getColor() {
        return Native.lightGetColor(this);
    }

    /**
     * The constant term of the distance attenuation.
     *
     * @return the constant attenuation
     */
    public float getConstantAttenuation() {
        return Native.lightGetAttenuation(this, 0);
    }

    /**
     * The factor the light's color is multiplied by.
     *
     * @return the intensity
     */
    public float getIntensity() {
        return Native.lightGetIntensity(this);
    }

    /**
     * The term of the distance attenuation proportional to the distance.
     *
     * @return the linear attenuation
     */
    public float getLinearAttenuation() {
        return Native.lightGetAttenuation(this, 1);
    }

    /**
     * The kind of light.
     *
     * @return {@link #AMBIENT}, {@link #DIRECTIONAL}, {@link #OMNI} or {@link #SPOT}
     */
    public int getMode() {
        return Native.lightGetMode(this);
    }

    /**
     * The term of the distance attenuation proportional to the squared distance.
     *
     * @return the quadratic attenuation
     */
    public float getQuadraticAttenuation() {
        return Native.lightGetAttenuation(this, 2);
    }

    /**
     * Half the opening angle of the spot cone, in degrees.
     *
     * @return the spot angle
     */
    public float getSpotAngle() {
        return Native.lightGetSpotAngle(this);
    }

    /**
     * How sharply a spot light falls off from the cone's axis.
     *
     * @return the spot exponent
     */
    public float getSpotExponent() {
        return Native.lightGetSpotExponent(this);
    }

    /**
     * Sets the distance attenuation of omni and spot lights: the light is divided by
     * {@code constant + linear * d + quadratic * d * d}.
     *
     * @param constant the constant term, 0 or more
     * @param linear the linear term, 0 or more
     * @param quadratic the quadratic term, 0 or more
     * @throws IllegalArgumentException if a term is negative or all three are 0
     */
    public void setAttenuation(float constant, float linear, float quadratic) {
        Native.lightSetAttenuation(this, constant, linear, quadratic);
    }

    /**
     * Sets the light's color; the top byte is ignored.
     *
     * @param RGB the color as 0xRRGGBB
     */
    public void setColor(int RGB) {
        Native.lightSetColor(this, RGB);
    }

    /**
     * Sets the factor the color is multiplied by; any value, negative ones darken.
     *
     * @param intensity the intensity
     */
    public void setIntensity(float intensity) {
        Native.lightSetIntensity(this, intensity);
    }

    /**
     * Sets the kind of light.
     *
     * @param mode {@link #AMBIENT}, {@link #DIRECTIONAL}, {@link #OMNI} or {@link #SPOT}
     * @throws IllegalArgumentException if {@code mode} is none of them
     */
    public void setMode(int mode) {
        Native.lightSetMode(this, mode);
    }

    /**
     * Sets half the opening angle of the spot cone.
     *
     * @param angle the angle in degrees, in [0, 90]
     * @throws IllegalArgumentException if {@code angle} is outside [0, 90]
     */
    public void setSpotAngle(float angle) {
        Native.lightSetSpotAngle(this, angle);
    }

    /**
     * Sets how sharply a spot light falls off from its axis (0: evenly across the cone).
     *
     * @param exponent the exponent, in [0, 128]
     * @throws IllegalArgumentException if {@code exponent} is outside [0, 128]
     */
    public void setSpotExponent(float exponent) {
        Native.lightSetSpotExponent(this, exponent);
    }
}
