/*
 * resolver.c - m3g_loader_load_file: reads a file and resolves external
 * references inside its folder. The loader hands over URIs already joined to
 * the referencing file's folder and normalised relative to the top file's
 * folder (no absolute paths, schemes, backslashes, empty, "." or ".."
 * segments: uri_is_safe checks it again), asks for each once and refuses
 * loops.
 *
 * All the opening of files is here, in POSIX calls (it cross-builds for ARM
 * Linux):
 * - Only regular files are read. A named pipe, a tty or another device would
 *   block the read (and with it the caller's lock) or never end, so each file
 *   is looked at before it is opened, opened with O_NONBLOCK (an open never
 *   waits for a FIFO's writer) and checked again with fstat on the open
 *   descriptor.
 * - A reference may not lead out of the top file's folder through a symbolic
 *   link. A link whose target lies inside the folder is followed (realpath,
 *   then a prefix check on the folder's own real path); the real path is then
 *   opened component by component from a descriptor of the folder with
 *   O_NOFOLLOW, so a link put in place between the check and the open makes
 *   the open fail instead of leaving the folder.
 * The top file itself is the caller's choice and may be anywhere (a link is
 * followed); it is only required to be a regular file.
 */
#define _XOPEN_SOURCE 700 /* POSIX.1-2008 with XSI: openat, fstatat, O_NOFOLLOW, realpath */

#include "io_internal.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef PATH_MAX
#define PATH_MAX 4096
#endif
#ifdef O_SEARCH /* a folder descriptor for lookups only, where the system has it */
#define DIR_OPEN_FLAGS (O_SEARCH | O_DIRECTORY | O_CLOEXEC)
#else
#define DIR_OPEN_FLAGS (O_RDONLY | O_DIRECTORY | O_CLOEXEC)
#endif
#define FILE_OPEN_FLAGS (O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC)

/* Why the last file could not be read: the loader puts it in its message. */
#define WHY_SIZE M3G_IO_WHY_SIZE

/* struct m3g_io_file_resolver: io_internal.h */
typedef struct m3g_io_file_resolver file_resolver;

static void release_buffer(void *ctx, const uint8_t *data, size_t size)
{
    (void)ctx;
    m3g_free((void *)data, size ? size : 1);
}

static void say_errno(char *why, int err)
{
    const char *s;
    switch (err) {
    case ENOENT: s = "no such file"; break;
    case EACCES: s = "permission denied"; break;
    case ENOTDIR: s = "a part of the path is not a folder"; break;
    case ELOOP: s = "a symbolic link where none may be, or a loop of links"; break;
    case ENAMETOOLONG: s = "the path is too long"; break;
    case EMFILE:
    case ENFILE: s = "too many open files"; break;
    case EISDIR: s = "a folder, not a file"; break;
    default: snprintf(why, WHY_SIZE, "system error %d", err); return;
    }
    snprintf(why, WHY_SIZE, "%s", s);
}

/* M3G_OK for a regular file, else M3G_IO with what it is in `why`. */
static m3g_status check_regular(const struct stat *st, char *why)
{
    const char *kind;
    if (S_ISREG(st->st_mode))
        return M3G_OK;
    if (S_ISFIFO(st->st_mode))
        kind = "a named pipe (FIFO)";
    else if (S_ISCHR(st->st_mode))
        kind = "a character device (a tty?)";
    else if (S_ISBLK(st->st_mode))
        kind = "a block device";
    else if (S_ISDIR(st->st_mode))
        kind = "a folder";
    else if (S_ISSOCK(st->st_mode))
        kind = "a socket";
    else if (S_ISLNK(st->st_mode))
        kind = "a symbolic link that changed while it was opened";
    else
        kind = "of an unknown kind";
    snprintf(why, WHY_SIZE, "not a regular file: %s", kind);
    return M3G_IO;
}

/*
 * Reads the whole of an open file (at most `limit` bytes) into an
 * m3g_alloc'ed block, after checking that it is a regular file. Closes fd.
 */
static m3g_status read_fd(int fd, size_t limit, uint8_t **out, size_t *out_size, char *why)
{
    struct stat st;
    size_t n, got = 0;
    uint8_t *buf;
    int flags;
    *out = NULL;
    *out_size = 0;
    if (fstat(fd, &st) != 0) {
        say_errno(why, errno);
        close(fd);
        return M3G_IO;
    }
    if (check_regular(&st, why) != M3G_OK) {
        close(fd);
        return M3G_IO;
    }
    if (st.st_size < 0 || (uintmax_t)st.st_size > (uintmax_t)limit) {
        snprintf(why, WHY_SIZE, "larger than the allocation limit of %zu bytes", limit);
        close(fd);
        return M3G_IO;
    }
    /* O_NONBLOCK was for the open only: reads of a regular file wait */
    flags = fcntl(fd, F_GETFL);
    if (flags != -1)
        (void)fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    n = (size_t)st.st_size;
    buf = m3g_alloc(n ? n : 1);
    if (!buf) {
        close(fd);
        return M3G_NO_MEMORY;
    }
    while (got < n) {
        ssize_t r = read(fd, buf + got, n - got);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0) {
            if (r == 0)
                snprintf(why, WHY_SIZE, "the file got shorter while it was read");
            else
                say_errno(why, errno);
            close(fd);
            m3g_free(buf, n ? n : 1);
            return M3G_IO;
        }
        got += (size_t)r;
    }
    close(fd);
    *out = buf;
    *out_size = n;
    return M3G_OK;
}

/* The top file: any path the caller gives, links followed. */
m3g_status m3g_io_read_top_file(const char *path, size_t limit, uint8_t **out, size_t *out_size,
                                char *why)
{
    struct stat st;
    int fd;
    /* look before opening: a device is not even opened */
    if (stat(path, &st) != 0) {
        say_errno(why, errno);
        return M3G_IO;
    }
    if (check_regular(&st, why) != M3G_OK)
        return M3G_IO;
    fd = open(path, FILE_OPEN_FLAGS);
    if (fd < 0) {
        say_errno(why, errno);
        return M3G_IO;
    }
    return read_fd(fd, limit, out, out_size, why);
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

/* The top folder's real path and a descriptor of it, at the first reference. */
static m3g_status open_top_folder(file_resolver *fr)
{
    char *dir;
    if (fr->dir_fd >= 0)
        return M3G_OK;
    if (!fr->real_dir) {
        fr->real_dir = m3g_alloc(PATH_MAX);
        if (!fr->real_dir)
            return M3G_NO_MEMORY;
    }
    /* the folder as given, without its trailing '/' ("." when there is none) */
    dir = m3g_alloc(fr->dir_size + 2);
    if (!dir)
        return M3G_NO_MEMORY;
    if (fr->dir_size) {
        memcpy(dir, fr->dir, fr->dir_size);
        dir[fr->dir_size - 1 ? fr->dir_size - 1 : 1] = 0; /* "/" stays "/" */
    } else {
        dir[0] = '.';
        dir[1] = 0;
    }
    if (!realpath(dir, fr->real_dir)) {
        say_errno(fr->why, errno);
        m3g_free(dir, fr->dir_size + 2);
        return M3G_IO;
    }
    m3g_free(dir, fr->dir_size + 2);
    fr->real_dir_len = strlen(fr->real_dir);
    fr->dir_fd = open(fr->real_dir, DIR_OPEN_FLAGS);
    if (fr->dir_fd < 0) {
        say_errno(fr->why, errno);
        return M3G_IO;
    }
    return M3G_OK;
}

/*
 * Opens `rel` (a '/'-separated path of real names, no links, no "." or "..",
 * modified in place) below the folder dir_fd, refusing any link on the way.
 */
static int open_below(int dir_fd, char *rel, char *why)
{
    int cur = dir_fd, fd;
    char *name = rel, *slash;
    struct stat st;
    while ((slash = strchr(name, '/')) != NULL) {
        int next;
        *slash = 0;
        next = openat(cur, name, DIR_OPEN_FLAGS | O_NOFOLLOW);
        if (next < 0)
            say_errno(why, errno);
        if (cur != dir_fd)
            close(cur);
        if (next < 0)
            return -1;
        cur = next;
        name = slash + 1;
    }
    fd = -1;
    if (fstatat(cur, name, &st, AT_SYMLINK_NOFOLLOW) != 0)
        say_errno(why, errno);
    else if (check_regular(&st, why) == M3G_OK) {
        fd = openat(cur, name, FILE_OPEN_FLAGS | O_NOFOLLOW);
        if (fd < 0)
            say_errno(why, errno);
    }
    if (cur != dir_fd)
        close(cur);
    return fd;
}

m3g_status m3g_io_file_resolver_resolve(void *ctx, const char *uri, m3g_loader_blob *out)
{
    file_resolver *fr = (file_resolver *)ctx;
    size_t ulen = strlen(uri);
    size_t plen = fr->dir_size + ulen + 1;
    char *path, *real, *rel = NULL;
    uint8_t *buf;
    size_t size;
    int fd;
    m3g_status st;
    size_t limit = fr->user && fr->user->allocation_limit ? fr->user->allocation_limit
                                                          : M3G_LOADER_DEFAULT_ALLOCATION_LIMIT;
    fr->why[0] = 0;
    if (!uri_is_safe(uri))
        return M3G_INVALID_VALUE;
    st = open_top_folder(fr);
    if (st != M3G_OK) {
        if (st == M3G_IO) { /* say that it is the folder that failed */
            char folder_why[WHY_SIZE];
            memcpy(folder_why, fr->why, WHY_SIZE);
            snprintf(fr->why, WHY_SIZE, "the top file's folder: %.130s", folder_why);
        }
        return st;
    }
    path = m3g_alloc(plen);
    real = m3g_alloc(PATH_MAX);
    if (!path || !real) {
        if (path)
            m3g_free(path, plen);
        if (real)
            m3g_free(real, PATH_MAX);
        return M3G_NO_MEMORY;
    }
    memcpy(path, fr->dir, fr->dir_size);
    memcpy(path + fr->dir_size, uri, ulen + 1);
    if (!realpath(path, real)) {
        say_errno(fr->why, errno);
        st = M3G_IO;
    } else if (fr->real_dir_len == 1) { /* the folder is "/" */
        rel = real + 1;
    } else if (strncmp(real, fr->real_dir, fr->real_dir_len) == 0 &&
               (real[fr->real_dir_len] == '/' || !real[fr->real_dir_len])) {
        rel = real + fr->real_dir_len + (real[fr->real_dir_len] == '/');
    } else {
        snprintf(fr->why, WHY_SIZE, "a symbolic link leads out of the top file's folder");
        st = M3G_IO;
    }
    m3g_free(path, plen);
    if (st == M3G_OK && !rel[0]) { /* a link to the folder itself */
        snprintf(fr->why, WHY_SIZE, "not a regular file: a folder");
        st = M3G_IO;
    }
    if (st == M3G_OK) {
        fd = open_below(fr->dir_fd, rel, fr->why);
        st = fd < 0 ? M3G_IO : read_fd(fd, limit, &buf, &size, fr->why);
    }
    m3g_free(real, PATH_MAX);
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
    size_t size;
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
    memset(&fr, 0, sizeof fr);
    fr.dir_fd = -1;
    st = m3g_io_read_top_file(path, o.allocation_limit ? o.allocation_limit
                                                       : M3G_LOADER_DEFAULT_ALLOCATION_LIMIT,
                              &buf, &size, fr.why);
    if (st != M3G_OK) {
        if (error && error_size && st == M3G_NO_MEMORY)
            snprintf(error, error_size, "out of memory while reading \"%s\"", path);
        else if (error && error_size)
            snprintf(error, error_size, "cannot read \"%s\": %s", path, fr.why);
        return st == M3G_NO_MEMORY ? M3G_NO_MEMORY : M3G_IO;
    }
    if (m3g_io_file_resolver_init(&fr, path, opts) != M3G_OK) {
        m3g_free(buf, size ? size : 1);
        if (error && error_size)
            snprintf(error, error_size, "out of memory while loading \"%s\"", path);
        return M3G_NO_MEMORY;
    }
    if (!o.resolve) {
        o.resolve = m3g_io_file_resolver_resolve;
        o.resolve_ctx = &fr;
    }
    st = m3g_io_load_named(buf, size, &o, path + fr.dir_size,
                           o.resolve == m3g_io_file_resolver_resolve ? fr.why : NULL, roots,
                           root_count, error, error_size);
    m3g_io_file_resolver_fini(&fr);
    m3g_free(buf, size ? size : 1);
    return st;
}

m3g_status m3g_io_file_resolver_init(m3g_io_file_resolver *fr, const char *path,
                                     const m3g_loader_options *opts)
{
    const char *slash = strrchr(path, '/');
    memset(fr, 0, sizeof *fr);
    fr->dir_fd = -1;
    fr->dir_size = slash ? (size_t)(slash - path) + 1 : 0;
    fr->dir = m3g_alloc(fr->dir_size + 1);
    fr->user = opts;
    if (!fr->dir)
        return M3G_NO_MEMORY;
    memcpy(fr->dir, path, fr->dir_size);
    return M3G_OK;
}

const char *m3g_io_file_resolver_why(const m3g_io_file_resolver *fr)
{
    return fr->why;
}

void m3g_io_file_resolver_fini(m3g_io_file_resolver *fr)
{
    if (fr->dir_fd >= 0)
        close(fr->dir_fd);
    if (fr->real_dir)
        m3g_free(fr->real_dir, PATH_MAX);
    if (fr->dir)
        m3g_free(fr->dir, fr->dir_size + 1);
    memset(fr, 0, sizeof *fr);
    fr->dir_fd = -1;
}
