package javax.microedition.m3g;

/**
 * A 2D image: mutable (zero-filled, written with set) or immutable (from
 * pixels or a palette).
 *
 * Pixels are rows from top to bottom, each row left to right, the bytes of a
 * pixel in format order (A; L; L A; R G B; R G B A).
 *
 * The platform-image constructor {@link #Image2D(int, Object)} takes what an
 * adapter registered with org.openm3g.embed.Targets hands out as 32-bit ARGB
 * pixels (the whole surface; an opaque one reads as alpha 0xFF): on a desktop
 * JVM, a java.awt.image.BufferedImage of TYPE_INT_ARGB or TYPE_INT_RGB; a
 * VM's lcdui Image through its own adapter (this package is limited to CLDC
 * 1.1, which has no image type, and reaches the registry by name). Any other
 * object gives IllegalArgumentException, null NullPointerException. The image
 * is immutable and converted per format (ALPHA from A, LUMINANCE from the
 * BT.601 weights of R, G, B, ...; see m3g_image2d_create_from_argb).
 */
public class Image2D extends Object3D {

    /** Format: one byte per pixel, alpha only. */
    public static final int ALPHA = 96;
    /** Format: one byte per pixel, luminance only. */
    public static final int LUMINANCE = 97;
    /** Format: two bytes per pixel, luminance then alpha. */
    public static final int LUMINANCE_ALPHA = 98;
    /** Format: three bytes per pixel, red, green, blue. */
    public static final int RGB = 99;
    /** Format: four bytes per pixel, red, green, blue, alpha. */
    public static final int RGBA = 100;

    /**
     * Creates an immutable image from a platform image (see the class comment), converted to
     * {@code format}.
     *
     * @param format one of the format constants
     * @param image the platform image
     * @throws NullPointerException if {@code image} is null
     * @throws IllegalArgumentException if {@code image} is not a supported platform image or
     *         the format is unknown
     */
    public Image2D(int format, Object image) {
        super(fromPlatformImage(format, image), true);
    }

    /**
     * Creates a mutable image with all bytes 0, written with {@link #set}, usable as a
     * rendering target.
     *
     * @param format one of the format constants
     * @param width the width in pixels, 1 or more
     * @param height the height in pixels, 1 or more
     * @throws IllegalArgumentException if the format is unknown or a size is not positive or
     *         too large
     */
    public Image2D(int format, int width, int height) {
        super(Native.image2dCreate(format, width, height), true);
    }

    /**
     * Creates an immutable image from pixel bytes (rows top to bottom, each pixel's bytes in
     * format order); extra bytes are ignored.
     *
     * @param format one of the format constants
     * @param width the width in pixels, 1 or more
     * @param height the height in pixels, 1 or more
     * @param image at least width * height * bytes-per-pixel bytes
     * @throws NullPointerException if {@code image} is null
     * @throws IllegalArgumentException if {@code image} is too short, the format is unknown or
     *         a size is not positive or too large
     */
    public Image2D(int format, int width, int height, byte[] image) {
        super(Native.image2dCreateFromPixels(format, width, height, image), true);
    }

    /**
     * Creates an immutable image from one palette index per pixel; the palette holds the
     * colors, each in format order.
     *
     * @param format one of the format constants, the format of the palette's entries
     * @param width the width in pixels, 1 or more
     * @param height the height in pixels, 1 or more
     * @param image at least width * height indices (unsigned bytes)
     * @param palette up to 256 entries of bytes-per-pixel bytes each
     * @throws NullPointerException if {@code image} or {@code palette} is null
     * @throws IllegalArgumentException if {@code image} is too short, an index is past the
     *         palette, the palette is not a whole number of entries (when shorter than 256
     *         entries), the format is unknown or a size is not positive or too large
     */
    public Image2D(int format, int width, int height, byte[] image, byte[] palette) {
        super(Native.image2dCreateFromPalette(format, width, height, palette, image), true);
    }

    Image2D(long handle, boolean created) {
        super(handle, created);
    }

    /** See the class comment. */
    private static long fromPlatformImage(int format, Object image) {
        if (image == null) {
            throw new NullPointerException("Image2D.<init>: image is null");
        }
        Object[] px = Platform.pixelTarget(image);
        if (px == null || !(px[0] instanceof int[])) {
            if (px != null) {
                ((Runnable) px[2]).run();
            }
            // StringBuffer: CLDC 1.1 has no StringBuilder (which + compiles to)
            StringBuffer msg = new StringBuffer("Image2D.<init>: unsupported image class ");
            msg.append(image.getClass().getName());
            msg.append(" (a BufferedImage of TYPE_INT_ARGB or TYPE_INT_RGB on a desktop JVM, or"
                       + " a 32-bit ARGB surface of an adapter registered with"
                       + " org.openm3g.embed.Targets)");
            throw new IllegalArgumentException(msg.toString());
        }
        // the whole surface (geometry: offset, stride, width, height, format,
        // alpha, ...; see org.openm3g.embed.TargetBridge), read and unlocked
        int[] geo = (int[]) px[1];
        try {
            return Native.image2dCreateFromArgb(format, geo[2], geo[3], (int[]) px[0], geo[0],
                                                geo[1], geo[5] != 0);
        } finally {
            ((Runnable) px[2]).run();
        }
    }

    /**
     * The pixel format.
     *
     * @return one of the format constants
     */
    public int getFormat() {
        return Native.image2dGetFormat(this);
    }

    /**
     * The height.
     *
     * @return the height in pixels
     */
    public int getHeight() {
        return Native.image2dGetHeight(this);
    }

    /**
     * The width.
     *
     * @return the width in pixels
     */
    public int getWidth() {
        return Native.image2dGetWidth(this);
    }

    /**
     * Whether the pixels can be changed with {@link #set} (and the image used as a target).
     *
     * @return true for an image made by {@link #Image2D(int, int, int)}
     */
    public boolean isMutable() {
        return Native.image2dIsMutable(this);
    }

    /**
     * Overwrites a rectangle of a mutable image with pixel bytes in format order, rows top to
     * bottom.
     *
     * @param x the rectangle's left column, 0 or more
     * @param y the rectangle's top row, 0 or more
     * @param width the rectangle's width, 1 or more
     * @param height the rectangle's height, 1 or more
     * @param image at least width * height * bytes-per-pixel bytes
     * @throws NullPointerException if {@code image} is null
     * @throws IllegalStateException if the image is immutable
     * @throws IllegalArgumentException if the rectangle is empty or reaches outside the image,
     *         or {@code image} is too short
     */
    public void set(int x, int y, int width, int height, byte[] image) {
        Native.image2dSet(this, x, y, width, height, image);
    }
}
