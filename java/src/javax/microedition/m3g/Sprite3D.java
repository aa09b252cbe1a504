package javax.microedition.m3g;

/** A screen-facing, cropped Image2D rectangle, scaled or pixel-sized. */
public class Sprite3D extends Node {

    public Sprite3D(boolean scaled, Image2D image, Appearance appearance) {
        super(Native.sprite3dCreate(scaled, image, appearance), true);
    }

    Sprite3D(long handle, boolean created) {
        super(handle, created);
    }

    public Appearance getAppearance() {
        return Native.sprite3dGetAppearance(this);
    }

    public int getCropHeight() {
        return Native.sprite3dGetCrop(this, 3);
    }

    public int getCropWidth() {
        return Native.sprite3dGetCrop(this, 2);
    }

    public int getCropX() {
        return Native.sprite3dGetCrop(this, 0);
    }

    public int getCropY() {
        return Native.sprite3dGetCrop(this, 1);
    }

    public Image2D getImage() {
        return Native.sprite3dGetImage(this);
    }

    public boolean isScaled() {
        return Native.sprite3dIsScaled(this);
    }

    public void setAppearance(Appearance appearance) {
        Native.sprite3dSetAppearance(this, appearance);
    }

    public void setCrop(int cropX, int cropY, int width, int height) {
        Native.sprite3dSetCrop(this, cropX, cropY, width, height);
    }

    public void setImage(Image2D image) {
        Native.sprite3dSetImage(this, image);
    }
}
