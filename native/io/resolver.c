/*
 * resolver.c - m3g_loader_load_file: reads a file and resolves external
 * references inside its folder. The loader hands over URIs already joined to
 * the referencing file's folder and normalised relative to the top file's
 * folder (no absolute paths, schemes, backslashes, empty, "." or ".."
 * segments: uri_is_safe checks it again), asks for each once and refuses
 * loops.
 */
#include "io_internal.h"

#include <stdio.h>

typedef struct file_resolver {
    char *dir; /* with a trailing '/' (or empty) */
    size_t dir_size;
    const m3g_loader_options *user;
} file_resolver;

static void release_buffer(void *ctx, const uint8_t *data, size_t size)
{
    (void)ctx;
    m3g_free((void *)data, size ? size : 1);
}

/* Reads a whole file into an m3g_alloc'ed block (at most `limit` bytes). */
static m3g_status read_file(const char *path, size_t limit, uint8_t **out, size_t *out_size)
{
    FILE *f = fopen(path, "rb");
    long n;
    uint8_t *buf;
    *out = NULL;
    *out_size = 0;
    if (!f)
        return M3G_IO;
    if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0 ||
        (unsigned long)n > limit) {
        fclose(f);
        return M3G_IO;
    }
    buf = m3g_alloc(n ? (size_t)n : 1);
    if (!buf) {
        fclose(f);
        return M3G_NO_MEMORY;
    }
    if (n && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        fclose(f);
        m3g_free(buf, n ? (size_t)n : 1);
        return M3G_IO;
    }
    fclose(f);
    *out = buf;
    *out_size = (size_t)n;
    return M3G_OK;
}

static int uri_is_safe(const char *uri)
{
    const char *p = uri;
    if (!*uri || uri[0] == '/' || uri[0] == '\\')
        return 0;
    if (strchr(uri, ':')) /* schemes, drive letters */
        return 0;
    if (strchr(uri, '\\'))
        return 0;
    while (*p) {
        const char *e = strchr(p, '/');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        if ((len == 2 && p[0] == '.' && p[1] == '.') || (len == 1 && p[0] == '.'))
            return 0;
        if (len == 0) /* "//" or a trailing '/' */
            return 0;
        p += len;
        if (*p == '/')
            p++;
    }
    return 1;
}

static m3g_status resolve_file(void *ctx, const char *uri, m3g_loader_blob *out)
{
    file_resolver *fr = (file_resolver *)ctx;
    size_t ulen = strlen(uri);
    size_t plen = fr->dir_size + ulen + 1;
    char *path;
    uint8_t *buf;
    size_t size;
    m3g_status st;
    size_t limit = fr->user && fr->user->allocation_limit ? fr->user->allocation_limit
                                                          : M3G_LOADER_DEFAULT_ALLOCATION_LIMIT;
    if (!uri_is_safe(uri))
        return M3G_INVALID_VALUE;
    path = m3g_alloc(plen);
    if (!path)
        return M3G_NO_MEMORY;
    memcpy(path, fr->dir, fr->dir_size);
    memcpy(path + fr->dir_size, uri, ulen + 1);
    st = read_file(path, limit, &buf, &size);
    m3g_free(path, plen);
    if (st != M3G_OK)
        return st;
    out->data = buf;
    out->size = size;
    out->release = release_buffer;
    out->release_ctx = NULL;
    return M3G_OK;
}

m3g_status m3g_loader_load_file(const char *path, const m3g_loader_options *opts,
                                m3g_object ***roots, int *root_count, char *error,
                                size_t error_size)
{
    file_resolver fr;
    m3g_loader_options o;
    uint8_t *buf;
    size_t size, plen;
    const char *slash;
    m3g_status st;
    if (error && error_size)
        error[0] = 0;
    if (!roots || !root_count)
        return M3G_NULL_POINTER;
    *roots = NULL;
    *root_count = 0;
    if (!path)
        return M3G_NULL_POINTER;
    if (opts)
        o = *opts;
    else
        m3g_loader_options_init(&o);
    st = read_file(path, o.allocation_limit ? o.allocation_limit
                                            : M3G_LOADER_DEFAULT_ALLOCATION_LIMIT,
                   &buf, &size);
    if (st != M3G_OK) {
        if (error && error_size && st == M3G_NO_MEMORY)
            snprintf(error, error_size, "out of memory while reading \"%s\"", path);
        else if (error && error_size)
            snprintf(error, error_size,
                     "cannot read \"%s\" (missing, unreadable or over the allocation limit)",
                     path);
        return st == M3G_NO_MEMORY ? M3G_NO_MEMORY : M3G_IO;
    }
    plen = strlen(path);
    slash = strrchr(path, '/');
    fr.dir_size = slash ? (size_t)(slash - path) + 1 : 0;
    fr.dir = m3g_alloc(fr.dir_size + 1);
    fr.user = opts;
    if (!fr.dir) {
        m3g_free(buf, size ? size : 1);
        if (error && error_size)
            snprintf(error, error_size, "out of memory while loading \"%s\"", path);
        return M3G_NO_MEMORY;
    }
    memcpy(fr.dir, path, fr.dir_size);
    (void)plen;
    if (!o.resolve) {
        o.resolve = resolve_file;
        o.resolve_ctx = &fr;
    }
    st = m3g_io_load_named(buf, size, &o, path + fr.dir_size, roots, root_count, error,
                           error_size);
    m3g_free(fr.dir, fr.dir_size + 1);
    m3g_free(buf, size ? size : 1);
    return st;
}
