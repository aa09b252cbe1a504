package javax.microedition.m3g;

/**
 * A 2D image: mutable (zero-filled, written with set) or immutable (from
 * pixels or a palette).
 *
 * Pixels are rows from top to bottom, each row left to right, the bytes of a
 * pixel in format order (A; L; L A; R G B; R G B A).
 *
 * The platform-image constructor {@link #Image2D(int, Object)} accepts no
 * image class on this platform: the package is limited to CLDC 1.1, which has
 * no image type, so any non-null object gives IllegalArgumentException (null
 * gives NullPointerException). Decode images into bytes and use the byte[]
 * constructors; a VM that has its own Image class converts it through the C
 * call m3g_image2d_create_from_argb.
 */
public class Image2D extends Object3D {

    public static final int ALPHA = 96;
    public static final int LUMINANCE = 97;
    public static final int LUMINANCE_ALPHA = 98;
    public static final int RGB = 99;
    public static final int RGBA = 100;

    public Image2D(int format, Object image) {
        super(fromPlatformImage(format, image), true);
    }

    public Image2D(int format, int width, int height) {
        super(Native.image2dCreate(format, width, height), true);
    }

    public Image2D(int format, int width, int height, byte[] image) {
        super(Native.image2dCreateFromPixels(format, width, height, image), true);
    }

    public Image2D(int format, int width, int height, byte[] image, byte[] palette) {
        super(Native.image2dCreateFromPalette(format, width, height, palette, image), true);
    }

    Image2D(long handle, boolean created) {
        super(handle, created);
    }

    /** Always throws: see the class comment. */
    private static long fromPlatformImage(int format, Object image) {
        if (image == null) {
            throw new NullPointerException("Image2D.<init>: image is null");
        }
        throw new IllegalArgumentException(
            "Image2D.<init>: no platform image type is supported; use the byte[] constructors");
    }

    public int getFormat() {
        return Native.image2dGetFormat(this);
    }

    public int getHeight() {
        return Native.image2dGetHeight(this);
    }

    public int getWidth() {
        return Native.image2dGetWidth(this);
    }

    public boolean isMutable() {
        return Native.image2dIsMutable(this);
    }

    public void set(int x, int y, int width, int height, byte[] image) {
        Native.image2dSet(this, x, y, width, height, image);
    }
}
