package javax.microedition.m3g;

/**
 * How the color and depth buffers are cleared: a color (0xAARRGGBB), an
 * optional RGB or RGBA image with a crop rectangle and BORDER / REPEAT modes,
 * and the clear enables.
 */
public class Background extends Object3D {

    /** Image mode: outside the crop rectangle's image the background color shows. */
    public static final int BORDER = 32;
    /** Image mode: the image repeats beyond its edges. */
    public static final int REPEAT = 33;

    /**
     * Creates a background that clears color to 0x00000000 and depth to the far plane, with
     * no image.
     */
    public Background() {
        super(Native.backgroundCreate(), true);
    }

    Background(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * The clear color.
     *
     * @return the color as 0xAARRGGBB
     */
    public int getColor() {
        return Native.backgroundGetColor(this);
    }

    /**
     * The height of the image area drawn.
     *
     * @return the crop height in pixels
     */
    public int getCropHeight() {
        return Native.backgroundGetCropHeight(this);
    }

    /**
     * The width of the image area drawn.
     *
     * @return the crop width in pixels
     */
    public int getCropWidth() {
        return Native.backgroundGetCropWidth(this);
    }

    /**
     * The left edge of the image area drawn.
     *
     * @return the crop x in image pixels
     */
    public int getCropX() {
        return Native.backgroundGetCropX(this);
    }

    /**
     * The top edge of the image area drawn.
     *
     * @return the crop y in image pixels
     */
    public int getCropY() {
        return Native.backgroundGetCropY(this);
    }

    /**
     * The image drawn behind the scene.
     *
     * @return the image, or null
     */
    public Image2D getImage() {
        return Native.backgroundGetImage(this);
    }

    /**
     * How the image is continued horizontally beyond its edges.
     *
     * @return {@link #BORDER} or {@link #REPEAT}
     */
    public int getImageModeX() {
        return Native.backgroundGetImageModeX(this);
    }

    /**
     * How the image is continued vertically beyond its edges.
     *
     * @return {@link #BORDER} or {@link #REPEAT}
     */
    public int getImageModeY() {
        return Native.backgroundGetImageModeY(this);
    }

    /**
     * Whether clearing writes the color (or image) into the color buffer.
     *
     * @return the color clear flag (default true)
     */
    public boolean isColorClearEnabled() {
        return Native.backgroundIsColorClearEnabled(this);
    }

    /**
     * Whether clearing resets the depth buffer to the far plane.
     *
     * @return the depth clear flag (default true)
     */
    public boolean isDepthClearEnabled() {
        return Native.backgroundIsDepthClearEnabled(this);
    }

    /**
     * Sets the clear color, drawn where there is no image.
     *
     * @param ARGB the color as 0xAARRGGBB
     */
    public void setColor(int ARGB) {
        Native.backgroundSetColor(this, ARGB);
    }

    /**
     * Enables or disables clearing the color buffer.
     *
     * @param enable the color clear flag
     */
    public void setColorClearEnable(boolean enable) {
        Native.backgroundSetColorClearEnable(this, enable);
    }

    /**
     * Sets the area of the image that is stretched over the viewport; it may extend beyond
     * the image, where the image modes apply.
     *
     * @param cropX the left edge in image pixels
     * @param cropY the top edge in image pixels
     * @param width the width, 0 or more
     * @param height the height, 0 or more
     * @throws IllegalArgumentException if {@code width} or {@code height} is negative
     */
    public void setCrop(int cropX, int cropY, int width, int height) {
        Native.backgroundSetCrop(this, cropX, cropY, width, height);
    }

    /**
     * Enables or disables clearing the depth buffer.
     *
     * @param enable the depth clear flag
     */
    public void setDepthClearEnable(boolean enable) {
        Native.backgroundSetDepthClearEnable(this, enable);
    }

    /**
     * Sets the image drawn behind the scene; the crop rectangle becomes the whole image. Its
     * format must match the target's when clearing.
     *
     * @param image an RGB or RGBA image, or null for the color only
     * @throws IllegalArgumentException if {@code image} is neither RGB nor RGBA
     */
    public void setImage(Image2D image) {
        Native.backgroundSetImage(this, image);
    }

    /**
     * Sets how the image is continued beyond its edges, per direction.
     *
     * @param modeX {@link #BORDER} or {@link #REPEAT}
     * @param modeY {@link #BORDER} or {@link #REPEAT}
     * @throws IllegalArgumentException if a mode is neither
     */
    public void setImageMode(int modeX, int modeY) {
        Native.backgroundSetImageMode(this, modeX, modeY);
    }
}
