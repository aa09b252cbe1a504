/* world.c - World: a Group with an active camera and a background. */
#include "scene_internal.h"

static void world_destroy(m3g_object *obj)
{
    m3g_world *w = (m3g_world *)obj;
    m3g_object_unref(w->active_camera);
    m3g_object_unref(w->background);
    m3g_group_destroy(obj);
}

static int world_references(m3g_object *obj, m3g_object **refs)
{
    m3g_world *w = (m3g_world *)obj;
    int n = m3g_group_references(obj, refs);
    if (w->active_camera) {
        if (refs)
            refs[n] = w->active_camera;
        n++;
    }
    if (w->background) {
        if (refs)
            refs[n] = w->background;
        n++;
    }
    return n;
}

static m3g_status world_duplicate(m3g_object *src, m3g_object *dst)
{
    m3g_world *w = (m3g_world *)dst;
    /* Camera and background are shared references; the camera normally is a
     * child too, so a copy keeps pointing at the original one (as the spec
     * lead's engine does). */
    m3g_object_ref(w->active_camera);
    m3g_object_ref(w->background);
    return m3g_group_duplicate(src, dst);
}

/* Children, then the background. */
static int world_animated_reference_count(m3g_object *obj)
{
    return m3g_group_animated_reference_count(obj) + 1;
}

static m3g_object *world_animated_reference(m3g_object *obj, int index)
{
    m3g_world *w = (m3g_world *)obj;
    return index < w->group.child_count ? m3g_group_animated_reference(obj, index)
                                        : w->background;
}

const m3g_node_class m3g_class_world = {
    .transformable.cls = {
        .id = M3G_CLASS_WORLD,
        .name = "World",
        .base = &m3g_class_group.transformable.cls,
        .size = sizeof(m3g_world),
        .destroy = world_destroy,
        .get_references = world_references,
        .duplicate = world_duplicate,
        .is_compatible = m3g_node_is_compatible,
        .apply_animation = m3g_node_apply_animation,
        .animated_reference_count = world_animated_reference_count,
        .animated_reference = world_animated_reference,
        M3G_GROUP_SUBNODE_ENTRIES,
    },
    .root_only = 1,
};

static m3g_object *obj_of_world(m3g_world *w)
{
    return &w->group.node.transformable.base;
}

m3g_world *m3g_as_world(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_WORLD) ? (m3g_world *)obj : NULL;
}

m3g_status m3g_world_create(m3g_world **out)
{
    m3g_world *w;
    if (!out)
        return M3G_NULL_POINTER;
    w = (m3g_world *)m3g_object_new(&m3g_class_world.transformable.cls);
    *out = w;
    if (!w)
        return M3G_NO_MEMORY;
    m3g_node_init(&w->group.node);
    return M3G_OK;
}

m3g_status m3g_world_set_active_camera(m3g_world *w, m3g_camera *camera)
{
    m3g_object *c = (m3g_object *)camera;
    if (!c)
        return M3G_NULL_POINTER;
    if (!m3g_object_is_instance(c, M3G_CLASS_CAMERA))
        return M3G_INVALID_VALUE;
    m3g_object_ref(c);
    m3g_object_unref(w->active_camera);
    w->active_camera = c;
    return M3G_OK;
}

m3g_camera *m3g_world_get_active_camera(const m3g_world *w)
{
    return (m3g_camera *)w->active_camera;
}

m3g_status m3g_world_set_background(m3g_world *w, m3g_background *background)
{
    m3g_object *b = (m3g_object *)background;
    if (b && !m3g_object_is_instance(b, M3G_CLASS_BACKGROUND))
        return M3G_INVALID_VALUE;
    m3g_object_ref(b);
    m3g_object_unref(w->background);
    w->background = b;
    m3g_object_touch(obj_of_world(w));
    return M3G_OK;
}

m3g_background *m3g_world_get_background(const m3g_world *w)
{
    return (m3g_background *)w->background;
}
