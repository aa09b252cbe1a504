/*
 * reader.c - the loader's failures, allocation budget and byte reader
 * (loader_internal.h): every field of the basic types (8.1) is read and
 * checked here, and every failure is placed and recorded here.
 */
#include "loader_internal.h"

#include <stdarg.h>
#include <stdio.h>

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

m3g_status m3g_rd_fail(file_ctx *fc, const char *field, const char *fmt, ...)
{
    va_list ap;
    m3g_status st;
    va_start(ap, fmt);
    st = failv(fc, M3G_IO, field, fmt, ap);
    va_end(ap);
    return st;
}

m3g_status m3g_rd_fail_status(file_ctx *fc, m3g_status st, const char *field, const char *fmt,
                              ...)
{
    va_list ap;
    va_start(ap, fmt);
    st = failv(fc, st, field, fmt, ap);
    va_end(ap);
    return st;
}

m3g_status m3g_rd_fail_mem(file_ctx *fc, const char *field, const char *what)
{
    return m3g_rd_fail_status(fc, M3G_NO_MEMORY, field, "out of memory while %s", what);
}

m3g_status m3g_rd_refused(file_ctx *fc, m3g_status st, const char *field)
{
    if (st == M3G_NO_MEMORY) {
        const char *type = fc->type_name ? fc->type_name : "object";
        if (field && strcmp(field, type) == 0) /* the create call itself */
            field = NULL;
        return m3g_rd_fail_status(fc, M3G_NO_MEMORY, field,
                                  "out of memory while building the %s", type);
    }
    return m3g_rd_fail(fc, field, "value refused (%s)", m3g_status_string(st));
}

m3g_status m3g_rd_charge(file_ctx *fc, const char *field, size_t bytes)
{
    shared_state *sh = fc->sh;
    if (bytes > sh->limit || sh->used > sh->limit - bytes)
        return m3g_rd_fail(fc, field, "needs %zu bytes, over the allocation limit of %zu",
                           bytes, sh->limit);
    sh->used += bytes;
    return M3G_OK;
}

m3g_status m3g_rd_check(file_ctx *fc, rd *r, const char *field, size_t bytes)
{
    if (m3g_rd_left(r) < bytes)
        return m3g_rd_fail(fc, field, "object data ends early (%zu bytes needed, %zu left)",
                           bytes, m3g_rd_left(r));
    return M3G_OK;
}

m3g_status m3g_rd_need(file_ctx *fc, rd *r, const char *field, size_t bytes)
{
    if (m3g_rd_check(fc, r, field, bytes))
        return M3G_IO;
    if (r->pos + bytes > r->have && m3g_io_rd_resident(fc, r))
        return M3G_IO;
    return M3G_OK;
}

m3g_status m3g_rd_bulk(file_ctx *fc, rd *r, uint8_t *dst, size_t len)
{
    size_t k = r->have > r->pos ? r->have - r->pos : 0;
    if (k > len)
        k = len;
    memcpy(dst, r->p + r->pos, k);
    r->pos += k;
    if (k < len && m3g_io_rd_inflate(fc, r, dst + k, len - k))
        return M3G_IO;
    return M3G_OK;
}

m3g_status m3g_rd_need_count(file_ctx *fc, rd *r, const char *field, uint32_t count, size_t each)
{
    if (each && (size_t)count > m3g_rd_left(r) / each)
        return m3g_rd_fail(fc, field, "count %u does not fit in the %zu bytes left", count,
                           m3g_rd_left(r));
    return M3G_OK;
}

m3g_status m3g_rd_bad_float(file_ctx *fc, const char *field, uint32_t u)
{
    return m3g_rd_fail(fc, field, "float is %s (0x%08X)",
                       ((u >> 23) & 0xFF) == 0xFF ? "NaN or infinite" : "denormal or -0", u);
}

m3g_status m3g_rd_floats(file_ctx *fc, rd *r, const char *field, float *out, int n)
{
    int i;
    for (i = 0; i < n; i++)
        if (m3g_rd_f32(fc, r, field, &out[i]))
            return M3G_IO;
    return M3G_OK;
}

m3g_status m3g_rd_bool(file_ctx *fc, rd *r, const char *field, int *out)
{
    uint8_t b;
    if (m3g_rd_u8(fc, r, field, &b))
        return M3G_IO;
    if (b > 1)
        return m3g_rd_fail(fc, field, "boolean is %u (must be 0 or 1)", b);
    *out = b;
    return M3G_OK;
}

m3g_status m3g_rd_rgb(file_ctx *fc, rd *r, const char *field, uint32_t *out)
{
    if (m3g_rd_need(fc, r, field, 3))
        return M3G_IO;
    *out = m3g_io_get_rgb(r->p + r->pos);
    r->pos += 3;
    return M3G_OK;
}

m3g_status m3g_rd_rgba(file_ctx *fc, rd *r, const char *field, uint32_t *out)
{
    if (m3g_rd_need(fc, r, field, 4))
        return M3G_IO;
    *out = m3g_io_get_rgba(r->p + r->pos);
    r->pos += 4;
    return M3G_OK;
}

m3g_status m3g_rd_string(file_ctx *fc, rd *r, const char *field, const char **out, size_t *len)
{
    const uint8_t *end;
    if (m3g_rd_streamed(r) && m3g_io_rd_resident(fc, r))
        return M3G_IO;
    end = memchr(r->p + r->pos, 0, m3g_rd_left(r));
    if (!end)
        return m3g_rd_fail(fc, field, "string is not terminated inside the object");
    *out = (const char *)(r->p + r->pos);
    *len = (size_t)(end - (r->p + r->pos));
    r->pos += *len + 1;
    return M3G_OK;
}

m3g_status m3g_rd_ref_entry(file_ctx *fc, rd *r, const char *field, m3g_class_id want,
                            int allow_null, int weak, entry **out)
{
    uint32_t idx;
    entry *e;
    if (m3g_rd_u32(fc, r, field, &idx))
        return M3G_IO;
    *out = NULL;
    if (idx == M3G_IO_NULL_INDEX) {
        if (!allow_null)
            return m3g_rd_fail(fc, field, "null reference where an object is required");
        return M3G_OK;
    }
    if (idx >= (uint32_t)fc->object_index)
        return m3g_rd_fail(fc, field, "index %u does not refer to an earlier object (this is %d)",
                           idx, fc->object_index);
    e = &fc->objs[idx - 1];
    if (!e->obj)
        return m3g_rd_fail(fc, field, "index %u is the header, not a %s", idx,
                           m3g_io_class_name(want));
    if (!m3g_object_is_instance(e->obj, want))
        return m3g_rd_fail(fc, field, "index %u is a %s, not a %s", idx,
                           m3g_io_class_name(m3g_object_get_class(e->obj)),
                           m3g_io_class_name(want));
    if (!weak)
        e->referenced = 1;
    *out = e;
    return M3G_OK;
}

static m3g_status ref_object(file_ctx *fc, rd *r, const char *field, m3g_class_id want,
                             int allow_null, int weak, m3g_object **out)
{
    entry *e = NULL;
    m3g_status st = m3g_rd_ref_entry(fc, r, field, want, allow_null, weak, &e);
    *out = e ? e->obj : NULL;
    return st;
}

m3g_status m3g_rd_ref(file_ctx *fc, rd *r, const char *field, m3g_class_id want, int allow_null,
                      m3g_object **out)
{
    return ref_object(fc, r, field, want, allow_null, 0, out);
}

m3g_status m3g_rd_weak_ref(file_ctx *fc, rd *r, const char *field, m3g_class_id want,
                           m3g_object **out)
{
    return ref_object(fc, r, field, want, 1, 1, out);
}
