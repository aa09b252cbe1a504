/* png.c - PNG to immutable Image2D with libpng; every block through m3g_alloc. */
#include "io_internal.h"

#include <png.h>
#include <setjmp.h>
#include <stdio.h>

typedef struct png_src {
    const uint8_t *data;
    size_t size, pos;
    char *err;
    size_t err_size;
    /* set when an allocation failed: a decode that then fails ran out of
     * memory (M3G_NO_MEMORY), whatever message libpng gave */
    volatile int oom;
} png_src;

#define OOM_MESSAGE "out of memory while decoding the PNG image"

/* The error libpng's failure ends with: M3G_NO_MEMORY (message replaced)
 * after a failed allocation, else M3G_IO with libpng's message. */
static m3g_status failure_status(png_src *s)
{
    if (!s->oom)
        return M3G_IO;
    if (s->err && s->err_size)
        snprintf(s->err, s->err_size, "%s", OOM_MESSAGE);
    return M3G_NO_MEMORY;
}

static void read_fn(png_structp png, png_bytep out, png_size_t n)
{
    png_src *s = (png_src *)png_get_io_ptr(png);
    if (n > s->size - s->pos)
        png_error(png, "PNG data ends early");
    memcpy(out, s->data + s->pos, n);
    s->pos += n;
}

static void error_fn(png_structp png, png_const_charp msg)
{
    png_src *s = (png_src *)png_get_error_ptr(png);
    if (s->err && s->err_size)
        snprintf(s->err, s->err_size, "%s", msg ? msg : "libpng error");
    png_longjmp(png, 1);
}

static void warning_fn(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

static png_voidp malloc_fn(png_structp png, png_alloc_size_t n)
{
    size_t *b;
    if (n > (png_alloc_size_t)(SIZE_MAX - 2 * sizeof(size_t)))
        return NULL; /* cannot be asked for: libpng's own limits come first */
    b = m3g_alloc((size_t)n + 2 * sizeof(size_t));
    if (!b) {
        png_src *s = (png_src *)png_get_mem_ptr(png);
        if (s)
            s->oom = 1;
        return NULL;
    }
    b[0] = (size_t)n;
    return b + 2;
}

static void free_fn(png_structp png, png_voidp p)
{
    (void)png;
    if (p) {
        size_t *b = (size_t *)p - 2;
        m3g_free(b, b[0] + 2 * sizeof(size_t));
    }
}

m3g_status m3g_io_decode_png(const uint8_t *data, size_t size, size_t *budget, size_t limit,
                             m3g_image2d **out, char *err, size_t err_size)
{
    png_src src;
    png_structp png;
    png_infop info = NULL;
    uint8_t *volatile pixels = NULL;
    png_bytep *volatile rows = NULL;
    volatile size_t pixel_size = 0, row_count = 0;
    volatile int charged = 0;
    png_uint_32 w, h;
    int depth, color, channels, format, y;
    size_t rowbytes;
    m3g_status st;

    *out = NULL;
    src.data = data;
    src.size = size;
    src.pos = 0;
    src.err = err;
    src.err_size = err_size;
    src.oom = 0;
    png = png_create_read_struct_2(PNG_LIBPNG_VER_STRING, &src, error_fn, warning_fn, &src,
                                   malloc_fn, free_fn);
    if (!png) {
        /* libpng only fails here when its allocation does (or on a version
         * mismatch, which this build cannot have) */
        if (err && err_size)
            snprintf(err, err_size, "out of memory while starting libpng");
        return M3G_NO_MEMORY;
    }
    info = png_create_info_struct(png);
    if (!info) {
        png_destroy_read_struct(&png, NULL, NULL);
        if (err && err_size)
            snprintf(err, err_size, "out of memory while starting libpng");
        return M3G_NO_MEMORY;
    }
    if (setjmp(png_jmpbuf(png))) {
        if (rows)
            m3g_free_array(rows, row_count, sizeof(png_bytep));
        if (pixels)
            m3g_free(pixels, pixel_size);
        if (charged)
            *budget -= pixel_size;
        png_destroy_read_struct(&png, &info, NULL);
        return failure_status(&src);
    }
    png_set_read_fn(png, &src, read_fn);
    png_set_user_limits(png, 4096, 4096);
    png_read_info(png, info);
    png_get_IHDR(png, info, &w, &h, &depth, &color, NULL, NULL, NULL);
    if (depth == 16)
        png_set_strip_16(png);
    if (color == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(png);
    if (color == PNG_COLOR_TYPE_GRAY && depth < 8)
        png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS))
        png_set_tRNS_to_alpha(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    channels = png_get_channels(png, info);
    rowbytes = png_get_rowbytes(png, info);
    switch (channels) {
    case 1: format = M3G_LUMINANCE; break;
    case 2: format = M3G_LUMINANCE_ALPHA; break;
    case 3: format = M3G_RGB; break;
    case 4: format = M3G_RGBA; break;
    default: png_error(png, "unsupported PNG channel layout"); return M3G_IO;
    }
    if (rowbytes != (size_t)w * (size_t)channels)
        png_error(png, "unexpected PNG row size");
    pixel_size = rowbytes * h;
    if (pixel_size > limit || *budget > limit - pixel_size)
        png_error(png, "PNG image is over the allocation limit");
    *budget += pixel_size;
    charged = 1;
    pixels = m3g_alloc(pixel_size);
    row_count = h;
    rows = m3g_alloc_array(h, sizeof(png_bytep));
    if (!pixels || !rows) {
        src.oom = 1;
        png_error(png, OOM_MESSAGE);
    }
    for (y = 0; y < (int)h; y++)
        rows[y] = pixels + (size_t)y * rowbytes;
    png_read_image(png, rows);
    png_read_end(png, NULL);
    st = m3g_image2d_create_from_pixels(format, (int)w, (int)h, pixels, (int)pixel_size, out);
    m3g_free_array(rows, row_count, sizeof(png_bytep));
    m3g_free(pixels, pixel_size);
    *budget -= pixel_size;
    png_destroy_read_struct(&png, &info, NULL);
    if (st == M3G_NO_MEMORY && err && err_size)
        snprintf(err, err_size, "out of memory while creating the Image2D");
    else if (st != M3G_OK && err && err_size)
        snprintf(err, err_size, "Image2D refused the decoded image (%s)", m3g_status_string(st));
    return st == M3G_OK ? M3G_OK : (st == M3G_NO_MEMORY ? M3G_NO_MEMORY : M3G_IO);
}
