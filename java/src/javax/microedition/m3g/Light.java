package javax.microedition.m3g;

/** An ambient, directional, omnidirectional or spot light Node. */
public class Light extends Node {

    public static final int AMBIENT = 128;
    public static final int DIRECTIONAL = 129;
    public static final int OMNI = 130;
    public static final int SPOT = 131;

    public Light() {
        super(Native.lightCreate(), true);
    }

    Light(long handle, boolean created) {
        super(handle, created);
    }

    public int getColor() {
        return Native.lightGetColor(this);
    }

    public float getConstantAttenuation() {
        return Native.lightGetAttenuation(this, 0);
    }

    public float getIntensity() {
        return Native.lightGetIntensity(this);
    }

    public float getLinearAttenuation() {
        return Native.lightGetAttenuation(this, 1);
    }

    public int getMode() {
        return Native.lightGetMode(this);
    }

    public float getQuadraticAttenuation() {
        return Native.lightGetAttenuation(this, 2);
    }

    public float getSpotAngle() {
        return Native.lightGetSpotAngle(this);
    }

    public float getSpotExponent() {
        return Native.lightGetSpotExponent(this);
    }

    public void setAttenuation(float constant, float linear, float quadratic) {
        Native.lightSetAttenuation(this, constant, linear, quadratic);
    }

    public void setColor(int RGB) {
        Native.lightSetColor(this, RGB);
    }

    public void setIntensity(float intensity) {
        Native.lightSetIntensity(this, intensity);
    }

    public void setMode(int mode) {
        Native.lightSetMode(this, mode);
    }

    public void setSpotAngle(float angle) {
        Native.lightSetSpotAngle(this, angle);
    }

    public void setSpotExponent(float exponent) {
        Native.lightSetSpotExponent(this, exponent);
    }
}
