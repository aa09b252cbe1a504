/*
 * image2d.h - Image2D: a 2D image in one of five formats, mutable or
 * immutable. Not animatable; it has no references.
 *
 * Pixel layout (every call that takes or returns pixels): rows from top to
 * bottom, each row from left to right, width * bytes-per-pixel bytes per row
 * with no padding, the bytes of a pixel in format order:
 *   M3G_IMAGE2D_ALPHA A (1 byte), M3G_LUMINANCE L (1), M3G_LUMINANCE_ALPHA L A
 *   (2), M3G_RGB R G B (3), M3G_RGBA R G B A (4).
 * Sizes: width and height must be >= 1 and width * height * bytes-per-pixel
 * at most INT32_MAX (the largest Java byte[]); larger images are refused with
 * M3G_INVALID_VALUE before anything is allocated.
 */
#ifndef M3G_IMAGE2D_H
#define M3G_IMAGE2D_H

#include "m3g_reasons.h"
#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Formats (Image2D.ALPHA shares its name with AnimationTrack.ALPHA, hence the
 * class prefix). */
#define M3G_IMAGE2D_ALPHA 96
#define M3G_LUMINANCE 97
#define M3G_LUMINANCE_ALPHA 98
#define M3G_RGB 99
#define M3G_RGBA 100

/* Bytes per pixel of a format (1, 1, 2, 3, 4), or 0 for an unknown format. */
M3G_API int m3g_image2d_format_bytes_per_pixel(int format);

/*
 * New mutable image, every byte 0 (one reference to the caller).
 * Errors (reason): M3G_NULL_POINTER (OUT_NULL); M3G_INVALID_VALUE
 * (IMAGE_FORMAT: unknown format; IMAGE_SIZE: width or height < 1;
 * IMAGE_TOO_LARGE, see above); M3G_NO_MEMORY. The constructors below check
 * format and size with the same reasons.
 * Every call of this header that fails has an _ex variant that also gives
 * the reason (m3g_reasons.h).
 */
M3G_API m3g_status m3g_image2d_create(int format, int width, int height, m3g_image2d **out);
M3G_API m3g_status m3g_image2d_create_ex(int format, int width, int height, m3g_image2d **out,
                                         m3g_reason *why);
/*
 * New immutable image from `count` bytes of pixels (copied; bytes past
 * width * height * bytes-per-pixel are ignored).
 * Errors: M3G_NULL_POINTER (out; IMAGE_NULL); M3G_INVALID_VALUE
 * (unknown format, bad size, or IMAGE_PIXELS_SHORT: count < width * height *
 * bytes-per-pixel); M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_image2d_create_from_pixels(int format, int width, int height,
                                                  const uint8_t *pixels, int count,
                                                  m3g_image2d **out);
M3G_API m3g_status m3g_image2d_create_from_pixels_ex(int format, int width, int height,
                                                     const uint8_t *pixels, int count,
                                                     m3g_image2d **out, m3g_reason *why);
/*
 * New immutable paletted image: `indices` holds width * height one-byte
 * palette indices (extra ones ignored); `palette` holds the entries, each
 * bytes-per-pixel bytes in format order. A palette shorter than 256 entries
 * must be a whole number of entries; entries past 256 are ignored. The image
 * is stored expanded (m3g_image2d_get_pixels returns the looked-up pixels).
 * An RGB or RGBA one is drawn as a texture from its base level only, as the
 * spec lead's core draws paletted images: a Texture2D's level filter
 * LINEAR or NEAREST is treated as BASE_LEVEL for it (texture2d.h).
 * Errors: M3G_NULL_POINTER (out; IMAGE_PALETTE_NULL; IMAGE_NULL:
 * indices NULL); M3G_INVALID_VALUE (unknown format, bad size;
 * IMAGE_PALETTE_LENGTH: palette_count < 256 * bpp and not a multiple of bpp;
 * IMAGE_INDICES_SHORT: index_count < width * height;
 * IMAGE_INDEX_PAST_PALETTE: an index >= the number of palette entries);
 * M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_image2d_create_from_palette(int format, int width, int height,
                                                   const uint8_t *palette, int palette_count,
                                                   const uint8_t *indices, int index_count,
                                                   m3g_image2d **out);
M3G_API m3g_status m3g_image2d_create_from_palette_ex(int format, int width, int height,
                                                      const uint8_t *palette, int palette_count,
                                                      const uint8_t *indices, int index_count,
                                                      m3g_image2d **out, m3g_reason *why);
/*
 * New immutable image converted from a platform image given as `count`
 * 0xAARRGGBB pixels (row by row, top first; extra ones ignored), as a VM
 * hands over an Image. Conversion per format: ALPHA <- A; LUMINANCE <- L;
 * LUMINANCE_ALPHA <- L, A; RGB <- R, G, B; RGBA <- R, G, B, A; where
 * L = (299 R + 587 G + 114 B + 500) / 1000 (integer, the ITU-R BT.601 weights;
 * the spec text fixing the weights was not available to us).
 * Errors: M3G_NULL_POINTER (out; IMAGE_NULL: argb NULL);
 * M3G_INVALID_VALUE (unknown format, bad size; IMAGE_ARGB_SHORT: count <
 * width * height); M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_image2d_create_from_argb(int format, int width, int height,
                                                const uint32_t *argb, int count,
                                                m3g_image2d **out);
M3G_API m3g_status m3g_image2d_create_from_argb_ex(int format, int width, int height,
                                                   const uint32_t *argb, int count,
                                                   m3g_image2d **out, m3g_reason *why);
/* NULL when obj is not an Image2D. */
M3G_API m3g_image2d *m3g_as_image2d(m3g_object *obj);

/*
 * Replaces the pixels of the rectangle (x, y, w, h) with `count` bytes of
 * pixels (w * h pixels in the layout above, rows of w pixels; extra bytes
 * ignored).
 * Errors, in this order (reason): M3G_NULL_POINTER (IMAGE_NULL);
 * M3G_INVALID_OPERATION (IMAGE_IMMUTABLE); M3G_INVALID_VALUE (IMAGE_REGION:
 * x < 0, y < 0, w < 1, h < 1, x + w > width, y + h > height;
 * IMAGE_REGION_SHORT: count < w * h * bytes-per-pixel). Nothing changes on
 * error.
 */
M3G_API m3g_status m3g_image2d_set(m3g_image2d *img, int x, int y, int w, int h,
                                   const uint8_t *pixels, int count);
M3G_API m3g_status m3g_image2d_set_ex(m3g_image2d *img, int x, int y, int w, int h,
                                      const uint8_t *pixels, int count, m3g_reason *why);

M3G_API int m3g_image2d_get_format(const m3g_image2d *img);
M3G_API int m3g_image2d_get_width(const m3g_image2d *img);
M3G_API int m3g_image2d_get_height(const m3g_image2d *img);
/* 1 for images made by m3g_image2d_create, else 0. */
M3G_API int m3g_image2d_is_mutable(const m3g_image2d *img);
M3G_API int m3g_image2d_get_bytes_per_pixel(const m3g_image2d *img);
/* The pixels (width * height * bytes-per-pixel bytes, layout above), owned by
 * the image and valid until it is destroyed; m3g_image2d_set writes into
 * them. For the renderer and for tests. */
M3G_API const uint8_t *m3g_image2d_get_pixels(const m3g_image2d *img);

#ifdef __cplusplus
}
#endif
#endif
