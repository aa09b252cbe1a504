/* fog.c - Fog: exponential or linear, with a color. */
#include "appearance_internal.h"

static int fog_is_compatible(int property)
{
    return property == M3G_COLOR || property == M3G_DENSITY || property == M3G_NEAR_DISTANCE ||
           property == M3G_FAR_DISTANCE;
}

/* Spec semantics 2.2: COLOR clamped to [0, 1], x255, rounded; DENSITY
 * negative -> 0; NEAR/FAR as they come. */
static void fog_apply_animation(m3g_object *obj, int property, const float *v, int n)
{
    m3g_fog *f = (m3g_fog *)obj;
    (void)n;
    switch (property) {
    case M3G_COLOR:
        f->color = m3g_color_with_rgb(0, v);
        break;
    case M3G_DENSITY:
        /* NaN (only from NaN keyframes) is refused like a negative value */
        f->density = v[0] > 0.0f ? v[0] : 0.0f;
        break;
    case M3G_NEAR_DISTANCE:
        f->near_distance = v[0];
        break;
    case M3G_FAR_DISTANCE:
        f->far_distance = v[0];
        break;
    default:
        break;
    }
}

const m3g_class m3g_class_fog = {
    .id = M3G_CLASS_FOG,
    .name = "Fog",
    .base = &m3g_class_object3d,
    .size = sizeof(m3g_fog),
    .is_compatible = fog_is_compatible,
    .apply_animation = fog_apply_animation,
};

m3g_fog *m3g_as_fog(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_FOG) ? (m3g_fog *)obj : NULL;
}

m3g_status m3g_fog_create(m3g_fog **out)
{
    m3g_fog *f;
    if (!out)
        return M3G_NULL_POINTER;
    f = (m3g_fog *)m3g_object_new(&m3g_class_fog);
    *out = f;
    if (!f)
        return M3G_NO_MEMORY;
    f->mode = M3G_FOG_LINEAR;
    f->density = 1.0f;
    f->near_distance = 0.0f;
    f->far_distance = 1.0f;
    return M3G_OK;
}

m3g_status m3g_fog_set_mode(m3g_fog *f, int mode)
{
    if (mode != M3G_EXPONENTIAL && mode != M3G_FOG_LINEAR)
        return M3G_INVALID_VALUE;
    f->mode = mode;
    return M3G_OK;
}

int m3g_fog_get_mode(const m3g_fog *f)
{
    return f->mode;
}

m3g_status m3g_fog_set_density(m3g_fog *f, float density)
{
    if (!(density >= 0.0f))
        return M3G_INVALID_VALUE;
    f->density = density;
    return M3G_OK;
}

float m3g_fog_get_density(const m3g_fog *f)
{
    return f->density;
}

void m3g_fog_set_linear(m3g_fog *f, float near_distance, float far_distance)
{
    f->near_distance = near_distance;
    f->far_distance = far_distance;
}

float m3g_fog_get_near_distance(const m3g_fog *f)
{
    return f->near_distance;
}

float m3g_fog_get_far_distance(const m3g_fog *f)
{
    return f->far_distance;
}

void m3g_fog_set_color(m3g_fog *f, uint32_t rgb)
{
    f->color = rgb & 0x00FFFFFFu;
}

uint32_t m3g_fog_get_color(const m3g_fog *f)
{
    return f->color;
}
