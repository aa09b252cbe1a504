/*
 * writer.c - the .m3g file writer (semantics section 8), the inverse of
 * loader.c. The objects themselves are written in write_objects.c.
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
#include "writer_internal.h"
#include "nodes_internal.h" /* the alignment references a Node's data names */

#include <stdarg.h>
#include <stdio.h>
#include <zlib.h>

/* ---- growable byte buffer ------------------------------------------------- */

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

m3g_status m3g_wr_fail(writer *w, m3g_status st, const char *fmt, ...)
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

m3g_status m3g_wr_fail_status(writer *w, m3g_status st)
{
    if (st == M3G_NO_MEMORY)
        return m3g_wr_fail(w, st, "out of memory");
    if (st == M3G_INVALID_VALUE)
        return m3g_wr_fail(w, st, "the file would pass 4 GiB (UInt32 lengths)");
    return m3g_wr_fail(w, st, "%s", m3g_status_string(st));
}

/* ---- basic types (8.1) ----------------------------------------------------- */

void m3g_wr_bytes(writer *w, wbuf *b, const void *src, size_t n)
{
    m3g_status st;
    if (w->st)
        return;
    st = wbuf_reserve(b, n);
    if (st) {
        m3g_wr_fail_status(w, st);
        return;
    }
    if (n)
        memcpy(b->p + b->n, src, n);
    b->n += n;
}

void m3g_wr_u8(writer *w, unsigned v)
{
    uint8_t b = (uint8_t)v;
    m3g_wr_bytes(w, &w->objs, &b, 1);
}

void m3g_wr_u16(writer *w, unsigned v)
{
    uint8_t b[2];
    m3g_io_put_le16(b, v);
    m3g_wr_bytes(w, &w->objs, b, 2);
}

void m3g_wr_u32(writer *w, uint32_t v)
{
    uint8_t b[4];
    m3g_io_put_le32(b, v);
    m3g_wr_bytes(w, &w->objs, b, 4);
}

void m3g_wr_i32(writer *w, int32_t v)
{
    m3g_wr_u32(w, (uint32_t)v); /* two's complement, as the loader reads it */
}

void m3g_wr_bool(writer *w, int v)
{
    m3g_wr_u8(w, v ? 1 : 0);
}

void m3g_wr_f32(writer *w, const char *field, float f)
{
    uint32_t u;
    memcpy(&u, &f, 4);
    if (!m3g_io_float_bits_ok(u)) {
        if (((u >> 23) & 0xFF) == 0xFF) {
            const char *saved = w->field;
            w->field = field;
            m3g_wr_fail(w, M3G_INVALID_VALUE,
                        "%s cannot be stored (the format has only finite floats)",
                        f != f ? "NaN" : "an infinite value");
            w->field = saved;
            return;
        }
        u = 0;
    }
    m3g_wr_u32(w, u);
}

void m3g_wr_floats(writer *w, const char *field, const float *f, int n)
{
    int i;
    for (i = 0; i < n; i++)
        m3g_wr_f32(w, field, f[i]);
}

void m3g_wr_rgb(writer *w, uint32_t c)
{
    uint8_t b[3];
    m3g_io_put_rgb(b, c);
    m3g_wr_bytes(w, &w->objs, b, 3);
}

void m3g_wr_rgba(writer *w, uint32_t c)
{
    uint8_t b[4];
    m3g_io_put_rgba(b, c);
    m3g_wr_bytes(w, &w->objs, b, 4);
}

void m3g_wr_ref(writer *w, m3g_object *obj)
{
    slot *s;
    if (!obj) {
        m3g_wr_u32(w, M3G_IO_NULL_INDEX);
        return;
    }
    s = table_get(w, obj, 0);
    m3g_wr_u32(w, s ? s->index : M3G_IO_NULL_INDEX);
}

/* float in 0..1 -> byte, rounded (Node alpha, alpha threshold) */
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
    uint8_t hdr[M3G_IO_OBJECT_HEAD];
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
        return m3g_wr_fail(w, M3G_INVALID_VALUE, "the external image callback gave an empty URI");
    if (push_ptr(&w->externals, &w->external_count, &w->external_cap, obj))
        return m3g_wr_fail_status(w, M3G_NO_MEMORY);
    hdr[0] = M3G_IO_TYPE_EXTERNAL_REFERENCE;
    m3g_io_put_le32(hdr + 1, (uint32_t)(len + 1));
    m3g_wr_bytes(w, &w->ext, hdr, sizeof hdr);
    m3g_wr_bytes(w, &w->ext, uri, len + 1);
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
        return m3g_wr_fail(w, M3G_INVALID_VALUE,
                     "refers to %s, which contains it (a Node aligned to its ancestor?): an "
                     "ObjectIndex must name an earlier object, so the file cannot express this",
                     a);
    }
    if (!s) {
        s = table_get(w, obj, 1);
        if (!s)
            return m3g_wr_fail_status(w, M3G_NO_MEMORY);
    }
    st = try_external(w, obj, s, &taken);
    if (st || taken)
        return st;
    st = open_frame(w, obj, s);
    if (st)
        return m3g_wr_fail_status(w, st);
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
                return m3g_wr_fail_status(w, M3G_NO_MEMORY);
            w->dep_count = f->dep_start;
            w->frame_count--;
        }
    }
    return st;
}

/* ---- sections (8.2) ------------------------------------------------------------ */

/* Builds a section around `data` into *out: scheme, lengths, the stored
 * (possibly deflated) bytes, Adler-32 over all of it. */
static m3g_status make_section(writer *w, const wbuf *data, int zlib, wbuf *out)
{
    const size_t head = M3G_IO_SECTION_HEAD;
    uint8_t hdr[M3G_IO_SECTION_HEAD], sum[4];
    size_t stored;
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
            return m3g_wr_fail_status(w, zr == Z_MEM_ERROR ? M3G_NO_MEMORY : M3G_INVALID_VALUE);
        bound = deflateBound(&zs, (uLong)data->n);
        if (bound > (uLong)UINT32_MAX - M3G_IO_SECTION_OVERHEAD) { /* zlib counts in uInt */
            deflateEnd(&zs);
            return m3g_wr_fail_status(w, M3G_INVALID_VALUE);
        }
        st = wbuf_reserve(out, head + (size_t)bound + 4);
        if (st) {
            deflateEnd(&zs);
            return m3g_wr_fail_status(w, st);
        }
        zs.next_in = data->p;
        zs.avail_in = (uInt)data->n;
        zs.next_out = out->p + head;
        zs.avail_out = (uInt)bound;
        zr = deflate(&zs, Z_FINISH);
        stored = (size_t)zs.total_out;
        deflateEnd(&zs);
        if (zr != Z_STREAM_END)
            return m3g_wr_fail_status(w, zr == Z_MEM_ERROR || zr == Z_BUF_ERROR
                                             ? M3G_NO_MEMORY
                                             : M3G_INVALID_VALUE);
    } else {
        stored = data->n;
        st = wbuf_reserve(out, head + stored + 4);
        if (st)
            return m3g_wr_fail_status(w, st);
        if (stored)
            memcpy(out->p + head, data->p, stored);
    }
    if (stored > (size_t)UINT32_MAX - M3G_IO_SECTION_OVERHEAD)
        return m3g_wr_fail_status(w, M3G_INVALID_VALUE);
    hdr[0] = (uint8_t)(zlib ? M3G_IO_SCHEME_ZLIB : M3G_IO_SCHEME_NONE);
    m3g_io_put_le32(hdr + 1, (uint32_t)(stored + M3G_IO_SECTION_OVERHEAD));
    m3g_io_put_le32(hdr + 5, (uint32_t)data->n);
    memcpy(out->p, hdr, head);
    m3g_io_put_le32(sum, m3g_io_section_checksum(out->p, head + stored));
    memcpy(out->p + head + stored, sum, 4);
    out->n = head + stored + 4;
    return M3G_OK;
}

/* The header object (8.4) for a file of `total` bytes. */
static m3g_status make_header(writer *w, uint32_t total, wbuf *out)
{
    const char *author = w->opts->authoring_field ? w->opts->authoring_field : "";
    size_t alen = strlen(author);
    uint8_t fixed[M3G_IO_OBJECT_HEAD + M3G_IO_HEADER_FIXED];
    fixed[0] = M3G_IO_TYPE_HEADER;
    m3g_io_put_le32(fixed + 1, (uint32_t)(M3G_IO_HEADER_FIXED + alen + 1));
    fixed[5] = M3G_IO_VERSION_MAJOR;
    fixed[6] = M3G_IO_VERSION_MINOR;
    fixed[7] = w->external_count ? 1 : 0;
    m3g_io_put_le32(fixed + 8, total);
    m3g_io_put_le32(fixed + 12, total); /* ApproximateContentSize: this file is what we know */
    w->cur = NULL;
    m3g_wr_bytes(w, out, fixed, sizeof fixed);
    m3g_wr_bytes(w, out, author, alen + 1);
    return w->st;
}

static size_t header_section_size(const writer *w)
{
    const char *author = w->opts->authoring_field ? w->opts->authoring_field : "";
    return M3G_IO_SECTION_OVERHEAD + M3G_IO_OBJECT_HEAD + M3G_IO_HEADER_FIXED + strlen(author) +
           1;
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
    uint32_t index = M3G_IO_FIRST_OBJECT_INDEX;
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
        st = m3g_io_write_object(w, w->order[k]);
    if (!st && w->external_count)
        st = make_section(w, &w->ext, zlib, &esec);
    if (!st && w->objs.n)
        st = make_section(w, &w->objs, zlib, &osec);
    if (!st) {
        size_t hs = header_section_size(w);
        total = sizeof m3g_io_file_identifier + hs;
        if (esec.n > (size_t)UINT32_MAX - total || osec.n > (size_t)UINT32_MAX - total - esec.n)
            st = m3g_wr_fail_status(w, M3G_INVALID_VALUE);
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
            st = m3g_wr_fail_status(w, M3G_NO_MEMORY);
        } else {
            size_t pos = 0;
            memcpy(out, m3g_io_file_identifier, sizeof m3g_io_file_identifier);
            pos = sizeof m3g_io_file_identifier;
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
        return m3g_wr_fail(&w, M3G_NULL_POINTER, "out_data and out_size must not be NULL");
    if (root_count < 0)
        return m3g_wr_fail(&w, M3G_INVALID_VALUE, "root_count %d is negative", root_count);
    if (!roots && root_count > 0)
        return m3g_wr_fail(&w, M3G_NULL_POINTER, "roots is NULL with root_count %d", root_count);
    for (i = 0; i < root_count; i++)
        if (!roots[i])
            return m3g_wr_fail(&w, M3G_NULL_POINTER, "root %d is NULL", i);
    if (!opts) {
        m3g_writer_options_init(&defaults);
        opts = &defaults;
    }
    if (opts->compression != M3G_WRITER_RAW && opts->compression != M3G_WRITER_ZLIB)
        return m3g_wr_fail(&w, M3G_INVALID_VALUE, "unknown compression %d", (int)opts->compression);
    if (opts->zlib_level < -1 || opts->zlib_level > 9)
        return m3g_wr_fail(&w, M3G_INVALID_VALUE, "zlib level %d (must be -1..9)",
                           opts->zlib_level);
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
