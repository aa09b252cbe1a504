/*
 * loader_internal.h - the loader's state and the calls between its files
 * (not installed): reader.c (failures, allocation budget, byte reader),
 * load_objects.c (one reader per object type), references.c (external
 * references), loader.c (sections and entry points).
 */
#ifndef M3G_IO_LOADER_INTERNAL_H
#define M3G_IO_LOADER_INTERNAL_H

#include "io_internal.h"

/* The fuzz build (tests/fuzz) takes a wrong Adler-32 or TotalFileSize, so
 * that mutated inputs reach the object parsers instead of stopping at the
 * checksum. Never in a library that reads real files. */
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
#define M3G_IO_FUZZING 1
#else
#define M3G_IO_FUZZING 0
#endif

/* ---- state ----------------------------------------------------------------- */

typedef struct param_set {
    m3g_object *obj; /* one reference */
    uint32_t count;
    uint32_t *ids;
    uint32_t *lengths;
    uint8_t **data;
} param_set;

typedef struct cache_entry {
    char *uri; /* normalised (see references.c), NUL-terminated */
    size_t uri_size; /* strlen(uri) */
    size_t uri_cap; /* bytes allocated for uri */
    m3g_object *obj; /* one reference */
} cache_entry;

/* One load, shared by the top file and the files it references. */
typedef struct shared_state {
    const m3g_loader_options *opts;
    size_t used;
    size_t limit;
    int max_depth;
    cache_entry *cache;
    int cache_count, cache_cap;
    const char *stack[64]; /* normalised URIs being loaded (borrowed); [0] may be
                            * the top file's own name (m3g_io_load_named) */
    int stack_count;
    param_set *params;
    int param_count, param_cap;
    char *err;
    size_t err_size;
    int err_set;
    /* Status of the first failure (set with its message): M3G_IO for a bad
     * or refused file, M3G_NO_MEMORY when the allocator failed. */
    m3g_status status;
    const char *resolve_why; /* the resolver's reason for a failure, or NULL */
} shared_state;

typedef struct entry {
    m3g_object *obj; /* one reference; NULL for the header */
    uint8_t referenced;
    uint8_t external; /* from an ExternalReference: may share obj with another entry */
    int bone_of;      /* object index of the SkinnedMesh that last took obj as a bone */
} entry;

/* One file being read. */
typedef struct file_ctx {
    shared_state *sh;
    const char *uri; /* NULL: the top-level data */
    int depth;
    entry *objs;
    int count, cap;
    int section;
    int object_index; /* index the current object gets */
    const char *type_name;
    int header_seen;
} file_ctx;

/* The data of the object being read: n bytes, of which the first `have`
 * are at p. have < n only for a large Image2D in a zlib section, whose
 * pixels are inflated straight into the image (m3g_rd_bulk); any other read
 * past `have` first makes the whole object resident (m3g_rd_need), which
 * moves p, so readers hold no pointer into the data across a read. */
struct section_in;
typedef struct rd {
    const uint8_t *p;
    size_t n;
    size_t pos;
    size_t have;
    struct section_in *src; /* where the rest comes from (have < n), else NULL */
} rd;

/* ---- failures (reader.c) -----------------------------------------------------
 *
 * Every failure goes through these, which keep the first failure's message
 * (placed by file, section, object and field) and status (sh->status). The
 * readers only pass "failed" up (a nonzero status, mostly M3G_IO);
 * m3g_loader_load returns the recorded status, so an allocator failure
 * anywhere, also in a nested file, ends the load with M3G_NO_MEMORY and
 * everything else with M3G_IO. Each returns the status it recorded.
 */

/* The file is bad or refused: M3G_IO. */
m3g_status m3g_rd_fail(file_ctx *fc, const char *field, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* A failure with a given status (M3G_IO or M3G_NO_MEMORY). */
m3g_status m3g_rd_fail_status(file_ctx *fc, m3g_status st, const char *field, const char *fmt,
                              ...) __attribute__((format(printf, 4, 5)));
/* The allocator failed (not the file): M3G_NO_MEMORY, "out of memory while <what>". */
m3g_status m3g_rd_fail_mem(file_ctx *fc, const char *field, const char *what);
/* A create call or setter refused a value from the file, or ran out of memory. */
m3g_status m3g_rd_refused(file_ctx *fc, m3g_status st, const char *field);
/* Charges the allocation budget before an allocation the file asks for. */
m3g_status m3g_rd_charge(file_ctx *fc, const char *field, size_t bytes);

/* ---- the byte reader (reader.c) ------------------------------------------------
 *
 * Each reads one field of the basic types (8.1) at r->pos, checked (bytes
 * left, booleans 0/1, floats normal or +0), and fails naming `field`.
 */

static inline size_t m3g_rd_left(const rd *r)
{
    return r->n - r->pos;
}

/* `bytes` are left in the object: they are then at r->p + r->pos. */
m3g_status m3g_rd_need(file_ctx *fc, rd *r, const char *field, size_t bytes);
/* `bytes` are left in the object (they may not be resident). */
m3g_status m3g_rd_check(file_ctx *fc, rd *r, const char *field, size_t bytes);
/* Copies the next len bytes (checked with m3g_rd_check) to dst. */
m3g_status m3g_rd_bulk(file_ctx *fc, rd *r, uint8_t *dst, size_t len);
/* 1 when the object is not all resident (a streamed Image2D). */
static inline int m3g_rd_streamed(const rd *r)
{
    return r->have < r->n;
}
/* count elements of at least `each` bytes still fit in the object data */
m3g_status m3g_rd_need_count(file_ctx *fc, rd *r, const char *field, uint32_t count, size_t each);
/* The fixed-size fields are inline (they are most of the reading): the
 * bytes are resident (r->pos <= r->have always), else m3g_rd_need fails or
 * makes them so. */
#define M3G_RD_TAKE(fc, r, field, bytes)                                                  \
    do {                                                                               \
        if ((r)->have - (r)->pos < (bytes) && m3g_rd_need(fc, r, field, bytes))         \
            return M3G_IO;                                                             \
    } while (0)

static inline m3g_status m3g_rd_u8(file_ctx *fc, rd *r, const char *field, uint8_t *out)
{
    M3G_RD_TAKE(fc, r, field, 1);
    *out = r->p[r->pos++];
    return M3G_OK;
}

static inline m3g_status m3g_rd_u16(file_ctx *fc, rd *r, const char *field, uint16_t *out)
{
    M3G_RD_TAKE(fc, r, field, 2);
    *out = m3g_io_get_le16(r->p + r->pos);
    r->pos += 2;
    return M3G_OK;
}

static inline m3g_status m3g_rd_u32(file_ctx *fc, rd *r, const char *field, uint32_t *out)
{
    M3G_RD_TAKE(fc, r, field, 4);
    *out = m3g_io_get_le32(r->p + r->pos);
    r->pos += 4;
    return M3G_OK;
}

static inline m3g_status m3g_rd_i32(file_ctx *fc, rd *r, const char *field, int32_t *out)
{
    uint32_t u;
    M3G_RD_TAKE(fc, r, field, 4);
    u = m3g_io_get_le32(r->p + r->pos);
    r->pos += 4;
    memcpy(out, &u, 4);
    return M3G_OK;
}

/* The failure of a float that is not normal or +0. */
m3g_status m3g_rd_bad_float(file_ctx *fc, const char *field, uint32_t u);

static inline m3g_status m3g_rd_f32(file_ctx *fc, rd *r, const char *field, float *out)
{
    uint32_t u;
    M3G_RD_TAKE(fc, r, field, 4);
    u = m3g_io_get_le32(r->p + r->pos);
    r->pos += 4;
    if (!m3g_io_float_bits_ok(u))
        return m3g_rd_bad_float(fc, field, u);
    memcpy(out, &u, 4);
    return M3G_OK;
}
m3g_status m3g_rd_floats(file_ctx *fc, rd *r, const char *field, float *out, int n);
m3g_status m3g_rd_bool(file_ctx *fc, rd *r, const char *field, int *out);
/* ColorRGB -> 0x00RRGGBB; ColorRGBA -> 0xAARRGGBB */
m3g_status m3g_rd_rgb(file_ctx *fc, rd *r, const char *field, uint32_t *out);
m3g_status m3g_rd_rgba(file_ctx *fc, rd *r, const char *field, uint32_t *out);
/* Null-terminated string inside the object data; *out points into it. */
m3g_status m3g_rd_string(file_ctx *fc, rd *r, const char *field, const char **out, size_t *len);
/* ObjectIndex of an earlier object of class `want` (0 = null when allowed):
 * its entry in the object table (NULL for null). `weak`: the referrer will
 * not hold a counted reference (Node alignment), so the target stays a root
 * unless something else references it; else it would be released at the
 * end of the load and the reference cleared. */
m3g_status m3g_rd_ref_entry(file_ctx *fc, rd *r, const char *field, m3g_class_id want,
                            int allow_null, int weak, entry **out);
/* The same, giving the object (NULL for null). */
m3g_status m3g_rd_ref(file_ctx *fc, rd *r, const char *field, m3g_class_id want,
                      int allow_null, m3g_object **out);
/* A weak reference that may be null. */
m3g_status m3g_rd_weak_ref(file_ctx *fc, rd *r, const char *field, m3g_class_id want,
                           m3g_object **out);

/* ---- across the loader's files --------------------------------------------------- */

/* Reads one object of scene type `type` (1 .. M3G_IO_LAST_SCENE_TYPE) from r
 * into *out (a new reference), or fails (load_objects.c). */
m3g_status m3g_io_read_object(file_ctx *fc, rd *r, unsigned type, m3g_object **out);

/* The loader's side of a streamed object (loader.c): makes the rest of the
 * object resident (r->p moves), or inflates the next len bytes of it, which
 * are past the resident part, into dst. */
m3g_status m3g_io_rd_resident(file_ctx *fc, rd *r);
m3g_status m3g_io_rd_inflate(file_ctx *fc, rd *r, uint8_t *dst, size_t len);

/* Reads an ExternalReference and loads (or takes from the cache) what it
 * names into *out, a new reference (references.c). */
m3g_status m3g_io_read_external(file_ctx *fc, rd *r, m3g_object **out);
/* Releases the cache of referenced files. */
void m3g_io_free_cache(shared_state *sh);

/* Loads a whole .m3g or PNG file at `depth` (0: the top file); uri is its
 * normalised URI (NULL for the top file). *roots gets the objects nothing
 * in the file references (loader.c). */
m3g_status m3g_io_load_data(shared_state *sh, const uint8_t *data, size_t size, const char *uri,
                            int depth, m3g_object ***roots, int *root_count);

#endif
