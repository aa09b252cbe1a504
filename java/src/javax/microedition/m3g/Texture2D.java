package javax.microedition.m3g;

/**
 * A texture: an Image2D (power-of-two sides up to 4096) with blending,
 * wrapping, filtering and a blend color (0x00RRGGBB); its Transformable
 * transform maps texture coordinates and accepts any matrix.
 */
public class Texture2D extends Transformable {

    /** Level filter: only the base image is used (no mipmaps). */
    public static final int FILTER_BASE_LEVEL = 208;
    /** Filter: the nearest texels (or levels) are blended linearly. */
    public static final int FILTER_LINEAR = 209;
    /** Filter: the nearest texel (or level) is taken. */
    public static final int FILTER_NEAREST = 210;
    /** Blending: the texture color is added to the incoming color. */
    public static final int FUNC_ADD = 224;
    /** Blending: the texture color mixes the incoming color with the blend color. */
    public static final int FUNC_BLEND = 225;
    /** Blending: the texture is laid over the incoming color by its alpha. */
    public static final int FUNC_DECAL = 226;
    /** Blending: the texture color multiplies the incoming color. */
    public static final int FUNC_MODULATE = 227;
    /** Blending: the texture color replaces the incoming color. */
    public static final int FUNC_REPLACE = 228;
    /** Wrapping: coordinates outside [0, 1] take the edge texels. */
    public static final int WRAP_CLAMP = 240;
    /** Wrapping: the image repeats outside [0, 1]. */
    public static final int WRAP_REPEAT = 241;

    /**
     * Creates a texture of an image with an identity transform, {@link #FUNC_MODULATE},
     * {@link #WRAP_REPEAT} both ways, {@link #FILTER_BASE_LEVEL} and {@link #FILTER_NEAREST},
     * and blend color 0.
     *
     * @param image the image; its width and height must be powers of two up to
     *        maxTextureDimension
     * @throws NullPointerException if {@code image} is null
     * @throws IllegalArgumentException if the image's width or height is not such a power of two
     */
    public Texture2D(Image2D image) {
        super(Native.texture2dCreate(image), true);
    }

    Texture2D(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * The constant color used by {@link #FUNC_BLEND}.
     *
     * @return the color as 0x00RRGGBB
     */
    public int getBlendColor() {
        return Native.texture2dGetBlendColor(this);
    }

    /**
     * How the texture combines with the incoming color.
     *
     * @return one of the FUNC_ constants
     */
    public int getBlending() {
        return Native.texture2dGetBlending(this);
    }

    /**
     * The texture's image.
     *
     * @return the image, never null
     */
    public Image2D getImage() {
        return Native.texture2dGetImage(this);
    }

    /**
     * How texels are sampled within a level.
     *
     * @return {@link #FILTER_LINEAR} or {@link #FILTER_NEAREST}
     */
    public int getImageFilter() {
        return Native.texture2dGetImageFilter(this);
    }

    /**
     * How mipmap levels are chosen.
     *
     * @return {@link #FILTER_BASE_LEVEL}, {@link #FILTER_LINEAR} or {@link #FILTER_NEAREST}
     */
    public int getLevelFilter() {
        return Native.texture2dGetLevelFilter(this);
    }

    /**
     * How the S coordinate is treated outside [0, 1].
     *
     * @return {@link #WRAP_CLAMP} or {@link #WRAP_REPEAT}
     */
    public int getWrappingS() {
        return Native.texture2dGetWrappingS(this);
    }

    /**
     * How the T coordinate is treated outside [0, 1].
     *
     * @return {@link #WRAP_CLAMP} or {@link #WRAP_REPEAT}
     */
    public int getWrappingT() {
        return Native.texture2dGetWrappingT(this);
    }

    /**
     * Sets the constant color used by {@link #FUNC_BLEND}; the top byte is ignored.
     *
     * @param RGB the color as 0xRRGGBB
     */
    public void setBlendColor(int RGB) {
        Native.texture2dSetBlendColor(this, RGB);
    }

    /**
     * Sets how the texture combines with the incoming color.
     *
     * @param func {@link #FUNC_ADD}, {@link #FUNC_BLEND}, {@link #FUNC_DECAL},
     *        {@link #FUNC_MODULATE} or {@link #FUNC_REPLACE}
     * @throws IllegalArgumentException if {@code func} is none of them
     */
    public void setBlending(int func) {
        Native.texture2dSetBlending(this, func);
    }

    /**
     * Sets how mipmap levels are chosen and texels sampled.
     *
     * @param levelFilter {@link #FILTER_BASE_LEVEL}, {@link #FILTER_LINEAR} or
     *        {@link #FILTER_NEAREST}
     * @param imageFilter {@link #FILTER_LINEAR} or {@link #FILTER_NEAREST}
     * @throws IllegalArgumentException if a filter is not one of those allowed
     */
    public void setFiltering(int levelFilter, int imageFilter) {
        Native.texture2dSetFiltering(this, levelFilter, imageFilter);
    }

    /**
     * Replaces the texture's image.
     *
     * @param image the image; its width and height must be powers of two up to
     *        maxTextureDimension
     * @throws NullPointerException if {@code image} is null
     * @throws IllegalArgumentException if the image's width or height is not such a power of two
     */
    public void setImage(Image2D image) {
        Native.texture2dSetImage(this, image);
    }

    /**
     * Sets how coordinates outside [0, 1] are treated, per direction.
     *
     * @param wrapS {@link #WRAP_CLAMP} or {@link #WRAP_REPEAT}
     * @param wrapT {@link #WRAP_CLAMP} or {@link #WRAP_REPEAT}
     * @throws IllegalArgumentException if a mode is neither
     */
    public void setWrapping(int wrapS, int wrapT) {
        Native.texture2dSetWrapping(this, wrapS, wrapT);
    }
}
