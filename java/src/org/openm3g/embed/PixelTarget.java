package org.openm3g.embed;

/**
 * What a {@link TargetAdapter} hands to Graphics3D.bindTarget: the pixels of
 * a surface, the part of it to draw into, and how to write alpha.
 *
 * <p>Pixel (x, y) of the surface is {@code pixels[offset + y * stride + x]},
 * row 0 at the top; {@code pixels} is an {@code int[]} of 0xAARRGGBB
 * ({@link #ARGB8888}) or a {@code short[]} of RRRRRGGGGGGBBBBB
 * ({@link #RGB565}). M3G draws into the clip rectangle of the translated
 * Graphics: the clip is given in the Graphics' own coordinates, as
 * {@code Graphics.getClipX()} reports it, and the translation is where the
 * Graphics' origin lies on the surface ({@code getTranslateX()}), so the clip
 * covers surface pixels {@code translateX + clipX ..} (cut to the surface).
 * An empty clip draws nothing. Graphics3D's viewport starts as that clip
 * and is given and reported relative to the translated origin.
 *
 * <p>Graphics3D reads the pixels inside the clip when the target is bound
 * and writes them back when it is released, then calls
 * {@link TargetAdapter#unlock}; the array must not change in between.
 */
public final class PixelTarget {

    /** int[] of 0xAARRGGBB. */
    public static final int ARGB8888 = 0;
    /** short[] of 5-6-5 bit RGB (rounded to nearest each way). */
    public static final int RGB565 = 1;

    /** ARGB8888 only: the rendered alpha is written (a translucent surface). */
    public static final int ALPHA_RENDERED = 0;
    /** ARGB8888 only: alpha 0xFF is written; the top byte is read as opaque. */
    public static final int ALPHA_OPAQUE = 1;
    /** ARGB8888 only: the top byte already there is kept; read as opaque. */
    public static final int ALPHA_KEEP = 2;

    private final Object pixels;
    private final int format;
    private final int offset;
    private final int stride;
    private final int width;
    private final int height;
    private int alpha;
    private int translateX;
    private int translateY;
    private int clipX;
    private int clipY;
    private int clipWidth;
    private int clipHeight;

    /**
     * A surface of width x height pixels, with no translation, the whole
     * surface as the clip and, for ARGB8888, {@link #ALPHA_OPAQUE} (a
     * Canvas or an RGB image: the common case).
     *
     * @throws IllegalArgumentException when pixels is neither an int[]
     *         (ARGB8888) nor a short[] (RGB565) matching format; the sizes
     *         are checked when the target is bound.
     */
    public PixelTarget(Object pixels, int format, int offset, int stride, int width, int height) {
        if (!(format == ARGB8888 && pixels instanceof int[])
            && !(format == RGB565 && pixels instanceof short[])) {
            throw new IllegalArgumentException(
                "pixels must be an int[] for ARGB8888 or a short[] for RGB565");
        }
        this.pixels = pixels;
        this.format = format;
        this.offset = offset;
        this.stride = stride;
        this.width = width;
        this.height = height;
        this.alpha = ALPHA_OPAQUE;
        this.clipWidth = width;
        this.clipHeight = height;
    }

    /** One of the ALPHA_ constants (ignored for RGB565); returns this. */
    public PixelTarget setAlpha(int alphaMode) {
        if (alphaMode < ALPHA_RENDERED || alphaMode > ALPHA_KEEP) {
            throw new IllegalArgumentException(
                "the alpha mode is ALPHA_RENDERED, ALPHA_OPAQUE or ALPHA_KEEP");
        }
        this.alpha = alphaMode;
        return this;
    }

    /** The Graphics' translation (its origin on the surface); returns this. */
    public PixelTarget setTranslation(int x, int y) {
        this.translateX = x;
        this.translateY = y;
        return this;
    }

    /** The clip in the translated coordinates; width or height &lt;= 0: draw nothing. */
    public PixelTarget setClip(int x, int y, int w, int h) {
        this.clipX = x;
        this.clipY = y;
        this.clipWidth = w;
        this.clipHeight = h;
        return this;
    }

    public Object getPixels() {
        return pixels;
    }

    public int getFormat() {
        return format;
    }

    public int getAlpha() {
        return alpha;
    }

    public int getOffset() {
        return offset;
    }

    public int getStride() {
        return stride;
    }

    public int getWidth() {
        return width;
    }

    public int getHeight() {
        return height;
    }

    public int getTranslateX() {
        return translateX;
    }

    public int getTranslateY() {
        return translateY;
    }

    public int getClipX() {
        return clipX;
    }

    public int getClipY() {
        return clipY;
    }

    public int getClipWidth() {
        return clipWidth;
    }

    public int getClipHeight() {
        return clipHeight;
    }

    /** The layout Graphics3D passes to the native side (TargetBridge). */
    int[] geometry() {
        return new int[] {offset, stride, width, height, format, alpha, translateX, translateY,
                          clipX, clipY, clipWidth, clipHeight};
    }
}
