/* format.c - the .m3g format facts the loader and the writer share (format.h). */
#include "format.h"

#include <stdlib.h>
#include <zlib.h>

const uint8_t m3g_io_file_identifier[12] = {0xAB, 0x4A, 0x53, 0x52, 0x31, 0x38,
                                            0x34, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};

/* Each table row's ObjectType is its class id (format.h). */
#define X(type, cls, name, part, stem) _Static_assert(type == cls, name " type is its class id");
M3G_IO_OBJECT_TYPES(X)
#undef X

const char *m3g_io_class_name(m3g_class_id id)
{
    switch (id) {
#define X(type, cls, name, part, stem)                                                     \
    case cls: return name;
        M3G_IO_OBJECT_TYPES(X)
#undef X
    case M3G_CLASS_OBJECT3D: return "Object3D";
    case M3G_CLASS_TRANSFORMABLE: return "Transformable";
    case M3G_CLASS_NODE: return "Node";
    case M3G_CLASS_INDEX_BUFFER: return "IndexBuffer";
    }
    return "?";
}

const char *m3g_io_type_name(unsigned type)
{
    if (type == M3G_IO_TYPE_HEADER)
        return "Header";
    if (type == M3G_IO_TYPE_EXTERNAL_REFERENCE)
        return "ExternalReference";
    if (type >= 1 && type <= M3G_IO_LAST_SCENE_TYPE)
        return m3g_io_class_name((m3g_class_id)type);
    return "reserved type";
}

uint32_t m3g_io_section_checksum(const uint8_t *p, size_t n)
{
    return (uint32_t)adler32(adler32(0L, Z_NULL, 0), p, (uInt)n);
}

void *m3g_io_zalloc(void *opaque, unsigned items, unsigned size)
{
    size_t n = (size_t)items * size;
    size_t *b;
    (void)opaque;
    if (size && n / size != items)
        return NULL;
    b = m3g_alloc(n + sizeof(size_t) * 2);
    if (!b)
        return NULL;
    b[0] = n;
    return b + 2;
}

void m3g_io_zfree(void *opaque, void *p)
{
    (void)opaque;
    if (p) {
        size_t *b = (size_t *)p - 2;
        m3g_free(b, b[0] + sizeof(size_t) * 2);
    }
}

static int cmp_u32(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return x < y ? -1 : x > y;
}

int m3g_io_find_duplicate_id(const uint32_t *ids, uint32_t n, uint32_t *dup)
{
    uint32_t i, *sorted = m3g_alloc_array(n, sizeof *sorted);
    int found = 0;
    if (!sorted)
        return -1;
    memcpy(sorted, ids, (size_t)n * sizeof *sorted);
    qsort(sorted, n, sizeof *sorted, cmp_u32);
    for (i = 1; i < n && !found; i++)
        if (sorted[i] == sorted[i - 1]) {
            *dup = sorted[i];
            found = 1;
        }
    m3g_free_array(sorted, n, sizeof *sorted);
    return found;
}

static const uint8_t k_png_sig[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};

/* Here, not in png.c: a build without PNG decoding still recognises a PNG
 * (and says it cannot decode it) instead of calling it a bad .m3g file. */
int m3g_io_is_png(const uint8_t *data, size_t size)
{
    return data && size >= 8 && memcmp(data, k_png_sig, 8) == 0;
}
