/* io_internal.h - what the io files call across each other (not installed);
 * the file format itself is in format.h. */
#ifndef M3G_IO_INTERNAL_H
#define M3G_IO_INTERNAL_H

#include "format.h"
#include "scene_classes.h"
#include <m3g/loader.h>
#include <m3g/writer.h>

/* ---- loading ---------------------------------------------------------- */

/*
 * m3g_loader_load, told the top file's own name (a file name without '/',
 * e.g. "a.m3g"; NULL or "" when unnamed): a reference that normalises to it
 * is a reference loop at once (m3g_loader_load_file passes the base name).
 * resolve_why (NULL: none) is a string the resolver fills with the reason
 * when it fails; the loader's message then gives it instead of the status.
 */
m3g_status m3g_io_load_named(const uint8_t *data, size_t size, const m3g_loader_options *opts,
                             const char *top_name, const char *resolve_why,
                             m3g_object ***roots, int *root_count, char *error,
                             size_t error_size);

/* ---- PNG ---------------------------------------------------------------- */

/* 1 when data starts with the 8-byte PNG signature. */
int m3g_io_is_png(const uint8_t *data, size_t size);

/*
 * Decodes a PNG into a new immutable Image2D (gray -> LUMINANCE, gray+alpha
 * -> LUMINANCE_ALPHA, RGB/palette -> RGB, with alpha or tRNS -> RGBA; 16-bit
 * channels are cut to 8). *budget is charged with the decoded size and the
 * decode fails (M3G_IO) when it would pass `limit`; M3G_NO_MEMORY when an
 * allocation (libpng's or the image's) fails, M3G_IO for any other failure.
 * Messages go to err ("out of memory while ..." for M3G_NO_MEMORY).
 */
m3g_status m3g_io_decode_png(const uint8_t *data, size_t size, size_t *budget, size_t limit,
                             m3g_image2d **out, char *err, size_t err_size);

#endif
