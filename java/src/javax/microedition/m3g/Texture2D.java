package javax.microedition.m3g;

/**
 * A texture: an Image2D (power-of-two sides up to 4096) with blending,
 * wrapping, filtering and a blend color (0x00RRGGBB); its Transformable
 * transform maps texture coordinates and accepts any matrix.
 */
public class Texture2D extends Transformable {

    public static final int FILTER_BASE_LEVEL = 208;
    public static final int FILTER_LINEAR = 209;
    public static final int FILTER_NEAREST = 210;
    public static final int FUNC_ADD = 224;
    public static final int FUNC_BLEND = 225;
    public static final int FUNC_DECAL = 226;
    public static final int FUNC_MODULATE = 227;
    public static final int FUNC_REPLACE = 228;
    public static final int WRAP_CLAMP = 240;
    public static final int WRAP_REPEAT = 241;

    public Texture2D(Image2D image) {
        super(Native.texture2dCreate(image), true);
    }

    Texture2D(long handle, boolean created) {
        super(handle, created);
    }

    public int getBlendColor() {
        return Native.texture2dGetBlendColor(this);
    }

    public int getBlending() {
        return Native.texture2dGetBlending(this);
    }

    public Image2D getImage() {
        return Native.texture2dGetImage(this);
    }

    public int getImageFilter() {
        return Native.texture2dGetImageFilter(this);
    }

    public int getLevelFilter() {
        return Native.texture2dGetLevelFilter(this);
    }

    public int getWrappingS() {
        return Native.texture2dGetWrappingS(this);
    }

    public int getWrappingT() {
        return Native.texture2dGetWrappingT(this);
    }

    public void setBlendColor(int RGB) {
        Native.texture2dSetBlendColor(this, RGB);
    }

    public void setBlending(int func) {
        Native.texture2dSetBlending(this, func);
    }

    public void setFiltering(int levelFilter, int imageFilter) {
        Native.texture2dSetFiltering(this, levelFilter, imageFilter);
    }

    public void setImage(Image2D image) {
        Native.texture2dSetImage(this, image);
    }

    public void setWrapping(int wrapS, int wrapT) {
        Native.texture2dSetWrapping(this, wrapS, wrapT);
    }
}
