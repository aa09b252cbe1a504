/*
 * loader.c - the .m3g file reader (semantics section 8): file identifier,
 * sections (zlib, Adler-32), the header object, and one reader per object
 * type that builds the object through the public C API.
 *
 * Shape: every object reader parses all of its fields first (each checked:
 * counts against the bytes left before any allocation, booleans 0/1, floats
 * normal or +0, ObjectIndex to an earlier object of a fitting class), then
 * creates the object and applies them through the setters; a setter that
 * refuses a value fails the load. Any failure unwinds everything.
 */
#include "io_internal.h"
#include "scene/geometry_internal.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <zlib.h>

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
    char *uri; /* normalised (see normalise_uri), NUL-terminated */
    size_t uri_size; /* strlen(uri) */
    size_t uri_cap; /* bytes allocated for uri */
    m3g_object *obj; /* one reference */
} cache_entry;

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
    int referenced;
    int external; /* from an ExternalReference: may share obj with another entry */
} entry;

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

typedef struct rd {
    const uint8_t *p;
    size_t n;
    size_t pos;
} rd;

const uint8_t m3g_io_file_identifier[12] = {0xAB, 0x4A, 0x53, 0x52, 0x31, 0x38,
                                            0x34, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};

/* ---- errors ----------------------------------------------------------------
 *
 * Every failure goes through failv, which keeps the first failure's message
 * and status (sh->status). The readers only pass "failed" up (a nonzero
 * status, mostly M3G_IO); m3g_loader_load returns the recorded status, so an
 * allocator failure anywhere, also in a nested file, ends the load with
 * M3G_NO_MEMORY and everything else with M3G_IO.
 */

static m3g_status failv(file_ctx *fc, m3g_status st, const char *field, const char *fmt,
                        va_list ap)
{
    shared_state *sh = fc->sh;
    if (!sh->err_set && sh->err && sh->err_size > 0) {
        char msg[256], where[200];
        size_t w = 0;
        vsnprintf(msg, sizeof msg, fmt, ap);
        where[0] = 0;
        if (fc->uri)
            w += (size_t)snprintf(where + w, sizeof where - w, "in \"%.80s\": ", fc->uri);
        if (w < sizeof where && fc->section >= 0)
            w += (size_t)snprintf(where + w, sizeof where - w, "section %d", fc->section);
        else if (w < sizeof where)
            w += (size_t)snprintf(where + w, sizeof where - w, "file");
        if (w < sizeof where && fc->object_index > 0 && fc->type_name)
            w += (size_t)snprintf(where + w, sizeof where - w, ", object %d (%s)",
                                  fc->object_index, fc->type_name);
        if (w < sizeof where && field)
            snprintf(where + w, sizeof where - w, ", field %s", field);
        snprintf(sh->err, sh->err_size, "%s: %s", where, msg);
    }
    if (!sh->err_set)
        sh->status = st;
    sh->err_set = 1;
    return st;
}

static m3g_status fail(file_ctx *fc, const char *field, const char *fmt, ...)
{
    va_list ap;
    m3g_status st;
    va_start(ap, fmt);
    st = failv(fc, M3G_IO, field, fmt, ap);
    va_end(ap);
    return st;
}

/* A failure with a given status (M3G_IO or M3G_NO_MEMORY). */
static m3g_status fail_status(file_ctx *fc, m3g_status st, const char *field, const char *fmt,
                              ...)
{
    va_list ap;
    va_start(ap, fmt);
    st = failv(fc, st, field, fmt, ap);
    va_end(ap);
    return st;
}

/* The allocator failed (not the file): M3G_NO_MEMORY, "out of memory while <what>". */
static m3g_status fail_mem(file_ctx *fc, const char *field, const char *what)
{
    return fail_status(fc, M3G_NO_MEMORY, field, "out of memory while %s", what);
}

/* A create call or setter refused a value from the file, or ran out of memory. */
static m3g_status refused(file_ctx *fc, m3g_status st, const char *field)
{
    if (st == M3G_NO_MEMORY) {
        const char *type = fc->type_name ? fc->type_name : "object";
        if (field && strcmp(field, type) == 0) /* the create call itself */
            field = NULL;
        return fail_status(fc, M3G_NO_MEMORY, field, "out of memory while building the %s",
                           type);
    }
    return fail(fc, field, "value refused (%s)", m3g_status_string(st));
}

#define TRY(x)                                                                             \
    do {                                                                                   \
        m3g_status try_st_ = (x);                                                          \
        if (try_st_ != M3G_OK)                                                             \
            goto fail;                                                                     \
    } while (0)
#define SET(x, field)                                                                      \
    do {                                                                                   \
        m3g_status set_st_ = (x);                                                          \
        if (set_st_ != M3G_OK) {                                                           \
            refused(fc, set_st_, field);                                                   \
            goto fail;                                                                     \
        }                                                                                  \
    } while (0)

/* Charges the allocation budget before an allocation the file asks for. */
static m3g_status charge(file_ctx *fc, const char *field, size_t bytes)
{
    shared_state *sh = fc->sh;
    if (bytes > sh->limit || sh->used > sh->limit - bytes)
        return fail(fc, field, "needs %zu bytes, over the allocation limit of %zu", bytes,
                    sh->limit);
    sh->used += bytes;
    return M3G_OK;
}

/* ---- basic types ----------------------------------------------------------- */

static size_t left(const rd *r)
{
    return r->n - r->pos;
}

static m3g_status need(file_ctx *fc, rd *r, const char *field, size_t bytes)
{
    if (left(r) < bytes)
        return fail(fc, field, "object data ends early (%zu bytes needed, %zu left)", bytes,
                    left(r));
    return M3G_OK;
}

/* count elements of at least `each` bytes still fit in the object data */
static m3g_status need_count(file_ctx *fc, rd *r, const char *field, uint32_t count, size_t each)
{
    if (each && (size_t)count > left(r) / each)
        return fail(fc, field, "count %u does not fit in the %zu bytes left", count, left(r));
    return M3G_OK;
}

static m3g_status rd_u8(file_ctx *fc, rd *r, const char *field, uint8_t *out)
{
    if (need(fc, r, field, 1))
        return M3G_IO;
    *out = r->p[r->pos++];
    return M3G_OK;
}

static m3g_status rd_u16(file_ctx *fc, rd *r, const char *field, uint16_t *out)
{
    if (need(fc, r, field, 2))
        return M3G_IO;
    *out = (uint16_t)(r->p[r->pos] | (r->p[r->pos + 1] << 8));
    r->pos += 2;
    return M3G_OK;
}

static uint32_t le32(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) |
           ((uint32_t)p[3] << 24);
}

static m3g_status rd_u32(file_ctx *fc, rd *r, const char *field, uint32_t *out)
{
    if (need(fc, r, field, 4))
        return M3G_IO;
    *out = le32(r->p + r->pos);
    r->pos += 4;
    return M3G_OK;
}

static m3g_status rd_i32(file_ctx *fc, rd *r, const char *field, int32_t *out)
{
    uint32_t u;
    if (rd_u32(fc, r, field, &u))
        return M3G_IO;
    memcpy(out, &u, 4);
    return M3G_OK;
}

static m3g_status rd_f32(file_ctx *fc, rd *r, const char *field, float *out)
{
    uint32_t u;
    if (rd_u32(fc, r, field, &u))
        return M3G_IO;
    if (!m3g_io_float_bits_ok(u))
        return fail(fc, field, "float is %s (0x%08X)",
                    ((u >> 23) & 0xFF) == 0xFF ? "NaN or infinite" : "denormal or -0", u);
    memcpy(out, &u, 4);
    return M3G_OK;
}

static m3g_status rd_floats(file_ctx *fc, rd *r, const char *field, float *out, int n)
{
    int i;
    for (i = 0; i < n; i++)
        if (rd_f32(fc, r, field, &out[i]))
            return M3G_IO;
    return M3G_OK;
}

static m3g_status rd_bool(file_ctx *fc, rd *r, const char *field, int *out)
{
    uint8_t b;
    if (rd_u8(fc, r, field, &b))
        return M3G_IO;
    if (b > 1)
        return fail(fc, field, "boolean is %u (must be 0 or 1)", b);
    *out = b;
    return M3G_OK;
}

static m3g_status rd_rgb(file_ctx *fc, rd *r, const char *field, uint32_t *out)
{
    if (need(fc, r, field, 3))
        return M3G_IO;
    *out = ((uint32_t)r->p[r->pos] << 16) | ((uint32_t)r->p[r->pos + 1] << 8) |
           r->p[r->pos + 2];
    r->pos += 3;
    return M3G_OK;
}

/* ColorRGBA R G B A -> 0xAARRGGBB */
static m3g_status rd_rgba(file_ctx *fc, rd *r, const char *field, uint32_t *out)
{
    if (need(fc, r, field, 4))
        return M3G_IO;
    *out = ((uint32_t)r->p[r->pos + 3] << 24) | ((uint32_t)r->p[r->pos] << 16) |
           ((uint32_t)r->p[r->pos + 1] << 8) | r->p[r->pos + 2];
    r->pos += 4;
    return M3G_OK;
}

/* Null-terminated string inside the object data; *out points into it. */
static m3g_status rd_string(file_ctx *fc, rd *r, const char *field, const char **out,
                            size_t *len)
{
    const uint8_t *end = memchr(r->p + r->pos, 0, left(r));
    if (!end)
        return fail(fc, field, "string is not terminated inside the object");
    *out = (const char *)(r->p + r->pos);
    *len = (size_t)(end - (r->p + r->pos));
    r->pos += *len + 1;
    return M3G_OK;
}

const char *m3g_io_class_name(m3g_class_id id)
{
    switch (id) {
    case M3G_CLASS_ANIMATION_CONTROLLER: return "AnimationController";
    case M3G_CLASS_ANIMATION_TRACK: return "AnimationTrack";
    case M3G_CLASS_APPEARANCE: return "Appearance";
    case M3G_CLASS_BACKGROUND: return "Background";
    case M3G_CLASS_CAMERA: return "Camera";
    case M3G_CLASS_COMPOSITING_MODE: return "CompositingMode";
    case M3G_CLASS_FOG: return "Fog";
    case M3G_CLASS_POLYGON_MODE: return "PolygonMode";
    case M3G_CLASS_GROUP: return "Group";
    case M3G_CLASS_IMAGE2D: return "Image2D";
    case M3G_CLASS_TRIANGLE_STRIP_ARRAY: return "TriangleStripArray";
    case M3G_CLASS_LIGHT: return "Light";
    case M3G_CLASS_MATERIAL: return "Material";
    case M3G_CLASS_MESH: return "Mesh";
    case M3G_CLASS_MORPHING_MESH: return "MorphingMesh";
    case M3G_CLASS_SKINNED_MESH: return "SkinnedMesh";
    case M3G_CLASS_TEXTURE2D: return "Texture2D";
    case M3G_CLASS_SPRITE3D: return "Sprite3D";
    case M3G_CLASS_KEYFRAME_SEQUENCE: return "KeyframeSequence";
    case M3G_CLASS_VERTEX_ARRAY: return "VertexArray";
    case M3G_CLASS_VERTEX_BUFFER: return "VertexBuffer";
    case M3G_CLASS_WORLD: return "World";
    case M3G_CLASS_OBJECT3D: return "Object3D";
    case M3G_CLASS_TRANSFORMABLE: return "Transformable";
    case M3G_CLASS_NODE: return "Node";
    case M3G_CLASS_INDEX_BUFFER: return "IndexBuffer";
    }
    return "?";
}

/* ObjectIndex of an earlier object of class `want` (0 = null when allowed).
 * `weak`: the referrer will not hold a counted reference (Node alignment),
 * so the target stays a root unless something else references it; else it
 * would be released at the end of the load and the reference cleared. */
static m3g_status rd_ref_as(file_ctx *fc, rd *r, const char *field, m3g_class_id want,
                            int allow_null, int weak, m3g_object **out)
{
    uint32_t idx;
    entry *e;
    if (rd_u32(fc, r, field, &idx))
        return M3G_IO;
    *out = NULL;
    if (idx == 0) {
        if (!allow_null)
            return fail(fc, field, "null reference where an object is required");
        return M3G_OK;
    }
    if (idx >= (uint32_t)fc->object_index)
        return fail(fc, field, "index %u does not refer to an earlier object (this is %d)", idx,
                    fc->object_index);
    e = &fc->objs[idx - 1];
    if (!e->obj)
        return fail(fc, field, "index %u is the header, not a %s", idx, m3g_io_class_name(want));
    if (!m3g_object_is_instance(e->obj, want))
        return fail(fc, field, "index %u is a %s, not a %s", idx,
                    m3g_io_class_name(m3g_object_get_class(e->obj)), m3g_io_class_name(want));
    if (!weak)
        e->referenced = 1;
    *out = e->obj;
    return M3G_OK;
}

static m3g_status rd_ref(file_ctx *fc, rd *r, const char *field, m3g_class_id want,
                         int allow_null, m3g_object **out)
{
    return rd_ref_as(fc, r, field, want, allow_null, 0, out);
}

/* ---- Object3D, Transformable, Node data ------------------------------------- */

typedef struct obj3d_data {
    uint32_t user_id;
    uint32_t track_count;
    m3g_animation_track **tracks; /* borrowed entries */
    uint32_t param_count;
    uint32_t *ids;
    uint32_t *lengths;
    uint8_t **data;
} obj3d_data;

typedef struct tf_data {
    int has_component, has_general;
    float translation[3], scale[3], angle, axis[3];
    float matrix[16];
} tf_data;

typedef struct node_data {
    obj3d_data o;
    tf_data t;
    int rendering, picking;
    uint8_t alpha;
    int32_t scope;
    int has_alignment;
    uint8_t z_target, y_target;
    m3g_object *z_ref, *y_ref;
} node_data;

static void obj3d_free(obj3d_data *d)
{
    uint32_t i;
    m3g_free_array(d->tracks, d->track_count, sizeof *d->tracks);
    if (d->data && d->lengths) /* data[i] is only set once lengths exists */
        for (i = 0; i < d->param_count; i++)
            m3g_free(d->data[i], d->lengths[i] ? d->lengths[i] : 1);
    m3g_free_array(d->data, d->param_count, sizeof *d->data);
    m3g_free_array(d->ids, d->param_count, sizeof *d->ids);
    m3g_free_array(d->lengths, d->param_count, sizeof *d->lengths);
    memset(d, 0, sizeof *d);
}

static int cmp_u32(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return x < y ? -1 : x > y;
}

static m3g_status rd_object3d(file_ctx *fc, rd *r, obj3d_data *d)
{
    uint32_t i, n;
    memset(d, 0, sizeof *d);
    if (rd_u32(fc, r, "userID", &d->user_id) || rd_u32(fc, r, "animationTrackCount", &n) ||
        need_count(fc, r, "animationTrackCount", n, 4))
        return M3G_IO;
    if (n) {
        if (charge(fc, "animationTrackCount", (size_t)n * sizeof *d->tracks))
            return M3G_IO;
        d->tracks = m3g_alloc_array(n, sizeof *d->tracks);
        if (!d->tracks)
            return fail_mem(fc, "animationTracks", "reading the animation tracks");
        d->track_count = n;
        for (i = 0; i < n; i++) {
            m3g_object *t;
            if (rd_ref(fc, r, "animationTracks", M3G_CLASS_ANIMATION_TRACK, 0, &t))
                goto fail;
            d->tracks[i] = (m3g_animation_track *)t;
        }
    }
    if (rd_u32(fc, r, "userParameterCount", &n) ||
        need_count(fc, r, "userParameterCount", n, 8))
        goto fail;
    if (n) {
        uint32_t *sorted;
        if (charge(fc, "userParameterCount", (size_t)n * 24))
            goto fail;
        d->ids = m3g_alloc_array(n, sizeof *d->ids);
        d->lengths = m3g_alloc_array(n, sizeof *d->lengths);
        d->data = m3g_alloc_array(n, sizeof *d->data);
        d->param_count = n;
        if (!d->ids || !d->lengths || !d->data) {
            fail_mem(fc, "userParameterCount", "reading the user parameters");
            goto fail;
        }
        for (i = 0; i < n; i++) {
            uint32_t len;
            if (rd_u32(fc, r, "parameterID", &d->ids[i]) ||
                rd_u32(fc, r, "parameterValue length", &len) ||
                need(fc, r, "parameterValue", len) || charge(fc, "parameterValue", len))
                goto fail;
            d->data[i] = m3g_alloc(len ? len : 1);
            if (!d->data[i]) {
                fail_mem(fc, "parameterValue", "reading a user parameter");
                goto fail;
            }
            d->lengths[i] = len;
            memcpy(d->data[i], r->p + r->pos, len);
            r->pos += len;
        }
        sorted = m3g_alloc_array(n, sizeof *sorted);
        if (!sorted) {
            fail_mem(fc, "parameterID", "checking the user parameter ids");
            goto fail;
        }
        memcpy(sorted, d->ids, (size_t)n * sizeof *sorted);
        qsort(sorted, n, sizeof *sorted, cmp_u32);
        for (i = 1; i < n; i++)
            if (sorted[i] == sorted[i - 1]) {
                uint32_t dup = sorted[i];
                m3g_free_array(sorted, n, sizeof *sorted);
                fail(fc, "parameterID", "duplicate user parameter id %u", dup);
                goto fail;
            }
        m3g_free_array(sorted, n, sizeof *sorted);
    }
    return M3G_OK;
fail:
    obj3d_free(d);
    return M3G_IO;
}

static m3g_status rd_transformable(file_ctx *fc, rd *r, tf_data *t)
{
    memset(t, 0, sizeof *t);
    if (rd_bool(fc, r, "hasComponentTransform", &t->has_component))
        return M3G_IO;
    if (t->has_component &&
        (rd_floats(fc, r, "translation", t->translation, 3) ||
         rd_floats(fc, r, "scale", t->scale, 3) || rd_f32(fc, r, "orientationAngle", &t->angle) ||
         rd_floats(fc, r, "orientationAxis", t->axis, 3)))
        return M3G_IO;
    if (rd_bool(fc, r, "hasGeneralTransform", &t->has_general))
        return M3G_IO;
    if (t->has_general && rd_floats(fc, r, "transform", t->matrix, 16))
        return M3G_IO;
    return M3G_OK;
}

static m3g_status rd_node(file_ctx *fc, rd *r, node_data *d)
{
    memset(d, 0, sizeof *d);
    if (rd_object3d(fc, r, &d->o))
        return M3G_IO;
    if (rd_transformable(fc, r, &d->t) || rd_bool(fc, r, "enableRendering", &d->rendering) ||
        rd_bool(fc, r, "enablePicking", &d->picking) || rd_u8(fc, r, "alphaFactor", &d->alpha) ||
        rd_i32(fc, r, "scope", &d->scope) || rd_bool(fc, r, "hasAlignment", &d->has_alignment))
        goto fail;
    if (d->has_alignment &&
        (rd_u8(fc, r, "zTarget", &d->z_target) || rd_u8(fc, r, "yTarget", &d->y_target) ||
         rd_ref_as(fc, r, "zReference", M3G_CLASS_NODE, 1, 1, &d->z_ref) ||
         rd_ref_as(fc, r, "yReference", M3G_CLASS_NODE, 1, 1, &d->y_ref)))
        goto fail;
    return M3G_OK;
fail:
    obj3d_free(&d->o);
    return M3G_IO;
}

/* Applies the Object3D data; moves the user parameters to the shared list. */
static m3g_status apply_object3d(file_ctx *fc, m3g_object *obj, obj3d_data *d)
{
    uint32_t i;
    shared_state *sh = fc->sh;
    m3g_object_set_user_id(obj, (int32_t)d->user_id);
    for (i = 0; i < d->track_count; i++) {
        m3g_status st = m3g_object_add_animation_track(obj, d->tracks[i]);
        if (st)
            return refused(fc, st, "animationTracks");
    }
    if (d->param_count) {
        param_set *p;
        param_set *np = m3g_array_grow(sh->params, &sh->param_cap, sh->param_count, sizeof *np);
        if (!np)
            return fail_mem(fc, NULL, "keeping the user parameters");
        sh->params = np;
        p = &sh->params[sh->param_count++];
        p->obj = m3g_object_ref(obj);
        p->count = d->param_count;
        p->ids = d->ids;
        p->lengths = d->lengths;
        p->data = d->data;
        d->ids = NULL;
        d->lengths = NULL;
        d->data = NULL;
        d->param_count = 0;
    }
    return M3G_OK;
}

static m3g_status apply_transformable(file_ctx *fc, m3g_transformable *t, const tf_data *d)
{
    m3g_status st;
    if (d->has_component) {
        m3g_transformable_set_translation(t, d->translation[0], d->translation[1],
                                          d->translation[2]);
        m3g_transformable_set_scale(t, d->scale[0], d->scale[1], d->scale[2]);
        st = m3g_transformable_set_orientation(t, d->angle, d->axis[0], d->axis[1], d->axis[2]);
        if (st)
            return refused(fc, st, "orientation");
    }
    if (d->has_general) {
        m3g_transform m;
        m3g_transform_set_identity(&m);
        st = m3g_transform_set_matrix(&m, d->matrix, 16);
        if (!st)
            st = m3g_transformable_set_transform(t, &m);
        if (st)
            return refused(fc, st, "transform");
    }
    return M3G_OK;
}

static m3g_status apply_node(file_ctx *fc, m3g_node *n, node_data *d)
{
    m3g_status st;
    if (apply_object3d(fc, M3G_OBJECT(n), &d->o) ||
        apply_transformable(fc, M3G_TRANSFORMABLE(n), &d->t))
        return M3G_IO;
    m3g_node_set_rendering_enable(n, d->rendering);
    m3g_node_set_picking_enable(n, d->picking);
    st = m3g_node_set_alpha_factor(n, d->alpha / 255.0f);
    if (st)
        return refused(fc, st, "alphaFactor");
    m3g_node_set_scope(n, d->scope);
    if (d->has_alignment) {
        st = m3g_node_set_alignment(n, (m3g_node *)d->z_ref, d->z_target, (m3g_node *)d->y_ref,
                                    d->y_target);
        if (st)
            return refused(fc, st, "alignment");
    }
    return M3G_OK;
}

/* ---- object readers -------------------------------------------------------- */

/* Each reader builds one object into *out (a new reference) or fails. */

static m3g_status rd_animation_controller(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    float speed, weight, ref_seq;
    int32_t start, end, ref_world;
    m3g_animation_controller *c = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (rd_f32(fc, r, "speed", &speed) || rd_f32(fc, r, "weight", &weight) ||
        rd_i32(fc, r, "activeIntervalStart", &start) ||
        rd_i32(fc, r, "activeIntervalEnd", &end) ||
        rd_f32(fc, r, "referenceSequenceTime", &ref_seq) ||
        rd_i32(fc, r, "referenceWorldTime", &ref_world))
        goto fail;
    SET(m3g_animation_controller_create(&c), "AnimationController");
    SET(m3g_animation_controller_set_weight(c, weight), "weight");
    SET(m3g_animation_controller_set_active_interval(c, start, end), "activeInterval");
    m3g_animation_controller_set_position(c, ref_seq, ref_world);
    m3g_animation_controller_set_speed(c, speed, ref_world);
    TRY(apply_object3d(fc, M3G_OBJECT(c), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(c);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (c)
        m3g_object_unref(M3G_OBJECT(c));
    return M3G_IO;
}

static m3g_status rd_animation_track(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    m3g_object *ks, *ctrl;
    uint32_t property;
    m3g_animation_track *t = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (rd_ref(fc, r, "keyframeSequence", M3G_CLASS_KEYFRAME_SEQUENCE, 0, &ks) ||
        rd_ref(fc, r, "animationController", M3G_CLASS_ANIMATION_CONTROLLER, 1, &ctrl) ||
        rd_u32(fc, r, "propertyID", &property))
        goto fail;
    if (property < M3G_ALPHA || property > M3G_VISIBILITY) {
        fail(fc, "propertyID", "unknown property %u", property);
        goto fail;
    }
    SET(m3g_animation_track_create((m3g_keyframe_sequence *)ks, (int)property, &t),
        "propertyID");
    if (ctrl)
        m3g_animation_track_set_controller(t, (m3g_animation_controller *)ctrl);
    TRY(apply_object3d(fc, M3G_OBJECT(t), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(t);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (t)
        m3g_object_unref(M3G_OBJECT(t));
    return M3G_IO;
}

static m3g_status rd_appearance(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint8_t layer;
    m3g_object *cm, *fog, *pm, *mat;
    uint32_t n, i;
    m3g_appearance *a = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (rd_u8(fc, r, "layer", &layer) ||
        rd_ref(fc, r, "compositingMode", M3G_CLASS_COMPOSITING_MODE, 1, &cm) ||
        rd_ref(fc, r, "fog", M3G_CLASS_FOG, 1, &fog) ||
        rd_ref(fc, r, "polygonMode", M3G_CLASS_POLYGON_MODE, 1, &pm) ||
        rd_ref(fc, r, "material", M3G_CLASS_MATERIAL, 1, &mat) ||
        rd_u32(fc, r, "textureCount", &n) || need_count(fc, r, "textureCount", n, 4))
        goto fail;
    if (n > M3G_NUM_TEXTURE_UNITS) {
        fail(fc, "textureCount", "%u textures, at most %d units", n, M3G_NUM_TEXTURE_UNITS);
        goto fail;
    }
    SET(m3g_appearance_create(&a), "Appearance");
    SET(m3g_appearance_set_layer(a, (int)(int8_t)layer), "layer"); /* signed: ambiguity 4 */
    SET(m3g_appearance_set_compositing_mode(a, (m3g_compositing_mode *)cm), "compositingMode");
    SET(m3g_appearance_set_fog(a, (m3g_fog *)fog), "fog");
    SET(m3g_appearance_set_polygon_mode(a, (m3g_polygon_mode *)pm), "polygonMode");
    SET(m3g_appearance_set_material(a, (m3g_material *)mat), "material");
    for (i = 0; i < n; i++) {
        m3g_object *tex;
        if (rd_ref(fc, r, "textures", M3G_CLASS_TEXTURE2D, 1, &tex))
            goto fail;
        SET(m3g_appearance_set_texture(a, (int)i, (m3g_texture2d *)tex), "textures");
    }
    TRY(apply_object3d(fc, M3G_OBJECT(a), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(a);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (a)
        m3g_object_unref(M3G_OBJECT(a));
    return M3G_IO;
}

static m3g_status rd_background(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint32_t color;
    m3g_object *img;
    uint8_t mx, my;
    int32_t cx, cy, cw, ch;
    int depth_clear, color_clear;
    m3g_background *b = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (rd_rgba(fc, r, "backgroundColor", &color) ||
        rd_ref(fc, r, "backgroundImage", M3G_CLASS_IMAGE2D, 1, &img) ||
        rd_u8(fc, r, "backgroundImageModeX", &mx) || rd_u8(fc, r, "backgroundImageModeY", &my) ||
        rd_i32(fc, r, "cropX", &cx) || rd_i32(fc, r, "cropY", &cy) ||
        rd_i32(fc, r, "cropWidth", &cw) || rd_i32(fc, r, "cropHeight", &ch) ||
        rd_bool(fc, r, "depthClearEnabled", &depth_clear) || /* spec order: ambiguity 1 */
        rd_bool(fc, r, "colorClearEnabled", &color_clear))
        goto fail;
    SET(m3g_background_create(&b), "Background");
    m3g_background_set_color(b, color);
    SET(m3g_background_set_image_mode(b, mx, my), "backgroundImageMode");
    SET(m3g_background_set_image(b, (m3g_image2d *)img), "backgroundImage");
    SET(m3g_background_set_crop(b, cx, cy, cw, ch), "crop");
    m3g_background_set_depth_clear_enable(b, depth_clear);
    m3g_background_set_color_clear_enable(b, color_clear);
    TRY(apply_object3d(fc, M3G_OBJECT(b), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(b);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (b)
        m3g_object_unref(M3G_OBJECT(b));
    return M3G_IO;
}

static m3g_status rd_camera(file_ctx *fc, rd *r, m3g_object **out)
{
    node_data d;
    uint8_t type;
    float p[16];
    m3g_camera *c = NULL;
    if (rd_node(fc, r, &d))
        return M3G_IO;
    if (rd_u8(fc, r, "projectionType", &type))
        goto fail;
    if (type == M3G_GENERIC) {
        if (rd_floats(fc, r, "projectionMatrix", p, 16))
            goto fail;
    } else if (type == M3G_PERSPECTIVE || type == M3G_PARALLEL) {
        if (rd_floats(fc, r, "projection parameters", p, 4))
            goto fail;
    } else {
        fail(fc, "projectionType", "unknown projection type %u", type);
        goto fail;
    }
    SET(m3g_camera_create(&c), "Camera");
    if (type == M3G_GENERIC) {
        m3g_transform m;
        m3g_transform_set_identity(&m);
        SET(m3g_transform_set_matrix(&m, p, 16), "projectionMatrix");
        SET(m3g_camera_set_generic(c, &m), "projectionMatrix");
    } else if (type == M3G_PERSPECTIVE) {
        SET(m3g_camera_set_perspective(c, p[0], p[1], p[2], p[3]), "projection parameters");
    } else {
        SET(m3g_camera_set_parallel(c, p[0], p[1], p[2], p[3]), "projection parameters");
    }
    TRY(apply_node(fc, M3G_NODE(c), &d));
    obj3d_free(&d.o);
    *out = M3G_OBJECT(c);
    return M3G_OK;
fail:
    obj3d_free(&d.o);
    if (c)
        m3g_object_unref(M3G_OBJECT(c));
    return M3G_IO;
}

static m3g_status rd_compositing_mode(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    int dt = 0, dw = 0, cw = 0, aw = 0; /* set by rd_bool; 0 quiets -Wmaybe-uninitialized */
    uint8_t blending, threshold;
    float factor, units;
    m3g_compositing_mode *cm = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (rd_bool(fc, r, "depthTestEnabled", &dt) || rd_bool(fc, r, "depthWriteEnabled", &dw) ||
        rd_bool(fc, r, "colorWriteEnabled", &cw) || rd_bool(fc, r, "alphaWriteEnabled", &aw) ||
        rd_u8(fc, r, "blending", &blending) || rd_u8(fc, r, "alphaThreshold", &threshold) ||
        rd_f32(fc, r, "depthOffsetFactor", &factor) ||
        rd_f32(fc, r, "depthOffsetUnits", &units))
        goto fail;
    SET(m3g_compositing_mode_create(&cm), "CompositingMode");
    m3g_compositing_mode_set_depth_test_enable(cm, dt);
    m3g_compositing_mode_set_depth_write_enable(cm, dw);
    m3g_compositing_mode_set_color_write_enable(cm, cw);
    m3g_compositing_mode_set_alpha_write_enable(cm, aw);
    SET(m3g_compositing_mode_set_blending(cm, blending), "blending");
    SET(m3g_compositing_mode_set_alpha_threshold(cm, threshold / 255.0f), "alphaThreshold");
    m3g_compositing_mode_set_depth_offset(cm, factor, units);
    TRY(apply_object3d(fc, M3G_OBJECT(cm), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(cm);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (cm)
        m3g_object_unref(M3G_OBJECT(cm));
    return M3G_IO;
}

static m3g_status rd_fog(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint32_t color;
    uint8_t mode;
    float density = 0, fnear = 0, ffar = 0;
    m3g_fog *f = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (rd_rgb(fc, r, "color", &color) || rd_u8(fc, r, "mode", &mode))
        goto fail;
    if (mode == M3G_EXPONENTIAL) {
        if (rd_f32(fc, r, "density", &density))
            goto fail;
    } else if (mode == M3G_FOG_LINEAR) {
        if (rd_f32(fc, r, "near", &fnear) || rd_f32(fc, r, "far", &ffar))
            goto fail;
    } else {
        fail(fc, "mode", "unknown fog mode %u", mode);
        goto fail;
    }
    SET(m3g_fog_create(&f), "Fog");
    m3g_fog_set_color(f, color);
    SET(m3g_fog_set_mode(f, mode), "mode");
    if (mode == M3G_EXPONENTIAL)
        SET(m3g_fog_set_density(f, density), "density");
    else
        m3g_fog_set_linear(f, fnear, ffar);
    TRY(apply_object3d(fc, M3G_OBJECT(f), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(f);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (f)
        m3g_object_unref(M3G_OBJECT(f));
    return M3G_IO;
}

static m3g_status rd_polygon_mode(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint8_t culling, shading, winding;
    int two = 0, local = 0, persp = 0;
    m3g_polygon_mode *pm = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (rd_u8(fc, r, "culling", &culling) || rd_u8(fc, r, "shading", &shading) ||
        rd_u8(fc, r, "winding", &winding) ||
        rd_bool(fc, r, "twoSidedLightingEnabled", &two) ||
        rd_bool(fc, r, "localCameraLightingEnabled", &local) ||
        rd_bool(fc, r, "perspectiveCorrectionEnabled", &persp))
        goto fail;
    SET(m3g_polygon_mode_create(&pm), "PolygonMode");
    SET(m3g_polygon_mode_set_culling(pm, culling), "culling");
    SET(m3g_polygon_mode_set_shading(pm, shading), "shading");
    SET(m3g_polygon_mode_set_winding(pm, winding), "winding");
    m3g_polygon_mode_set_two_sided_lighting_enable(pm, two);
    m3g_polygon_mode_set_local_camera_lighting_enable(pm, local);
    m3g_polygon_mode_set_perspective_correction_enable(pm, persp);
    TRY(apply_object3d(fc, M3G_OBJECT(pm), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(pm);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (pm)
        m3g_object_unref(M3G_OBJECT(pm));
    return M3G_IO;
}

/* Group children (after the Node data), added to g. */
static m3g_status rd_children(file_ctx *fc, rd *r, m3g_group *g)
{
    uint32_t n, i;
    if (rd_u32(fc, r, "childCount", &n) || need_count(fc, r, "childCount", n, 4))
        return M3G_IO;
    for (i = 0; i < n; i++) {
        m3g_object *child;
        m3g_status st;
        if (rd_ref(fc, r, "children", M3G_CLASS_NODE, 0, &child))
            return M3G_IO;
        st = m3g_group_add_child(g, (m3g_node *)child);
        if (st)
            return refused(fc, st, "children");
    }
    return M3G_OK;
}

static m3g_status rd_group_or_world(file_ctx *fc, rd *r, m3g_object **out, int world)
{
    node_data d;
    m3g_group *g = NULL;
    m3g_world *w = NULL;
    if (rd_node(fc, r, &d))
        return M3G_IO;
    if (world) {
        SET(m3g_world_create(&w), "World");
        g = M3G_GROUP(w);
    } else {
        SET(m3g_group_create(&g), "Group");
    }
    TRY(apply_node(fc, M3G_NODE(g), &d));
    TRY(rd_children(fc, r, g));
    if (world) {
        m3g_object *cam, *bg;
        if (rd_ref(fc, r, "activeCamera", M3G_CLASS_CAMERA, 1, &cam) ||
            rd_ref(fc, r, "background", M3G_CLASS_BACKGROUND, 1, &bg))
            goto fail;
        if (cam) /* setActiveCamera(null) is an NPE; a file may have no camera */
            SET(m3g_world_set_active_camera(w, (m3g_camera *)cam), "activeCamera");
        SET(m3g_world_set_background(w, (m3g_background *)bg), "background");
    }
    obj3d_free(&d.o);
    *out = M3G_OBJECT(g);
    return M3G_OK;
fail:
    obj3d_free(&d.o);
    if (g)
        m3g_object_unref(M3G_OBJECT(g));
    return M3G_IO;
}

static m3g_status rd_image2d(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint8_t format;
    int is_mutable = 0;
    uint32_t w, h, plen = 0, pxlen = 0;
    const uint8_t *palette = NULL, *pixels = NULL;
    m3g_image2d *img = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (rd_u8(fc, r, "format", &format) || rd_bool(fc, r, "isMutable", &is_mutable) ||
        rd_u32(fc, r, "width", &w) || rd_u32(fc, r, "height", &h))
        goto fail;
    if (format < M3G_IMAGE2D_ALPHA || format > M3G_RGBA) {
        fail(fc, "format", "unknown image format %u", format);
        goto fail;
    }
    if (w == 0 || h == 0 || w > 65536 || h > 65536) {
        fail(fc, "width/height", "bad image size %ux%u", w, h);
        goto fail;
    }
    if (!is_mutable) {
        if (rd_u32(fc, r, "paletteLength", &plen) || need(fc, r, "palette", plen))
            goto fail;
        palette = r->p + r->pos;
        r->pos += plen;
        if (rd_u32(fc, r, "pixelsLength", &pxlen) || need(fc, r, "pixels", pxlen))
            goto fail;
        pixels = r->p + r->pos;
        r->pos += pxlen;
    }
    {
        uint64_t bytes = (uint64_t)w * h * (uint64_t)m3g_image2d_format_bytes_per_pixel(format);
        if (bytes > (uint64_t)SIZE_MAX / 2) {
            fail(fc, "width/height", "image too large");
            goto fail;
        }
        if (!is_mutable) {
            /* the pixel data must be there before anything is allocated */
            uint64_t want = palette && plen ? (uint64_t)w * h
                                            : bytes;
            if (pxlen != want) {
                fail(fc, "pixels", "%u bytes for a %ux%u image (%llu expected)", pxlen, w, h,
                     (unsigned long long)want);
                goto fail;
            }
        }
        if (charge(fc, "pixels", (size_t)bytes))
            goto fail;
    }
    if (is_mutable)
        SET(m3g_image2d_create(format, (int)w, (int)h, &img), "Image2D");
    else if (plen)
        SET(m3g_image2d_create_from_palette(format, (int)w, (int)h, palette, (int)plen, pixels,
                                            (int)pxlen, &img),
            "palette");
    else
        SET(m3g_image2d_create_from_pixels(format, (int)w, (int)h, pixels, (int)pxlen, &img),
            "pixels");
    TRY(apply_object3d(fc, M3G_OBJECT(img), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(img);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (img)
        m3g_object_unref(M3G_OBJECT(img));
    return M3G_IO;
}

static m3g_status rd_triangle_strip_array(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint8_t enc;
    uint32_t start = 0, count = 0, nstrips, i;
    int32_t *indices = NULL, *strips = NULL;
    m3g_triangle_strip_array *t = NULL;
    size_t isize = 0;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (rd_u8(fc, r, "encoding", &enc))
        goto fail;
    switch (enc) {
    case 0:
        TRY(rd_u32(fc, r, "startIndex", &start));
        break;
    case 1: {
        uint8_t b;
        TRY(rd_u8(fc, r, "startIndex", &b));
        start = b;
        break;
    }
    case 2: {
        uint16_t s;
        TRY(rd_u16(fc, r, "startIndex", &s));
        start = s;
        break;
    }
    case 128:
    case 129:
    case 130:
        isize = enc == 128 ? 4 : enc == 129 ? 1 : 2;
        TRY(rd_u32(fc, r, "indexCount", &count));
        TRY(need_count(fc, r, "indexCount", count, isize));
        TRY(charge(fc, "indices", (size_t)count * 4));
        indices = m3g_alloc_array(count ? count : 1, 4);
        if (!indices) {
            fail_mem(fc, "indices", "reading the indices");
            goto fail;
        }
        for (i = 0; i < count; i++) {
            uint32_t v;
            if (isize == 4) {
                TRY(rd_u32(fc, r, "indices", &v));
            } else if (isize == 1) {
                uint8_t b;
                TRY(rd_u8(fc, r, "indices", &b));
                v = b;
            } else {
                uint16_t s;
                TRY(rd_u16(fc, r, "indices", &s));
                v = s;
            }
            if (v > INT32_MAX) {
                fail(fc, "indices", "index %u out of range", v);
                goto fail;
            }
            indices[i] = (int32_t)v;
        }
        break;
    default:
        fail(fc, "encoding", "unknown index encoding %u", enc);
        goto fail;
    }
    if (start > INT32_MAX) {
        fail(fc, "startIndex", "start index %u out of range", start);
        goto fail;
    }
    TRY(rd_u32(fc, r, "stripLengthCount", &nstrips));
    TRY(need_count(fc, r, "stripLengthCount", nstrips, 4));
    TRY(charge(fc, "stripLengths", (size_t)nstrips * 4));
    strips = m3g_alloc_array(nstrips ? nstrips : 1, 4);
    if (!strips) {
        fail_mem(fc, "stripLengths", "reading the strip lengths");
        goto fail;
    }
    for (i = 0; i < nstrips; i++) {
        uint32_t v;
        TRY(rd_u32(fc, r, "stripLengths", &v));
        if (v > INT32_MAX) {
            fail(fc, "stripLengths", "strip length %u out of range", v);
            goto fail;
        }
        strips[i] = (int32_t)v;
    }
    if (isize)
        SET(m3g_triangle_strip_array_create_explicit(indices, (int)count, strips, (int)nstrips,
                                                     &t),
            "indices");
    else
        SET(m3g_triangle_strip_array_create_implicit((int)start, strips, (int)nstrips, &t),
            "stripLengths");
    TRY(apply_object3d(fc, M3G_OBJECT(t), &o));
    obj3d_free(&o);
    m3g_free_array(indices, count ? count : 1, 4);
    m3g_free_array(strips, nstrips ? nstrips : 1, 4);
    *out = M3G_OBJECT(t);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (indices)
        m3g_free_array(indices, count ? count : 1, 4);
    if (strips)
        m3g_free_array(strips, nstrips ? nstrips : 1, 4);
    if (t)
        m3g_object_unref(M3G_OBJECT(t));
    return M3G_IO;
}

static m3g_status rd_light(file_ctx *fc, rd *r, m3g_object **out)
{
    node_data d;
    float att[3], intensity, angle, exponent;
    uint32_t color;
    uint8_t mode;
    m3g_light *l = NULL;
    if (rd_node(fc, r, &d))
        return M3G_IO;
    if (rd_floats(fc, r, "attenuation", att, 3) || rd_rgb(fc, r, "color", &color) ||
        rd_u8(fc, r, "mode", &mode) || rd_f32(fc, r, "intensity", &intensity) ||
        rd_f32(fc, r, "spotAngle", &angle) || rd_f32(fc, r, "spotExponent", &exponent))
        goto fail;
    SET(m3g_light_create(&l), "Light");
    SET(m3g_light_set_attenuation(l, att[0], att[1], att[2]), "attenuation");
    m3g_light_set_color(l, color);
    SET(m3g_light_set_mode(l, mode), "mode");
    m3g_light_set_intensity(l, intensity);
    SET(m3g_light_set_spot_angle(l, angle), "spotAngle");
    SET(m3g_light_set_spot_exponent(l, exponent), "spotExponent");
    TRY(apply_node(fc, M3G_NODE(l), &d));
    obj3d_free(&d.o);
    *out = M3G_OBJECT(l);
    return M3G_OK;
fail:
    obj3d_free(&d.o);
    if (l)
        m3g_object_unref(M3G_OBJECT(l));
    return M3G_IO;
}

static m3g_status rd_material(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint32_t amb, dif, emi, spe;
    float shininess;
    int tracking;
    m3g_material *m = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (rd_rgb(fc, r, "ambientColor", &amb) || rd_rgba(fc, r, "diffuseColor", &dif) ||
        rd_rgb(fc, r, "emissiveColor", &emi) || rd_rgb(fc, r, "specularColor", &spe) ||
        rd_f32(fc, r, "shininess", &shininess) ||
        rd_bool(fc, r, "vertexColorTrackingEnabled", &tracking))
        goto fail;
    SET(m3g_material_create(&m), "Material");
    SET(m3g_material_set_color(m, M3G_MATERIAL_AMBIENT, amb), "ambientColor");
    SET(m3g_material_set_color(m, M3G_DIFFUSE, dif), "diffuseColor");
    SET(m3g_material_set_color(m, M3G_EMISSIVE, emi), "emissiveColor");
    SET(m3g_material_set_color(m, M3G_SPECULAR, spe), "specularColor");
    SET(m3g_material_set_shininess(m, shininess), "shininess");
    m3g_material_set_vertex_color_tracking_enable(m, tracking);
    TRY(apply_object3d(fc, M3G_OBJECT(m), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(m);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (m)
        m3g_object_unref(M3G_OBJECT(m));
    return M3G_IO;
}

/* 1 when adding `bone` failed on the core's cap of 65535 distinct bones
 * (m3g_skinned_mesh_add_transform says M3G_NO_MEMORY for it too): a refused
 * file, not an allocator failure. */
static int past_bone_cap(const m3g_skinned_mesh *sm, const m3g_object *bone)
{
    int i;
    if (sm->bone_count < 65535)
        return 0;
    for (i = 0; i < sm->bone_count; i++)
        if (M3G_OBJECT(sm->bones[i].node) == bone)
            return 0;
    return 1;
}

/* Mesh, SkinnedMesh (16), MorphingMesh (15). */
static m3g_status rd_mesh(file_ctx *fc, rd *r, m3g_object **out, int type)
{
    node_data d;
    m3g_object *vb;
    uint32_t n = 0, i, nt = 0;
    m3g_status st;
    m3g_index_buffer **ibs = NULL;
    m3g_appearance **aps = NULL;
    m3g_vertex_buffer **targets = NULL;
    float *weights = NULL;
    m3g_object *obj = NULL;
    if (rd_node(fc, r, &d))
        return M3G_IO;
    TRY(rd_ref(fc, r, "vertexBuffer", M3G_CLASS_VERTEX_BUFFER, 0, &vb));
    TRY(rd_u32(fc, r, "submeshCount", &n));
    TRY(need_count(fc, r, "submeshCount", n, 8));
    if (n == 0) {
        fail(fc, "submeshCount", "a mesh needs at least one submesh");
        goto fail;
    }
    TRY(charge(fc, "submeshCount", (size_t)n * 2 * sizeof(void *)));
    ibs = m3g_alloc_array(n, sizeof *ibs);
    aps = m3g_alloc_array(n, sizeof *aps);
    if (!ibs || !aps) {
        fail_mem(fc, "submeshCount", "reading the submeshes");
        goto fail;
    }
    for (i = 0; i < n; i++) {
        m3g_object *ib, *ap;
        TRY(rd_ref(fc, r, "indexBuffer", M3G_CLASS_INDEX_BUFFER, 0, &ib));
        TRY(rd_ref(fc, r, "appearance", M3G_CLASS_APPEARANCE, 1, &ap));
        ibs[i] = (m3g_index_buffer *)ib;
        aps[i] = (m3g_appearance *)ap;
    }
    if (type == M3G_CLASS_MESH) {
        m3g_mesh *m = NULL;
        SET(m3g_mesh_create((m3g_vertex_buffer *)vb, ibs, (int)n, aps, (int)n, &m), "Mesh");
        obj = M3G_OBJECT(m);
    } else if (type == M3G_CLASS_SKINNED_MESH) {
        m3g_object *skel;
        m3g_skinned_mesh *sm = NULL;
        uint32_t nb;
        TRY(rd_ref(fc, r, "skeleton", M3G_CLASS_GROUP, 0, &skel));
        SET(m3g_skinned_mesh_create((m3g_vertex_buffer *)vb, ibs, (int)n, aps, (int)n,
                                    (m3g_group *)skel, &sm),
            "SkinnedMesh");
        obj = M3G_OBJECT(sm);
        TRY(rd_u32(fc, r, "transformReferenceCount", &nb));
        TRY(need_count(fc, r, "transformReferenceCount", nb, 16));
        for (i = 0; i < nb; i++) {
            m3g_object *bone;
            uint32_t first, count;
            int32_t weight;
            TRY(rd_ref(fc, r, "transformNode", M3G_CLASS_NODE, 0, &bone));
            TRY(rd_u32(fc, r, "firstVertex", &first));
            TRY(rd_u32(fc, r, "vertexCount", &count));
            TRY(rd_i32(fc, r, "weight", &weight));
            if (first > INT32_MAX || count > INT32_MAX) {
                fail(fc, "firstVertex/vertexCount", "out of range");
                goto fail;
            }
            st = m3g_skinned_mesh_add_transform(sm, (m3g_node *)bone, weight, (int)first,
                                                (int)count);
            if (st == M3G_NO_MEMORY && past_bone_cap(sm, bone)) {
                fail(fc, "transformReferences", "more than 65535 distinct bones");
                goto fail;
            }
            SET(st, "transformReferences");
        }
    } else {
        m3g_morphing_mesh *mm = NULL;
        TRY(rd_u32(fc, r, "morphTargetCount", &nt));
        TRY(need_count(fc, r, "morphTargetCount", nt, 8));
        TRY(charge(fc, "morphTargetCount", (size_t)nt * (sizeof(void *) + sizeof(float))));
        targets = m3g_alloc_array(nt ? nt : 1, sizeof *targets);
        weights = m3g_alloc_array(nt ? nt : 1, sizeof *weights);
        if (!targets || !weights) {
            fail_mem(fc, "morphTargetCount", "reading the morph targets");
            goto fail;
        }
        for (i = 0; i < nt; i++) {
            m3g_object *t;
            TRY(rd_ref(fc, r, "morphTarget", M3G_CLASS_VERTEX_BUFFER, 0, &t));
            TRY(rd_f32(fc, r, "initialWeight", &weights[i]));
            targets[i] = (m3g_vertex_buffer *)t;
        }
        SET(m3g_morphing_mesh_create((m3g_vertex_buffer *)vb, targets, (int)nt, ibs, (int)n, aps,
                                     (int)n, &mm),
            "MorphingMesh");
        obj = M3G_OBJECT(mm);
        if (nt) /* ambiguity 3: applied */
            SET(m3g_morphing_mesh_set_weights(mm, weights, (int)nt), "initialWeight");
    }
    TRY(apply_node(fc, (m3g_node *)obj, &d));
    obj3d_free(&d.o);
    m3g_free_array(ibs, n, sizeof *ibs);
    m3g_free_array(aps, n, sizeof *aps);
    m3g_free_array(targets, nt ? nt : 1, sizeof *targets);
    m3g_free_array(weights, nt ? nt : 1, sizeof *weights);
    *out = obj;
    return M3G_OK;
fail:
    obj3d_free(&d.o);
    m3g_free_array(ibs, n, sizeof *ibs);
    m3g_free_array(aps, n, sizeof *aps);
    m3g_free_array(targets, nt ? nt : 1, sizeof *targets);
    m3g_free_array(weights, nt ? nt : 1, sizeof *weights);
    if (obj)
        m3g_object_unref(obj);
    return M3G_IO;
}

static m3g_status rd_texture2d(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    tf_data t;
    m3g_object *img;
    uint32_t blend_color;
    uint8_t blending, ws, wt, lf, imf;
    m3g_texture2d *tex = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (rd_transformable(fc, r, &t) ||
        rd_ref(fc, r, "image", M3G_CLASS_IMAGE2D, 0, &img) ||
        rd_rgb(fc, r, "blendColor", &blend_color) || rd_u8(fc, r, "blending", &blending) ||
        rd_u8(fc, r, "wrappingS", &ws) || rd_u8(fc, r, "wrappingT", &wt) ||
        rd_u8(fc, r, "levelFilter", &lf) || rd_u8(fc, r, "imageFilter", &imf))
        goto fail;
    SET(m3g_texture2d_create((m3g_image2d *)img, &tex), "image");
    m3g_texture2d_set_blend_color(tex, blend_color);
    SET(m3g_texture2d_set_blending(tex, blending), "blending");
    SET(m3g_texture2d_set_wrapping(tex, ws, wt), "wrapping");
    SET(m3g_texture2d_set_filtering(tex, lf, imf), "filtering");
    TRY(apply_object3d(fc, M3G_OBJECT(tex), &o));
    TRY(apply_transformable(fc, M3G_TRANSFORMABLE(tex), &t));
    obj3d_free(&o);
    *out = M3G_OBJECT(tex);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (tex)
        m3g_object_unref(M3G_OBJECT(tex));
    return M3G_IO;
}

static m3g_status rd_sprite3d(file_ctx *fc, rd *r, m3g_object **out)
{
    node_data d;
    m3g_object *img, *ap;
    int scaled = 0;
    int32_t c[4];
    m3g_sprite3d *s = NULL;
    if (rd_node(fc, r, &d))
        return M3G_IO;
    if (rd_ref(fc, r, "image", M3G_CLASS_IMAGE2D, 0, &img) ||
        rd_ref(fc, r, "appearance", M3G_CLASS_APPEARANCE, 1, &ap) ||
        rd_bool(fc, r, "isScaled", &scaled) || rd_i32(fc, r, "cropX", &c[0]) ||
        rd_i32(fc, r, "cropY", &c[1]) || rd_i32(fc, r, "cropWidth", &c[2]) ||
        rd_i32(fc, r, "cropHeight", &c[3]))
        goto fail;
    SET(m3g_sprite3d_create(scaled, (m3g_image2d *)img, (m3g_appearance *)ap, &s), "Sprite3D");
    SET(m3g_sprite3d_set_crop(s, c[0], c[1], c[2], c[3]), "crop");
    TRY(apply_node(fc, M3G_NODE(s), &d));
    obj3d_free(&d.o);
    *out = M3G_OBJECT(s);
    return M3G_OK;
fail:
    obj3d_free(&d.o);
    if (s)
        m3g_object_unref(M3G_OBJECT(s));
    return M3G_IO;
}

static m3g_status rd_keyframe_sequence(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint8_t interp, repeat, enc;
    uint32_t duration, first, last, comps = 0, keys, k, c;
    float *bias = NULL, *scale = NULL, *value = NULL;
    m3g_keyframe_sequence *ks = NULL;
    size_t per_key;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (rd_u8(fc, r, "interpolation", &interp) || rd_u8(fc, r, "repeatMode", &repeat) ||
        rd_u8(fc, r, "encoding", &enc) || rd_u32(fc, r, "duration", &duration) ||
        rd_u32(fc, r, "validRangeFirst", &first) || rd_u32(fc, r, "validRangeLast", &last) ||
        rd_u32(fc, r, "componentCount", &comps) || rd_u32(fc, r, "keyframeCount", &keys))
        goto fail;
    if (interp < M3G_LINEAR || interp > M3G_STEP) {
        fail(fc, "interpolation", "unknown interpolation %u", interp);
        goto fail;
    }
    if (repeat != M3G_CONSTANT && repeat != M3G_LOOP) {
        fail(fc, "repeatMode", "unknown repeat mode %u", repeat);
        goto fail;
    }
    if (enc > 2) {
        fail(fc, "encoding", "unknown keyframe encoding %u", enc);
        goto fail;
    }
    if (comps == 0 || keys == 0 || comps > 65536 || keys > 1u << 24) {
        fail(fc, "componentCount/keyframeCount", "bad counts %u components, %u keyframes", comps,
             keys);
        goto fail;
    }
    if (duration > INT32_MAX || first > INT32_MAX || last > INT32_MAX) {
        fail(fc, "duration/validRange", "value out of range");
        goto fail;
    }
    per_key = 4 + (size_t)comps * (enc == 0 ? 4 : enc == 1 ? 1 : 2);
    if (enc && need(fc, r, "vectorBias/vectorScale", (size_t)comps * 8))
        goto fail;
    if ((size_t)keys > (left(r) - (enc ? (size_t)comps * 8 : 0)) / per_key) {
        fail(fc, "keyframeCount", "%u keyframes do not fit in the %zu bytes left", keys,
             left(r));
        goto fail;
    }
    TRY(charge(fc, "keyframes", (size_t)keys * (4 + (size_t)comps * 4) + (size_t)comps * 12));
    bias = m3g_alloc_array(comps, sizeof(float));
    scale = m3g_alloc_array(comps, sizeof(float));
    value = m3g_alloc_array(comps, sizeof(float));
    if (!bias || !scale || !value) {
        fail_mem(fc, "keyframes", "reading the keyframes");
        goto fail;
    }
    if (enc) {
        TRY(rd_floats(fc, r, "vectorBias", bias, (int)comps));
        TRY(rd_floats(fc, r, "vectorScale", scale, (int)comps));
    }
    SET(m3g_keyframe_sequence_create((int)keys, (int)comps, interp, &ks), "KeyframeSequence");
    for (k = 0; k < keys; k++) {
        int32_t time;
        TRY(rd_i32(fc, r, "keyframe time", &time));
        for (c = 0; c < comps; c++) {
            if (enc == 0) {
                TRY(rd_f32(fc, r, "keyframe value", &value[c]));
            } else if (enc == 1) {
                uint8_t q;
                TRY(rd_u8(fc, r, "keyframe value", &q));
                value[c] = bias[c] + scale[c] * (float)q / 255.0f;
            } else {
                uint16_t q;
                TRY(rd_u16(fc, r, "keyframe value", &q));
                value[c] = bias[c] + scale[c] * (float)q / 65535.0f;
            }
        }
        SET(m3g_keyframe_sequence_set_keyframe(ks, (int)k, time, value, (int)comps),
            "keyframe time");
    }
    SET(m3g_keyframe_sequence_set_repeat_mode(ks, repeat), "repeatMode");
    SET(m3g_keyframe_sequence_set_duration(ks, (int)duration), "duration");
    SET(m3g_keyframe_sequence_set_valid_range(ks, (int)first, (int)last), "validRange");
    TRY(apply_object3d(fc, M3G_OBJECT(ks), &o));
    obj3d_free(&o);
    m3g_free_array(bias, comps, sizeof(float));
    m3g_free_array(scale, comps, sizeof(float));
    m3g_free_array(value, comps, sizeof(float));
    *out = M3G_OBJECT(ks);
    return M3G_OK;
fail:
    obj3d_free(&o);
    m3g_free_array(bias, comps, sizeof(float));
    m3g_free_array(scale, comps, sizeof(float));
    m3g_free_array(value, comps, sizeof(float));
    if (ks)
        m3g_object_unref(M3G_OBJECT(ks));
    return M3G_IO;
}

static m3g_status rd_vertex_array(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint8_t size, comps, enc;
    uint16_t count;
    size_t n = 0, i;
    void *vals = NULL;
    m3g_vertex_array *va = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (rd_u8(fc, r, "componentSize", &size) || rd_u8(fc, r, "componentCount", &comps) ||
        rd_u8(fc, r, "encoding", &enc) || rd_u16(fc, r, "vertexCount", &count))
        goto fail;
    if (size != 1 && size != 2) {
        fail(fc, "componentSize", "component size %u (must be 1 or 2)", size);
        goto fail;
    }
    if (enc > 1) {
        fail(fc, "encoding", "unknown vertex encoding %u", enc);
        goto fail;
    }
    if (comps < 2 || comps > 4) {
        fail(fc, "componentCount", "component count %u (must be 2..4)", comps);
        goto fail;
    }
    if (count == 0) {
        fail(fc, "vertexCount", "vertex count 0");
        goto fail;
    }
    n = (size_t)count * comps;
    TRY(need(fc, r, "vertices", n * size));
    TRY(charge(fc, "vertices", n * size));
    vals = m3g_alloc(n * size);
    if (!vals) {
        fail_mem(fc, "vertices", "reading the vertices");
        goto fail;
    }
    /* delta: a running value per component (ambiguity 2), wrapping */
    for (i = 0; i < n; i++) {
        if (size == 1) {
            uint8_t v = r->p[r->pos + i];
            if (enc && i >= comps)
                v = (uint8_t)(v + ((uint8_t *)vals)[i - comps]);
            ((uint8_t *)vals)[i] = v;
        } else {
            const uint8_t *q = r->p + r->pos + 2 * i;
            uint16_t v = (uint16_t)(q[0] | (q[1] << 8));
            if (enc && i >= comps)
                v = (uint16_t)(v + ((uint16_t *)vals)[i - comps]);
            ((uint16_t *)vals)[i] = v;
        }
    }
    r->pos += n * size;
    SET(m3g_vertex_array_create(count, comps, size, &va), "VertexArray");
    if (size == 1)
        SET(m3g_vertex_array_set_bytes(va, 0, count, (const int8_t *)vals, (int)n), "vertices");
    else
        SET(m3g_vertex_array_set_shorts(va, 0, count, (const int16_t *)vals, (int)n),
            "vertices");
    TRY(apply_object3d(fc, M3G_OBJECT(va), &o));
    obj3d_free(&o);
    m3g_free(vals, n * size);
    *out = M3G_OBJECT(va);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (vals)
        m3g_free(vals, n * size);
    if (va)
        m3g_object_unref(M3G_OBJECT(va));
    return M3G_IO;
}

static m3g_status rd_vertex_buffer(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint32_t color, n, i;
    m3g_object *pos, *normals, *colors;
    float pbias[3], pscale;
    m3g_vertex_buffer *vb = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (rd_rgba(fc, r, "defaultColor", &color) ||
        rd_ref(fc, r, "positions", M3G_CLASS_VERTEX_ARRAY, 1, &pos) ||
        rd_floats(fc, r, "positionBias", pbias, 3) || rd_f32(fc, r, "positionScale", &pscale) ||
        rd_ref(fc, r, "normals", M3G_CLASS_VERTEX_ARRAY, 1, &normals) ||
        rd_ref(fc, r, "colors", M3G_CLASS_VERTEX_ARRAY, 1, &colors) ||
        rd_u32(fc, r, "texcoordArrayCount", &n) ||
        need_count(fc, r, "texcoordArrayCount", n, 20))
        goto fail;
    if (n > M3G_NUM_TEXTURE_UNITS) {
        fail(fc, "texcoordArrayCount", "%u texture coordinate arrays, at most %d", n,
             M3G_NUM_TEXTURE_UNITS);
        goto fail;
    }
    SET(m3g_vertex_buffer_create(&vb), "VertexBuffer");
    m3g_vertex_buffer_set_default_color(vb, color);
    if (pos)
        SET(m3g_vertex_buffer_set_positions(vb, (m3g_vertex_array *)pos, pscale, pbias, 3),
            "positions");
    if (normals)
        SET(m3g_vertex_buffer_set_normals(vb, (m3g_vertex_array *)normals), "normals");
    if (colors)
        SET(m3g_vertex_buffer_set_colors(vb, (m3g_vertex_array *)colors), "colors");
    for (i = 0; i < n; i++) {
        m3g_object *tc;
        float bias[3], scale;
        TRY(rd_ref(fc, r, "texCoords", M3G_CLASS_VERTEX_ARRAY, 1, &tc));
        TRY(rd_floats(fc, r, "texCoordBias", bias, 3));
        TRY(rd_f32(fc, r, "texCoordScale", &scale));
        if (tc)
            SET(m3g_vertex_buffer_set_tex_coords(vb, (int)i, (m3g_vertex_array *)tc, scale, bias,
                                                 3),
                "texCoords");
    }
    TRY(apply_object3d(fc, M3G_OBJECT(vb), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(vb);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (vb)
        m3g_object_unref(M3G_OBJECT(vb));
    return M3G_IO;
}

/* ---- nested files ---------------------------------------------------------- */

static m3g_status load_data(shared_state *sh, const uint8_t *data, size_t size, const char *uri,
                            int depth, m3g_object ***roots, int *root_count);

/*
 * External reference URIs (loader.h): `ref` is joined to the folder part of
 * `base` (the normalised URI of the referencing file; NULL for the top file,
 * whose folder is the root "") and normalised: "." segments are dropped and
 * "x/.." pairs folded. out has room for strlen(base) + ref_len + 1 bytes
 * (the result is never longer). Returns 0 on success, 1 when ref is not a
 * relative path (empty, absolute, a scheme or drive letter, a backslash or
 * an empty segment), 2 when a ".." climbs above the top file's folder, 3
 * when the result names a folder (ends in "." or "..", or is empty).
 */
int m3g_io_normalise_uri(const char *base, const char *ref, size_t ref_len, char *out)
{
    size_t o = 0, i = 0;
    const char *slash;
    if (ref_len == 0 || ref[0] == '/' || memchr(ref, ':', ref_len) || memchr(ref, '\\', ref_len))
        return 1;
    if (ref[ref_len - 1] == '/')
        return 1;
    for (i = 0; i + 1 < ref_len; i++)
        if (ref[i] == '/' && ref[i + 1] == '/')
            return 1;
    if (base && (slash = strrchr(base, '/')) != NULL) {
        o = (size_t)(slash - base) + 1; /* "sub/" */
        memcpy(out, base, o);
    }
    i = 0;
    while (i < ref_len) {
        const char *seg = ref + i;
        const char *e = memchr(seg, '/', ref_len - i);
        size_t n = e ? (size_t)(e - seg) : ref_len - i;
        int last = e == NULL;
        i += n + (last ? 0 : 1);
        if (n == 1 && seg[0] == '.') {
            if (last)
                return 3;
            continue;
        }
        if (n == 2 && seg[0] == '.' && seg[1] == '.') {
            if (o == 0)
                return 2;
            o--; /* out ends in '/': drop the last segment */
            while (o > 0 && out[o - 1] != '/')
                o--;
            if (last)
                return 3;
            continue;
        }
        memcpy(out + o, seg, n);
        o += n;
        if (!last)
            out[o++] = '/';
    }
    if (o == 0 || out[o - 1] == '/')
        return 3;
    out[o] = 0;
    return 0;
}

static m3g_status rd_external(file_ctx *fc, rd *r, m3g_object **out)
{
    shared_state *sh = fc->sh;
    const char *uri = NULL;
    size_t len = 0, cap, klen;
    int i, bad;
    m3g_loader_blob blob;
    m3g_status st;
    m3g_object **roots = NULL;
    int nroots = 0;
    char *key;
    if (rd_string(fc, r, "URI", &uri, &len))
        return M3G_IO;
    cap = (fc->uri ? strlen(fc->uri) : 0) + len + 1;
    key = m3g_alloc(cap);
    if (!key)
        return fail_status(fc, M3G_NO_MEMORY, "URI",
                           "out of memory while resolving external reference \"%s\"", uri);
    bad = m3g_io_normalise_uri(fc->uri, uri, len, key);
    if (bad) {
        m3g_free(key, cap);
        if (bad == 2)
            return fail(fc, "URI",
                        "external reference \"%s\" climbs above the top file's folder", uri);
        if (bad == 3)
            return fail(fc, "URI", "external reference \"%s\" names a folder, not a file", uri);
        return fail(fc, "URI",
                    "external reference \"%s\" is not a relative path (absolute, a scheme or "
                    "drive letter, a backslash or an empty segment)",
                    uri);
    }
    klen = strlen(key);
    for (i = 0; i < sh->cache_count; i++)
        if (sh->cache[i].uri_size == klen && memcmp(sh->cache[i].uri, key, klen) == 0) {
            m3g_free(key, cap);
            *out = m3g_object_ref(sh->cache[i].obj);
            return M3G_OK;
        }
    for (i = 0; i < sh->stack_count; i++)
        if (strcmp(sh->stack[i], key) == 0) {
            m3g_free(key, cap);
            return fail(fc, "URI", "reference loop through \"%s\"", sh->stack[i]);
        }
    if (fc->depth + 1 > sh->max_depth ||
        sh->stack_count >= (int)(sizeof sh->stack / sizeof sh->stack[0])) {
        m3g_free(key, cap);
        return fail(fc, "URI", "external references nested deeper than %d", sh->max_depth);
    }
    if (!sh->opts || !sh->opts->resolve) {
        m3g_free(key, cap);
        return fail(fc, "URI", "external reference \"%s\" and no resolver", uri);
    }
    memset(&blob, 0, sizeof blob);
    st = sh->opts->resolve(sh->opts->resolve_ctx, key, &blob);
    if (st == M3G_NO_MEMORY) {
        fail_status(fc, M3G_NO_MEMORY, "URI",
                    "out of memory while resolving external reference \"%s\"", key);
        m3g_free(key, cap);
        return M3G_NO_MEMORY;
    }
    if (st != M3G_OK || (!blob.data && blob.size)) {
        if (st == M3G_OK && blob.release)
            blob.release(blob.release_ctx, blob.data, blob.size);
        fail(fc, "URI", "external reference \"%s\" could not be resolved (%s)", key,
             st != M3G_OK && sh->resolve_why && sh->resolve_why[0]
                 ? sh->resolve_why
                 : m3g_status_string(st == M3G_OK ? M3G_NULL_POINTER : st));
        m3g_free(key, cap);
        return M3G_IO;
    }
    sh->stack[sh->stack_count++] = key;
    st = load_data(sh, blob.data, blob.size, key, fc->depth + 1, &roots, &nroots);
    sh->stack_count--;
    if (blob.release)
        blob.release(blob.release_ctx, blob.data, blob.size);
    if (st == M3G_OK && nroots == 0) {
        fail(fc, "URI", "\"%s\" holds no object", key);
        st = M3G_IO;
    }
    if (st == M3G_OK) {
        cache_entry *nc = m3g_array_grow(sh->cache, &sh->cache_cap, sh->cache_count, sizeof *nc);
        if (!nc)
            st = fail_mem(fc, "URI", "caching an external reference");
        else
            sh->cache = nc;
    }
    if (st != M3G_OK) {
        m3g_loader_free_roots(roots, nroots);
        if (!sh->err_set)
            fail(fc, "URI", "external reference \"%s\" failed", key);
        m3g_free(key, cap);
        return M3G_IO;
    }
    sh->cache[sh->cache_count].uri = key;
    sh->cache[sh->cache_count].uri_size = klen;
    sh->cache[sh->cache_count].uri_cap = cap;
    sh->cache[sh->cache_count].obj = m3g_object_ref(roots[0]);
    sh->cache_count++;
    *out = m3g_object_ref(roots[0]);
    m3g_loader_free_roots(roots, nroots);
    return M3G_OK;
}

/* ---- sections and objects ---------------------------------------------------- */

static m3g_status rd_header(file_ctx *fc, rd *r, size_t file_size)
{
    uint8_t major, minor;
    int has_ext;
    uint32_t total, approx;
    const char *author;
    size_t len;
    if (rd_u8(fc, r, "VersionNumber", &major) || rd_u8(fc, r, "VersionNumber", &minor))
        return M3G_IO;
    if (major != M3G_IO_VERSION_MAJOR || minor != M3G_IO_VERSION_MINOR)
        return fail(fc, "VersionNumber",
                    "file format version %u.%u is not supported (only 1.0)", major, minor);
    if (rd_bool(fc, r, "hasExternalReferences", &has_ext) ||
        rd_u32(fc, r, "TotalFileSize", &total) ||
        rd_u32(fc, r, "ApproximateContentSize", &approx) ||
        rd_string(fc, r, "AuthoringField", &author, &len))
        return M3G_IO;
    if ((size_t)total != file_size && !M3G_IO_FUZZING)
        return fail(fc, "TotalFileSize", "header says %u bytes, the file has %zu", total,
                    file_size);
    return M3G_OK;
}

static const char *type_name(uint8_t type)
{
    if (type == 0)
        return "Header";
    if (type == 255)
        return "ExternalReference";
    if (type >= 1 && type <= 22)
        return m3g_io_class_name((m3g_class_id)type);
    return "reserved type";
}

static m3g_status add_entry(file_ctx *fc, m3g_object *obj)
{
    entry *ne = m3g_array_grow(fc->objs, &fc->cap, fc->count, sizeof *ne);
    if (!ne) {
        if (obj)
            m3g_object_unref(obj);
        return fail_mem(fc, NULL, "adding the object to the object table");
    }
    fc->objs = ne;
    fc->objs[fc->count].obj = obj;
    fc->objs[fc->count].referenced = 0;
    fc->objs[fc->count].external = 0;
    fc->count++;
    return M3G_OK;
}

static m3g_status rd_objects(file_ctx *fc, const uint8_t *p, size_t n, size_t file_size)
{
    size_t pos = 0;
    int in_section = 0;
    while (pos < n) {
        uint8_t type;
        uint32_t len;
        rd r;
        m3g_object *obj = NULL;
        m3g_status st;
        fc->object_index = fc->count + 1;
        fc->type_name = NULL;
        if (n - pos < 5)
            return fail(fc, "object header", "%zu bytes left, an object needs 5", n - pos);
        type = p[pos];
        len = le32(p + pos + 1);
        fc->type_name = type_name(type);
        if (len > n - pos - 5)
            return fail(fc, "Length", "length %u runs past the section (%zu bytes left)", len,
                        n - pos - 5);
        r.p = p + pos + 5;
        r.n = len;
        r.pos = 0;
        if (fc->section == 0 && (type != 0 || in_section > 0))
            return fail(fc, NULL, "section 0 must hold only the header");
        if (fc->section > 0 && type == 0)
            return fail(fc, NULL, "a header outside section 0");
        switch (type) {
        case 0: st = rd_header(fc, &r, file_size); break;
        case 1: st = rd_animation_controller(fc, &r, &obj); break;
        case 2: st = rd_animation_track(fc, &r, &obj); break;
        case 3: st = rd_appearance(fc, &r, &obj); break;
        case 4: st = rd_background(fc, &r, &obj); break;
        case 5: st = rd_camera(fc, &r, &obj); break;
        case 6: st = rd_compositing_mode(fc, &r, &obj); break;
        case 7: st = rd_fog(fc, &r, &obj); break;
        case 8: st = rd_polygon_mode(fc, &r, &obj); break;
        case 9: st = rd_group_or_world(fc, &r, &obj, 0); break;
        case 10: st = rd_image2d(fc, &r, &obj); break;
        case 11: st = rd_triangle_strip_array(fc, &r, &obj); break;
        case 12: st = rd_light(fc, &r, &obj); break;
        case 13: st = rd_material(fc, &r, &obj); break;
        case 14: st = rd_mesh(fc, &r, &obj, M3G_CLASS_MESH); break;
        case 15: st = rd_mesh(fc, &r, &obj, M3G_CLASS_MORPHING_MESH); break;
        case 16: st = rd_mesh(fc, &r, &obj, M3G_CLASS_SKINNED_MESH); break;
        case 17: st = rd_texture2d(fc, &r, &obj); break;
        case 18: st = rd_sprite3d(fc, &r, &obj); break;
        case 19: st = rd_keyframe_sequence(fc, &r, &obj); break;
        case 20: st = rd_vertex_array(fc, &r, &obj); break;
        case 21: st = rd_vertex_buffer(fc, &r, &obj); break;
        case 22: st = rd_group_or_world(fc, &r, &obj, 1); break;
        case 255: st = rd_external(fc, &r, &obj); break;
        default: return fail(fc, "ObjectType", "unknown object type %u", type);
        }
        if (st != M3G_OK)
            return fail(fc, NULL, "bad object"); /* message already set */
        if (r.pos != r.n) {
            if (obj)
                m3g_object_unref(obj);
            return fail(fc, "Length", "object is %u bytes, its fields take %zu", len, r.pos);
        }
        if (type == 0)
            fc->header_seen = 1;
        if (add_entry(fc, obj))
            return M3G_IO;
        fc->objs[fc->count - 1].external = type == 255;
        in_section++;
        pos += 5 + (size_t)len;
    }
    return M3G_OK;
}

void *m3g_io_zalloc(void *opaque, unsigned items, unsigned size)
{
    size_t n = (size_t)items * size;
    size_t *b;
    (void)opaque;
    if (size && n / size != items)
        return NULL;
    b = m3g_alloc(n + sizeof(size_t) * 2);
    if (!b)
        return NULL;
    b[0] = n;
    return b + 2;
}

void m3g_io_zfree(void *opaque, void *p)
{
    (void)opaque;
    if (p) {
        size_t *b = (size_t *)p - 2;
        m3g_free(b, b[0] + sizeof(size_t) * 2);
    }
}

static m3g_status inflate_section(file_ctx *fc, const uint8_t *src, size_t n, uint8_t *dst,
                                  size_t out_n)
{
    z_stream zs;
    int zr;
    memset(&zs, 0, sizeof zs);
    zs.zalloc = m3g_io_zalloc;
    zs.zfree = m3g_io_zfree;
    zr = inflateInit(&zs);
    if (zr == Z_MEM_ERROR)
        return fail_mem(fc, "Objects", "starting zlib");
    if (zr != Z_OK)
        return fail(fc, "Objects", "zlib could not start (%d)", zr);
    zs.next_in = (Bytef *)src;
    zs.avail_in = (uInt)n;
    zs.next_out = dst;
    zs.avail_out = (uInt)out_n;
    zr = inflate(&zs, Z_FINISH);
    if (zr == Z_MEM_ERROR) {
        inflateEnd(&zs);
        return fail_mem(fc, "Objects", "decompressing the section");
    }
    if (zr == Z_BUF_ERROR && zs.avail_out == 0) {
        /* The output is full: one more byte tells "more data" from a stream
         * cut right at the declared length. */
        uint8_t extra;
        zs.next_out = &extra;
        zs.avail_out = 1;
        zr = inflate(&zs, Z_FINISH);
        if (zr == Z_MEM_ERROR) {
            inflateEnd(&zs);
            return fail_mem(fc, "Objects", "decompressing the section");
        }
        if (zs.avail_out == 0) {
            inflateEnd(&zs);
            return fail(fc, "UncompressedLength",
                        "the data decompresses to more than the declared %zu bytes", out_n);
        }
        if (zr == Z_STREAM_END) /* only the stream's end (no data) was left */
            zs.avail_out = 0;
    }
    if (zr != Z_STREAM_END) {
        inflateEnd(&zs);
        return fail(fc, "Objects", "zlib data is corrupt or truncated (%s)",
                    zs.msg ? zs.msg : "inflate error");
    }
    inflateEnd(&zs);
    if (zs.avail_out != 0)
        return fail(fc, "UncompressedLength", "decompressed to %zu bytes, %zu declared",
                    out_n - zs.avail_out, out_n);
    if (zs.avail_in != 0)
        return fail(fc, "Objects", "%u bytes after the end of the zlib stream",
                    (unsigned)zs.avail_in);
    return M3G_OK;
}

static void free_file(file_ctx *fc)
{
    int i;
    for (i = 0; i < fc->count; i++)
        if (fc->objs[i].obj)
            m3g_object_unref(fc->objs[i].obj);
    m3g_free_array(fc->objs, (size_t)fc->cap, sizeof *fc->objs);
    fc->objs = NULL;
    fc->count = fc->cap = 0;
}

static m3g_status load_m3g(file_ctx *fc, const uint8_t *data, size_t size)
{
    size_t pos = 12;
    fc->section = -1;
    if (size < 12 || memcmp(data, m3g_io_file_identifier, 12) != 0)
        return fail(fc, NULL, "not a .m3g file (bad file identifier)");
    if (size == 12)
        return fail(fc, NULL, "no sections after the file identifier");
    fc->section = 0;
    while (pos < size) {
        uint8_t scheme;
        uint32_t total, ulen, sum;
        const uint8_t *stored;
        size_t stored_n;
        uint8_t *buf = NULL;
        m3g_status st;
        fc->object_index = 0;
        fc->type_name = NULL;
        if (size - pos < 13)
            return fail(fc, NULL, "section header ends early (%zu bytes left)", size - pos);
        scheme = data[pos];
        total = le32(data + pos + 1);
        ulen = le32(data + pos + 5);
        if (scheme > 1)
            return fail(fc, "CompressionScheme", "unknown compression scheme %u", scheme);
        if (total < 13 || total > size - pos)
            return fail(fc, "TotalSectionLength", "length %u does not fit (%zu bytes left)",
                        total, size - pos);
        stored = data + pos + 9;
        stored_n = total - 13;
        sum = le32(data + pos + total - 4);
        if (adler32(adler32(0L, Z_NULL, 0), data + pos, total - 4) != sum && !M3G_IO_FUZZING)
            return fail(fc, "Checksum", "Adler-32 checksum mismatch");
        if (scheme == 0 && ulen != stored_n)
            return fail(fc, "UncompressedLength", "%u declared, %zu stored", ulen, stored_n);
        if (fc->section == 0 && scheme != 0)
            return fail(fc, "CompressionScheme", "section 0 must not be compressed");
        if (scheme == 1 && ulen == 0) {
            /* An empty section (exporters write them): its stream must
             * still be a whole zlib stream that inflates to nothing. */
            uint8_t none;
            st = inflate_section(fc, stored, stored_n, &none, 0);
        } else if (scheme == 1) {
            if (charge(fc, "UncompressedLength", ulen))
                return M3G_IO;
            buf = m3g_alloc(ulen);
            if (!buf)
                return fail_mem(fc, "UncompressedLength", "allocating the section buffer");
            st = inflate_section(fc, stored, stored_n, buf, ulen);
            if (st == M3G_OK)
                st = rd_objects(fc, buf, ulen, size);
            m3g_free(buf, ulen);
            fc->sh->used -= ulen; /* the buffer is gone again */
        } else {
            st = rd_objects(fc, stored, stored_n, size);
        }
        if (st != M3G_OK)
            return M3G_IO;
        if (fc->section == 0 && !fc->header_seen) {
            fc->object_index = 0;
            return fail(fc, NULL, "section 0 does not hold the header");
        }
        pos += total;
        fc->section++;
    }
    return M3G_OK;
}

static m3g_status load_data(shared_state *sh, const uint8_t *data, size_t size, const char *uri,
                            int depth, m3g_object ***roots, int *root_count)
{
    file_ctx fc;
    m3g_status st;
    int i, n = 0;
    m3g_object **out;
    memset(&fc, 0, sizeof fc);
    fc.sh = sh;
    fc.uri = uri;
    fc.depth = depth;
    fc.section = -1;
    *roots = NULL;
    *root_count = 0;
    if (!data)
        size = 0;
    if (m3g_io_is_png(data, size)) {
        m3g_image2d *img = NULL;
        char msg[200];
        msg[0] = 0;
        st = m3g_io_decode_png(data, size, &sh->used, sh->limit, &img, msg, sizeof msg);
        if (st != M3G_OK) {
            if (!msg[0])
                snprintf(msg, sizeof msg, "%s",
                         st == M3G_NO_MEMORY ? "out of memory while decoding"
                                             : m3g_status_string(st));
            return fail_status(&fc, st == M3G_NO_MEMORY ? M3G_NO_MEMORY : M3G_IO, NULL,
                               "PNG image: %s", msg);
        }
        out = m3g_alloc(sizeof *out);
        if (!out) {
            m3g_object_unref(M3G_OBJECT(img));
            return fail_mem(&fc, NULL, "returning the PNG image");
        }
        out[0] = M3G_OBJECT(img);
        *roots = out;
        *root_count = 1;
        return M3G_OK;
    }
    st = load_m3g(&fc, data, size);
    if (st != M3G_OK) {
        free_file(&fc);
        return M3G_IO;
    }
    /* an object that came in through several ExternalReferences is one
     * object: a root only when none of its entries is referenced, once */
    for (i = 0; i < fc.count; i++) {
        int j;
        if (!fc.objs[i].external || !fc.objs[i].obj)
            continue;
        for (j = i + 1; j < fc.count; j++)
            if (fc.objs[j].external && fc.objs[j].obj == fc.objs[i].obj) {
                if (fc.objs[j].referenced)
                    fc.objs[i].referenced = 1;
                fc.objs[j].referenced = 1; /* emitted (or not) through entry i */
            }
    }
    for (i = 0; i < fc.count; i++)
        if (fc.objs[i].obj && !fc.objs[i].referenced)
            n++;
    out = m3g_alloc_array(n ? (size_t)n : 1, sizeof *out);
    if (!out) {
        free_file(&fc);
        fc.section = -1; /* the whole file, not its last object */
        fc.object_index = 0;
        return fail_mem(&fc, NULL, "returning the root objects");
    }
    n = 0;
    for (i = 0; i < fc.count; i++)
        if (fc.objs[i].obj && !fc.objs[i].referenced)
            out[n++] = m3g_object_ref(fc.objs[i].obj);
    free_file(&fc);
    *roots = out;
    *root_count = n;
    return M3G_OK;
}

/* ---- public entry points ------------------------------------------------------ */

void m3g_loader_options_init(m3g_loader_options *opts)
{
    if (!opts)
        return;
    memset(opts, 0, sizeof *opts);
    opts->allocation_limit = M3G_LOADER_DEFAULT_ALLOCATION_LIMIT;
    opts->max_depth = M3G_LOADER_DEFAULT_MAX_DEPTH;
}

void m3g_loader_free_roots(m3g_object **roots, int root_count)
{
    int i;
    if (!roots)
        return;
    for (i = 0; i < root_count; i++)
        if (roots[i])
            m3g_object_unref(roots[i]);
    m3g_free_array(roots, root_count ? (size_t)root_count : 1, sizeof *roots);
}

static void free_shared(shared_state *sh)
{
    int i;
    uint32_t k;
    for (i = 0; i < sh->cache_count; i++) {
        m3g_free(sh->cache[i].uri, sh->cache[i].uri_cap);
        m3g_object_unref(sh->cache[i].obj);
    }
    m3g_free_array(sh->cache, (size_t)sh->cache_cap, sizeof *sh->cache);
    for (i = 0; i < sh->param_count; i++) {
        param_set *p = &sh->params[i];
        for (k = 0; k < p->count; k++)
            m3g_free(p->data[k], p->lengths[k] ? p->lengths[k] : 1);
        m3g_free_array(p->data, p->count, sizeof *p->data);
        m3g_free_array(p->ids, p->count, sizeof *p->ids);
        m3g_free_array(p->lengths, p->count, sizeof *p->lengths);
        m3g_object_unref(p->obj);
    }
    m3g_free_array(sh->params, (size_t)sh->param_cap, sizeof *sh->params);
}

m3g_status m3g_loader_load(const uint8_t *data, size_t size, const m3g_loader_options *opts,
                           m3g_object ***roots, int *root_count, char *error,
                           size_t error_size)
{
    return m3g_io_load_named(data, size, opts, NULL, NULL, roots, root_count, error, error_size);
}

m3g_status m3g_io_load_named(const uint8_t *data, size_t size, const m3g_loader_options *opts,
                             const char *top_name, const char *resolve_why,
                             m3g_object ***roots, int *root_count, char *error,
                             size_t error_size)
{
    shared_state sh;
    m3g_status st;
    m3g_object **out = NULL;
    int n = 0, i;
    if (error && error_size)
        error[0] = 0;
    if (!roots || !root_count)
        return M3G_NULL_POINTER;
    *roots = NULL;
    *root_count = 0;
    if (!data && size)
        return M3G_NULL_POINTER;
    memset(&sh, 0, sizeof sh);
    sh.opts = opts;
    sh.limit = opts && opts->allocation_limit ? opts->allocation_limit
                                              : M3G_LOADER_DEFAULT_ALLOCATION_LIMIT;
    sh.max_depth = opts && opts->max_depth > 0 ? opts->max_depth : M3G_LOADER_DEFAULT_MAX_DEPTH;
    sh.err = error;
    sh.err_size = error_size;
    sh.resolve_why = resolve_why;
    if (top_name && top_name[0] && !strchr(top_name, '/'))
        sh.stack[sh.stack_count++] = top_name; /* a reference back to it is a loop */
    st = load_data(&sh, data, size, NULL, 0, &out, &n);
    if (st != M3G_OK)
        st = sh.status != M3G_OK ? sh.status : M3G_IO; /* the first failure's */
    if (st == M3G_OK && opts && opts->user_parameters) {
        for (i = 0; i < sh.param_count && st == M3G_OK; i++) {
            param_set *p = &sh.params[i];
            st = opts->user_parameters(opts->user_parameters_ctx, p->obj, (int)p->count, p->ids,
                                       (const uint8_t *const *)p->data, p->lengths);
            if (st == M3G_NO_MEMORY && error && error_size)
                snprintf(error, error_size,
                         "out of memory while passing on the user parameters of the object "
                         "with user ID %d",
                         m3g_object_get_user_id(p->obj));
            else if (st != M3G_OK && error && error_size)
                snprintf(error, error_size, "user parameters of object with user ID %d: %s",
                         m3g_object_get_user_id(p->obj), m3g_status_string(st));
        }
    }
    free_shared(&sh);
    if (st != M3G_OK) {
        m3g_loader_free_roots(out, n);
        return st == M3G_NO_MEMORY ? M3G_NO_MEMORY : M3G_IO;
    }
    *roots = out;
    *root_count = n;
    return M3G_OK;
}
