/* writer_absent.c - include/m3g/writer.h in a build without the writer
 * (M3G_WITH_WRITER=OFF): every write fails with M3G_INVALID_OPERATION and
 * says why; no file is created. The option defaults and m3g_writer_free
 * are in io_options.c, as in every build. */
#include "m3g_internal.h"

#include <m3g/writer.h>
#include <stdio.h>

static m3g_status absent(char *error, size_t error_size)
{
    if (error && error_size)
        snprintf(error, error_size, "%s",
                 "the .m3g writer is not built into this library (M3G_WITH_WRITER=OFF)");
    return M3G_INVALID_OPERATION;
}

m3g_status m3g_writer_write(m3g_object *const *roots, int root_count,
                            const m3g_writer_options *opts, uint8_t **out_data, size_t *out_size,
                            char *error, size_t error_size)
{
    (void)roots;
    (void)root_count;
    (void)opts;
    m3g_status st = absent(error, error_size);
    if (!out_data || !out_size)
        return M3G_NULL_POINTER;
    *out_data = NULL;
    *out_size = 0;
    return st;
}

m3g_status m3g_writer_write_file(const char *path, m3g_object *const *roots, int root_count,
                                 const m3g_writer_options *opts, char *error, size_t error_size)
{
    (void)roots;
    (void)root_count;
    (void)opts;
    m3g_status st = absent(error, error_size);
    return path ? st : M3G_NULL_POINTER;
}
