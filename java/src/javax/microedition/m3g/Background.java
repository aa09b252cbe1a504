package javax.microedition.m3g;

/**
 * How the color and depth buffers are cleared: a color (0xAARRGGBB), an
 * optional RGB or RGBA image with a crop rectangle and BORDER / REPEAT modes,
 * and the clear enables.
 */
public class Background extends Object3D {

    public static final int BORDER = 32;
    public static final int REPEAT = 33;

    public Background() {
        super(Native.backgroundCreate(), true);
    }

    Background(long handle, boolean created) {
        super(handle, created);
    }

    public int getColor() {
        return Native.backgroundGetColor(this);
    }

    public int getCropHeight() {
        return Native.backgroundGetCropHeight(this);
    }

    public int getCropWidth() {
        return Native.backgroundGetCropWidth(this);
    }

    public int getCropX() {
        return Native.backgroundGetCropX(this);
    }

    public int getCropY() {
        return Native.backgroundGetCropY(this);
    }

    public Image2D getImage() {
        return Native.backgroundGetImage(this);
    }

    public int getImageModeX() {
        return Native.backgroundGetImageModeX(this);
    }

    public int getImageModeY() {
        return Native.backgroundGetImageModeY(this);
    }

    public boolean isColorClearEnabled() {
        return Native.backgroundIsColorClearEnabled(this);
    }

    public boolean isDepthClearEnabled() {
        return Native.backgroundIsDepthClearEnabled(this);
    }

    public void setColor(int ARGB) {
        Native.backgroundSetColor(this, ARGB);
    }

    public void setColorClearEnable(boolean enable) {
        Native.backgroundSetColorClearEnable(this, enable);
    }

    public void setCrop(int cropX, int cropY, int width, int height) {
        Native.backgroundSetCrop(this, cropX, cropY, width, height);
    }

    public void setDepthClearEnable(boolean enable) {
        Native.backgroundSetDepthClearEnable(this, enable);
    }

    public void setImage(Image2D image) {
        Native.backgroundSetImage(this, image);
    }

    public void setImageMode(int modeX, int modeY) {
        Native.backgroundSetImageMode(this, modeX, modeY);
    }
}
