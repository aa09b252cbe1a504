/* io_internal.h - shared between the loader's and the writer's files (not installed). */
#ifndef M3G_IO_INTERNAL_H
#define M3G_IO_INTERNAL_H

#include "m3g_internal.h"
#include "scene_classes.h"
#include <m3g/loader.h>
#include <m3g/writer.h>

/* ---- the .m3g format (semantics section 8), stated once for both sides ---- */

/* The 12-byte file identifier: "\xABJSR184\xBB\r\n\x1A\n" (8.2). */
extern const uint8_t m3g_io_file_identifier[12];

/* Object types beyond the class ids (concrete class ids are their types, 8.3). */
#define M3G_IO_TYPE_HEADER 0
#define M3G_IO_TYPE_EXTERNAL_REFERENCE 255

/* Section CompressionScheme values. */
#define M3G_IO_SCHEME_NONE 0
#define M3G_IO_SCHEME_ZLIB 1

/* Bytes of a section besides its objects: scheme, two lengths, checksum. */
#define M3G_IO_SECTION_OVERHEAD 13

/* The only file format version (8.4 Header; ambiguity 5). */
#define M3G_IO_VERSION_MAJOR 1
#define M3G_IO_VERSION_MINOR 0

/* Java class name of a class id ("?" for none). */
const char *m3g_io_class_name(m3g_class_id id);

/* 1 when the bits of a Float32 are allowed in a file: normal or +0 (8.1). */
static inline int m3g_io_float_bits_ok(uint32_t u)
{
    uint32_t e = (u >> 23) & 0xFF;
    return e != 0xFF && (e != 0 || u == 0);
}

/* zlib allocation hooks routed to m3g_alloc (so the allocator hooks and the
 * out-of-memory tests see zlib's blocks). opaque is unused. */
void *m3g_io_zalloc(void *opaque, unsigned items, unsigned size);
void m3g_io_zfree(void *opaque, void *p);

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
