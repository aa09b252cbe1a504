package javax.microedition.m3g;

/** A screen-facing, cropped Image2D rectangle, scaled or pixel-sized. */
public class Sprite3D extends Node {

    /**
     * Creates a sprite of a whole image (the crop is the image, within maxSpriteCropDimension).
     *
     * @param scaled true for a 1 x 1 square in the sprite's coordinates that shrinks with
     *        distance; false for a fixed size in pixels (the crop's)
     * @param image the image
     * @param appearance the appearance (of which a sprite uses the compositing mode and fog),
     *        or null (the sprite is not drawn)
     * @throws NullPointerException if {@code image} is null
     */
    public Sprite3D(boolean scaled, Image2D image, Appearance appearance) {
        super(Native.sprite3dCreate(scaled, image, appearance), true);
    }

    Sprite3D(long handle, boolean created) {
        super(handle, created);
    }

    /**
     * The sprite's appearance.
     *
     * @return the appearance, or null
     */
    public Appearance getAppearance() {
        return Native.sprite3dGetAppearance(this);
    }

    /**
     * The height of the image area drawn; negative when the image is flipped vertically.
     *
     * @return the crop height
     */
    public int getCropHeight() {
        return Native.sprite3dGetCrop(this, 3);
    }

    /**
     * The width of the image area drawn; negative when the image is flipped horizontally.
     *
     * @return the crop width
     */
    public int getCropWidth() {
        return Native.sprite3dGetCrop(this, 2);
    }

    /**
     * The left edge of the image area drawn.
     *
     * @return the crop x in image pixels
     */
    public int getCropX() {
        return Native.sprite3dGetCrop(this, 0);
    }

    /**
     * The top edge of the image area drawn.
     *
     * @return the crop y in image pixels
     */
    public int getCropY() {
        return Native.sprite3dGetCrop(this, 1);
    }

    /**
     * The sprite's image.
     *
     * @return the image, never null
     */
    public Image2D getImage() {
        return Native.sprite3dGetImage(this);
    }

    /**
     * Whether the sprite's size follows its distance (true) or is a fixed size in pixels.
     *
     * @return the scaled flag given at construction
     */
    public boolean isScaled() {
        return Native.sprite3dIsScaled(this);
    }

    /**
     * Sets the appearance.
     *
     * @param appearance the appearance, or null to stop drawing the sprite
     */
    public void setAppearance(Appearance appearance) {
        Native.sprite3dSetAppearance(this, appearance);
    }

    /**
     * Sets the image area drawn; only its part inside the image shows. A negative width or
     * height mirrors the image in that direction.
     *
     * @param cropX the left edge in image pixels
     * @param cropY the top edge in image pixels
     * @param width the width, at most maxSpriteCropDimension in magnitude
     * @param height the height, at most maxSpriteCropDimension in magnitude
     * @throws IllegalArgumentException if |width| or |height| exceeds maxSpriteCropDimension
     */
    public void setCrop(int cropX, int cropY, int width, int height) {
        Native.sprite3dSetCrop(this, cropX, cropY, width, height);
    }

    /**
     * Replaces the image; the crop becomes the whole new image.
     *
     * @param image the image
     * @throws NullPointerException if {@code image} is null
     */
    public void setImage(Image2D image) {
        Native.sprite3dSetImage(this, image);
    }
}
