/* light.c - Light: mode, color, intensity, attenuation, spot cone. */
#include "nodes_internal.h"
#include <math.h>

static int light_is_compatible(int property)
{
    return property == M3G_COLOR || property == M3G_INTENSITY || property == M3G_SPOT_ANGLE ||
           property == M3G_SPOT_EXPONENT || m3g_node_is_compatible(property);
}

/* [0, 1] -> 0..255, rounded half away from zero. */
static uint32_t color_byte(float x)
{
    return (uint32_t)m3g_round_to_int(m3g_clampf(x, 0.0f, 1.0f) * 255.0);
}

static void light_apply_animation(m3g_object *obj, int property, const float *v, int count)
{
    m3g_light *l = (m3g_light *)obj;
    switch (property) {
    case M3G_COLOR:
        l->color = color_byte(v[0]) << 16 | color_byte(v[1]) << 8 | color_byte(v[2]);
        break;
    case M3G_INTENSITY:
        l->intensity = v[0];
        break;
    case M3G_SPOT_ANGLE:
        l->spot_angle = m3g_clampf(v[0], 0.0f, 90.0f);
        break;
    case M3G_SPOT_EXPONENT:
        l->spot_exponent = m3g_clampf(v[0], 0.0f, 128.0f);
        break;
    default:
        m3g_node_apply_animation(obj, property, v, count);
        break;
    }
}

static void light_destroy(m3g_object *obj)
{
    m3g_node_destroy(obj);
}

const m3g_node_class m3g_class_light = {
    .transformable.cls = {
        .id = M3G_CLASS_LIGHT,
        .name = "Light",
        .base = &m3g_class_node.transformable.cls,
        .size = sizeof(m3g_light),
        .destroy = light_destroy,
        .duplicate = m3g_node_duplicate,
        .is_compatible = light_is_compatible,
        .apply_animation = light_apply_animation,
        .animation_storage = m3g_transformable_animation_storage,
    },
};

m3g_light *m3g_as_light(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_LIGHT) ? (m3g_light *)obj : NULL;
}

m3g_status m3g_light_create(m3g_light **out)
{
    m3g_light *l;
    if (!out)
        return M3G_NULL_POINTER;
    l = (m3g_light *)m3g_object_new(&m3g_class_light.transformable.cls);
    *out = l;
    if (!l)
        return M3G_NO_MEMORY;
    m3g_node_init(&l->node);
    l->mode = M3G_DIRECTIONAL;
    l->color = 0x00FFFFFFu;
    l->intensity = 1.0f;
    l->attenuation[0] = 1.0f;
    l->spot_angle = 45.0f;
    return M3G_OK;
}

m3g_status m3g_light_set_mode(m3g_light *l, int mode)
{
    if (mode < M3G_LIGHT_AMBIENT || mode > M3G_SPOT)
        return M3G_INVALID_VALUE;
    l->mode = mode;
    return M3G_OK;
}

int m3g_light_get_mode(const m3g_light *l)
{
    return l->mode;
}

void m3g_light_set_color(m3g_light *l, uint32_t rgb)
{
    l->color = rgb & 0x00FFFFFFu;
}

uint32_t m3g_light_get_color(const m3g_light *l)
{
    return l->color;
}

void m3g_light_set_intensity(m3g_light *l, float intensity)
{
    l->intensity = intensity;
}

float m3g_light_get_intensity(const m3g_light *l)
{
    return l->intensity;
}

static int valid_attenuation(float a)
{
    return a >= 0.0f && isfinite(a);
}

m3g_status m3g_light_set_attenuation(m3g_light *l, float constant, float linear, float quadratic)
{
    if (!valid_attenuation(constant) || !valid_attenuation(linear) ||
        !valid_attenuation(quadratic) ||
        (constant == 0.0f && linear == 0.0f && quadratic == 0.0f))
        return M3G_INVALID_VALUE;
    l->attenuation[0] = constant;
    l->attenuation[1] = linear;
    l->attenuation[2] = quadratic;
    return M3G_OK;
}

float m3g_light_get_constant_attenuation(const m3g_light *l)
{
    return l->attenuation[0];
}

float m3g_light_get_linear_attenuation(const m3g_light *l)
{
    return l->attenuation[1];
}

float m3g_light_get_quadratic_attenuation(const m3g_light *l)
{
    return l->attenuation[2];
}

m3g_status m3g_light_set_spot_angle(m3g_light *l, float angle)
{
    if (!(angle >= 0.0f && angle <= 90.0f))
        return M3G_INVALID_VALUE;
    l->spot_angle = angle;
    return M3G_OK;
}

float m3g_light_get_spot_angle(const m3g_light *l)
{
    return l->spot_angle;
}

m3g_status m3g_light_set_spot_exponent(m3g_light *l, float exponent)
{
    if (!(exponent >= 0.0f && exponent <= 128.0f))
        return M3G_INVALID_VALUE;
    l->spot_exponent = exponent;
    return M3G_OK;
}

float m3g_light_get_spot_exponent(const m3g_light *l)
{
    return l->spot_exponent;
}
