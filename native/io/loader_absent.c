/* loader_absent.c - include/m3g/loader.h in a build without the loader
 * (M3G_WITH_LOADER=OFF): every load fails with M3G_IO (what Loader.load's
 * IOException stands for) and says why. The option defaults and
 * m3g_loader_free_roots are in io_options.c, as in every build. */
#include "m3g_internal.h"

#include <m3g/loader.h>
#include <stdio.h>

static m3g_status absent(m3g_object ***roots, int *root_count, char *error, size_t error_size)
{
    if (error && error_size)
        snprintf(error, error_size, "%s",
                 "the .m3g loader is not built into this library (M3G_WITH_LOADER=OFF)");
    if (!roots || !root_count)
        return M3G_NULL_POINTER;
    *roots = NULL;
    *root_count = 0;
    return M3G_IO;
}

m3g_status m3g_loader_load(const uint8_t *data, size_t size, const m3g_loader_options *opts,
                           m3g_object ***roots, int *root_count, char *error, size_t error_size)
{
    (void)data;
    (void)size;
    (void)opts;
    return absent(roots, root_count, error, error_size);
}

m3g_status m3g_loader_load_file(const char *path, const m3g_loader_options *opts,
                                m3g_object ***roots, int *root_count, char *error,
                                size_t error_size)
{
    (void)path;
    (void)opts;
    return absent(roots, root_count, error, error_size);
}
