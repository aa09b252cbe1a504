package javax.microedition.m3g;

/**
 * The rendering attributes of a submesh or sprite: a layer (-63..63) and
 * optional CompositingMode, Fog, PolygonMode, Material and one Texture2D per
 * texture unit (units 0..1).
 */
public class Appearance extends Object3D {

    /**
     * Creates an appearance at layer 0 with no components: no compositing mode, fog, polygon
     * mode, material or textures (the defaults of each then apply; without a material the
     * submesh is not lit).
     */
    public Appearance() {
        super(Native.appearanceCreate(), true);
    }

    Appearance(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * How fragments are blended and depth tested.
     *
     * @return the compositing mode, or null (the defaults of a new CompositingMode)
     */
    public CompositingMode getCompositingMode() {
        return Native.appearanceGetCompositingMode(this);
    }

    /**
     * The fog applied to what this appearance draws.
     *
     * @return the fog, or null for none
     */
    public Fog getFog() {
        return Native.appearanceGetFog(this);
    }

    /**
     * The rendering layer: lower layers are drawn first.
     *
     * @return the layer, in [-63, 63]
     */
    public int getLayer() {
        return Native.appearanceGetLayer(this);
    }

    /**
     * The material used for lighting.
     *
     * @return the material, or null (lighting off: the vertex or default colors are used)
     */
    public Material getMaterial() {
        return Native.appearanceGetMaterial(this);
    }

    /**
     * How polygons are culled, shaded and lit.
     *
     * @return the polygon mode, or null (the defaults of a new PolygonMode)
     */
    public PolygonMode getPolygonMode() {
        return Native.appearanceGetPolygonMode(this);
    }

    /**
     * The texture of one texture unit.
     *
     * @param index the unit, in [0, numTextureUnits)
     * @return the texture, or null
     * @throws IndexOutOfBoundsException if {@code index} is outside [0, numTextureUnits)
     */
    public Texture2D getTexture(int index) {
        return Native.appearanceGetTexture(this, index);
    }

    /**
     * Sets how fragments are blended and depth tested.
     *
     * @param compositingMode the compositing mode, or null for the defaults
     */
    public void setCompositingMode(CompositingMode compositingMode) {
        Native.appearanceSetCompositingMode(this, compositingMode);
    }

    /**
     * Sets the fog.
     *
     * @param fog the fog, or null for none
     */
    public void setFog(Fog fog) {
        Native.appearanceSetFog(this, fog);
    }

    /**
     * Sets the rendering layer: submeshes and sprites are drawn in ascending layer order, so a
     * higher layer is drawn over a lower one.
     *
     * @param layer the layer, in [-63, 63]
     * @throws IndexOutOfBoundsException if {@code layer} is outside [-63, 63]
     */
    public void setLayer(int layer) {
        Native.appearanceSetLayer(this, layer);
    }

    /**
     * Sets the material used for lighting.
     *
     * @param material the material, or null to draw unlit
     */
    public void setMaterial(Material material) {
        Native.appearanceSetMaterial(this, material);
    }

    /**
     * Sets how polygons are culled, shaded and lit.
     *
     * @param polygonMode the polygon mode, or null for the defaults
     */
    public void setPolygonMode(PolygonMode polygonMode) {
        Native.appearanceSetPolygonMode(this, polygonMode);
    }

    /**
     * Sets the texture of one texture unit; units are applied in ascending order.
     *
     * @param index the unit, in [0, numTextureUnits)
     * @param texture the texture, or null to turn the unit off
     * @throws IndexOutOfBoundsException if {@code index} is outside [0, numTextureUnits)
     */
    public void setTexture(int index, Texture2D texture) {
        Native.appearanceSetTexture(this, index, texture);
    }
}
