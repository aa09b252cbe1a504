/* vertex_buffer.c - VertexBuffer: vertex arrays in their roles, scale/bias,
 * default color (animatable COLOR and ALPHA). */
#include "geometry_internal.h"

/* Every array slot, in getReferences order. */
#define SLOT_COUNT (3 + M3G_NUM_TEXTURE_UNITS)

static m3g_vertex_array **slot(m3g_vertex_buffer *vb, int i)
{
    switch (i) {
    case 0:
        return &vb->positions;
    case 1:
        return &vb->normals;
    case 2:
        return &vb->colors;
    default:
        return &vb->tex_coords[i - 3];
    }
}

static void vertex_buffer_destroy(m3g_object *obj)
{
    m3g_vertex_buffer *vb = (m3g_vertex_buffer *)obj;
    int i;
    for (i = 0; i < SLOT_COUNT; i++)
        m3g_object_unref((m3g_object *)*slot(vb, i));
}

static int vertex_buffer_references(m3g_object *obj, m3g_object **refs)
{
    m3g_vertex_buffer *vb = (m3g_vertex_buffer *)obj;
    int i, n = 0;
    for (i = 0; i < SLOT_COUNT; i++) {
        m3g_vertex_array *a = *slot(vb, i);
        if (a) {
            if (refs)
                refs[n] = &a->base;
            n++;
        }
    }
    return n;
}

static m3g_status vertex_buffer_duplicate(m3g_object *src, m3g_object *dst)
{
    m3g_vertex_buffer *vb = (m3g_vertex_buffer *)dst;
    int i;
    (void)src;
    /* The arrays are shared: the byte copy holds the pointers, take the references. */
    for (i = 0; i < SLOT_COUNT; i++)
        m3g_object_ref((m3g_object *)*slot(vb, i));
    return M3G_OK;
}

static int vertex_buffer_is_compatible(int property)
{
    return property == M3G_COLOR || property == M3G_ALPHA;
}

static uint8_t color_byte(float x)
{
    return (uint8_t)(255.0f * m3g_clampf(x, 0.0f, 1.0f) + 0.5f);
}

static void vertex_buffer_apply_animation(m3g_object *obj, int property, const float *v, int n)
{
    m3g_vertex_buffer *vb = (m3g_vertex_buffer *)obj;
    (void)n;
    if (property == M3G_COLOR) {
        vb->default_color[0] = color_byte(v[0]);
        vb->default_color[1] = color_byte(v[1]);
        vb->default_color[2] = color_byte(v[2]);
    } else if (property == M3G_ALPHA) {
        vb->default_color[3] = color_byte(v[0]);
    }
}

static const m3g_class m3g_class_vertex_buffer = {
    .id = M3G_CLASS_VERTEX_BUFFER,
    .name = "VertexBuffer",
    .base = &m3g_class_object3d,
    .size = sizeof(m3g_vertex_buffer),
    .destroy = vertex_buffer_destroy,
    .get_references = vertex_buffer_references,
    .duplicate = vertex_buffer_duplicate,
    .is_compatible = vertex_buffer_is_compatible,
    .apply_animation = vertex_buffer_apply_animation,
};

m3g_vertex_buffer *m3g_as_vertex_buffer(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_VERTEX_BUFFER) ? (m3g_vertex_buffer *)obj
                                                                : NULL;
}

m3g_status m3g_vertex_buffer_create(m3g_vertex_buffer **out)
{
    m3g_vertex_buffer *vb;
    int u;
    if (!out)
        return M3G_NULL_POINTER;
    vb = (m3g_vertex_buffer *)m3g_object_new(&m3g_class_vertex_buffer);
    *out = vb;
    if (!vb)
        return M3G_NO_MEMORY;
    memset(vb->default_color, 0xFF, sizeof vb->default_color);
    vb->position_scale = 1.0f;
    for (u = 0; u < M3G_NUM_TEXTURE_UNITS; u++)
        vb->tex_coord_scale[u] = 1.0f;
    return M3G_OK;
}

int m3g_vertex_buffer_get_vertex_count(const m3g_vertex_buffer *vb)
{
    return vb->vertex_count;
}

/* May `array` go into slot `which`? Checks the vertex count rule only (the
 * class and component checks are the caller's). */
static m3g_status check_count(m3g_vertex_buffer *vb, int which, const m3g_vertex_array *array,
                              m3g_reason *why)
{
    int i, others = 0;
    if (!array)
        return M3G_OK;
    for (i = 0; i < SLOT_COUNT; i++)
        if (i != which && *slot(vb, i))
            others++;
    return others == 0 || array->vertex_count == vb->vertex_count
               ? M3G_OK
               : m3g_fail(why, M3G_REASON_VERTEX_COUNT_DIFFERS);
}

/* Puts `array` (checked) into slot `which` and updates the vertex count. */
static void store(m3g_vertex_buffer *vb, int which, m3g_vertex_array *array)
{
    m3g_vertex_array **s = slot(vb, which);
    int i;
    m3g_object_ref((m3g_object *)array);
    m3g_object_unref((m3g_object *)*s);
    *s = array;
    vb->vertex_count = 0;
    for (i = 0; i < SLOT_COUNT; i++)
        if (*slot(vb, i))
            vb->vertex_count = (*slot(vb, i))->vertex_count;
}

/* The argument as a VertexArray: M3G_INVALID_VALUE for another class. */
static m3g_status as_array(m3g_vertex_array *a, m3g_reason *why)
{
    return !a || m3g_object_is_instance(&a->base, M3G_CLASS_VERTEX_ARRAY)
               ? M3G_OK
               : m3g_fail(why, M3G_REASON_NOT_VERTEX_ARRAY);
}

m3g_status m3g_vertex_buffer_set_positions(m3g_vertex_buffer *vb, m3g_vertex_array *positions,
                                           float scale, const float *bias, int bias_count)
{
    return m3g_vertex_buffer_set_positions_ex(vb, positions, scale, bias, bias_count, NULL);
}

m3g_status m3g_vertex_buffer_set_positions_ex(m3g_vertex_buffer *vb, m3g_vertex_array *positions,
                                              float scale, const float *bias, int bias_count,
                                              m3g_reason *why)
{
    m3g_status st;
    m3g_why_clear(why);
    st = as_array(positions, why);
    if (st != M3G_OK)
        return st;
    if (positions && positions->component_count != 3)
        return m3g_fail(why, M3G_REASON_POSITIONS_COMPONENTS);
    if (positions && bias && bias_count < 3)
        return m3g_fail(why, M3G_REASON_POSITIONS_BIAS);
    st = check_count(vb, 0, positions, why);
    if (st != M3G_OK)
        return st;
    store(vb, 0, positions);
    if (positions) {
        vb->position_scale = scale;
        vb->position_bias[0] = bias ? bias[0] : 0.0f;
        vb->position_bias[1] = bias ? bias[1] : 0.0f;
        vb->position_bias[2] = bias ? bias[2] : 0.0f;
    } else {
        vb->position_scale = 1.0f;
        memset(vb->position_bias, 0, sizeof vb->position_bias);
    }
    return M3G_OK;
}

m3g_status m3g_vertex_buffer_get_positions(const m3g_vertex_buffer *vb, float *scale_bias,
                                           int count, m3g_vertex_array **positions)
{
    return m3g_vertex_buffer_get_positions_ex(vb, scale_bias, count, positions, NULL);
}

m3g_status m3g_vertex_buffer_get_positions_ex(const m3g_vertex_buffer *vb, float *scale_bias,
                                              int count, m3g_vertex_array **positions,
                                              m3g_reason *why)
{
    m3g_why_clear(why);
    if (!positions)
        return m3g_fail(why, M3G_REASON_OUT_NULL);
    if (vb->positions && scale_bias) {
        if (count < 4)
            return m3g_fail(why, M3G_REASON_SCALE_BIAS_SHORT);
        scale_bias[0] = vb->position_scale;
        memcpy(scale_bias + 1, vb->position_bias, sizeof vb->position_bias);
    }
    *positions = vb->positions;
    return M3G_OK;
}

m3g_status m3g_vertex_buffer_set_normals(m3g_vertex_buffer *vb, m3g_vertex_array *normals)
{
    return m3g_vertex_buffer_set_normals_ex(vb, normals, NULL);
}

m3g_status m3g_vertex_buffer_set_normals_ex(m3g_vertex_buffer *vb, m3g_vertex_array *normals,
                                            m3g_reason *why)
{
    m3g_status st;
    m3g_why_clear(why);
    st = as_array(normals, why);
    if (st != M3G_OK)
        return st;
    if (normals && normals->component_count != 3)
        return m3g_fail(why, M3G_REASON_NORMALS_COMPONENTS);
    st = check_count(vb, 1, normals, why);
    if (st == M3G_OK)
        store(vb, 1, normals);
    return st;
}

m3g_vertex_array *m3g_vertex_buffer_get_normals(const m3g_vertex_buffer *vb)
{
    return vb->normals;
}

m3g_status m3g_vertex_buffer_set_colors(m3g_vertex_buffer *vb, m3g_vertex_array *colors)
{
    return m3g_vertex_buffer_set_colors_ex(vb, colors, NULL);
}

m3g_status m3g_vertex_buffer_set_colors_ex(m3g_vertex_buffer *vb, m3g_vertex_array *colors,
                                           m3g_reason *why)
{
    m3g_status st;
    m3g_why_clear(why);
    st = as_array(colors, why);
    if (st != M3G_OK)
        return st;
    if (colors && (colors->component_size != 1 ||
                   (colors->component_count != 3 && colors->component_count != 4)))
        return m3g_fail(why, M3G_REASON_COLORS_FORMAT);
    st = check_count(vb, 2, colors, why);
    if (st == M3G_OK)
        store(vb, 2, colors);
    return st;
}

m3g_vertex_array *m3g_vertex_buffer_get_colors(const m3g_vertex_buffer *vb)
{
    return vb->colors;
}

m3g_status m3g_vertex_buffer_set_tex_coords(m3g_vertex_buffer *vb, int unit,
                                            m3g_vertex_array *tex_coords, float scale,
                                            const float *bias, int bias_count)
{
    return m3g_vertex_buffer_set_tex_coords_ex(vb, unit, tex_coords, scale, bias, bias_count,
                                               NULL);
}

m3g_status m3g_vertex_buffer_set_tex_coords_ex(m3g_vertex_buffer *vb, int unit,
                                               m3g_vertex_array *tex_coords, float scale,
                                               const float *bias, int bias_count,
                                               m3g_reason *why)
{
    m3g_status st;
    int c;
    m3g_why_clear(why);
    if (unit < 0 || unit >= M3G_NUM_TEXTURE_UNITS)
        return m3g_fail(why, M3G_REASON_TEXTURE_UNIT);
    st = as_array(tex_coords, why);
    if (st != M3G_OK)
        return st;
    if (tex_coords) {
        c = tex_coords->component_count;
        if (c != 2 && c != 3)
            return m3g_fail(why, M3G_REASON_TEX_COORDS_COMPONENTS);
        if (bias && bias_count < c)
            return m3g_fail(why, M3G_REASON_TEX_COORDS_BIAS);
    }
    st = check_count(vb, 3 + unit, tex_coords, why);
    if (st != M3G_OK)
        return st;
    store(vb, 3 + unit, tex_coords);
    memset(vb->tex_coord_bias[unit], 0, sizeof vb->tex_coord_bias[unit]);
    vb->tex_coord_scale[unit] = 1.0f;
    if (tex_coords) {
        vb->tex_coord_scale[unit] = scale;
        if (bias)
            for (c = 0; c < tex_coords->component_count; c++)
                vb->tex_coord_bias[unit][c] = bias[c];
    }
    return M3G_OK;
}

m3g_status m3g_vertex_buffer_get_tex_coords(const m3g_vertex_buffer *vb, int unit,
                                            float *scale_bias, int count,
                                            m3g_vertex_array **tex_coords)
{
    return m3g_vertex_buffer_get_tex_coords_ex(vb, unit, scale_bias, count, tex_coords, NULL);
}

m3g_status m3g_vertex_buffer_get_tex_coords_ex(const m3g_vertex_buffer *vb, int unit,
                                               float *scale_bias, int count,
                                               m3g_vertex_array **tex_coords, m3g_reason *why)
{
    const m3g_vertex_array *a;
    m3g_why_clear(why);
    if (!tex_coords)
        return m3g_fail(why, M3G_REASON_OUT_NULL);
    if (unit < 0 || unit >= M3G_NUM_TEXTURE_UNITS)
        return m3g_fail(why, M3G_REASON_TEXTURE_UNIT);
    a = vb->tex_coords[unit];
    if (a && scale_bias) {
        int c;
        if (count < a->component_count + 1)
            return m3g_fail(why, M3G_REASON_SCALE_BIAS_SHORT);
        scale_bias[0] = vb->tex_coord_scale[unit];
        for (c = 0; c < a->component_count; c++)
            scale_bias[1 + c] = vb->tex_coord_bias[unit][c];
    }
    *tex_coords = vb->tex_coords[unit];
    return M3G_OK;
}

void m3g_vertex_buffer_set_default_color(m3g_vertex_buffer *vb, uint32_t argb)
{
    vb->default_color[0] = (uint8_t)(argb >> 16);
    vb->default_color[1] = (uint8_t)(argb >> 8);
    vb->default_color[2] = (uint8_t)argb;
    vb->default_color[3] = (uint8_t)(argb >> 24);
}

uint32_t m3g_vertex_buffer_get_default_color(const m3g_vertex_buffer *vb)
{
    return (uint32_t)vb->default_color[3] << 24 | (uint32_t)vb->default_color[0] << 16 |
           (uint32_t)vb->default_color[1] << 8 | (uint32_t)vb->default_color[2];
}
