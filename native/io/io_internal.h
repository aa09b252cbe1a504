/* io_internal.h - shared between the loader's and the writer's files (not installed). */
#ifndef M3G_IO_INTERNAL_H
#define M3G_IO_INTERNAL_H

#include "core/m3g_internal.h"
#include <m3g/loader.h>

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

/* ---- the file resolver (resolver.c), shared with the glTF importer ------- */

/*
 * External reference URIs (loader.h, m3g_loader_resolve_fn): `ref` (ref_len
 * bytes) is joined to the folder part of `base` (NULL: the top file's folder)
 * and normalised into out (room for strlen(base) + ref_len + 1 bytes).
 * Returns 0 on success, 1 when ref is not a relative path (empty, absolute,
 * a scheme or drive letter, a backslash or an empty segment), 2 when a ".."
 * climbs above the top file's folder, 3 when the result names a folder.
 */
int m3g_io_normalise_uri(const char *base, const char *ref, size_t ref_len, char *out);

/* Bytes of a resolver's reason ("no such file", ...), NUL included. */
#define M3G_IO_WHY_SIZE 160

/* The file resolver of m3g_loader_load_file (its rules are in loader.h):
 * opens normalised URIs inside the folder of the top file. Fields are
 * resolver.c's own. */
typedef struct m3g_io_file_resolver m3g_io_file_resolver;
struct m3g_io_file_resolver {
    char *dir; /* the folder of the top file as given, with a trailing '/' (or empty) */
    size_t dir_size;
    const m3g_loader_options *user;
    char *real_dir; /* realpath of the folder (PATH_MAX bytes), NULL until the first reference */
    size_t real_dir_len;
    int dir_fd; /* the folder, -1 until the first reference */
    char why[M3G_IO_WHY_SIZE];
};

/* Reads the top file `path` (any regular file, links followed; at most
 * `limit` bytes) into an m3g_alloc'ed block (release with m3g_free(*out,
 * *out_size ? *out_size : 1)). M3G_IO with the reason in why
 * (M3G_IO_WHY_SIZE bytes), or M3G_NO_MEMORY. */
m3g_status m3g_io_read_top_file(const char *path, size_t limit, uint8_t **out, size_t *out_size,
                                char *why);
/* Sets fr up for the folder of `path` (opts: its allocation_limit caps each
 * file; may be NULL). M3G_NO_MEMORY. Release with m3g_io_file_resolver_fini
 * (also after a failed init). */
m3g_status m3g_io_file_resolver_init(m3g_io_file_resolver *fr, const char *path,
                                     const m3g_loader_options *opts);
/* An m3g_loader_resolve_fn (ctx: the m3g_io_file_resolver). */
m3g_status m3g_io_file_resolver_resolve(void *ctx, const char *uri, m3g_loader_blob *out);
/* Why the last resolve failed ("" when it did not say). */
const char *m3g_io_file_resolver_why(const m3g_io_file_resolver *fr);
void m3g_io_file_resolver_fini(m3g_io_file_resolver *fr);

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
