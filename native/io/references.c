/*
 * references.c - ExternalReference objects (semantics 8.4, loader.h): the
 * URI rules, the cache that makes one object of each referenced file, the
 * loop and depth checks, and the nested load through the resolver.
 */
#include "loader_internal.h"

/* io_internal.h: the joining and normalising of external reference URIs. */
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

m3g_status m3g_io_read_external(file_ctx *fc, rd *r, m3g_object **out)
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
    if (m3g_rd_string(fc, r, "URI", &uri, &len))
        return M3G_IO;
    cap = (fc->uri ? strlen(fc->uri) : 0) + len + 1;
    key = m3g_alloc(cap);
    if (!key)
        return m3g_rd_fail_status(fc, M3G_NO_MEMORY, "URI",
                                  "out of memory while resolving external reference \"%s\"", uri);
    bad = m3g_io_normalise_uri(fc->uri, uri, len, key);
    if (bad) {
        m3g_free(key, cap);
        if (bad == 2)
            return m3g_rd_fail(fc, "URI",
                               "external reference \"%s\" climbs above the top file's folder",
                               uri);
        if (bad == 3)
            return m3g_rd_fail(fc, "URI",
                               "external reference \"%s\" names a folder, not a file", uri);
        return m3g_rd_fail(fc, "URI",
                           "external reference \"%s\" is not a relative path (absolute, a "
                           "scheme or drive letter, a backslash or an empty segment)",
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
            return m3g_rd_fail(fc, "URI", "reference loop through \"%s\"", sh->stack[i]);
        }
    if (fc->depth + 1 > sh->max_depth ||
        sh->stack_count >= (int)(sizeof sh->stack / sizeof sh->stack[0])) {
        m3g_free(key, cap);
        return m3g_rd_fail(fc, "URI", "external references nested deeper than %d", sh->max_depth);
    }
    if (!sh->opts || !sh->opts->resolve) {
        m3g_free(key, cap);
        return m3g_rd_fail(fc, "URI", "external reference \"%s\" and no resolver", uri);
    }
    memset(&blob, 0, sizeof blob);
    st = sh->opts->resolve(sh->opts->resolve_ctx, key, &blob);
    if (st == M3G_NO_MEMORY) {
        m3g_rd_fail_status(fc, M3G_NO_MEMORY, "URI",
                           "out of memory while resolving external reference \"%s\"", key);
        m3g_free(key, cap);
        return M3G_NO_MEMORY;
    }
    if (st != M3G_OK || (!blob.data && blob.size)) {
        if (st == M3G_OK && blob.release)
            blob.release(blob.release_ctx, blob.data, blob.size);
        m3g_rd_fail(fc, "URI", "external reference \"%s\" could not be resolved (%s)", key,
                    st != M3G_OK && sh->resolve_why && sh->resolve_why[0]
                        ? sh->resolve_why
                        : m3g_status_string(st == M3G_OK ? M3G_NULL_POINTER : st));
        m3g_free(key, cap);
        return M3G_IO;
    }
    sh->stack[sh->stack_count++] = key;
    st = m3g_io_load_data(sh, blob.data, blob.size, key, fc->depth + 1, &roots, &nroots);
    sh->stack_count--;
    if (blob.release)
        blob.release(blob.release_ctx, blob.data, blob.size);
    if (st == M3G_OK && nroots == 0) {
        m3g_rd_fail(fc, "URI", "\"%s\" holds no object", key);
        st = M3G_IO;
    }
    if (st == M3G_OK) {
        cache_entry *nc = m3g_array_grow(sh->cache, &sh->cache_cap, sh->cache_count, sizeof *nc);
        if (!nc)
            st = m3g_rd_fail_mem(fc, "URI", "caching an external reference");
        else
            sh->cache = nc;
    }
    if (st != M3G_OK) {
        m3g_loader_free_roots(roots, nroots);
        if (!sh->err_set)
            m3g_rd_fail(fc, "URI", "external reference \"%s\" failed", key);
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

void m3g_io_free_cache(shared_state *sh)
{
    int i;
    for (i = 0; i < sh->cache_count; i++) {
        m3g_free(sh->cache[i].uri, sh->cache[i].uri_cap);
        m3g_object_unref(sh->cache[i].obj);
    }
    m3g_free_array(sh->cache, (size_t)sh->cache_cap, sizeof *sh->cache);
}
