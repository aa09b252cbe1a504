/* png_absent.c - a loader without PNG decoding (M3G_WITH_PNG=OFF, no
 * libpng): a PNG file or an external reference to one fails the load with
 * M3G_IO, the message naming the missing feature. */
#include "io_internal.h"

#include <stdio.h>

m3g_status m3g_io_decode_png(const uint8_t *data, size_t size, size_t *budget, size_t limit,
                             m3g_image2d **out, char *err, size_t err_size)
{
    (void)data;
    (void)size;
    (void)budget;
    (void)limit;
    *out = NULL;
    if (err && err_size)
        snprintf(err, err_size, "%s",
                 "PNG images are not built into this library (M3G_WITH_PNG=OFF)");
    return M3G_IO;
}
