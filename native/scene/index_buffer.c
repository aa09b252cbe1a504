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

m3g_status m3g_index_buffer_draw_list(m3g_index_buffer *ib, const uint16_t **out)
{
    size_t n = 3 * (size_t)ib->triangle_count;
    uint16_t *p;
    int s, start, j;
    *out = NULL;
    if (ib->draw_list && ib->draw_list_generation == ib->base.generation) {
        *out = ib->draw_list;
        return M3G_OK;
    }
    if (!ib->draw_list) {
        ib->draw_list = (uint16_t *)m3g_alloc_array(n, sizeof *ib->draw_list);
        if (!ib->draw_list)
            return M3G_NO_MEMORY;
    }
    p = ib->draw_list;
    for (s = 0, start = 0; s < ib->strip_count; start += ib->strip_lengths[s++]) {
        for (j = 0; j < ib->strip_lengths[s] - 2; j++, p += 3) {
            int odd = j & 1;
            p[0] = (uint16_t)m3g_index_buffer_strip_index(ib, start + j + odd);
            p[1] = (uint16_t)m3g_index_buffer_strip_index(ib, start + j + 1 - odd);
            p[2] = (uint16_t)m3g_index_buffer_strip_index(ib, start + j + 2);
        }
    }
    ib->draw_list_generation = ib->base.generation;
    *out = ib->draw_list;
    return M3G_OK;
}
