/*
 * writer.h - the .m3g file writer (file format 1.0, semantics section 8):
 * the inverse of loader.h, so that loading what it writes gives back the
 * same object graph, field by field.
 *
 * What is written: every object reachable from the roots (through
 * m3g_object_get_references, plus the nodes a Node is aligned to), each
 * once, every referenced object before its referrer (an ObjectIndex must
 * name an earlier object), roots in the order given. Section 0 holds the
 * header (version 1.0, hasExternalReferences, TotalFileSize,
 * ApproximateContentSize = TotalFileSize, AuthoringField); external
 * references, if any, follow in a section of their own; then one section
 * with the scene objects. The output depends only on the graph and the
 * options (no pointers, times or uninitialised bytes), so it is
 * deterministic.
 *
 * What the format cannot keep (by its definition, not a writer choice):
 * - a mutable Image2D's pixels (the format stores only its size and format;
 *   it loads as a new mutable image);
 * - the Fog parameters of the mode not in use (density for LINEAR, near
 *   and far for EXPONENTIAL);
 * - Node alpha and CompositingMode alpha threshold as floats: they are
 *   stored as bytes (value * 255, rounded);
 * - -0 and denormal floats (written as +0; the loader refuses them);
 * - a SkinnedMesh's bone that no longer influences any vertex, and the
 *   at-rest transforms (the loader recaptures them from the skeleton's pose
 *   as written); the per-vertex weights themselves are kept exactly;
 * - an Image2D written as an external reference keeps only its URI (user
 *   ID and user parameters are not stored); images given the same URI load
 *   as one object.
 * Objects or values the format cannot express at all fail the write with
 * M3G_INVALID_VALUE and a message naming the object and the field: NaN or
 * infinite floats, a KeyframeSequence with duration 0 (the loader's
 * setDuration refuses it), a Node aligned to an object that must come
 * after it (its own ancestor: a reference cycle in file order), duplicate
 * user parameter ids, a file past 4 GiB.
 *
 * A library built with M3G_WITH_WRITER=OFF (CMakeLists.txt) has every call
 * below, but m3g_writer_write and m3g_writer_write_file fail with
 * M3G_INVALID_OPERATION and the message "the .m3g writer is not built into
 * this library (M3G_WITH_WRITER=OFF)" (M3G_NULL_POINTER still comes first;
 * no file is created); m3g_writer_options_init and m3g_writer_free work as
 * always.
 */
#ifndef M3G_WRITER_H
#define M3G_WRITER_H

#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum m3g_writer_compression {
    M3G_WRITER_RAW = 0, /* sections stored as they are */
    M3G_WRITER_ZLIB = 1 /* sections after section 0 zlib-compressed (RFC 1950) */
} m3g_writer_compression;

/*
 * Asked once per distinct Image2D in the graph when set: returns the URI to
 * write as an ExternalReference object in place of the image, or NULL to
 * write the image itself. The string is copied before the next call; it
 * must not be empty.
 */
typedef const char *(*m3g_writer_external_image_fn)(void *ctx, m3g_image2d *image);

/*
 * Asked once per written object when set (the reverse of
 * m3g_loader_user_parameters_fn): sets *count (0: none) and, when *count >
 * 0, *ids, *data and *lengths to arrays of *count entries (data[i] has
 * lengths[i] bytes; NULL allowed when lengths[i] is 0). The arrays are
 * only read until the callback returns control to the writer for the next
 * object. A status other than M3G_OK fails the write with that status; ids
 * must be distinct (else M3G_INVALID_VALUE). The JNI glue can serve the
 * Hashtable<Integer, byte[]> user objects through it.
 */
typedef m3g_status (*m3g_writer_user_parameters_fn)(void *ctx, m3g_object *obj, int *count,
                                                    const uint32_t **ids,
                                                    const uint8_t *const **data,
                                                    const uint32_t **lengths);

typedef struct m3g_writer_options {
    m3g_writer_compression compression;
    /* zlib level 0..9, or -1 for zlib's default; used with M3G_WRITER_ZLIB. */
    int zlib_level;
    /* Header AuthoringField (UTF-8, copied as is). NULL: empty. */
    const char *authoring_field;
    m3g_writer_external_image_fn external_image; /* NULL: every image inline */
    void *external_image_ctx;
    m3g_writer_user_parameters_fn user_parameters; /* NULL: no parameters written */
    void *user_parameters_ctx;
} m3g_writer_options;

/* Fills opts with the defaults: raw sections, zlib level -1, no authoring
 * field, every image inline, no user parameters. NULL is ignored. */
M3G_API void m3g_writer_options_init(m3g_writer_options *opts);

/*
 * Writes the graph of `roots` (root_count of them; 0 writes a file with
 * only a header) as a .m3g file in memory. opts NULL: defaults. Objects
 * are only read (no reference is taken or kept); the callbacks must not
 * change the graph while it is written. Roots that other written objects
 * reference are written once, and are no roots when the file is loaded.
 * On M3G_OK, *out_data is a new block of *out_size bytes (allocated with
 * the library's allocator hooks), released with m3g_writer_free. On failure
 * *out_data is NULL, *out_size 0, nothing leaks, and `error` (if not NULL
 * and error_size > 0) holds a NUL-terminated message; it is "" on success.
 * Errors: M3G_NULL_POINTER (out_data or out_size NULL, roots NULL with
 * root_count > 0, or a NULL root); M3G_INVALID_VALUE (root_count < 0, an
 * unknown compression or a zlib level outside -1..9, an empty external
 * URI, or a graph the format cannot express, see above); M3G_NO_MEMORY;
 * any other status a callback returned.
 */
M3G_API m3g_status m3g_writer_write(m3g_object *const *roots, int root_count,
                                    const m3g_writer_options *opts, uint8_t **out_data,
                                    size_t *out_size, char *error, size_t error_size);

/*
 * As m3g_writer_write, then writes the bytes to `path` (created or
 * truncated). Errors: those of m3g_writer_write; M3G_NULL_POINTER (path
 * NULL); M3G_IO (the file could not be opened or fully written; a partly
 * written file is removed).
 */
M3G_API m3g_status m3g_writer_write_file(const char *path, m3g_object *const *roots,
                                         int root_count, const m3g_writer_options *opts,
                                         char *error, size_t error_size);

/* Releases a block from m3g_writer_write; `size` is its *out_size. NULL is
 * ignored. */
M3G_API void m3g_writer_free(uint8_t *data, size_t size);

#ifdef __cplusplus
}
#endif
#endif
