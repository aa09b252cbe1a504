package javax.microedition.m3g;

/**
 * Lighting colors (0xAARRGGBB; only the diffuse color keeps its alpha, the
 * others read back with alpha 0), shininess and vertex color tracking.
 */
public class Material extends Object3D {

    /** Color target: reflected ambient light. */
    public static final int AMBIENT = 1024;
    /** Color target: reflected diffuse light; its alpha is the surface's alpha. */
    public static final int DIFFUSE = 2048;
    /** Color target: light emitted by the surface itself. */
    public static final int EMISSIVE = 4096;
    /** Color target: highlights. */
    public static final int SPECULAR = 8192;

    /**
     * Creates a material with ambient 0x00333333, diffuse 0xFFCCCCCC, emissive and specular
     * black, shininess 0 and vertex color tracking off.
     */
    public Material() {
        super(Native.materialCreate(), true);
    }

    Material(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * Reads one of the material's colors.
     *
     * @param target exactly one of {@link #AMBIENT}, {@link #DIFFUSE}, {@link #EMISSIVE} and
     *        {@link #SPECULAR}
     * @return the color as 0xAARRGGBB (alpha 0 except for the diffuse color)
     * @throws IllegalArgumentException if {@code target} is not exactly one of them
     */
    public int getColor(int target) {
        return Native.materialGetColor(this, target);
    }

    /**
     * The specular exponent.
     *
     * @return the shininess, in [0, 128]
     */
    public float getShininess() {
        return Native.materialGetShininess(this);
    }

    /**
     * Whether the vertex colors stand in for the ambient and diffuse colors.
     *
     * @return the tracking flag
     */
    public boolean isVertexColorTrackingEnabled() {
        return Native.materialIsVertexColorTrackingEnabled(this);
    }

    /**
     * Sets one or more of the material's colors to the same value; only the diffuse color
     * keeps the alpha.
     *
     * @param target a bitwise OR of {@link #AMBIENT}, {@link #DIFFUSE}, {@link #EMISSIVE} and
     *        {@link #SPECULAR}
     * @param ARGB the color as 0xAARRGGBB
     * @throws IllegalArgumentException if {@code target} is 0 or has another bit set
     */
    public void setColor(int target, int ARGB) {
        Native.materialSetColor(this, target, ARGB);
    }

    /**
     * Sets the specular exponent: higher values make smaller highlights.
     *
     * @param shininess the exponent, in [0, 128]
     * @throws IllegalArgumentException if {@code shininess} is outside [0, 128]
     */
    public void setShininess(float shininess) {
        Native.materialSetShininess(this, shininess);
    }

    /**
     * Enables or disables taking the ambient and diffuse colors from the vertex colors.
     *
     * @param enable the tracking flag
     */
    public void setVertexColorTrackingEnable(boolean enable) {
        Native.materialSetVertexColorTrackingEnable(this, enable);
    }
}
