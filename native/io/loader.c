/*
 * loader.c - the .m3g file reader (semantics section 8): file identifier,
 * sections (zlib, Adler-32), the header object, the object table, and the
 * entry points. The objects themselves are read in load_objects.c, external
 * references in references.c, the basic types in reader.c.
 */
#include "loader_internal.h"

#include <stdio.h>
#include <zlib.h>

/* ---- section data ----------------------------------------------------------------
 *
 * The object data of one section, handed out object by object. A raw
 * section's bytes are read in place. A zlib section is inflated while it is
 * parsed, into a window that holds at least the current object: the loader
 * holds the largest object, not the whole inflated section (issue 14). The
 * budget is still charged with the whole UncompressedLength for the
 * section's time, so that the allocation limit refuses the same files.
 */

#define WINDOW_CHUNK ((size_t)32 * 1024) /* inflated per refill at least */

typedef struct section_in {
    const uint8_t *p; /* raw: the stored bytes; zlib: the window */
    size_t n;         /* bytes valid at p */
    size_t pos;       /* next unread byte at p */
    size_t total;     /* the section's object bytes (UncompressedLength) */
    size_t dropped;   /* zlib: bytes handed out and dropped before p */
    int zlib;
    int zlib_started; /* zs needs inflateEnd */
    int ended;        /* zlib: Z_STREAM_END seen */
    z_stream zs;
    uint8_t *buf; /* the window (p), cap bytes */
    size_t cap;
    int bulk; /* the current object's pixels went past the window (m3g_io_rd_inflate) */
} section_in;

static size_t sec_left(const section_in *s)
{
    return s->total - s->dropped - s->pos;
}

static m3g_status sec_corrupt(file_ctx *fc, const section_in *s)
{
    return m3g_rd_fail(fc, "Objects", "zlib data is corrupt or truncated (%s)",
                       s->zs.msg ? s->zs.msg : "inflate error");
}

static m3g_status sec_open_zlib(file_ctx *fc, section_in *s, const uint8_t *src, size_t n,
                                size_t total)
{
    int zr;
    memset(s, 0, sizeof *s);
    s->zlib = 1;
    s->total = total;
    s->zs.zalloc = m3g_io_zalloc;
    s->zs.zfree = m3g_io_zfree;
    zr = inflateInit(&s->zs);
    if (zr == Z_MEM_ERROR)
        return m3g_rd_fail_mem(fc, "Objects", "starting zlib");
    if (zr != Z_OK)
        return m3g_rd_fail(fc, "Objects", "zlib could not start (%d)", zr);
    s->zlib_started = 1;
    s->zs.next_in = (Bytef *)src;
    s->zs.avail_in = (uInt)n;
    return M3G_OK;
}

static void sec_close(section_in *s)
{
    if (s->zlib_started)
        inflateEnd(&s->zs);
    if (s->buf)
        m3g_free(s->buf, s->cap);
    s->zlib_started = 0;
    s->buf = NULL;
    s->cap = 0;
}

/* Inflates into buf + n until n >= want (never past the declared total). */
static m3g_status sec_inflate(file_ctx *fc, section_in *s, uint8_t *buf, size_t cap,
                              size_t *n, size_t want)
{
    while (*n < want) {
        size_t room = cap - *n, rest = s->total - s->dropped - *n;
        int zr;
        if (room > rest)
            room = rest;
        if (s->ended)
            return m3g_rd_fail(fc, "UncompressedLength", "decompressed to %zu bytes, %zu declared",
                               s->dropped + *n, s->total);
        s->zs.next_out = buf + *n;
        s->zs.avail_out = (uInt)room;
        zr = inflate(&s->zs, Z_NO_FLUSH);
        *n += room - s->zs.avail_out;
        if (zr == Z_STREAM_END)
            s->ended = 1;
        else if (zr == Z_MEM_ERROR)
            return m3g_rd_fail_mem(fc, "Objects", "decompressing the section");
        else if (zr != Z_OK && !(zr == Z_BUF_ERROR && s->zs.avail_out < room))
            return sec_corrupt(fc, s); /* corrupt, or no progress: the input ran out */
    }
    return M3G_OK;
}

/* Makes `want` bytes (at most sec_left) readable at s->p + s->pos. */
static m3g_status sec_need(file_ctx *fc, section_in *s, size_t want)
{
    size_t keep = s->n - s->pos, target;
    uint8_t *buf = s->buf;
    if (keep >= want)
        return M3G_OK;
    /* The window: the object, or a chunk of the rest when that is more;
     * shrunk again after a large object. */
    target = s->total - s->dropped - s->pos;
    if (target > WINDOW_CHUNK)
        target = WINDOW_CHUNK;
    if (target < want)
        target = want;
    if (s->cap < want || s->cap > 2 * target) {
        buf = m3g_alloc(target);
        if (!buf)
            return m3g_rd_fail_mem(fc, "UncompressedLength", "allocating the section buffer");
        if (keep)
            memcpy(buf, s->p + s->pos, keep);
        if (s->buf)
            m3g_free(s->buf, s->cap);
        s->buf = buf;
        s->cap = target;
    } else if (keep && s->pos) {
        memmove(buf, buf + s->pos, keep);
    }
    s->dropped += s->pos;
    s->pos = 0;
    s->p = buf;
    s->n = keep;
    return sec_inflate(fc, s, buf, s->cap, &s->n, want);
}

/* After the last object: the stream must end there, with no bytes after it. */
static m3g_status sec_finish(file_ctx *fc, section_in *s)
{
    uint8_t extra;
    int zr = Z_STREAM_END;
    if (!s->ended) {
        s->zs.next_out = &extra;
        s->zs.avail_out = 1;
        zr = inflate(&s->zs, Z_FINISH);
        if (zr == Z_MEM_ERROR)
            return m3g_rd_fail_mem(fc, "Objects", "decompressing the section");
        if (s->zs.avail_out == 0)
            return m3g_rd_fail(fc, "UncompressedLength",
                               "the data decompresses to more than the declared %zu bytes",
                               s->total);
    }
    if (zr != Z_STREAM_END)
        return sec_corrupt(fc, s);
    s->ended = 1;
    if (s->zs.avail_in != 0)
        return m3g_rd_fail(fc, "Objects", "%u bytes after the end of the zlib stream",
                           (unsigned)s->zs.avail_in);
    return M3G_OK;
}

/* An object failed in a zlib section. Inflating the whole section first
 * would have found a bad stream before any object: when the rest of the
 * stream is bad, its failure is the one reported, placed at the section. */
static void sec_check_rest(file_ctx *fc, section_in *s)
{
    uint8_t scratch[1024];
    char msg[256];
    shared_state *sh = fc->sh;
    char *err = sh->err;
    size_t err_size = sh->err_size;
    int err_set = sh->err_set;
    m3g_status status = sh->status, st = M3G_OK;
    if (!s->zlib_started)
        return;
    msg[0] = 0;
    sh->err = msg; /* record the probe's failure aside */
    sh->err_size = sizeof msg;
    sh->err_set = 0;
    sh->status = M3G_OK;
    fc->object_index = 0;
    fc->type_name = NULL;
    while (st == M3G_OK && s->total - s->dropped - s->n > 0) {
        size_t rest;
        s->dropped += s->n;
        s->n = s->pos = 0;
        rest = s->total - s->dropped;
        st = sec_inflate(fc, s, scratch, sizeof scratch, &s->n,
                         rest < sizeof scratch ? rest : sizeof scratch);
    }
    if (st == M3G_OK)
        st = sec_finish(fc, s);
    sh->err = err;
    sh->err_size = err_size;
    if (st == M3G_OK) {
        sh->err_set = err_set;
        sh->status = status;
    } else if (err && err_size) {
        snprintf(err, err_size, "%s", msg);
    }
}

/* ---- objects ------------------------------------------------------------------- */

static m3g_status rd_header(file_ctx *fc, rd *r, size_t file_size)
{
    uint8_t major, minor;
    int has_ext;
    uint32_t total, approx;
    const char *author;
    size_t len;
    if (m3g_rd_u8(fc, r, "VersionNumber", &major) || m3g_rd_u8(fc, r, "VersionNumber", &minor))
        return M3G_IO;
    if (major != M3G_IO_VERSION_MAJOR || minor != M3G_IO_VERSION_MINOR)
        return m3g_rd_fail(fc, "VersionNumber",
                           "file format version %u.%u is not supported (only 1.0)", major, minor);
    if (m3g_rd_bool(fc, r, "hasExternalReferences", &has_ext) ||
        m3g_rd_u32(fc, r, "TotalFileSize", &total) ||
        m3g_rd_u32(fc, r, "ApproximateContentSize", &approx) ||
        m3g_rd_string(fc, r, "AuthoringField", &author, &len))
        return M3G_IO;
    if ((size_t)total != file_size && !M3G_IO_FUZZING)
        return m3g_rd_fail(fc, "TotalFileSize", "header says %u bytes, the file has %zu", total,
                           file_size);
    return M3G_OK;
}

static m3g_status add_entry(file_ctx *fc, m3g_object *obj, int external)
{
    entry *e, *ne = m3g_array_grow(fc->objs, &fc->cap, fc->count, sizeof *ne);
    if (!ne) {
        if (obj)
            m3g_object_unref(obj);
        return m3g_rd_fail_mem(fc, NULL, "adding the object to the object table");
    }
    fc->objs = ne;
    e = &fc->objs[fc->count++];
    memset(e, 0, sizeof *e);
    e->obj = obj;
    e->external = (uint8_t)external;
    return M3G_OK;
}

static m3g_status rd_objects(file_ctx *fc, section_in *s, size_t file_size)
{
    int in_section = 0;
    size_t left;
    while ((left = sec_left(s)) > 0) {
        uint8_t type;
        uint32_t len;
        const uint8_t *p;
        rd r;
        m3g_object *obj = NULL;
        m3g_status st;
        int streamed;
        fc->object_index = fc->count + 1;
        fc->type_name = NULL;
        if (left < M3G_IO_OBJECT_HEAD)
            return m3g_rd_fail(fc, "object header", "%zu bytes left, an object needs 5", left);
        if (sec_need(fc, s, M3G_IO_OBJECT_HEAD))
            return M3G_IO;
        p = s->p + s->pos;
        type = p[0];
        len = m3g_io_get_le32(p + 1);
        fc->type_name = m3g_io_type_name(type);
        if (len > left - M3G_IO_OBJECT_HEAD)
            return m3g_rd_fail(fc, "Length", "length %u runs past the section (%zu bytes left)",
                               len, left - M3G_IO_OBJECT_HEAD);
        /* A large image in a zlib section streams: its pixels are inflated
         * into the image, not held in the window too. */
        streamed = s->zlib && type == M3G_CLASS_IMAGE2D && len > WINDOW_CHUNK;
        if (sec_need(fc, s, M3G_IO_OBJECT_HEAD + (streamed ? WINDOW_CHUNK : (size_t)len)))
            return M3G_IO;
        r.p = s->p + s->pos + M3G_IO_OBJECT_HEAD;
        r.n = len;
        r.pos = 0;
        r.have = s->n - s->pos - M3G_IO_OBJECT_HEAD;
        if (r.have > len)
            r.have = len;
        r.src = r.have < len ? s : NULL;
        if (fc->section == 0 && (type != M3G_IO_TYPE_HEADER || in_section > 0))
            return m3g_rd_fail(fc, NULL, "section 0 must hold only the header");
        if (fc->section > 0 && type == M3G_IO_TYPE_HEADER)
            return m3g_rd_fail(fc, NULL, "a header outside section 0");
        if (type == M3G_IO_TYPE_HEADER)
            st = rd_header(fc, &r, file_size);
        else if (type == M3G_IO_TYPE_EXTERNAL_REFERENCE)
            st = m3g_io_read_external(fc, &r, &obj);
        else if (type >= 1 && type <= M3G_IO_LAST_SCENE_TYPE)
            st = m3g_io_read_object(fc, &r, type, &obj);
        else
            return m3g_rd_fail(fc, "ObjectType", "unknown object type %u", type);
        if (st != M3G_OK)
            return m3g_rd_fail(fc, NULL, "bad object"); /* message already set */
        if (r.pos != r.n) {
            if (obj)
                m3g_object_unref(obj);
            return m3g_rd_fail(fc, "Length", "object is %u bytes, its fields take %zu", len,
                               r.pos);
        }
        if (type == M3G_IO_TYPE_HEADER)
            fc->header_seen = 1;
        if (add_entry(fc, obj, type == M3G_IO_TYPE_EXTERNAL_REFERENCE))
            return M3G_IO;
        in_section++;
        if (s->bulk) /* the stream is at the object's end already, the window empty */
            s->bulk = 0;
        else
            s->pos += M3G_IO_OBJECT_HEAD + (size_t)len;
    }
    return M3G_OK;
}

m3g_status m3g_io_rd_resident(file_ctx *fc, rd *r)
{
    section_in *s = r->src;
    if (!s)
        return M3G_OK;
    /* Unreachable: the one streamed reader (Image2D) reads nothing after its
     * pixels; say so rather than read a window that was given up. */
    if (s->bulk)
        return m3g_rd_fail(fc, NULL, "object read on after its streamed pixels");
    /* The object starts at s->pos: the window grows to all of it. */
    if (sec_need(fc, s, M3G_IO_OBJECT_HEAD + r->n))
        return M3G_IO;
    r->p = s->p + s->pos + M3G_IO_OBJECT_HEAD;
    r->have = r->n;
    r->src = NULL;
    return M3G_OK;
}

m3g_status m3g_io_rd_inflate(file_ctx *fc, rd *r, uint8_t *dst, size_t len)
{
    section_in *s = r->src;
    size_t got = 0;
    /* The window ends where the resident part of the object does: drop it
     * all, then inflate the rest straight into dst. */
    s->dropped += s->n;
    s->n = s->pos = 0;
    s->p = s->buf;
    s->bulk = 1;
    if (sec_inflate(fc, s, dst, len, &got, len))
        return M3G_IO;
    s->dropped += got;
    r->pos += len;
    r->have = r->pos;
    return M3G_OK;
}

/* The objects of a raw section (in place) or a zlib one (inflated as read). */
static m3g_status rd_section(file_ctx *fc, int scheme, const uint8_t *stored, size_t stored_n,
                             size_t ulen, size_t file_size)
{
    section_in s;
    m3g_status st;
    if (scheme == M3G_IO_SCHEME_NONE) {
        memset(&s, 0, sizeof s);
        s.p = stored;
        s.n = s.total = stored_n;
        return rd_objects(fc, &s, file_size);
    }
    /* Charged for the section's time, as the whole inflated section was. */
    if (ulen && m3g_rd_charge(fc, "UncompressedLength", ulen))
        return M3G_IO;
    st = sec_open_zlib(fc, &s, stored, stored_n, ulen);
    if (st == M3G_OK) {
        st = rd_objects(fc, &s, file_size);
        if (st == M3G_OK) {
            fc->object_index = 0; /* the stream's failure is the section's */
            fc->type_name = NULL;
            st = sec_finish(fc, &s);
        }
        else
            sec_check_rest(fc, &s);
    }
    sec_close(&s);
    fc->sh->used -= ulen;
    return st;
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

/* ---- files --------------------------------------------------------------------- */

static m3g_status load_m3g(file_ctx *fc, const uint8_t *data, size_t size)
{
    size_t pos = sizeof m3g_io_file_identifier;
    fc->section = -1;
    if (size < pos || memcmp(data, m3g_io_file_identifier, pos) != 0)
        return m3g_rd_fail(fc, NULL, "not a .m3g file (bad file identifier)");
    if (size == pos)
        return m3g_rd_fail(fc, NULL, "no sections after the file identifier");
    fc->section = 0;
    while (pos < size) {
        uint8_t scheme;
        uint32_t total, ulen, sum;
        const uint8_t *stored;
        size_t stored_n;
        m3g_status st;
        fc->object_index = 0;
        fc->type_name = NULL;
        if (size - pos < M3G_IO_SECTION_OVERHEAD)
            return m3g_rd_fail(fc, NULL, "section header ends early (%zu bytes left)", size - pos);
        scheme = data[pos];
        total = m3g_io_get_le32(data + pos + 1);
        ulen = m3g_io_get_le32(data + pos + 5);
        if (scheme != M3G_IO_SCHEME_NONE && scheme != M3G_IO_SCHEME_ZLIB)
            return m3g_rd_fail(fc, "CompressionScheme", "unknown compression scheme %u", scheme);
        if (total < M3G_IO_SECTION_OVERHEAD || total > size - pos)
            return m3g_rd_fail(fc, "TotalSectionLength", "length %u does not fit (%zu bytes left)",
                               total, size - pos);
        stored = data + pos + M3G_IO_SECTION_HEAD;
        stored_n = total - M3G_IO_SECTION_OVERHEAD;
        sum = m3g_io_get_le32(data + pos + total - 4);
        if (m3g_io_section_checksum(data + pos, total - 4) != sum && !M3G_IO_FUZZING)
            return m3g_rd_fail(fc, "Checksum", "Adler-32 checksum mismatch");
        if (scheme == M3G_IO_SCHEME_NONE && ulen != stored_n)
            return m3g_rd_fail(fc, "UncompressedLength", "%u declared, %zu stored", ulen, stored_n);
        if (fc->section == 0 && scheme != M3G_IO_SCHEME_NONE)
            return m3g_rd_fail(fc, "CompressionScheme", "section 0 must not be compressed");
        /* An empty zlib section (exporters write them) must still be a
         * whole zlib stream that inflates to nothing. */
        st = rd_section(fc, scheme, stored, stored_n, ulen, size);
        if (st != M3G_OK)
            return M3G_IO;
        if (fc->section == 0 && !fc->header_seen) {
            fc->object_index = 0;
            return m3g_rd_fail(fc, NULL, "section 0 does not hold the header");
        }
        pos += total;
        fc->section++;
    }
    return M3G_OK;
}

m3g_status m3g_io_load_data(shared_state *sh, const uint8_t *data, size_t size, const char *uri,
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
            return m3g_rd_fail_status(&fc, st == M3G_NO_MEMORY ? M3G_NO_MEMORY : M3G_IO, NULL,
                                      "PNG image: %s", msg);
        }
        out = m3g_alloc(sizeof *out);
        if (!out) {
            m3g_object_unref(M3G_OBJECT(img));
            return m3g_rd_fail_mem(&fc, NULL, "returning the PNG image");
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
        return m3g_rd_fail_mem(&fc, NULL, "returning the root objects");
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

static void free_shared(shared_state *sh)
{
    int i;
    uint32_t k;
    m3g_io_free_cache(sh);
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
    st = m3g_io_load_data(&sh, data, size, NULL, 0, &out, &n);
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
