package javax.microedition.m3g;

/**
 * The rendering attributes of a submesh or sprite: a layer (-63..63) and
 * optional CompositingMode, Fog, PolygonMode, Material and one Texture2D per
 * texture unit (units 0..1).
 */
public class Appearance extends Object3D {

    public Appearance() {
        super(Native.appearanceCreate(), true);
    }

    Appearance(long handle, boolean created) {
        super(handle, created);
    }

    public CompositingMode getCompositingMode() {
        return Native.appearanceGetCompositingMode(this);
    }

    public Fog getFog() {
        return Native.appearanceGetFog(this);
    }

    public int getLayer() {
        return Native.appearanceGetLayer(this);
    }

    public Material getMaterial() {
        return Native.appearanceGetMaterial(this);
    }

    public PolygonMode getPolygonMode() {
        return Native.appearanceGetPolygonMode(this);
    }

    public Texture2D getTexture(int index) {
        return Native.appearanceGetTexture(this, index);
    }

    public void setCompositingMode(CompositingMode compositingMode) {
        Native.appearanceSetCompositingMode(this, compositingMode);
    }

    public void setFog(Fog fog) {
        Native.appearanceSetFog(this, fog);
    }

    public void setLayer(int layer) {
        Native.appearanceSetLayer(this, layer);
    }

    public void setMaterial(Material material) {
        Native.appearanceSetMaterial(this, material);
    }

    public void setPolygonMode(PolygonMode polygonMode) {
        Native.appearanceSetPolygonMode(this, polygonMode);
    }

    public void setTexture(int index, Texture2D texture) {
        Native.appearanceSetTexture(this, index, texture);
    }
}
