/* io_internal.h - shared between the loader's files (not installed). */
#ifndef M3G_IO_INTERNAL_H
#define M3G_IO_INTERNAL_H

#include "core/m3g_internal.h"
#include <m3g/loader.h>

/* 1 when data starts with the 8-byte PNG signature. */
int m3g_io_is_png(const uint8_t *data, size_t size);

/*
 * Decodes a PNG into a new immutable Image2D (gray -> LUMINANCE, gray+alpha
 * -> LUMINANCE_ALPHA, RGB/palette -> RGB, with alpha or tRNS -> RGBA; 16-bit
 * channels are cut to 8). *budget is charged with the decoded size and the
 * decode fails (M3G_IO) when it would pass `limit`. Messages go to err.
 */
m3g_status m3g_io_decode_png(const uint8_t *data, size_t size, size_t *budget, size_t limit,
                             m3g_image2d **out, char *err, size_t err_size);

#endif
