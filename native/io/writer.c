/*
 * writer.c - the .m3g file writer (semantics section 8), the inverse of
 * loader.c: every field the loader reads is written here in the same order.
 *
 * Shape: (1) walk the graph from the roots depth first with an explicit
 * stack (deep hierarchies must not overflow the C stack), giving each object
 * its place after everything it references; (2) number the objects (header
 * 1, external references next, then the scene objects in walk order);
 * (3) serialise each object into one section buffer; (4) compress, then
 * assemble identifier, header section and the other sections with their
 * Adler-32. Bytes are written one at a time, little-endian, so the output is
 * the same on every host and never needs an aligned store.
 */
#include "io_internal.h"
#include "appearance_internal.h"
#include "geometry_internal.h"

#include <stdarg.h>
#include <stdio.h>
#include <zlib.h>

/* ---- growable byte buffer ------------------------------------------------- */

typedef struct wbuf {
    uint8_t *p;
    size_t n, cap;
} wbuf;

static void wbuf_free(wbuf *b)
{
    if (b->p)
        m3g_free(b->p, b->cap);
    b->p = NULL;
    b->n = b->cap = 0;
}

/* Room for `more` bytes; M3G_NO_MEMORY when the allocator fails, and
 * M3G_INVALID_VALUE past what a UInt32 length can describe. */
static m3g_status wbuf_reserve(wbuf *b, size_t more)
{
    size_t cap;
    uint8_t *np;
    if (more <= b->cap - b->n)
        return M3G_OK;
    if (more > (size_t)UINT32_MAX || b->n > (size_t)UINT32_MAX - more)
        return M3G_INVALID_VALUE;
    cap = b->cap ? b->cap : 256;
    while (cap - b->n < more)
        cap = cap > (size_t)UINT32_MAX / 2 ? (size_t)UINT32_MAX : cap * 2;
    np = m3g_alloc(cap);
    if (!np)
        return M3G_NO_MEMORY;
    if (b->n)
        memcpy(np, b->p, b->n);
    if (b->p)
        m3g_free(b->p, b->cap);
    b->p = np;
    b->cap = cap;
    return M3G_OK;
}

static void store_le32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
    p[2] = (uint8_t)(v >> 16);
    p[3] = (uint8_t)(v >> 24);
}

/* ---- object table: pointer -> walk state and file index ------------------- */

enum { ST_NEW = 0, ST_OPEN = 1, ST_DONE = 2 };

typedef struct slot {
    m3g_object *obj; /* NULL: empty */
    int state;
    uint32_t index;  /* file ObjectIndex, set after the walk */
    int external;    /* written as an ExternalReference */
} slot;

typedef struct frame {
    m3g_object *obj;
    size_t dep_start, dep_count, next;
} frame;

typedef struct writer {
    const m3g_writer_options *opts;
    slot *table;
    size_t table_cap, table_count;
    m3g_object **order; /* scene objects in file order */
    size_t order_count, order_cap;
    m3g_object **externals;
    size_t external_count, external_cap;
    wbuf ext;  /* ExternalReference objects */
    wbuf objs; /* scene objects */
    /* walk stacks */
    frame *frames;
    size_t frame_count, frame_cap;
    m3g_object **deps;
    size_t dep_count, dep_cap;
    /* current object, for messages and for patching its Length */
    m3g_object *cur;
    const char *field;
    m3g_status st; /* first failure; later writes are skipped */
    char *err;
    size_t err_size;
} writer;

static size_t hash_ptr(const void *p, size_t cap)
{
    uintptr_t u = (uintptr_t)p;
    u ^= u >> 16;
    u *= (uintptr_t)0x45D9F3Bu;
    u ^= u >> 16;
    return (size_t)u & (cap - 1);
}

/* The slot of obj, or NULL when absent (create 0) / out of memory (create 1). */
static slot *table_get(writer *w, m3g_object *obj, int create)
{
    size_t i;
    if (create && (w->table_count + 1) * 2 > w->table_cap) {
        size_t cap = w->table_cap ? w->table_cap * 2 : 64, k;
        slot *nt;
        if (cap > (size_t)-1 / sizeof *nt / 2)
            return NULL;
        nt = m3g_alloc_array(cap, sizeof *nt);
        if (!nt)
            return NULL;
        for (k = 0; k < w->table_cap; k++)
            if (w->table[k].obj) {
                size_t j = hash_ptr(w->table[k].obj, cap);
                while (nt[j].obj)
                    j = (j + 1) & (cap - 1);
                nt[j] = w->table[k];
            }
        m3g_free_array(w->table, w->table_cap, sizeof *nt);
        w->table = nt;
        w->table_cap = cap;
    }
    if (!w->table_cap)
        return NULL;
    i = hash_ptr(obj, w->table_cap);
    while (w->table[i].obj) {
        if (w->table[i].obj == obj)
            return &w->table[i];
        i = (i + 1) & (w->table_cap - 1);
    }
    if (!create)
        return NULL;
    w->table[i].obj = obj;
    w->table_count++;
    return &w->table[i];
}

/* Appends to a pointer array grown by doubling. */
static m3g_status push_ptr(m3g_object ***arr, size_t *count, size_t *cap, m3g_object *obj)
{
    if (*count == *cap) {
        size_t ncap = *cap ? *cap * 2 : 32;
        m3g_object **na = m3g_alloc_array(ncap, sizeof *na);
        if (!na)
            return M3G_NO_MEMORY;
        if (*count)
            memcpy(na, *arr, *count * sizeof *na);
        m3g_free_array(*arr, *cap, sizeof *na);
        *arr = na;
        *cap = ncap;
    }
    (*arr)[(*count)++] = obj;
    return M3G_OK;
}

/* ---- errors ---------------------------------------------------------------- */

static void describe(char *out, size_t n, m3g_object *obj)
{
    if (!obj)
        snprintf(out, n, "file");
    else
        snprintf(out, n, "%s (user ID %d)", m3g_io_class_name(m3g_object_get_class(obj)),
                 (int)m3g_object_get_user_id(obj));
}

/* Records the first failure with a message about the current object. */
static m3g_status failf(writer *w, m3g_status st, const char *fmt, ...)
{
    if (w->st == M3G_OK) {
        w->st = st;
        if (w->err && w->err_size) {
            char what[96], msg[256];
            va_list ap;
            va_start(ap, fmt);
            vsnprintf(msg, sizeof msg, fmt, ap);
            va_end(ap);
            describe(what, sizeof what, w->cur);
            if (w->field)
                snprintf(w->err, w->err_size, "%s, field %s: %s", what, w->field, msg);
            else
                snprintf(w->err, w->err_size, "%s: %s", what, msg);
        }
    }
    return w->st;
}

static m3g_status fail_status(writer *w, m3g_status st)
{
    if (st == M3G_NO_MEMORY)
        return failf(w, st, "out of memory");
    if (st == M3G_INVALID_VALUE)
        return failf(w, st, "the file would pass 4 GiB (UInt32 lengths)");
    return failf(w, st, "%s", m3g_status_string(st));
}

/* ---- basic types (8.1) ----------------------------------------------------- */

static void put_bytes(writer *w, wbuf *b, const void *src, size_t n)
{
    m3g_status st;
    if (w->st)
        return;
    st = wbuf_reserve(b, n);
    if (st) {
        fail_status(w, st);
        return;
    }
    if (n)
        memcpy(b->p + b->n, src, n);
    b->n += n;
}

static void put_u8(writer *w, unsigned v)
{
    uint8_t b = (uint8_t)v;
    put_bytes(w, &w->objs, &b, 1);
}

static void put_u16(writer *w, unsigned v)
{
    uint8_t b[2];
    b[0] = (uint8_t)v;
    b[1] = (uint8_t)(v >> 8);
    put_bytes(w, &w->objs, b, 2);
}

static void put_u32(writer *w, uint32_t v)
{
    uint8_t b[4];
    store_le32(b, v);
    put_bytes(w, &w->objs, b, 4);
}

static void put_i32(writer *w, int32_t v)
{
    put_u32(w, (uint32_t)v); /* two's complement, as the loader reads it */
}

static void put_bool(writer *w, int v)
{
    put_u8(w, v ? 1 : 0);
}

/* NaN and infinities cannot be stored; -0 and denormals, which the loader
 * refuses, become +0 (the nearest value the format has). */
static void put_f32(writer *w, const char *field, float f)
{
    uint32_t u;
    memcpy(&u, &f, 4);
    if (!m3g_io_float_bits_ok(u)) {
        if (((u >> 23) & 0xFF) == 0xFF) {
            const char *saved = w->field;
            w->field = field;
            failf(w, M3G_INVALID_VALUE, "%s cannot be stored (the format has only finite floats)",
                  f != f ? "NaN" : "an infinite value");
            w->field = saved;
            return;
        }
        u = 0;
    }
    put_u32(w, u);
}

static void put_floats(writer *w, const char *field, const float *f, int n)
{
    int i;
    for (i = 0; i < n; i++)
        put_f32(w, field, f[i]);
}

/* 0x??RRGGBB -> R G B */
static void put_rgb(writer *w, uint32_t c)
{
    put_u8(w, (c >> 16) & 0xFF);
    put_u8(w, (c >> 8) & 0xFF);
    put_u8(w, c & 0xFF);
}

/* 0xAARRGGBB -> R G B A */
static void put_rgba(writer *w, uint32_t c)
{
    put_rgb(w, c);
    put_u8(w, c >> 24);
}

static void put_ref(writer *w, m3g_object *obj)
{
    slot *s;
    if (!obj) {
        put_u32(w, 0);
        return;
    }
    s = table_get(w, obj, 0);
    /* the walk put every reference before this object */
    put_u32(w, s ? s->index : 0);
}

/* float in 0..1 -> byte, rounded (Node alpha, alpha threshold) */
static unsigned unit_byte(float f)
{
    return (unsigned)m3g_round_to_int((double)m3g_clampf(f, 0.0f, 1.0f) * 255.0);
}

/* ---- the references each object's data names, in data order --------------- */

static m3g_status dep(writer *w, m3g_object *obj)
{
    if (!obj)
        return M3G_OK;
    return push_ptr(&w->deps, &w->dep_count, &w->dep_cap, obj);
}

/* Appends what obj's fields refer to: the same set m3g_object_get_references
 * gives, plus the nodes a Node is aligned to (weak references that are
 * still ObjectIndex fields), in the order of the fields, so that the walk
 * order follows the file layout. */
static m3g_status push_deps(writer *w, m3g_object *obj)
{
    int i, n, k;
    m3g_status st = M3G_OK;
    m3g_object *small[32];
    m3g_object **refs = small;
    if (m3g_object_is_instance(obj, M3G_CLASS_NODE)) {
        m3g_node *node = (m3g_node *)obj;
        for (i = 0; i < obj->track_count && !st; i++)
            st = dep(w, M3G_OBJECT(obj->tracks[i]));
        for (i = 0; i < 2 && !st; i++)
            if (node->align[i].target != M3G_NONE)
                st = dep(w, M3G_OBJECT(node->align[i].ref));
        if (st)
            return st;
    }
    /* the rest through the class table (tracks again for non-Nodes) */
    n = 0;
    m3g_object_get_references(obj, NULL, 0, &n);
    if (n > (int)(sizeof small / sizeof small[0])) {
        refs = m3g_alloc_array((size_t)n, sizeof *refs);
        if (!refs)
            return M3G_NO_MEMORY;
    }
    m3g_object_get_references(obj, refs, n, &k);
    for (i = 0; i < k && !st; i++)
        st = dep(w, refs[i]);
    if (refs != small)
        m3g_free_array(refs, (size_t)n, sizeof *refs);
    return st;
}

/* ---- the walk ---------------------------------------------------------------- */

static m3g_status open_frame(writer *w, m3g_object *obj, slot *s)
{
    frame *f;
    m3g_status st;
    if (w->frame_count == w->frame_cap) {
        size_t cap = w->frame_cap ? w->frame_cap * 2 : 32;
        frame *nf = m3g_alloc_array(cap, sizeof *nf);
        if (!nf)
            return M3G_NO_MEMORY;
        if (w->frame_count)
            memcpy(nf, w->frames, w->frame_count * sizeof *nf);
        m3g_free_array(w->frames, w->frame_cap, sizeof *nf);
        w->frames = nf;
        w->frame_cap = cap;
    }
    s->state = ST_OPEN;
    f = &w->frames[w->frame_count];
    f->obj = obj;
    f->dep_start = w->dep_count;
    st = push_deps(w, obj);
    if (st)
        return st;
    f->dep_count = w->dep_count - f->dep_start;
    f->next = 0;
    w->frame_count++;
    return M3G_OK;
}

/* An image the callback turns into an ExternalReference: recorded, not walked. */
static m3g_status try_external(writer *w, m3g_object *obj, slot *s, int *taken)
{
    const char *uri;
    uint8_t hdr[5];
    size_t len;
    *taken = 0;
    if (!w->opts->external_image || m3g_object_get_class(obj) != M3G_CLASS_IMAGE2D)
        return M3G_OK;
    uri = w->opts->external_image(w->opts->external_image_ctx, (m3g_image2d *)obj);
    if (!uri)
        return M3G_OK;
    w->cur = obj;
    len = strlen(uri);
    if (len == 0)
        return failf(w, M3G_INVALID_VALUE, "the external image callback gave an empty URI");
    if (push_ptr(&w->externals, &w->external_count, &w->external_cap, obj))
        return fail_status(w, M3G_NO_MEMORY);
    hdr[0] = M3G_IO_TYPE_EXTERNAL_REFERENCE;
    store_le32(hdr + 1, (uint32_t)(len + 1));
    put_bytes(w, &w->ext, hdr, 5);
    put_bytes(w, &w->ext, uri, len + 1);
    s->external = 1;
    s->state = ST_DONE;
    *taken = 1;
    return w->st;
}

/* Visits obj (a root or a dependency) from the frame on top, if any. */
static m3g_status visit(writer *w, m3g_object *obj)
{
    slot *s = table_get(w, obj, 0);
    int taken;
    m3g_status st;
    if (s && s->state == ST_DONE)
        return M3G_OK;
    if (s && s->state == ST_OPEN) {
        /* obj is still waiting for its own references: the only way is a
         * Node aligned to an ancestor (the spec's other references are a
         * tree or point to leaves) */
        m3g_object *from = w->frames[w->frame_count - 1].obj;
        char a[96];
        describe(a, sizeof a, obj);
        w->cur = from;
        return failf(w, M3G_INVALID_VALUE,
                     "refers to %s, which contains it (a Node aligned to its ancestor?): an "
                     "ObjectIndex must name an earlier object, so the file cannot express this",
                     a);
    }
    if (!s) {
        s = table_get(w, obj, 1);
        if (!s)
            return fail_status(w, M3G_NO_MEMORY);
    }
    st = try_external(w, obj, s, &taken);
    if (st || taken)
        return st;
    st = open_frame(w, obj, s);
    if (st)
        return fail_status(w, st);
    return M3G_OK;
}

static m3g_status walk(writer *w, m3g_object *root)
{
    m3g_status st = visit(w, root);
    while (!st && w->frame_count) {
        frame *f = &w->frames[w->frame_count - 1];
        if (f->next < f->dep_count) {
            m3g_object *d = w->deps[f->dep_start + f->next++];
            st = visit(w, d);
        } else {
            slot *s = table_get(w, f->obj, 0);
            s->state = ST_DONE;
            if (push_ptr(&w->order, &w->order_count, &w->order_cap, f->obj))
                return fail_status(w, M3G_NO_MEMORY);
            w->dep_count = f->dep_start;
            w->frame_count--;
        }
    }
    return st;
}

/* ---- Object3D, Transformable, Node (8.4) --------------------------------------- */

static int cmp_u32(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return x < y ? -1 : x > y;
}

static void wr_user_parameters(writer *w, m3g_object *obj)
{
    int count = 0, i;
    const uint32_t *ids = NULL, *lengths = NULL;
    const uint8_t *const *data = NULL;
    m3g_status st;
    w->field = "userParameters";
    if (!w->opts->user_parameters) {
        put_u32(w, 0);
        return;
    }
    st = w->opts->user_parameters(w->opts->user_parameters_ctx, obj, &count, &ids, &data,
                                  &lengths);
    if (st) {
        failf(w, st, "the user parameter callback failed (%s)", m3g_status_string(st));
        return;
    }
    if (count < 0 || (count > 0 && (!ids || !data || !lengths))) {
        failf(w, M3G_INVALID_VALUE, "the user parameter callback gave %d entries%s", count,
              count > 0 ? " without arrays" : "");
        return;
    }
    if (count > 1) { /* the loader refuses duplicate ids */
        uint32_t *sorted = m3g_alloc_array((size_t)count, sizeof *sorted);
        if (!sorted) {
            fail_status(w, M3G_NO_MEMORY);
            return;
        }
        memcpy(sorted, ids, (size_t)count * sizeof *sorted);
        qsort(sorted, (size_t)count, sizeof *sorted, cmp_u32);
        for (i = 1; i < count; i++)
            if (sorted[i] == sorted[i - 1]) {
                failf(w, M3G_INVALID_VALUE, "duplicate user parameter id %u", sorted[i]);
                break;
            }
        m3g_free_array(sorted, (size_t)count, sizeof *sorted);
    }
    put_u32(w, (uint32_t)count);
    for (i = 0; i < count && !w->st; i++) {
        if (lengths[i] && !data[i]) {
            failf(w, M3G_INVALID_VALUE, "parameter %u has %u bytes and no data", ids[i],
                  lengths[i]);
            return;
        }
        put_u32(w, ids[i]);
        put_u32(w, lengths[i]);
        put_bytes(w, &w->objs, data[i], lengths[i]);
    }
}

static void wr_object3d(writer *w, m3g_object *obj)
{
    int i;
    w->field = "userID";
    put_u32(w, (uint32_t)obj->user_id);
    w->field = "animationTracks";
    put_u32(w, (uint32_t)obj->track_count);
    for (i = 0; i < obj->track_count; i++)
        put_ref(w, M3G_OBJECT(obj->tracks[i]));
    wr_user_parameters(w, obj);
}

static int is_identity(const m3g_transform *t)
{
    int i;
    for (i = 0; i < 16; i++)
        if (t->m[i] != ((i % 5) == 0 ? 1.0f : 0.0f))
            return 0;
    return 1;
}

/*
 * Float round trips that are not exact. The loader turns some values into
 * others with float arithmetic (angle/axis -> quaternion, quaternion keys
 * normalised again), and the obvious inverse can land an ulp off; repeated
 * load/write cycles then drift (near 180 degrees an axis component creeps
 * one ulp per cycle with no end). So the writer searches, among the
 * writable floats within a couple of ulps of the obvious inverse, for the
 * values the loader turns back into exactly the stored ones, and writes the
 * smallest of them (by bits). When the stored value has no exact preimage
 * (it did not come from a file), it does the same for what the loader will
 * make of the obvious inverse; that value has preimages, and loading the
 * file written gives it exactly, so a second write gives the same bytes.
 */
typedef void (*inverse_fn)(const float q[4], float w[4]); /* the obvious inverse */
typedef int (*forward_fn)(const float w[4], float q[4]);  /* what the loader does */

static int bits_less(const float a[4], const float b[4])
{
    int i;
    for (i = 0; i < 4; i++) {
        uint32_t x, y;
        memcpy(&x, &a[i], 4);
        memcpy(&y, &b[i], 4);
        if (x != y)
            return x < y;
    }
    return 0;
}

/* f moved by k ulps in value order; 0 when the result cannot be written. */
static int nudge(float f, int k, float *out)
{
    uint32_t u, r;
    int64_t o;
    memcpy(&u, &f, 4);
    o = (u & 0x80000000u) ? -(int64_t)(u & 0x7FFFFFFFu) : (int64_t)u;
    o += k;
    r = o < 0 ? (uint32_t)(-o) | 0x80000000u : (uint32_t)o;
    if (!m3g_io_float_bits_ok(r))
        return 0;
    memcpy(out, &r, 4);
    return 1;
}

/* Smallest w within k ulps of c (per component) with forward(w) == q. */
static int search_preimage(const float q[4], const float c[4], int k, forward_fn forward,
                           float out[4])
{
    int d[4], found = 0;
    float w[4], got[4];
    for (d[0] = -k; d[0] <= k; d[0]++)
        for (d[1] = -k; d[1] <= k; d[1]++)
            for (d[2] = -k; d[2] <= k; d[2]++)
                for (d[3] = -k; d[3] <= k; d[3]++) {
                    int i, ok = 1;
                    for (i = 0; i < 4 && ok; i++)
                        ok = nudge(c[i], d[i], &w[i]);
                    if (!ok || !forward(w, got) || memcmp(got, q, sizeof got) != 0)
                        continue;
                    if (!found || bits_less(w, out)) {
                        memcpy(out, w, sizeof w);
                        found = 1;
                    }
                }
    return found;
}

/* -0 and denormals as put_f32 writes them (+0); NaN and infinities are
 * left for put_f32 to refuse. */
static void writable(float v[4])
{
    int i;
    for (i = 0; i < 4; i++) {
        uint32_t u;
        memcpy(&u, &v[i], 4);
        if (!m3g_io_float_bits_ok(u) && ((u >> 23) & 0xFF) != 0xFF)
            v[i] = 0.0f;
    }
}

static int preimage(const float q[4], inverse_fn inverse, forward_fn forward, float out[4])
{
    float c[4];
    inverse(q, c);
    return search_preimage(q, c, 1, forward, out) || search_preimage(q, c, 2, forward, out);
}

static void stable_value(const float q[4], inverse_fn inverse, forward_fn forward, float out[4])
{
    float c[4], q2[4];
    if (preimage(q, inverse, forward, out))
        return;
    inverse(q, c);
    writable(c); /* what the file will hold, so what the loader will see */
    if (forward(c, q2) && preimage(q2, inverse, forward, out))
        return;
    memcpy(out, c, sizeof c); /* not expected; still a faithful value */
}

/* Orientation: the loader's setOrientation, and getOrientation as the inverse. */
static int orientation_forward(const float w[4], float q[4])
{
    m3g_transformable probe;
    memset(&probe, 0, sizeof probe);
    if (m3g_transformable_set_orientation(&probe, w[0], w[1], w[2], w[3]) != M3G_OK)
        return 0;
    memcpy(q, probe.orientation, sizeof probe.orientation);
    return 1;
}

static void orientation_inverse(const float q[4], float w[4])
{
    m3g_transformable probe;
    memset(&probe, 0, sizeof probe);
    memcpy(probe.orientation, q, sizeof probe.orientation);
    m3g_transformable_get_orientation(&probe, w, 4);
}

/* Quaternion keys: the loader normalises them (setKeyframe); written as they are. */
static int key_forward(const float w[4], float q[4])
{
    memcpy(q, w, 4 * sizeof *q);
    m3g_quat_normalize(q);
    return 1;
}

static void key_inverse(const float q[4], float w[4])
{
    memcpy(w, q, 4 * sizeof *w);
}

/* The orientation as the file keeps it (angle, axis). */
static void file_orientation(const m3g_transformable *t, float out[4])
{
    stable_value(t->orientation, orientation_inverse, orientation_forward, out);
}

static void wr_transformable(writer *w, m3g_transformable *t)
{
    const float *tr = t->translation, *sc = t->scale, *q = t->orientation;
    int component = tr[0] != 0.0f || tr[1] != 0.0f || tr[2] != 0.0f || sc[0] != 1.0f ||
                    sc[1] != 1.0f || sc[2] != 1.0f || q[0] != 0.0f || q[1] != 0.0f ||
                    q[2] != 0.0f || q[3] != 1.0f;
    w->field = "hasComponentTransform";
    put_bool(w, component);
    if (component) {
        float aa[4];
        file_orientation(t, aa);
        put_floats(w, "translation", tr, 3);
        put_floats(w, "scale", sc, 3);
        put_f32(w, "orientationAngle", aa[0]);
        put_floats(w, "orientationAxis", aa + 1, 3);
    }
    w->field = "hasGeneralTransform";
    put_bool(w, !is_identity(&t->matrix));
    if (!is_identity(&t->matrix)) {
        float rows[16];
        m3g_transform_get(&t->matrix, rows, 16); /* row-major, as Transform.get */
        put_floats(w, "transform", rows, 16);
    }
}

static void wr_node(writer *w, m3g_node *n)
{
    int align = n->align[0].target != M3G_NONE || n->align[1].target != M3G_NONE;
    wr_object3d(w, M3G_OBJECT(n));
    wr_transformable(w, M3G_TRANSFORMABLE(n));
    w->field = "enableRendering";
    put_bool(w, n->rendering_enabled);
    put_bool(w, n->picking_enabled);
    w->field = "alphaFactor";
    put_u8(w, unit_byte(m3g_node_get_alpha_factor(n)));
    put_i32(w, n->scope);
    w->field = "alignment";
    put_bool(w, align);
    if (align) {
        put_u8(w, (unsigned)n->align[0].target);
        put_u8(w, (unsigned)n->align[1].target);
        put_ref(w, M3G_OBJECT(n->align[0].ref));
        put_ref(w, M3G_OBJECT(n->align[1].ref));
    }
}

/* ---- object writers ------------------------------------------------------------ */

static void wr_group(writer *w, m3g_group *g)
{
    int i;
    wr_node(w, M3G_NODE(g));
    w->field = "children";
    put_u32(w, (uint32_t)g->child_count);
    for (i = 0; i < g->child_count; i++)
        put_ref(w, M3G_OBJECT(g->children[i]));
}

static void wr_world(writer *w, m3g_world *wd)
{
    wr_group(w, M3G_GROUP(wd));
    w->field = "activeCamera";
    put_ref(w, wd->active_camera);
    put_ref(w, wd->background);
}

static void wr_camera(writer *w, m3g_camera *c)
{
    wr_node(w, M3G_NODE(c));
    w->field = "projectionType";
    put_u8(w, (unsigned)c->projection_type);
    if (c->projection_type == M3G_GENERIC) {
        float rows[16];
        m3g_transform_get(&c->generic, rows, 16);
        put_floats(w, "projectionMatrix", rows, 16);
    } else {
        put_f32(w, "fovy", c->fovy);
        put_f32(w, "aspectRatio", c->aspect);
        put_f32(w, "near", c->near_distance);
        put_f32(w, "far", c->far_distance);
    }
}

static void wr_light(writer *w, m3g_light *l)
{
    wr_node(w, M3G_NODE(l));
    put_floats(w, "attenuation", l->attenuation, 3);
    put_rgb(w, l->color);
    put_u8(w, (unsigned)l->mode);
    put_f32(w, "intensity", l->intensity);
    put_f32(w, "spotAngle", l->spot_angle);
    put_f32(w, "spotExponent", l->spot_exponent);
}

static void wr_mesh_part(writer *w, m3g_mesh *m)
{
    int i;
    wr_node(w, M3G_NODE(m));
    w->field = "vertexBuffer";
    put_ref(w, M3G_OBJECT(m->vertex_buffer));
    w->field = "submeshes";
    put_u32(w, (uint32_t)m->submesh_count);
    for (i = 0; i < m->submesh_count; i++) {
        put_ref(w, M3G_OBJECT(m->submeshes[i]));
        put_ref(w, m->appearances[i]);
    }
}

/* The transform references rebuilt from the per-vertex influences: for each
 * bone (in order of its first addTransform), each run of consecutive
 * vertices with the same summed weight is one entry. Replaying them with
 * addTransform gives every vertex the same bones and weights (at most 4 per
 * vertex, so the loader's replacement rule never triggers). `emit` 0 only
 * counts. */
static uint32_t skin_entries(writer *w, const m3g_skinned_mesh *sm, int emit)
{
    uint32_t count = 0;
    int b, v, j;
    for (b = 0; b < sm->bone_count; b++) {
        v = 0;
        while (v < sm->weighted_count) {
            uint32_t wt = 0;
            int first = v, end;
            for (j = 0; j < M3G_MAX_TRANSFORMS_PER_VERTEX; j++) {
                size_t k = (size_t)v * M3G_MAX_TRANSFORMS_PER_VERTEX + (size_t)j;
                if (sm->influence_weight[k] && sm->influence_bone[k] == b)
                    wt = sm->influence_weight[k];
            }
            end = v + 1;
            while (wt && end < sm->weighted_count) {
                uint32_t wn = 0;
                for (j = 0; j < M3G_MAX_TRANSFORMS_PER_VERTEX; j++) {
                    size_t k = (size_t)end * M3G_MAX_TRANSFORMS_PER_VERTEX + (size_t)j;
                    if (sm->influence_weight[k] && sm->influence_bone[k] == b)
                        wn = sm->influence_weight[k];
                }
                if (wn != wt)
                    break;
                end++;
            }
            v = wt ? end : v + 1;
            /* weights are Int32 in the file: a sum past INT32_MAX takes
             * several entries (addTransform adds them up again) */
            while (wt) {
                uint32_t part = wt > (uint32_t)INT32_MAX ? (uint32_t)INT32_MAX : wt;
                if (emit) {
                    put_ref(w, M3G_OBJECT(sm->bones[b].node));
                    put_u32(w, (uint32_t)first);
                    put_u32(w, (uint32_t)(end - first));
                    put_i32(w, (int32_t)part);
                }
                count++;
                wt -= part;
            }
        }
    }
    return count;
}

static void wr_skinned_mesh(writer *w, m3g_skinned_mesh *sm)
{
    wr_mesh_part(w, M3G_MESH(sm));
    w->field = "skeleton";
    put_ref(w, M3G_OBJECT(sm->skeleton));
    w->field = "transformReferences";
    put_u32(w, skin_entries(w, sm, 0));
    skin_entries(w, sm, 1);
}

static void wr_morphing_mesh(writer *w, m3g_morphing_mesh *mm)
{
    int i;
    wr_mesh_part(w, M3G_MESH(mm));
    w->field = "morphTargets";
    put_u32(w, (uint32_t)mm->target_count);
    for (i = 0; i < mm->target_count; i++) {
        put_ref(w, M3G_OBJECT(mm->targets[i]));
        put_f32(w, "initialWeight", mm->weights[i]);
    }
}

static void wr_sprite3d(writer *w, m3g_sprite3d *s)
{
    wr_node(w, M3G_NODE(s));
    w->field = "image";
    put_ref(w, s->image);
    put_ref(w, s->appearance);
    put_bool(w, s->scaled);
    w->field = "crop";
    put_i32(w, s->crop[0]);
    put_i32(w, s->crop[1]);
    put_i32(w, s->crop[2]);
    put_i32(w, s->crop[3]);
}

static void wr_appearance(writer *w, m3g_appearance *a)
{
    int i, n = 0;
    wr_object3d(w, M3G_OBJECT(a));
    w->field = "layer";
    put_u8(w, (unsigned)(a->layer & 0xFF)); /* signed byte: ambiguity 4 */
    w->field = "compositingMode";
    put_ref(w, M3G_OBJECT(a->compositing_mode));
    put_ref(w, M3G_OBJECT(a->fog));
    put_ref(w, M3G_OBJECT(a->polygon_mode));
    put_ref(w, M3G_OBJECT(a->material));
    for (i = 0; i < M3G_NUM_TEXTURE_UNITS; i++)
        if (a->textures[i])
            n = i + 1;
    w->field = "textures";
    put_u32(w, (uint32_t)n);
    for (i = 0; i < n; i++)
        put_ref(w, M3G_OBJECT(a->textures[i]));
}

static void wr_compositing_mode(writer *w, m3g_compositing_mode *cm)
{
    wr_object3d(w, M3G_OBJECT(cm));
    w->field = "depthTestEnabled";
    put_bool(w, cm->depth_test);
    put_bool(w, cm->depth_write);
    put_bool(w, cm->color_write);
    put_bool(w, cm->alpha_write);
    put_u8(w, (unsigned)cm->blending);
    put_u8(w, unit_byte(cm->alpha_threshold));
    put_f32(w, "depthOffsetFactor", cm->depth_offset_factor);
    put_f32(w, "depthOffsetUnits", cm->depth_offset_units);
}

static void wr_polygon_mode(writer *w, m3g_polygon_mode *pm)
{
    wr_object3d(w, M3G_OBJECT(pm));
    w->field = "culling";
    put_u8(w, (unsigned)pm->culling);
    put_u8(w, (unsigned)pm->shading);
    put_u8(w, (unsigned)pm->winding);
    put_bool(w, pm->two_sided_lighting);
    put_bool(w, pm->local_camera_lighting);
    put_bool(w, pm->perspective_correction);
}

static void wr_material(writer *w, m3g_material *m)
{
    wr_object3d(w, M3G_OBJECT(m));
    w->field = "colors";
    put_rgb(w, m->ambient);
    put_rgba(w, m->diffuse);
    put_rgb(w, m->emissive);
    put_rgb(w, m->specular);
    put_f32(w, "shininess", m->shininess);
    put_bool(w, m->vertex_color_tracking);
}

static void wr_fog(writer *w, m3g_fog *f)
{
    wr_object3d(w, M3G_OBJECT(f));
    w->field = "color";
    put_rgb(w, f->color);
    put_u8(w, (unsigned)f->mode);
    if (f->mode == M3G_EXPONENTIAL) {
        put_f32(w, "density", f->density);
    } else {
        put_f32(w, "near", f->near_distance);
        put_f32(w, "far", f->far_distance);
    }
}

static void wr_background(writer *w, m3g_background *b)
{
    wr_object3d(w, M3G_OBJECT(b));
    w->field = "backgroundColor";
    put_rgba(w, b->color);
    put_ref(w, M3G_OBJECT(b->image));
    put_u8(w, (unsigned)b->mode_x);
    put_u8(w, (unsigned)b->mode_y);
    w->field = "crop";
    put_i32(w, b->crop_x);
    put_i32(w, b->crop_y);
    put_i32(w, b->crop_width);
    put_i32(w, b->crop_height);
    put_bool(w, b->depth_clear); /* spec order: ambiguity 1 */
    put_bool(w, b->color_clear);
}

static void wr_image2d(writer *w, m3g_image2d *img)
{
    wr_object3d(w, M3G_OBJECT(img));
    w->field = "format";
    put_u8(w, (unsigned)img->format);
    put_bool(w, img->is_mutable);
    put_u32(w, (uint32_t)img->width);
    put_u32(w, (uint32_t)img->height);
    if (!img->is_mutable) {
        /* palettes are expanded at creation: the pixels are the image */
        w->field = "pixels";
        put_u32(w, 0);
        if (img->pixel_bytes > (size_t)UINT32_MAX) {
            failf(w, M3G_INVALID_VALUE, "image data past 4 GiB");
            return;
        }
        put_u32(w, (uint32_t)img->pixel_bytes);
        put_bytes(w, &w->objs, img->pixels, img->pixel_bytes);
    }
}

static void wr_texture2d(writer *w, m3g_texture2d *t)
{
    wr_object3d(w, M3G_OBJECT(t));
    wr_transformable(w, M3G_TRANSFORMABLE(t));
    w->field = "image";
    put_ref(w, M3G_OBJECT(t->image));
    put_rgb(w, t->blend_color);
    put_u8(w, (unsigned)t->blending);
    put_u8(w, (unsigned)t->wrap_s);
    put_u8(w, (unsigned)t->wrap_t);
    put_u8(w, (unsigned)t->level_filter);
    put_u8(w, (unsigned)t->image_filter);
}

static void wr_vertex_array(writer *w, m3g_vertex_array *va)
{
    size_t n = (size_t)va->vertex_count * (size_t)va->component_count, i;
    wr_object3d(w, M3G_OBJECT(va));
    w->field = "componentSize";
    put_u8(w, (unsigned)va->component_size);
    put_u8(w, (unsigned)va->component_count);
    put_u8(w, 0); /* raw encoding: exact and simple; zlib takes care of size */
    put_u16(w, (unsigned)va->vertex_count);
    w->field = "vertices";
    if (va->component_size == 1) {
        put_bytes(w, &w->objs, va->data, n);
    } else {
        const int16_t *s = (const int16_t *)va->data;
        for (i = 0; i < n && !w->st; i++)
            put_u16(w, (uint16_t)s[i]);
    }
}

static void wr_vertex_buffer(writer *w, m3g_vertex_buffer *vb)
{
    int i, n = 0;
    uint32_t argb = ((uint32_t)vb->default_color[3] << 24) |
                    ((uint32_t)vb->default_color[0] << 16) |
                    ((uint32_t)vb->default_color[1] << 8) | vb->default_color[2];
    wr_object3d(w, M3G_OBJECT(vb));
    w->field = "defaultColor";
    put_rgba(w, argb);
    w->field = "positions";
    put_ref(w, M3G_OBJECT(vb->positions));
    put_floats(w, "positionBias", vb->position_bias, 3);
    put_f32(w, "positionScale", vb->position_scale);
    w->field = "normals";
    put_ref(w, M3G_OBJECT(vb->normals));
    put_ref(w, M3G_OBJECT(vb->colors));
    for (i = 0; i < M3G_NUM_TEXTURE_UNITS; i++)
        if (vb->tex_coords[i])
            n = i + 1;
    w->field = "texCoords";
    put_u32(w, (uint32_t)n);
    for (i = 0; i < n; i++) {
        put_ref(w, M3G_OBJECT(vb->tex_coords[i]));
        put_floats(w, "texCoordBias", vb->tex_coord_bias[i], 3);
        put_f32(w, "texCoordScale", vb->tex_coord_scale[i]);
    }
}

static void wr_triangle_strip_array(writer *w, m3g_triangle_strip_array *t)
{
    const m3g_index_buffer *ib = &t->ib;
    int i;
    wr_object3d(w, M3G_OBJECT(t));
    w->field = "encoding";
    if (!ib->indices) {
        /* the smallest startIndex encoding that holds it */
        if (ib->first_index <= 0xFF) {
            put_u8(w, 1);
            put_u8(w, (unsigned)ib->first_index);
        } else if (ib->first_index <= 0xFFFF) {
            put_u8(w, 2);
            put_u16(w, (unsigned)ib->first_index);
        } else {
            put_u8(w, 0);
            put_u32(w, (uint32_t)ib->first_index);
        }
    } else {
        int max = 0;
        for (i = 0; i < ib->strip_index_count; i++)
            if (ib->indices[i] > max)
                max = ib->indices[i];
        put_u8(w, max <= 0xFF ? 129 : 130); /* indices are 16-bit in memory */
        put_u32(w, (uint32_t)ib->strip_index_count);
        w->field = "indices";
        for (i = 0; i < ib->strip_index_count; i++) {
            if (max <= 0xFF)
                put_u8(w, ib->indices[i]);
            else
                put_u16(w, ib->indices[i]);
        }
    }
    w->field = "stripLengths";
    put_u32(w, (uint32_t)ib->strip_count);
    for (i = 0; i < ib->strip_count; i++)
        put_u32(w, (uint32_t)ib->strip_lengths[i]);
}

static void wr_keyframe_sequence(writer *w, m3g_keyframe_sequence *ks)
{
    int k;
    wr_object3d(w, M3G_OBJECT(ks));
    w->field = "duration";
    if (ks->duration <= 0) {
        failf(w, M3G_INVALID_VALUE,
              "duration %d cannot be stored: the loader applies it with setDuration, which "
              "refuses values < 1 (set a duration first)",
              ks->duration);
        return;
    }
    w->field = "interpolation";
    put_u8(w, (unsigned)ks->interpolation);
    put_u8(w, (unsigned)ks->repeat_mode);
    put_u8(w, 0); /* float keyframes: exact */
    put_u32(w, (uint32_t)ks->duration);
    put_u32(w, (uint32_t)ks->first);
    put_u32(w, (uint32_t)ks->last);
    put_u32(w, (uint32_t)ks->component_count);
    put_u32(w, (uint32_t)ks->keyframe_count);
    for (k = 0; k < ks->keyframe_count && !w->st; k++) {
        const float *v = ks->values + (size_t)k * (size_t)ks->component_count;
        w->field = "keyframes";
        put_i32(w, ks->times[k]);
        if ((ks->interpolation == M3G_SLERP || ks->interpolation == M3G_SQUAD) &&
            ks->component_count == 4) {
            /* the loader normalises quaternion keys again */
            float q[4];
            stable_value(v, key_inverse, key_forward, q);
            put_floats(w, "keyframe value", q, 4);
        } else {
            put_floats(w, "keyframe value", v, ks->component_count);
        }
    }
}

static void wr_animation_controller(writer *w, m3g_animation_controller *c)
{
    wr_object3d(w, M3G_OBJECT(c));
    put_f32(w, "speed", c->speed);
    put_f32(w, "weight", c->weight);
    w->field = "activeInterval";
    put_i32(w, c->start);
    put_i32(w, c->end);
    put_f32(w, "referenceSequenceTime", (float)c->ref_sequence_time);
    w->field = "referenceWorldTime";
    put_i32(w, c->ref_world_time);
}

static void wr_animation_track(writer *w, m3g_animation_track *t)
{
    wr_object3d(w, M3G_OBJECT(t));
    w->field = "keyframeSequence";
    put_ref(w, M3G_OBJECT(t->sequence));
    put_ref(w, M3G_OBJECT(t->controller));
    put_u32(w, (uint32_t)t->property);
}

/* One object: ObjectType, Length (patched afterwards), data. */
static m3g_status wr_object(writer *w, m3g_object *obj)
{
    m3g_class_id cls = m3g_object_get_class(obj);
    size_t at;
    w->cur = obj;
    w->field = NULL;
    put_u8(w, (unsigned)cls); /* concrete class ids are the file's object types */
    at = w->objs.n;
    put_u32(w, 0);
    switch (cls) {
    case M3G_CLASS_ANIMATION_CONTROLLER: wr_animation_controller(w, (void *)obj); break;
    case M3G_CLASS_ANIMATION_TRACK: wr_animation_track(w, (void *)obj); break;
    case M3G_CLASS_APPEARANCE: wr_appearance(w, (void *)obj); break;
    case M3G_CLASS_BACKGROUND: wr_background(w, (void *)obj); break;
    case M3G_CLASS_CAMERA: wr_camera(w, (void *)obj); break;
    case M3G_CLASS_COMPOSITING_MODE: wr_compositing_mode(w, (void *)obj); break;
    case M3G_CLASS_FOG: wr_fog(w, (void *)obj); break;
    case M3G_CLASS_POLYGON_MODE: wr_polygon_mode(w, (void *)obj); break;
    case M3G_CLASS_GROUP: wr_group(w, (void *)obj); break;
    case M3G_CLASS_IMAGE2D: wr_image2d(w, (void *)obj); break;
    case M3G_CLASS_TRIANGLE_STRIP_ARRAY: wr_triangle_strip_array(w, (void *)obj); break;
    case M3G_CLASS_LIGHT: wr_light(w, (void *)obj); break;
    case M3G_CLASS_MATERIAL: wr_material(w, (void *)obj); break;
    case M3G_CLASS_MESH: wr_mesh_part(w, (void *)obj); break;
    case M3G_CLASS_MORPHING_MESH: wr_morphing_mesh(w, (void *)obj); break;
    case M3G_CLASS_SKINNED_MESH: wr_skinned_mesh(w, (void *)obj); break;
    case M3G_CLASS_TEXTURE2D: wr_texture2d(w, (void *)obj); break;
    case M3G_CLASS_SPRITE3D: wr_sprite3d(w, (void *)obj); break;
    case M3G_CLASS_KEYFRAME_SEQUENCE: wr_keyframe_sequence(w, (void *)obj); break;
    case M3G_CLASS_VERTEX_ARRAY: wr_vertex_array(w, (void *)obj); break;
    case M3G_CLASS_VERTEX_BUFFER: wr_vertex_buffer(w, (void *)obj); break;
    case M3G_CLASS_WORLD: wr_world(w, (void *)obj); break;
    default:
        return failf(w, M3G_INVALID_VALUE, "class %d has no .m3g object type", (int)cls);
    }
    if (!w->st)
        store_le32(w->objs.p + at, (uint32_t)(w->objs.n - at - 4));
    return w->st;
}

/* ---- sections (8.2) ------------------------------------------------------------ */

/* Builds a section around `data` into *out: scheme, lengths, the stored
 * (possibly deflated) bytes, Adler-32 over all of it. */
static m3g_status make_section(writer *w, const wbuf *data, int zlib, wbuf *out)
{
    uint8_t hdr[9], sum[4];
    size_t stored;
    uLong a;
    m3g_status st;
    w->cur = NULL;
    w->field = NULL;
    if (zlib) {
        z_stream zs;
        uLong bound;
        int zr;
        memset(&zs, 0, sizeof zs);
        zs.zalloc = m3g_io_zalloc;
        zs.zfree = m3g_io_zfree;
        zr = deflateInit(&zs, w->opts->zlib_level);
        if (zr != Z_OK)
            return fail_status(w, zr == Z_MEM_ERROR ? M3G_NO_MEMORY : M3G_INVALID_VALUE);
        bound = deflateBound(&zs, (uLong)data->n);
        if (bound > (uLong)UINT32_MAX - M3G_IO_SECTION_OVERHEAD) { /* zlib counts in uInt */
            deflateEnd(&zs);
            return fail_status(w, M3G_INVALID_VALUE);
        }
        st = wbuf_reserve(out, 9 + (size_t)bound + 4);
        if (st) {
            deflateEnd(&zs);
            return fail_status(w, st);
        }
        zs.next_in = data->p;
        zs.avail_in = (uInt)data->n;
        zs.next_out = out->p + 9;
        zs.avail_out = (uInt)bound;
        zr = deflate(&zs, Z_FINISH);
        stored = (size_t)zs.total_out;
        deflateEnd(&zs);
        if (zr != Z_STREAM_END)
            return fail_status(w, zr == Z_MEM_ERROR || zr == Z_BUF_ERROR ? M3G_NO_MEMORY
                                                                          : M3G_INVALID_VALUE);
    } else {
        stored = data->n;
        st = wbuf_reserve(out, 9 + stored + 4);
        if (st)
            return fail_status(w, st);
        if (stored)
            memcpy(out->p + 9, data->p, stored);
    }
    if (stored > (size_t)UINT32_MAX - M3G_IO_SECTION_OVERHEAD)
        return fail_status(w, M3G_INVALID_VALUE);
    hdr[0] = (uint8_t)(zlib ? M3G_IO_SCHEME_ZLIB : M3G_IO_SCHEME_NONE);
    store_le32(hdr + 1, (uint32_t)(stored + M3G_IO_SECTION_OVERHEAD));
    store_le32(hdr + 5, (uint32_t)data->n);
    memcpy(out->p, hdr, 9);
    a = adler32(adler32(0L, Z_NULL, 0), out->p, (uInt)(9 + stored));
    store_le32(sum, (uint32_t)a);
    memcpy(out->p + 9 + stored, sum, 4);
    out->n = 9 + stored + 4;
    return M3G_OK;
}

/* The header object (8.4) for a file of `total` bytes. */
static m3g_status make_header(writer *w, uint32_t total, wbuf *out)
{
    const char *author = w->opts->authoring_field ? w->opts->authoring_field : "";
    size_t alen = strlen(author);
    uint8_t fixed[16];
    fixed[0] = M3G_IO_TYPE_HEADER;
    store_le32(fixed + 1, (uint32_t)(2 + 1 + 4 + 4 + alen + 1));
    fixed[5] = M3G_IO_VERSION_MAJOR;
    fixed[6] = M3G_IO_VERSION_MINOR;
    fixed[7] = w->external_count ? 1 : 0;
    store_le32(fixed + 8, total);
    store_le32(fixed + 12, total); /* ApproximateContentSize: this file is what we know */
    w->cur = NULL;
    put_bytes(w, out, fixed, 16);
    put_bytes(w, out, author, alen + 1);
    return w->st;
}

static size_t header_section_size(const writer *w)
{
    const char *author = w->opts->authoring_field ? w->opts->authoring_field : "";
    return M3G_IO_SECTION_OVERHEAD + 5 + 2 + 1 + 4 + 4 + strlen(author) + 1;
}

static void free_writer(writer *w)
{
    m3g_free_array(w->table, w->table_cap, sizeof *w->table);
    m3g_free_array(w->order, w->order_cap, sizeof *w->order);
    m3g_free_array(w->externals, w->external_cap, sizeof *w->externals);
    m3g_free_array(w->frames, w->frame_cap, sizeof *w->frames);
    m3g_free_array(w->deps, w->dep_cap, sizeof *w->deps);
    wbuf_free(&w->ext);
    wbuf_free(&w->objs);
}

static m3g_status write_all(writer *w, m3g_object *const *roots, int root_count,
                            uint8_t **out_data, size_t *out_size)
{
    int i;
    size_t k, total;
    uint32_t index = 2; /* 1 is the header */
    wbuf hsec = {0}, esec = {0}, osec = {0}, head = {0};
    int zlib = w->opts->compression == M3G_WRITER_ZLIB;
    m3g_status st = M3G_OK;

    for (i = 0; i < root_count && !st; i++)
        st = walk(w, roots[i]);
    if (st)
        return st;
    /* external references take the indices right after the header (8.2) */
    for (k = 0; k < w->external_count; k++)
        table_get(w, w->externals[k], 0)->index = index++;
    for (k = 0; k < w->order_count; k++)
        table_get(w, w->order[k], 0)->index = index++;
    for (k = 0; k < w->order_count && !st; k++)
        st = wr_object(w, w->order[k]);
    if (!st && w->external_count)
        st = make_section(w, &w->ext, zlib, &esec);
    if (!st && w->objs.n)
        st = make_section(w, &w->objs, zlib, &osec);
    if (!st) {
        size_t hs = header_section_size(w);
        total = 12 + hs;
        if (esec.n > (size_t)UINT32_MAX - total || osec.n > (size_t)UINT32_MAX - total - esec.n)
            st = fail_status(w, M3G_INVALID_VALUE);
        else
            total += esec.n + osec.n;
    }
    if (!st)
        st = make_header(w, (uint32_t)total, &head);
    if (!st)
        st = make_section(w, &head, 0, &hsec);
    if (!st) {
        uint8_t *out = m3g_alloc(total);
        if (!out) {
            st = fail_status(w, M3G_NO_MEMORY);
        } else {
            size_t pos = 0;
            memcpy(out, m3g_io_file_identifier, 12);
            pos = 12;
            memcpy(out + pos, hsec.p, hsec.n);
            pos += hsec.n;
            if (esec.n)
                memcpy(out + pos, esec.p, esec.n);
            pos += esec.n;
            if (osec.n)
                memcpy(out + pos, osec.p, osec.n);
            *out_data = out;
            *out_size = total;
        }
    }
    wbuf_free(&hsec);
    wbuf_free(&esec);
    wbuf_free(&osec);
    wbuf_free(&head);
    return st;
}

/* ---- public entry points --------------------------------------------------------- */

void m3g_writer_options_init(m3g_writer_options *opts)
{
    if (!opts)
        return;
    memset(opts, 0, sizeof *opts);
    opts->compression = M3G_WRITER_RAW;
    opts->zlib_level = -1;
}

void m3g_writer_free(uint8_t *data, size_t size)
{
    if (data)
        m3g_free(data, size);
}

m3g_status m3g_writer_write(m3g_object *const *roots, int root_count,
                            const m3g_writer_options *opts, uint8_t **out_data, size_t *out_size,
                            char *error, size_t error_size)
{
    writer w;
    m3g_writer_options defaults;
    m3g_status st;
    int i;
    if (error && error_size)
        error[0] = 0;
    if (out_data)
        *out_data = NULL;
    if (out_size)
        *out_size = 0;
    memset(&w, 0, sizeof w);
    w.err = error;
    w.err_size = error_size;
    if (!out_data || !out_size)
        return failf(&w, M3G_NULL_POINTER, "out_data and out_size must not be NULL");
    if (root_count < 0)
        return failf(&w, M3G_INVALID_VALUE, "root_count %d is negative", root_count);
    if (!roots && root_count > 0)
        return failf(&w, M3G_NULL_POINTER, "roots is NULL with root_count %d", root_count);
    for (i = 0; i < root_count; i++)
        if (!roots[i])
            return failf(&w, M3G_NULL_POINTER, "root %d is NULL", i);
    if (!opts) {
        m3g_writer_options_init(&defaults);
        opts = &defaults;
    }
    if (opts->compression != M3G_WRITER_RAW && opts->compression != M3G_WRITER_ZLIB)
        return failf(&w, M3G_INVALID_VALUE, "unknown compression %d", (int)opts->compression);
    if (opts->zlib_level < -1 || opts->zlib_level > 9)
        return failf(&w, M3G_INVALID_VALUE, "zlib level %d (must be -1..9)", opts->zlib_level);
    w.opts = opts;
    st = write_all(&w, roots, root_count, out_data, out_size);
    free_writer(&w);
    if (st != M3G_OK) {
        *out_data = NULL;
        *out_size = 0;
    }
    return st;
}

m3g_status m3g_writer_write_file(const char *path, m3g_object *const *roots, int root_count,
                                 const m3g_writer_options *opts, char *error, size_t error_size)
{
    uint8_t *data = NULL;
    size_t size = 0, put;
    FILE *f;
    m3g_status st;
    if (!path) {
        if (error && error_size)
            snprintf(error, error_size, "path is NULL");
        return M3G_NULL_POINTER;
    }
    st = m3g_writer_write(roots, root_count, opts, &data, &size, error, error_size);
    if (st != M3G_OK)
        return st;
    f = fopen(path, "wb");
    if (!f) {
        m3g_writer_free(data, size);
        if (error && error_size)
            snprintf(error, error_size, "cannot open \"%s\" for writing", path);
        return M3G_IO;
    }
    put = fwrite(data, 1, size, f);
    m3g_writer_free(data, size);
    if (fclose(f) != 0 || put != size) {
        remove(path);
        if (error && error_size)
            snprintf(error, error_size, "could not write all of \"%s\"", path);
        return M3G_IO;
    }
    return M3G_OK;
}
