/* group.c - Group: children with the parenting rules of spec section 5.4. */
#include "nodes_internal.h"
#include "geometry_internal.h" /* m3g_skinned_mesh_guards_node */

const m3g_class m3g_class_group = {
    .id = M3G_CLASS_GROUP,
    .name = "Group",
    .base = &m3g_class_node,
    .size = sizeof(m3g_group),
    .destroy = m3g_group_destroy,
    .get_references = m3g_group_references,
    .duplicate = m3g_group_duplicate,
    .is_compatible = m3g_node_is_compatible,
    .apply_animation = m3g_node_apply_animation,
    .animated_reference_count = m3g_group_animated_reference_count,
    .animated_reference = m3g_group_animated_reference,
};

m3g_group *m3g_as_group(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_GROUP) ? (m3g_group *)obj : NULL;
}

m3g_status m3g_group_create(m3g_group **out)
{
    m3g_group *g;
    if (!out)
        return M3G_NULL_POINTER;
    g = (m3g_group *)m3g_object_new(&m3g_class_group);
    *out = g;
    if (!g)
        return M3G_NO_MEMORY;
    m3g_node_init(&g->node);
    return M3G_OK;
}

void m3g_group_destroy(m3g_object *obj)
{
    m3g_group *g = (m3g_group *)obj;
    int i;
    m3g_node_destroy(obj);
    for (i = 0; i < g->child_count; i++) {
        g->children[i]->parent = NULL;
        m3g_object_unref((m3g_object *)g->children[i]);
    }
    m3g_free_array(g->children, (size_t)g->child_capacity, sizeof *g->children);
}

int m3g_group_references(m3g_object *obj, m3g_object **refs)
{
    m3g_group *g = (m3g_group *)obj;
    int i;
    if (refs)
        for (i = 0; i < g->child_count; i++)
            refs[i] = (m3g_object *)g->children[i];
    return g->child_count;
}

static m3g_status append_child(m3g_group *g, m3g_node *child)
{
    m3g_node **a = (m3g_node **)m3g_array_grow(g->children, &g->child_capacity, g->child_count,
                                               sizeof *a);
    if (!a)
        return M3G_NO_MEMORY;
    g->children = a;
    g->children[g->child_count++] = (m3g_node *)m3g_object_ref((m3g_object *)child);
    child->parent = &g->node;
    m3g_object_touch(&g->node.transformable.base);
    return M3G_OK;
}

m3g_status m3g_group_duplicate(m3g_object *src_obj, m3g_object *dst_obj)
{
    const m3g_group *src = (const m3g_group *)src_obj;
    m3g_group *dst = (m3g_group *)dst_obj;
    int i;
    m3g_node_duplicate(src_obj, dst_obj);
    /* Children are duplicated, not shared: a node has one parent. */
    dst->children = NULL;
    dst->child_count = dst->child_capacity = 0;
    for (i = 0; i < src->child_count; i++) {
        m3g_object *copy;
        m3g_status st = m3g_object_duplicate((m3g_object *)src->children[i], &copy);
        if (st != M3G_OK)
            return st;
        st = append_child(dst, (m3g_node *)copy);
        m3g_object_unref(copy);
        if (st != M3G_OK)
            return st;
    }
    m3g_node_duplicate_alignment(src_obj, dst_obj);
    return M3G_OK;
}

int m3g_group_animated_reference_count(m3g_object *obj)
{
    return ((m3g_group *)obj)->child_count;
}

m3g_object *m3g_group_animated_reference(m3g_object *obj, int index)
{
    return (m3g_object *)((m3g_group *)obj)->children[index];
}

m3g_status m3g_group_add_child(m3g_group *g, m3g_node *child)
{
    const m3g_node *n;
    if (!child)
        return M3G_NULL_POINTER;
    if (child->parent == &g->node)
        return M3G_OK;
    if (child == &g->node || child->parent ||
        m3g_object_is_instance((m3g_object *)child, M3G_CLASS_WORLD))
        return M3G_INVALID_VALUE;
    for (n = g->node.parent; n; n = n->parent)
        if (n == child)
            return M3G_INVALID_VALUE;
    return append_child(g, child);
}

m3g_status m3g_group_remove_child(m3g_group *g, m3g_node *child)
{
    int i;
    if (!child || child->parent != &g->node)
        return M3G_OK;
    if (m3g_skinned_mesh_guards_node(child))
        return M3G_INVALID_VALUE; /* a SkinnedMesh bone is, or is below, child */
    for (i = 0; i < g->child_count; i++) {
        if (g->children[i] == child) {
            memmove(g->children + i, g->children + i + 1,
                    (size_t)(g->child_count - i - 1) * sizeof *g->children);
            g->child_count--;
            child->parent = NULL;
            m3g_object_touch(&g->node.transformable.base);
            m3g_object_unref((m3g_object *)child);
            break;
        }
    }
    return M3G_OK;
}

int m3g_group_get_child_count(const m3g_group *g)
{
    return g->child_count;
}

m3g_status m3g_group_get_child(const m3g_group *g, int index, m3g_node **child)
{
    if (index < 0 || index >= g->child_count)
        return M3G_INVALID_INDEX;
    if (child)
        *child = g->children[index];
    return M3G_OK;
}
