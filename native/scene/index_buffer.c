/* index_buffer.c - IndexBuffer (abstract): the triangle-list view of the
 * strips kept in its struct (geometry_internal.h). */
#include "geometry_internal.h"

static int index_buffer_is_compatible(int property)
{
    (void)property;
    return 0;
}

/* Abstract: TriangleStripArray chains to these entries. */
const m3g_class m3g_class_index_buffer = {
    .id = M3G_CLASS_INDEX_BUFFER,
    .name = "IndexBuffer",
    .base = &m3g_class_object3d,
    .is_compatible = index_buffer_is_compatible,
};

m3g_index_buffer *m3g_as_index_buffer(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_INDEX_BUFFER) ? (m3g_index_buffer *)obj : NULL;
}

int m3g_index_buffer_get_index_count(const m3g_index_buffer *ib)
{
    return 3 * ib->triangle_count;
}

m3g_status m3g_index_buffer_get_indices(const m3g_index_buffer *ib, int32_t *indices, int count)
{
    m3g_triangle_iter it;
    int32_t *p = indices;
    if (!indices)
        return M3G_NULL_POINTER;
    if (count < 3 * ib->triangle_count)
        return M3G_INVALID_VALUE;
    for (m3g_index_buffer_first_triangle(ib, &it); m3g_index_buffer_next_triangle(&it, p);)
        p += 3;
    return M3G_OK;
}

/* Length of the strips joined into one: between two strips the last index
 * of the one and the first of the next, once more when needed so that
 * every strip starts at an even position (its triangles keep their parity,
 * so their winding and last vertex; the joining triangles have a repeated
 * index, no area and no pixels). */
static int joined_length(const m3g_index_buffer *ib)
{
    int s, n = 0;
    for (s = 0; s < ib->strip_count; s++) {
        if (s > 0) {
            n += 2;
            n += n & 1;
        }
        n += ib->strip_lengths[s];
    }
    return n;
}

static void build_joined(const m3g_index_buffer *ib, uint16_t *p)
{
    int s, k, start = 0, n = 0;
    for (s = 0; s < ib->strip_count; start += ib->strip_lengths[s++]) {
        if (s > 0) {
            uint16_t first = (uint16_t)m3g_index_buffer_strip_index(ib, start);
            p[n] = p[n - 1];
            n++;
            p[n++] = first;
            if (n & 1)
                p[n++] = first;
        }
        for (k = 0; k < ib->strip_lengths[s]; k++)
            p[n++] = (uint16_t)m3g_index_buffer_strip_index(ib, start + k);
    }
}

static void build_list(const m3g_index_buffer *ib, uint16_t *p)
{
    int s, start, j;
    for (s = 0, start = 0; s < ib->strip_count; start += ib->strip_lengths[s++]) {
        for (j = 0; j < ib->strip_lengths[s] - 2; j++, p += 3) {
            int odd = j & 1;
            p[0] = (uint16_t)m3g_index_buffer_strip_index(ib, start + j + odd);
            p[1] = (uint16_t)m3g_index_buffer_strip_index(ib, start + j + 1 - odd);
            p[2] = (uint16_t)m3g_index_buffer_strip_index(ib, start + j + 2);
        }
    }
}

m3g_status m3g_index_buffer_draw_list(m3g_index_buffer *ib, m3g_draw_list *out)
{
    if (!ib->draw_list || ib->draw_list_generation != ib->base.generation) {
        int joined = joined_length(ib), list = 3 * ib->triangle_count;
        int strip = joined < list; /* fewer indices for the rasteriser */
        int n = strip ? joined : list;
        if (ib->draw_list && n != ib->draw_list_count) {
            m3g_free_array(ib->draw_list, (size_t)ib->draw_list_count, sizeof *ib->draw_list);
            ib->draw_list = NULL;
        }
        if (!ib->draw_list) {
            ib->draw_list = (uint16_t *)m3g_alloc_array((size_t)n, sizeof *ib->draw_list);
            if (!ib->draw_list)
                return M3G_NO_MEMORY;
            ib->draw_list_count = n;
        }
        if (strip)
            build_joined(ib, ib->draw_list);
        else
            build_list(ib, ib->draw_list);
        ib->draw_list_strip = strip;
        ib->draw_list_generation = ib->base.generation;
    }
    out->indices = ib->draw_list;
    out->count = ib->draw_list_count;
    out->strip = ib->draw_list_strip;
    return M3G_OK;
}
