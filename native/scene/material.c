/* material.c - Material: lighting colors, shininess, vertex color tracking. */
#include "appearance_internal.h"

#define ALL_TARGETS (M3G_MATERIAL_AMBIENT | M3G_DIFFUSE | M3G_EMISSIVE | M3G_SPECULAR)

static int material_is_compatible(int property)
{
    return property == M3G_ALPHA || property == M3G_AMBIENT_COLOR ||
           property == M3G_DIFFUSE_COLOR || property == M3G_EMISSIVE_COLOR ||
           property == M3G_SPECULAR_COLOR || property == M3G_SHININESS;
}

/* Spec semantics 2.2: colors clamped to [0, 1], x255, rounded; DIFFUSE_COLOR
 * keeps the diffuse alpha, ALPHA keeps the diffuse RGB; SHININESS in [0, 128]. */
static void material_apply_animation(m3g_object *obj, int property, const float *v, int n)
{
    m3g_material *m = (m3g_material *)obj;
    (void)n;
    switch (property) {
    case M3G_ALPHA:
        m->diffuse = m3g_color_with_alpha(m->diffuse, v[0]);
        break;
    case M3G_AMBIENT_COLOR:
        m->ambient = m3g_color_with_rgb(0, v);
        break;
    case M3G_DIFFUSE_COLOR:
        m->diffuse = m3g_color_with_rgb(m->diffuse, v);
        break;
    case M3G_EMISSIVE_COLOR:
        m->emissive = m3g_color_with_rgb(0, v);
        break;
    case M3G_SPECULAR_COLOR:
        m->specular = m3g_color_with_rgb(0, v);
        break;
    case M3G_SHININESS:
        /* NaN (possible only from NaN keyframes) becomes 0, never stored */
        m->shininess = v[0] == v[0] ? m3g_clampf(v[0], 0.0f, 128.0f) : 0.0f;
        break;
    default:
        break;
    }
}

const m3g_class m3g_class_material = {
    .id = M3G_CLASS_MATERIAL,
    .name = "Material",
    .base = &m3g_class_object3d,
    .size = sizeof(m3g_material),
    .is_compatible = material_is_compatible,
    .apply_animation = material_apply_animation,
};

m3g_material *m3g_as_material(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_MATERIAL) ? (m3g_material *)obj : NULL;
}

m3g_status m3g_material_create(m3g_material **out)
{
    m3g_material *m;
    if (!out)
        return M3G_NULL_POINTER;
    m = (m3g_material *)m3g_object_new(&m3g_class_material);
    *out = m;
    if (!m)
        return M3G_NO_MEMORY;
    m->ambient = 0x00333333u;
    m->diffuse = 0xFFCCCCCCu;
    m->emissive = 0x00000000u;
    m->specular = 0x00000000u;
    return M3G_OK;
}

m3g_status m3g_material_set_color(m3g_material *m, int targets, uint32_t argb)
{
    if (targets == 0 || (targets & ~ALL_TARGETS) != 0)
        return M3G_INVALID_VALUE;
    if (targets & M3G_MATERIAL_AMBIENT)
        m->ambient = argb & 0x00FFFFFFu;
    if (targets & M3G_DIFFUSE)
        m->diffuse = argb;
    if (targets & M3G_EMISSIVE)
        m->emissive = argb & 0x00FFFFFFu;
    if (targets & M3G_SPECULAR)
        m->specular = argb & 0x00FFFFFFu;
    return M3G_OK;
}

m3g_status m3g_material_get_color(const m3g_material *m, int target, uint32_t *argb)
{
    uint32_t c;
    switch (target) {
    case M3G_MATERIAL_AMBIENT:
        c = m->ambient;
        break;
    case M3G_DIFFUSE:
        c = m->diffuse;
        break;
    case M3G_EMISSIVE:
        c = m->emissive;
        break;
    case M3G_SPECULAR:
        c = m->specular;
        break;
    default:
        return M3G_INVALID_VALUE;
    }
    if (!argb)
        return M3G_NULL_POINTER;
    *argb = c;
    return M3G_OK;
}

m3g_status m3g_material_set_shininess(m3g_material *m, float shininess)
{
    if (!(shininess >= 0.0f && shininess <= 128.0f))
        return M3G_INVALID_VALUE;
    m->shininess = shininess;
    return M3G_OK;
}

float m3g_material_get_shininess(const m3g_material *m)
{
    return m->shininess;
}

void m3g_material_set_vertex_color_tracking_enable(m3g_material *m, int enable)
{
    m->vertex_color_tracking = enable != 0;
}

int m3g_material_is_vertex_color_tracking_enabled(const m3g_material *m)
{
    return m->vertex_color_tracking;
}
