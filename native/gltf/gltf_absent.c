/* gltf_absent.c - include/m3g/gltf.h in a build without the importer
 * (M3G_WITH_GLTF=OFF, e.g. the small ARM builds): every import fails. */
#include <m3g/gltf.h>

#include <stdio.h>
#include <string.h>

static const char k_absent[] = "glTF import is not built into this library (M3G_WITH_GLTF=OFF)";

void m3g_gltf_options_init(m3g_gltf_options *opts)
{
    if (!opts)
        return;
    memset(opts, 0, sizeof *opts);
    m3g_loader_options_init(&opts->loader);
}

int m3g_gltf_available(void)
{
    return 0;
}

static m3g_status absent(m3g_object ***roots, int *root_count, m3g_gltf_summary *summary,
                         char *error, size_t error_size)
{
    if (error && error_size)
        snprintf(error, error_size, "%s", k_absent);
    if (summary)
        memset(summary, 0, sizeof *summary);
    if (!roots || !root_count)
        return M3G_NULL_POINTER;
    *roots = NULL;
    *root_count = 0;
    return M3G_IO;
}

m3g_status m3g_gltf_import(const uint8_t *data, size_t size, const m3g_gltf_options *opts,
                           m3g_object ***roots, int *root_count, m3g_gltf_summary *summary,
                           char *error, size_t error_size)
{
    (void)data;
    (void)size;
    (void)opts;
    return absent(roots, root_count, summary, error, error_size);
}

m3g_status m3g_gltf_import_file(const char *path, const m3g_gltf_options *opts,
                                m3g_object ***roots, int *root_count, m3g_gltf_summary *summary,
                                char *error, size_t error_size)
{
    (void)path;
    (void)opts;
    return absent(roots, root_count, summary, error, error_size);
}
