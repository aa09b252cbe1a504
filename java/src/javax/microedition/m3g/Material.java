package javax.microedition.m3g;

/**
 * Lighting colors (0xAARRGGBB; only the diffuse color keeps its alpha, the
 * others read back with alpha 0), shininess and vertex color tracking.
 */
public class Material extends Object3D {

    public static final int AMBIENT = 1024;
    public static final int DIFFUSE = 2048;
    public static final int EMISSIVE = 4096;
    public static final int SPECULAR = 8192;

    public Material() {
        super(Native.materialCreate(), true);
    }

    Material(long handle, boolean created) {
        super(handle, created);
    }

    public int getColor(int target) {
        return Native.materialGetColor(this, target);
    }

    public float getShininess() {
        return Native.materialGetShininess(this);
    }

    public boolean isVertexColorTrackingEnabled() {
        return Native.materialIsVertexColorTrackingEnabled(this);
    }

    public void setColor(int target, int ARGB) {
        Native.materialSetColor(this, target, ARGB);
    }

    public void setShininess(float shininess) {
        Native.materialSetShininess(this, shininess);
    }

    public void setVertexColorTrackingEnable(boolean enable) {
        Native.materialSetVertexColorTrackingEnable(this, enable);
    }
}
