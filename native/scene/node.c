/* node.c - Node: alpha factor, enable flags, scope, parent, getTransformTo. */
#include "scene_internal.h"
#include <math.h>

/* Abstract: concrete nodes chain to these entries. */
const m3g_class m3g_class_node = {
    .id = M3G_CLASS_NODE,
    .name = "Node",
    .base = &m3g_class_transformable,
    .duplicate = m3g_node_duplicate,
    .is_compatible = m3g_node_is_compatible,
    .apply_animation = m3g_node_apply_animation,
};

m3g_node *m3g_as_node(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_NODE) ? (m3g_node *)obj : NULL;
}

void m3g_node_init(m3g_node *n)
{
    m3g_transformable_init(&n->transformable);
    n->alpha = 0xFFFF;
    n->rendering_enabled = 1;
    n->picking_enabled = 1;
    n->scope = -1;
}

int m3g_node_is_compatible(int property)
{
    return property == M3G_ALPHA || property == M3G_PICKABILITY || property == M3G_VISIBILITY ||
           m3g_transformable_is_compatible(property);
}

void m3g_node_apply_animation(m3g_object *obj, int property, const float *v, int count)
{
    m3g_node *n = (m3g_node *)obj;
    switch (property) {
    case M3G_ALPHA:
        n->alpha = (uint16_t)m3g_round_to_int(m3g_clampf(v[0], 0.0f, 1.0f) * 65535.0);
        break;
    case M3G_PICKABILITY:
        n->picking_enabled = v[0] >= 0.5f;
        break;
    case M3G_VISIBILITY:
        n->rendering_enabled = v[0] >= 0.5f;
        break;
    default:
        m3g_transformable_apply_animation(obj, property, v, count);
        break;
    }
}

m3g_status m3g_node_duplicate(m3g_object *src, m3g_object *dst)
{
    (void)src;
    ((m3g_node *)dst)->parent = NULL;
    return M3G_OK;
}

m3g_status m3g_node_set_alpha_factor(m3g_node *n, float alpha)
{
    if (!(alpha >= 0.0f && alpha <= 1.0f))
        return M3G_INVALID_VALUE;
    n->alpha = (uint16_t)m3g_round_to_int((double)alpha * 65535.0);
    return M3G_OK;
}

float m3g_node_get_alpha_factor(const m3g_node *n)
{
    return (float)n->alpha / 65535.0f;
}

void m3g_node_set_rendering_enable(m3g_node *n, int enable)
{
    n->rendering_enabled = enable != 0;
}
int m3g_node_is_rendering_enabled(const m3g_node *n)
{
    return n->rendering_enabled;
}
void m3g_node_set_picking_enable(m3g_node *n, int enable)
{
    n->picking_enabled = enable != 0;
}
int m3g_node_is_picking_enabled(const m3g_node *n)
{
    return n->picking_enabled;
}
void m3g_node_set_scope(m3g_node *n, int32_t scope)
{
    n->scope = scope;
}
int32_t m3g_node_get_scope(const m3g_node *n)
{
    return n->scope;
}
m3g_node *m3g_node_get_parent(const m3g_node *n)
{
    return n->parent;
}

static int is_ancestor_or_self(const m3g_node *a, const m3g_node *n)
{
    for (; n; n = n->parent)
        if (n == a)
            return 1;
    return 0;
}

/* out <- the transform from n's coordinates to those of its ancestor `top`
 * (the product of the composites from just below top down to n). */
static void transform_to_ancestor(const m3g_node *n, const m3g_node *top, m3g_transform *out)
{
    m3g_transform_set_identity(out);
    for (; n != top; n = n->parent) {
        m3g_transform c, r;
        m3g_transformable_composite(&n->transformable, &c);
        glm_mat4_mul(M3G_MAT4(&c), M3G_MAT4(out), M3G_MAT4(&r));
        *out = r;
    }
}

m3g_status m3g_node_get_transform_to(m3g_node *n, m3g_node *target, m3g_transform *out,
                                     int *found)
{
    const m3g_node *common;
    m3g_transform from_n, from_target;
    m3g_status st;

    if (found)
        *found = 0;
    if (!target || !out)
        return M3G_NULL_POINTER;
    for (common = n; common && !is_ancestor_or_self(common, target); common = common->parent)
        ;
    if (!common)
        return M3G_OK;
    transform_to_ancestor(n, common, &from_n);
    transform_to_ancestor(target, common, &from_target);
    st = m3g_transform_invert(&from_target);
    if (st != M3G_OK)
        return st;
    m3g_transform_post_multiply(&from_target, &from_n);
    *out = from_target;
    if (found)
        *found = 1;
    return M3G_OK;
}
