/* image2d.c - Image2D: pixels in one of five formats, mutable or immutable. */
#include "appearance_internal.h"

static void image_destroy(m3g_object *obj)
{
    m3g_image2d *img = (m3g_image2d *)obj;
    if (img->pixels)
        m3g_free(img->pixels, img->pixel_bytes);
}

/* A copy owns a copy of the pixels. */
static m3g_status image_duplicate(m3g_object *src_obj, m3g_object *dst_obj)
{
    const m3g_image2d *src = (const m3g_image2d *)src_obj;
    m3g_image2d *dst = (m3g_image2d *)dst_obj;
    dst->pixels = (uint8_t *)m3g_alloc(src->pixel_bytes);
    if (!dst->pixels)
        return M3G_NO_MEMORY; /* destroyable: pixels NULL */
    memcpy(dst->pixels, src->pixels, src->pixel_bytes);
    return M3G_OK;
}

const m3g_class m3g_class_image2d = {
    .id = M3G_CLASS_IMAGE2D,
    .name = "Image2D",
    .base = &m3g_class_object3d,
    .size = sizeof(m3g_image2d),
    .destroy = image_destroy,
    .duplicate = image_duplicate,
    /* no references, nothing animatable */
};

m3g_image2d *m3g_as_image2d(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_IMAGE2D) ? (m3g_image2d *)obj : NULL;
}

int m3g_image2d_format_bytes_per_pixel(int format)
{
    switch (format) {
    case M3G_IMAGE2D_ALPHA:
    case M3G_LUMINANCE:
        return 1;
    case M3G_LUMINANCE_ALPHA:
        return 2;
    case M3G_RGB:
        return 3;
    case M3G_RGBA:
        return 4;
    default:
        return 0;
    }
}

/* *bytes <- width * height * bpp after checking format and size (header rules). */
static m3g_status check_size(int format, int width, int height, size_t *bytes, m3g_reason *why)
{
    int bpp = m3g_image2d_format_bytes_per_pixel(format);
    int64_t n;
    if (bpp == 0)
        return m3g_fail(why, M3G_REASON_IMAGE_FORMAT);
    if (width < 1 || height < 1)
        return m3g_fail(why, M3G_REASON_IMAGE_SIZE);
    n = (int64_t)width * height; /* < 2^62: no overflow */
    if (n > INT32_MAX / bpp)
        return m3g_fail(why, M3G_REASON_IMAGE_TOO_LARGE);
    n *= bpp;
    *bytes = (size_t)n;
    return M3G_OK;
}

/* A new image with zeroed pixels of a size already checked. */
static m3g_status new_image(int format, int width, int height, size_t bytes, int is_mutable,
                            m3g_image2d **out)
{
    m3g_image2d *img = (m3g_image2d *)m3g_object_new(&m3g_class_image2d);
    *out = NULL;
    if (!img)
        return M3G_NO_MEMORY;
    img->pixels = (uint8_t *)m3g_alloc(bytes);
    if (!img->pixels) {
        m3g_object_unref(&img->base);
        return M3G_NO_MEMORY;
    }
    img->pixel_bytes = bytes;
    img->format = format;
    img->width = width;
    img->height = height;
    img->bpp = m3g_image2d_format_bytes_per_pixel(format);
    img->is_mutable = (uint8_t)(is_mutable != 0);
    *out = img;
    return M3G_OK;
}

m3g_status m3g_image2d_create(int format, int width, int height, m3g_image2d **out)
{
    return m3g_image2d_create_ex(format, width, height, out, NULL);
}

m3g_status m3g_image2d_create_ex(int format, int width, int height, m3g_image2d **out,
                                 m3g_reason *why)
{
    size_t bytes;
    m3g_status st;
    m3g_why_clear(why);
    if (!out)
        return m3g_fail(why, M3G_REASON_OUT_NULL);
    *out = NULL;
    st = check_size(format, width, height, &bytes, why);
    if (st != M3G_OK)
        return st;
    st = new_image(format, width, height, bytes, 1, out);
    return st == M3G_OK ? M3G_OK : m3g_fail_status(why, st);
}

m3g_status m3g_image2d_create_from_pixels(int format, int width, int height,
                                          const uint8_t *pixels, int count, m3g_image2d **out)
{
    return m3g_image2d_create_from_pixels_ex(format, width, height, pixels, count, out, NULL);
}

m3g_status m3g_image2d_create_from_pixels_ex(int format, int width, int height,
                                             const uint8_t *pixels, int count, m3g_image2d **out,
                                             m3g_reason *why)
{
    size_t bytes;
    m3g_status st;
    m3g_why_clear(why);
    if (!out)
        return m3g_fail(why, M3G_REASON_OUT_NULL);
    *out = NULL;
    if (!pixels)
        return m3g_fail(why, M3G_REASON_IMAGE_NULL);
    st = check_size(format, width, height, &bytes, why);
    if (st != M3G_OK)
        return st;
    if (count < 0 || (size_t)count < bytes)
        return m3g_fail(why, M3G_REASON_IMAGE_PIXELS_SHORT);
    st = new_image(format, width, height, bytes, 0, out);
    if (st != M3G_OK)
        return m3g_fail_status(why, st);
    memcpy((*out)->pixels, pixels, bytes);
    return M3G_OK;
}

m3g_status m3g_image2d_create_filled(int format, int width, int height,
                                     m3g_status (*fill)(void *ctx, uint8_t *pixels, size_t bytes),
                                     void *ctx, m3g_image2d **out)
{
    size_t bytes;
    m3g_image2d *img;
    m3g_status st;
    *out = NULL;
    st = check_size(format, width, height, &bytes, NULL);
    if (st == M3G_OK)
        st = new_image(format, width, height, bytes, 0, &img);
    if (st != M3G_OK)
        return st;
    st = fill(ctx, img->pixels, bytes);
    if (st != M3G_OK) {
        m3g_object_unref(&img->base);
        return st;
    }
    *out = img;
    return M3G_OK;
}

m3g_status m3g_image2d_create_from_palette(int format, int width, int height,
                                           const uint8_t *palette, int palette_count,
                                           const uint8_t *indices, int index_count,
                                           m3g_image2d **out)
{
    return m3g_image2d_create_from_palette_ex(format, width, height, palette, palette_count,
                                              indices, index_count, out, NULL);
}

m3g_status m3g_image2d_create_from_palette_ex(int format, int width, int height,
                                              const uint8_t *palette, int palette_count,
                                              const uint8_t *indices, int index_count,
                                              m3g_image2d **out, m3g_reason *why)
{
    size_t bytes, pixel_count, i;
    int bpp, entries;
    m3g_status st;
    m3g_why_clear(why);
    if (!out)
        return m3g_fail(why, M3G_REASON_OUT_NULL);
    *out = NULL;
    if (!palette)
        return m3g_fail(why, M3G_REASON_IMAGE_PALETTE_NULL);
    if (!indices)
        return m3g_fail(why, M3G_REASON_IMAGE_NULL);
    st = check_size(format, width, height, &bytes, why);
    if (st != M3G_OK)
        return st;
    bpp = m3g_image2d_format_bytes_per_pixel(format);
    if (palette_count < 0 || (palette_count < 256 * bpp && palette_count % bpp != 0))
        return m3g_fail(why, M3G_REASON_IMAGE_PALETTE_LENGTH);
    entries = palette_count / bpp;
    if (entries > 256)
        entries = 256;
    pixel_count = (size_t)width * (size_t)height;
    if (index_count < 0 || (size_t)index_count < pixel_count)
        return m3g_fail(why, M3G_REASON_IMAGE_INDICES_SHORT);
    for (i = 0; i < pixel_count; i++)
        if (indices[i] >= entries)
            return m3g_fail(why, M3G_REASON_IMAGE_INDEX_PAST_PALETTE);
    st = new_image(format, width, height, bytes, 0, out);
    if (st != M3G_OK)
        return m3g_fail_status(why, st);
    for (i = 0; i < pixel_count; i++)
        memcpy((*out)->pixels + i * (size_t)bpp, palette + (size_t)indices[i] * (size_t)bpp,
               (size_t)bpp);
    /* the formats the spec lead's core stores paletted (the others it
     * expands, as we do): what decides its level filter */
    (*out)->is_paletted = format == M3G_RGB || format == M3G_RGBA;
    return M3G_OK;
}

m3g_status m3g_image2d_create_from_argb(int format, int width, int height, const uint32_t *argb,
                                        int count, m3g_image2d **out)
{
    return m3g_image2d_create_from_argb_ex(format, width, height, argb, count, out, NULL);
}

m3g_status m3g_image2d_create_from_argb_ex(int format, int width, int height,
                                           const uint32_t *argb, int count, m3g_image2d **out,
                                           m3g_reason *why)
{
    size_t bytes, pixel_count, i;
    m3g_status st;
    uint8_t *p;
    m3g_why_clear(why);
    if (!out)
        return m3g_fail(why, M3G_REASON_OUT_NULL);
    *out = NULL;
    if (!argb)
        return m3g_fail(why, M3G_REASON_IMAGE_NULL);
    st = check_size(format, width, height, &bytes, why);
    if (st != M3G_OK)
        return st;
    pixel_count = (size_t)width * (size_t)height;
    if (count < 0 || (size_t)count < pixel_count)
        return m3g_fail(why, M3G_REASON_IMAGE_ARGB_SHORT);
    st = new_image(format, width, height, bytes, 0, out);
    if (st != M3G_OK)
        return m3g_fail_status(why, st);
    p = (*out)->pixels;
    for (i = 0; i < pixel_count; i++) {
        uint32_t c = argb[i];
        uint8_t a = (uint8_t)(c >> 24), r = (uint8_t)(c >> 16), g = (uint8_t)(c >> 8),
                b = (uint8_t)c;
        uint8_t l = (uint8_t)((299u * r + 587u * g + 114u * b + 500u) / 1000u);
        switch (format) {
        case M3G_IMAGE2D_ALPHA:
            *p++ = a;
            break;
        case M3G_LUMINANCE:
            *p++ = l;
            break;
        case M3G_LUMINANCE_ALPHA:
            *p++ = l;
            *p++ = a;
            break;
        case M3G_RGB:
            *p++ = r;
            *p++ = g;
            *p++ = b;
            break;
        default: /* M3G_RGBA */
            *p++ = r;
            *p++ = g;
            *p++ = b;
            *p++ = a;
            break;
        }
    }
    return M3G_OK;
}

m3g_status m3g_image2d_set(m3g_image2d *img, int x, int y, int w, int h, const uint8_t *pixels,
                           int count)
{
    return m3g_image2d_set_ex(img, x, y, w, h, pixels, count, NULL);
}

m3g_status m3g_image2d_set_ex(m3g_image2d *img, int x, int y, int w, int h,
                              const uint8_t *pixels, int count, m3g_reason *why)
{
    size_t row_bytes;
    int row;
    m3g_why_clear(why);
    if (!pixels)
        return m3g_fail(why, M3G_REASON_IMAGE_NULL);
    if (!img->is_mutable)
        return m3g_fail(why, M3G_REASON_IMAGE_IMMUTABLE);
    if (x < 0 || y < 0 || w < 1 || h < 1 || (int64_t)x + w > img->width ||
        (int64_t)y + h > img->height)
        return m3g_fail(why, M3G_REASON_IMAGE_REGION);
    /* w * h * bpp <= width * height * bpp <= INT32_MAX */
    if (count < 0 || (int64_t)count < (int64_t)w * h * img->bpp)
        return m3g_fail(why, M3G_REASON_IMAGE_REGION_SHORT);
    row_bytes = (size_t)w * (size_t)img->bpp;
    for (row = 0; row < h; row++)
        memcpy(img->pixels + ((size_t)(y + row) * (size_t)img->width + (size_t)x) * img->bpp,
               pixels + (size_t)row * row_bytes, row_bytes);
    img->version++;
    return M3G_OK;
}

int m3g_image2d_get_format(const m3g_image2d *img)
{
    return img->format;
}

int m3g_image2d_get_width(const m3g_image2d *img)
{
    return img->width;
}

int m3g_image2d_get_height(const m3g_image2d *img)
{
    return img->height;
}

int m3g_image2d_is_mutable(const m3g_image2d *img)
{
    return img->is_mutable;
}

int m3g_image2d_get_bytes_per_pixel(const m3g_image2d *img)
{
    return img->bpp;
}

const uint8_t *m3g_image2d_get_pixels(const m3g_image2d *img)
{
    return img->pixels;
}
