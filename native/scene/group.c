/* group.c - Group: children with the parenting rules of spec section 5.4. */
#include "scene_internal.h"

const m3g_node_class m3g_class_group = {
    .transformable.cls = {
        .id = M3G_CLASS_GROUP,
        .name = "Group",
        .base = &m3g_class_node.transformable.cls,
        .size = sizeof(m3g_group),
        .destroy = m3g_group_destroy,
        .get_references = m3g_group_references,
        .duplicate = m3g_group_duplicate,
        .is_compatible = m3g_node_is_compatible,
        .apply_animation = m3g_node_apply_animation,
        .animation_storage = m3g_transformable_animation_storage,
        .animated_reference_count = m3g_group_animated_reference_count,
        .animated_reference = m3g_group_animated_reference,
        M3G_GROUP_SUBNODE_ENTRIES,
    },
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
    g = (m3g_group *)m3g_object_new(&m3g_class_group.transformable.cls);
    *out = g;
    if (!g)
        return M3G_NO_MEMORY;
    m3g_node_init(&g->node);
    return M3G_OK;
}

void m3g_group_destroy(m3g_object *obj)
{
    m3g_group *g = (m3g_group *)obj;
    /* The children were released before (m3g_group_detach_subnode). */
    m3g_node_destroy(obj);
    m3g_free_array(g->children, (size_t)g->child_capacity, sizeof *g->children);
}

m3g_object *m3g_group_detach_subnode(m3g_object *obj)
{
    m3g_group *g = (m3g_group *)obj;
    m3g_node *c;
    if (g->child_count == 0)
        return NULL;
    c = g->children[--g->child_count];
    c->parent = NULL;
    return (m3g_object *)c;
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
    m3g_group *dst = (m3g_group *)dst_obj;
    m3g_node_duplicate(src_obj, dst_obj);
    /* Children are duplicated, not shared (a node has one parent), by
     * m3g_object_duplicate's walk through the subnode entries. */
    dst->children = NULL;
    dst->child_count = dst->child_capacity = 0;
    return M3G_OK;
}

int m3g_group_subnode_count(m3g_object *obj)
{
    return ((m3g_group *)obj)->child_count;
}

m3g_object *m3g_group_subnode(m3g_object *obj, int index)
{
    return (m3g_object *)((m3g_group *)obj)->children[index];
}

m3g_status m3g_group_adopt_subnode(m3g_object *dst, m3g_object *copy)
{
    return append_child((m3g_group *)dst, (m3g_node *)copy);
}

m3g_status m3g_group_subnodes_duplicated(m3g_object *src, m3g_object *dst, int top)
{
    /* Alignment references into the copied subtree point at the copies; the
     * top's remap covers every node below it. */
    return top ? m3g_node_duplicate_alignment(src, dst) : M3G_OK;
}

int m3g_group_animated_reference_count(m3g_object *obj)
{
    return ((m3g_group *)obj)->child_count;
}

m3g_object *m3g_group_animated_reference(m3g_object *obj, int index)
{
    return (m3g_object *)((m3g_group *)obj)->children[index];
}

int m3g_group_ancestor_check(const m3g_group *g, const m3g_node *child, int *steps)
{
    const m3g_node *n;
    *steps = 0;
    /* Every ancestor of g has a node below it: a child without subnodes (a
     * new node, as when a chain is built top-down) cannot be one, so only a
     * child with a subtree pays for the walk up from g (to its root: child
     * has no parent, so it can only be g's root). */
    if (m3g_node_subnode_count(child) == 0)
        return 0;
    for (n = g->node.parent; n; n = n->parent) {
        ++*steps;
        if (n == child)
            return 1;
    }
    return 0;
}

m3g_status m3g_group_add_child(m3g_group *g, m3g_node *child)
{
    int steps;
    if (!child)
        return M3G_NULL_POINTER;
    if (child->parent == &g->node)
        return M3G_OK;
    if (child == &g->node || child->parent || m3g_node_class_of(child)->root_only)
        return M3G_INVALID_VALUE;
    if (m3g_group_ancestor_check(g, child, &steps))
        return M3G_INVALID_VALUE;
    return append_child(g, child);
}

/* 1 when an ancestor of n pins n's subtree to its place (its class's
 * pins_subtree entry says so). */
static int pinned(const m3g_node *n)
{
    const m3g_node *a;
    for (a = n->parent; a; a = a->parent) {
        const m3g_node_class *cls = m3g_node_class_of(a);
        if (cls->pins_subtree && cls->pins_subtree(a, n))
            return 1;
    }
    return 0;
}

m3g_status m3g_group_remove_child(m3g_group *g, m3g_node *child)
{
    int i;
    if (!child || child->parent != &g->node)
        return M3G_OK;
    if (pinned(child))
        return M3G_INVALID_VALUE;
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
