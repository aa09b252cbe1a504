/*
 * loader.h - the .m3g file loader (JSR 184 Loader, file format 1.0).
 *
 * Nothing read from a file is trusted: every length, index, enum, boolean,
 * float and checksum is checked before use, counts are checked against the
 * bytes left before anything is allocated, and the allocations the file asks
 * for are capped by m3g_loader_options.allocation_limit. Any failure is one
 * M3G_IO with a message saying what and where, or M3G_NO_MEMORY ("out of
 * memory while ...") when the allocator itself fails (also inside zlib,
 * libpng or the objects' create calls); a file that asks for more than the
 * allocation limit is refused with M3G_IO. On failure nothing is returned
 * and nothing leaks. An empty section (raw with no bytes, or zlib with an
 * UncompressedLength of 0 and a whole zlib stream of nothing) is legal and
 * holds no objects; a zlib stream that inflates to more or fewer bytes than
 * declared is an error. A zlib section is inflated while its objects are
 * read (the loader holds the current object, not the whole section); a bad
 * stream is still reported before a bad object in it.
 *
 * Feature options (CMakeLists.txt): a library built with
 * M3G_WITH_LOADER=OFF has every call below, but m3g_loader_load and
 * m3g_loader_load_file fail with M3G_IO and the message "the .m3g loader is
 * not built into this library (M3G_WITH_LOADER=OFF)" (M3G_NULL_POINTER still
 * comes first); m3g_loader_options_init and m3g_loader_free_roots work as
 * always. With M3G_WITH_PNG=OFF (no libpng) a PNG, loaded directly or as an
 * external reference, fails the load with M3G_IO and "PNG images are not
 * built into this library (M3G_WITH_PNG=OFF)" in the message.
 */
#ifndef M3G_LOADER_H
#define M3G_LOADER_H

#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * Bytes handed to the loader by a resolver. The loader only reads `data`
 * and, when it is done with them (before m3g_loader_load returns, on success
 * and on failure), calls release(release_ctx, data, size) if release is not
 * NULL. A resolver that returns static data leaves release NULL.
 */
typedef struct m3g_loader_blob {
    const uint8_t *data;
    size_t size;
    void (*release)(void *release_ctx, const uint8_t *data, size_t size);
    void *release_ctx;
} m3g_loader_blob;

/*
 * Resolves an external reference (object type 255): fills *out with the
 * bytes named by `uri` (a .m3g file or a PNG image) and returns M3G_OK, or
 * M3G_NO_MEMORY when it ran out of memory (the load then fails with
 * M3G_NO_MEMORY), or any other status (the load then fails with M3G_IO).
 *
 * `uri` is not the string in the file: the loader joins that string to the
 * folder of the file that holds it and normalises the result, so `uri` is
 * always relative to the top file's folder. A reference "b.png" in a file
 * that was itself loaded through "sub/a.m3g" arrives as "sub/b.png"; "."
 * segments are dropped and "x/.." pairs folded ("sub/../c.png" is "c.png").
 * The loader itself refuses (M3G_IO, the message naming the URI, the
 * resolver not asked) a reference that is empty, absolute ("/x"), holds a
 * scheme or drive letter (any ':'), a backslash or an empty segment ("a//b",
 * "a/"), names a folder ("sub/.."), or whose ".." climbs above the top
 * file's folder ("../x.png" in the top file, "../../x.png" in "sub/a.m3g").
 * So `uri` is a non-empty '/'-separated path of plain segments, never "."
 * or "..".
 *
 * Each distinct normalised URI is asked for at most once per load: "a.png",
 * "./a.png" and "sub/../a.png" share one load (the same objects come back
 * for all of them). A URI that normalises to a file being loaded is a
 * reference loop (M3G_IO).
 */
typedef m3g_status (*m3g_loader_resolve_fn)(void *ctx, const char *uri, m3g_loader_blob *out);

/*
 * Called once per object that has user parameters, after the whole load has
 * succeeded and before m3g_loader_load returns (parameter ids are distinct;
 * `data[i]` has `lengths[i]` bytes and is only valid during the call). A
 * status other than M3G_OK fails the load: M3G_NO_MEMORY with M3G_NO_MEMORY,
 * any other with M3G_IO. The JNI glue
 * uses it to build the Hashtable<Integer, byte[]> user objects.
 */
typedef m3g_status (*m3g_loader_user_parameters_fn)(void *ctx, m3g_object *obj, int count,
                                                    const uint32_t *ids,
                                                    const uint8_t *const *data,
                                                    const uint32_t *lengths);

typedef struct m3g_loader_options {
    m3g_loader_resolve_fn resolve; /* NULL: any external reference fails */
    void *resolve_ctx;
    m3g_loader_user_parameters_fn user_parameters; /* NULL: parameters are dropped */
    void *user_parameters_ctx;
    /* Cap on the bytes the file may make the loader allocate (decompressed
     * sections, arrays, images), over all referenced files; a zlib section
     * counts with its whole UncompressedLength while it is read. 0: default. */
    size_t allocation_limit;
    /* Maximum nesting of external references (file -> file -> ...). 0: default. */
    int max_depth;
} m3g_loader_options;

#define M3G_LOADER_DEFAULT_ALLOCATION_LIMIT ((size_t)64 * 1024 * 1024)
#define M3G_LOADER_DEFAULT_MAX_DEPTH 16

/* Fills opts with the defaults (no resolver, no parameter callback). */
M3G_API void m3g_loader_options_init(m3g_loader_options *opts);

/*
 * Loads a .m3g file (or a PNG image, which yields one immutable Image2D)
 * from memory. On M3G_OK, *roots is an array (m3g_alloc'ed) of the
 * root-level objects, those no other loaded object references, in file
 * order; each is a new reference owned by the caller; release them all with
 * m3g_loader_free_roots. On failure *roots is NULL, *root_count 0, and
 * `error` (if not NULL and error_size > 0) holds a NUL-terminated message.
 * opts NULL: defaults. data NULL with size 0 is an empty (bad) file.
 * Returns M3G_NULL_POINTER when roots or root_count is NULL, or data is NULL
 * with size > 0.
 */
M3G_API m3g_status m3g_loader_load(const uint8_t *data, size_t size,
                                   const m3g_loader_options *opts, m3g_object ***roots,
                                   int *root_count, char *error, size_t error_size);

/*
 * Loads a file from disk. External references are resolved inside the
 * folder of `path`: each reference is relative to the file that holds it
 * (see m3g_loader_resolve_fn for the joining and normalising), and may not
 * leave the folder of `path`; absolute URIs, "file:" or other schemes and
 * escaping ".." segments are refused; each file is read at most once; loops
 * (also back to `path` itself) fail. When opts->resolve is set it is used
 * instead of the file resolver (with the same normalised URIs).
 *
 * What the file resolver opens (POSIX):
 * - Only regular files, `path` included: a named pipe, a tty or another
 *   device, a socket or a folder is refused (M3G_IO, "not a regular file:
 *   a named pipe (FIFO)", ...) without being waited on, so a load never
 *   blocks on one.
 * - `path` itself may be anywhere and may be a symbolic link (followed); the
 *   top folder is the folder of `path` as given (of the link, not of its
 *   target).
 * - A symbolic link met by a reference (the file or any folder on its way)
 *   is followed only when its target, all links resolved, lies inside the
 *   top folder (compared on real paths), so "alias.m3g -> inner.m3g" or
 *   "textures -> assets/textures" inside the folder work; a link out of it
 *   ("../outside/x.m3g", "/etc/passwd", "/proc/self/...", "/dev/stdin") is
 *   refused with "a symbolic link leads out of the top file's folder". The
 *   file is then opened along its real path from the folder with every link
 *   refused, so a link swapped in meanwhile fails the open instead of
 *   leaving the folder. (A hard link is a file of the folder like any other.)
 * A reference that fails says why in the message ("... could not be resolved
 * (no such file)"); the load fails with M3G_IO (M3G_NO_MEMORY when the
 * allocator failed). M3G_IO for a missing, unreadable or non-regular `path`
 * or one larger than the allocation limit.
 */
M3G_API m3g_status m3g_loader_load_file(const char *path, const m3g_loader_options *opts,
                                        m3g_object ***roots, int *root_count, char *error,
                                        size_t error_size);

/* Releases every reference in roots and the array itself. NULL is ignored. */
M3G_API void m3g_loader_free_roots(m3g_object **roots, int root_count);

#ifdef __cplusplus
}
#endif
#endif
