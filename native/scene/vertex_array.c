/* vertex_array.c - VertexArray: packed 8- or 16-bit vertex components, and
 * Transform.transform(VertexArray, float[], boolean). */
#include "geometry_internal.h"

static size_t data_size(const m3g_vertex_array *va)
{
    return (size_t)va->vertex_count * (size_t)va->component_count * (size_t)va->component_size;
}

static void vertex_array_destroy(m3g_object *obj)
{
    m3g_vertex_array *va = (m3g_vertex_array *)obj;
    m3g_free(va->data, data_size(va));
}

static m3g_status vertex_array_duplicate(m3g_object *src_obj, m3g_object *dst_obj)
{
    const m3g_vertex_array *src = (const m3g_vertex_array *)src_obj;
    m3g_vertex_array *dst = (m3g_vertex_array *)dst_obj;
    dst->data = m3g_alloc(data_size(src));
    if (!dst->data) {
        /* Destroyable: free(NULL) is a no-op. */
        return M3G_NO_MEMORY;
    }
    memcpy(dst->data, src->data, data_size(src));
    return M3G_OK;
}

static int vertex_array_is_compatible(int property)
{
    (void)property;
    return 0;
}

static const m3g_class m3g_class_vertex_array = {
    .id = M3G_CLASS_VERTEX_ARRAY,
    .name = "VertexArray",
    .base = &m3g_class_object3d,
    .size = sizeof(m3g_vertex_array),
    .destroy = vertex_array_destroy,
    .duplicate = vertex_array_duplicate,
    .is_compatible = vertex_array_is_compatible,
};

m3g_vertex_array *m3g_as_vertex_array(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_VERTEX_ARRAY) ? (m3g_vertex_array *)obj : NULL;
}

m3g_status m3g_vertex_array_create(int vertex_count, int component_count, int component_size,
                                   m3g_vertex_array **out)
{
    return m3g_vertex_array_create_ex(vertex_count, component_count, component_size, out, NULL);
}

m3g_status m3g_vertex_array_create_ex(int vertex_count, int component_count, int component_size,
                                      m3g_vertex_array **out, m3g_reason *why)
{
    m3g_vertex_array *va;
    m3g_why_clear(why);
    if (!out)
        return m3g_fail(why, M3G_REASON_OUT_NULL);
    *out = NULL;
    if (vertex_count < 1 || vertex_count > M3G_MAX_VERTEX_COUNT)
        return m3g_fail(why, M3G_REASON_VERTEX_COUNT);
    if (component_count < 2 || component_count > 4)
        return m3g_fail(why, M3G_REASON_VERTEX_COMPONENTS);
    if (component_size != 1 && component_size != 2)
        return m3g_fail(why, M3G_REASON_VERTEX_COMPONENT_SIZE);
    va = (m3g_vertex_array *)m3g_object_new(&m3g_class_vertex_array);
    if (!va)
        return m3g_fail(why, M3G_REASON_NO_MEMORY);
    va->vertex_count = vertex_count;
    va->component_count = component_count;
    va->component_size = component_size;
    va->data = m3g_alloc(data_size(va)); /* zero-filled */
    if (!va->data) {
        m3g_object_unref(&va->base);
        return m3g_fail(why, M3G_REASON_NO_MEMORY);
    }
    *out = va;
    return M3G_OK;
}

int m3g_vertex_array_get_vertex_count(const m3g_vertex_array *va)
{
    return va->vertex_count;
}

int m3g_vertex_array_get_component_count(const m3g_vertex_array *va)
{
    return va->component_count;
}

int m3g_vertex_array_get_component_type(const m3g_vertex_array *va)
{
    return va->component_size;
}

/* The checks shared by set and get (header order). */
static m3g_status check_range(const m3g_vertex_array *va, int size, int first, int count,
                              const void *values, int value_count, m3g_reason *why)
{
    m3g_why_clear(why);
    if (!values)
        return m3g_fail(why, M3G_REASON_VERTEX_VALUES_NULL);
    if (va->component_size != size)
        return m3g_fail(why, M3G_REASON_VERTEX_WRONG_TYPE);
    if (count < 0)
        return m3g_fail(why, M3G_REASON_VERTEX_RANGE_COUNT);
    if (first < 0 || (int64_t)first + count > va->vertex_count)
        return m3g_fail(why, M3G_REASON_VERTEX_RANGE);
    if ((int64_t)value_count < (int64_t)count * va->component_count)
        return m3g_fail(why, M3G_REASON_VERTEX_VALUES_SHORT);
    return M3G_OK;
}

static m3g_status set_values(m3g_vertex_array *va, int size, int first, int count,
                             const void *values, int value_count, m3g_reason *why)
{
    m3g_status st = check_range(va, size, first, count, values, value_count, why);
    if (st != M3G_OK)
        return st;
    if (count > 0) {
        size_t stride = (size_t)va->component_count * (size_t)size;
        memcpy((char *)va->data + (size_t)first * stride, values, (size_t)count * stride);
    }
    va->version++;
    return M3G_OK;
}

static m3g_status get_values(const m3g_vertex_array *va, int size, int first, int count,
                             void *values, int value_count, m3g_reason *why)
{
    m3g_status st = check_range(va, size, first, count, values, value_count, why);
    if (st != M3G_OK)
        return st;
    if (count > 0) {
        size_t stride = (size_t)va->component_count * (size_t)size;
        memcpy(values, (const char *)va->data + (size_t)first * stride, (size_t)count * stride);
    }
    return M3G_OK;
}

m3g_status m3g_vertex_array_set_bytes(m3g_vertex_array *va, int first_vertex, int vertex_count,
                                      const int8_t *values, int value_count)
{
    return set_values(va, 1, first_vertex, vertex_count, values, value_count, NULL);
}

m3g_status m3g_vertex_array_set_bytes_ex(m3g_vertex_array *va, int first_vertex,
                                         int vertex_count, const int8_t *values, int value_count,
                                         m3g_reason *why)
{
    return set_values(va, 1, first_vertex, vertex_count, values, value_count, why);
}

m3g_status m3g_vertex_array_set_shorts(m3g_vertex_array *va, int first_vertex, int vertex_count,
                                       const int16_t *values, int value_count)
{
    return set_values(va, 2, first_vertex, vertex_count, values, value_count, NULL);
}

m3g_status m3g_vertex_array_set_shorts_ex(m3g_vertex_array *va, int first_vertex,
                                          int vertex_count, const int16_t *values,
                                          int value_count, m3g_reason *why)
{
    return set_values(va, 2, first_vertex, vertex_count, values, value_count, why);
}

m3g_status m3g_vertex_array_get_bytes(const m3g_vertex_array *va, int first_vertex,
                                      int vertex_count, int8_t *values, int value_count)
{
    return get_values(va, 1, first_vertex, vertex_count, values, value_count, NULL);
}

m3g_status m3g_vertex_array_get_bytes_ex(const m3g_vertex_array *va, int first_vertex,
                                         int vertex_count, int8_t *values, int value_count,
                                         m3g_reason *why)
{
    return get_values(va, 1, first_vertex, vertex_count, values, value_count, why);
}

m3g_status m3g_vertex_array_get_shorts(const m3g_vertex_array *va, int first_vertex,
                                       int vertex_count, int16_t *values, int value_count)
{
    return get_values(va, 2, first_vertex, vertex_count, values, value_count, NULL);
}

m3g_status m3g_vertex_array_get_shorts_ex(const m3g_vertex_array *va, int first_vertex,
                                          int vertex_count, int16_t *values, int value_count,
                                          m3g_reason *why)
{
    return get_values(va, 2, first_vertex, vertex_count, values, value_count, why);
}

m3g_status m3g_transform_transform_vertex_array(const m3g_transform *t,
                                                const m3g_vertex_array *in, float *out,
                                                int out_count, int w)
{
    int i, n, comps;
    float wv = w ? 1.0f : 0.0f;
    M3G_ASSERT(t);
    if (!in || !out)
        return M3G_NULL_POINTER;
    n = in->vertex_count;
    comps = in->component_count;
    if (comps == 4 || (int64_t)out_count < 4 * (int64_t)n)
        return M3G_INVALID_VALUE;
    for (i = 0; i < n; i++) {
        vec4 v, r;
        v[0] = (float)m3g_vertex_array_component(in, i, 0);
        v[1] = (float)m3g_vertex_array_component(in, i, 1);
        v[2] = comps == 3 ? (float)m3g_vertex_array_component(in, i, 2) : 0.0f;
        v[3] = wv;
        glm_mat4_mulv(M3G_CMAT4(t), v, r);
        memcpy(out + 4 * i, r, sizeof r);
    }
    return M3G_OK;
}
