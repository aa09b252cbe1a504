/* world.c - World: a Group with an active camera and a background. */
#include "scene_internal.h"

#include <float.h>
#include <math.h>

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
        .animation_storage = m3g_transformable_animation_storage,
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

/* --- a framing camera ------------------------------------------------------ */

typedef struct bounds_frame {
    m3g_node *n;
    m3g_transform to_world; /* n -> World */
    int next;               /* the next subnode to visit */
} bounds_frame;

/* Grows [lo, hi] by the positions node n draws (a Mesh of any class),
 * taken to World coordinates by to_world. */
static m3g_status bound_node(m3g_node *n, const m3g_transform *to_world, float lo[3], float hi[3])
{
    m3g_mesh_vertices mv;
    m3g_status st;
    int v, k;
    if (!m3g_object_is_instance(&n->transformable.base, M3G_CLASS_MESH))
        return M3G_OK;
    st = m3g_mesh_get_vertices((m3g_mesh *)n, M3G_MESH_POSITIONS, &mv);
    if (st != M3G_OK || !mv.positions)
        return st;
    for (v = 0; v < mv.vertex_count; v++) {
        vec4 p = {mv.positions[3 * v], mv.positions[3 * v + 1], mv.positions[3 * v + 2], 1.0f}, r;
        glm_mat4_mulv(M3G_MAT4(to_world), p, r);
        if (r[3] != 0.0f && r[3] != 1.0f)
            glm_vec3_divs(r, r[3], r); /* a node transform may be projective */
        for (k = 0; k < 3; k++) {
            lo[k] = r[k] < lo[k] ? r[k] : lo[k];
            hi[k] = r[k] > hi[k] ? r[k] : hi[k];
        }
    }
    return M3G_OK;
}

/* The box of everything w draws, walked without recursion (deep graphs must
 * not exhaust the stack) in the render traversal's order; subtrees with
 * rendering disabled are left out, as rendering leaves them out. */
static m3g_status world_bounds(m3g_world *w, float lo[3], float hi[3])
{
    bounds_frame local[8], *f;
    m3g_stack stack;
    m3g_status st = M3G_OK;
    m3g_stack_init(&stack, local, (int)(sizeof local / sizeof local[0]), sizeof local[0]);
    f = (bounds_frame *)m3g_stack_push(&stack);
    f->n = &w->group.node;
    m3g_transform_set_identity(&f->to_world); /* the World's own transform is ignored */
    f->next = 0;
    while (st == M3G_OK && stack.count) {
        m3g_node *child;
        m3g_transform m, local_m;
        f = (bounds_frame *)m3g_stack_top(&stack);
        if (f->next >= m3g_node_subnode_count(f->n)) {
            stack.count--;
            continue;
        }
        child = m3g_node_subnode(f->n, f->next++);
        if (!child || !child->rendering_enabled)
            continue;
        m = f->to_world;
        m3g_transformable_composite(&child->transformable, &local_m);
        m3g_transform_post_multiply(&m, &local_m);
        st = bound_node(child, &m, lo, hi);
        if (st == M3G_OK) {
            f = (bounds_frame *)m3g_stack_push(&stack); /* may move the stack */
            if (!f) {
                st = M3G_NO_MEMORY;
                break;
            }
            f->n = child;
            f->to_world = m;
            f->next = 0;
        }
    }
    m3g_stack_release(&stack);
    return st;
}

m3g_status m3g_world_add_framing_camera(m3g_world *w, float aspect, m3g_camera **out)
{
    float lo[3] = {FLT_MAX, FLT_MAX, FLT_MAX}, hi[3] = {-FLT_MAX, -FLT_MAX, -FLT_MAX};
    float c[3] = {0.0f, 0.0f, 0.0f}, r = 1.0f, half, d;
    m3g_camera *cam = NULL;
    m3g_status st;
    int k;
    if (!w)
        return M3G_NULL_POINTER;
    if (!(aspect > 0.0f) || !isfinite(aspect))
        return M3G_INVALID_VALUE;
    st = world_bounds(w, lo, hi);
    if (st != M3G_OK)
        return st;
    if (lo[0] <= hi[0]) {
        float d2 = 0.0f;
        for (k = 0; k < 3; k++) {
            c[k] = (lo[k] + hi[k]) * 0.5f;
            d2 += (hi[k] - lo[k]) * (hi[k] - lo[k]);
        }
        r = sqrtf(d2) * 0.5f;
        if (!(r >= 1e-3f))
            r = 1e-3f;
    }
    /* the narrower of the vertical 60 degrees and the horizontal angle
     * aspect gives; the sphere fits that half-angle at distance r / sin */
    half = atanf(aspect * tanf(glm_rad(30.0f)));
    if (half > glm_rad(30.0f))
        half = glm_rad(30.0f);
    d = r / sinf(half);
    st = m3g_camera_create(&cam);
    if (st == M3G_OK)
        st = m3g_camera_set_perspective(cam, 60.0f, aspect, fmaxf(r * 0.01f, (d - r) * 0.5f),
                                        d + 2.0f * r);
    if (st == M3G_OK)
        st = m3g_group_add_child(&w->group, (m3g_node *)cam);
    if (st == M3G_OK)
        st = m3g_world_set_active_camera(w, cam);
    if (st == M3G_OK) {
        m3g_transformable_set_translation((m3g_transformable *)cam, c[0], c[1], c[2] + d);
        if (out)
            *out = cam;
    }
    m3g_object_unref((m3g_object *)cam); /* the World holds it */
    return st;
}
