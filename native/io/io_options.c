/* io_options.c - the loader.h and writer.h calls every build has, with or
 * without the loader and the writer (M3G_WITH_LOADER, M3G_WITH_WRITER):
 * option defaults and releasing what a call returned. */
#include "m3g_internal.h"

#include <m3g/loader.h>
#include <m3g/writer.h>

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
