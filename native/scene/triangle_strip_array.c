/* triangle_strip_array.c - TriangleStripArray: implicit or explicit triangle
 * strips (the storage is the IndexBuffer part, geometry_internal.h). */
#include "geometry_internal.h"

static void tsa_destroy(m3g_object *obj)
{
    m3g_index_buffer *ib = (m3g_index_buffer *)obj;
    m3g_free_array(ib->strip_lengths, (size_t)ib->strip_count, sizeof *ib->strip_lengths);
    m3g_free_array(ib->indices, (size_t)ib->strip_index_count, sizeof *ib->indices);
    m3g_free_array(ib->draw_list, (size_t)ib->draw_list_count, sizeof *ib->draw_list);
}

static m3g_status tsa_duplicate(m3g_object *src_obj, m3g_object *dst_obj)
{
    const m3g_index_buffer *src = (const m3g_index_buffer *)src_obj;
    m3g_index_buffer *dst = (m3g_index_buffer *)dst_obj;
    int had_indices = src->indices != NULL;
    dst->strip_lengths = NULL;
    dst->indices = NULL;
    dst->draw_list = NULL; /* the copy builds its own when drawn */
    dst->strip_lengths =
        (int32_t *)m3g_alloc_array((size_t)src->strip_count, sizeof *dst->strip_lengths);
    if (!dst->strip_lengths)
        return M3G_NO_MEMORY;
    memcpy(dst->strip_lengths, src->strip_lengths,
           (size_t)src->strip_count * sizeof *dst->strip_lengths);
    if (had_indices) {
        dst->indices =
            (uint16_t *)m3g_alloc_array((size_t)src->strip_index_count, sizeof *dst->indices);
        if (!dst->indices)
            return M3G_NO_MEMORY;
        memcpy(dst->indices, src->indices, (size_t)src->strip_index_count * sizeof *dst->indices);
    }
    return M3G_OK;
}

const m3g_class m3g_class_triangle_strip_array = {
    .id = M3G_CLASS_TRIANGLE_STRIP_ARRAY,
    .name = "TriangleStripArray",
    .base = &m3g_class_index_buffer,
    .size = sizeof(m3g_triangle_strip_array),
    .destroy = tsa_destroy,
    .duplicate = tsa_duplicate,
    .is_compatible = NULL, /* nothing is animatable */
};

m3g_triangle_strip_array *m3g_as_triangle_strip_array(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_TRIANGLE_STRIP_ARRAY)
               ? (m3g_triangle_strip_array *)obj
               : NULL;
}

/* Checks the strip lengths; *total <- their sum (saturated past 65536). */
static m3g_status check_lengths(const int32_t *lengths, int count, int64_t *total,
                                m3g_reason *why)
{
    int i;
    *total = 0;
    if (count < 1)
        return m3g_fail(why, M3G_REASON_STRIP_LENGTHS_EMPTY);
    for (i = 0; i < count; i++) {
        if (lengths[i] < 3)
            return m3g_fail(why, M3G_REASON_STRIP_TOO_SHORT);
        *total += lengths[i];
    }
    return M3G_OK;
}

/* A new TSA with the strip lengths copied; indices left to the caller. */
static m3g_status make(const int32_t *lengths, int count, int total,
                       m3g_triangle_strip_array **out)
{
    m3g_triangle_strip_array *t =
        (m3g_triangle_strip_array *)m3g_object_new(&m3g_class_triangle_strip_array);
    m3g_index_buffer *ib;
    int i;
    if (!t)
        return M3G_NO_MEMORY;
    ib = &t->ib;
    ib->strip_lengths = (int32_t *)m3g_alloc_array((size_t)count, sizeof *ib->strip_lengths);
    if (!ib->strip_lengths) {
        m3g_object_unref(&ib->base);
        return M3G_NO_MEMORY;
    }
    ib->strip_count = count;
    ib->strip_index_count = total;
    for (i = 0; i < count; i++) {
        ib->strip_lengths[i] = lengths[i];
        ib->triangle_count += lengths[i] - 2;
    }
    *out = t;
    return M3G_OK;
}

m3g_status m3g_triangle_strip_array_create_implicit(int first_index, const int32_t *strip_lengths,
                                                    int strip_count,
                                                    m3g_triangle_strip_array **out)
{
    return m3g_triangle_strip_array_create_implicit_ex(first_index, strip_lengths, strip_count,
                                                       out, NULL);
}

m3g_status m3g_triangle_strip_array_create_implicit_ex(int first_index,
                                                       const int32_t *strip_lengths,
                                                       int strip_count,
                                                       m3g_triangle_strip_array **out,
                                                       m3g_reason *why)
{
    int64_t total;
    m3g_status st;
    m3g_why_clear(why);
    if (!out)
        return m3g_fail(why, M3G_REASON_OUT_NULL);
    *out = NULL;
    if (!strip_lengths)
        return m3g_fail(why, M3G_REASON_STRIP_LENGTHS_NULL);
    st = check_lengths(strip_lengths, strip_count, &total, why);
    if (st != M3G_OK)
        return st;
    /* Index range errors are IndexOutOfBounds (spec), the rest are values. */
    if (first_index < 0 || first_index + total > 65536)
        return m3g_fail(why, M3G_REASON_STRIP_FIRST_INDEX);
    st = make(strip_lengths, strip_count, (int)total, out);
    if (st != M3G_OK)
        return m3g_fail_status(why, st);
    (*out)->ib.first_index = first_index;
    (*out)->ib.max_index = first_index + (int)total - 1;
    return M3G_OK;
}

m3g_status m3g_triangle_strip_array_create_explicit(const int32_t *indices, int index_count,
                                                    const int32_t *strip_lengths,
                                                    int strip_count,
                                                    m3g_triangle_strip_array **out)
{
    return m3g_triangle_strip_array_create_explicit_ex(indices, index_count, strip_lengths,
                                                       strip_count, out, NULL);
}

m3g_status m3g_triangle_strip_array_create_explicit_ex(const int32_t *indices, int index_count,
                                                       const int32_t *strip_lengths,
                                                       int strip_count,
                                                       m3g_triangle_strip_array **out,
                                                       m3g_reason *why)
{
    int64_t total;
    m3g_status st;
    m3g_index_buffer *ib;
    int i;
    m3g_why_clear(why);
    if (!out)
        return m3g_fail(why, M3G_REASON_OUT_NULL);
    *out = NULL;
    if (!strip_lengths)
        return m3g_fail(why, M3G_REASON_STRIP_LENGTHS_NULL);
    if (!indices)
        return m3g_fail(why, M3G_REASON_STRIP_INDICES_NULL);
    st = check_lengths(strip_lengths, strip_count, &total, why);
    if (st != M3G_OK)
        return st;
    if (index_count < total)
        return m3g_fail(why, M3G_REASON_STRIP_INDICES_SHORT);
    for (i = 0; i < (int)total; i++)
        if (indices[i] < 0 || indices[i] > 65535)
            return m3g_fail(why, M3G_REASON_STRIP_INDEX);
    st = make(strip_lengths, strip_count, (int)total, out);
    if (st != M3G_OK)
        return m3g_fail_status(why, st);
    ib = &(*out)->ib;
    ib->indices = (uint16_t *)m3g_alloc_array((size_t)total, sizeof *ib->indices);
    if (!ib->indices) {
        m3g_object_unref(&ib->base);
        *out = NULL;
        return m3g_fail(why, M3G_REASON_NO_MEMORY);
    }
    for (i = 0; i < (int)total; i++) {
        ib->indices[i] = (uint16_t)indices[i];
        if (indices[i] > ib->max_index)
            ib->max_index = indices[i];
    }
    return M3G_OK;
}
