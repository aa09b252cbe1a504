/* node.c - Node: alpha factor, enable flags, scope, parent, getTransformTo,
 * alignment. */
#include "scene_internal.h"
#include <math.h>

/* Abstract: concrete nodes chain to these entries. */
const m3g_node_class m3g_class_node = {
    .transformable.cls = {
        .id = M3G_CLASS_NODE,
        .name = "Node",
        .base = &m3g_class_transformable.cls,
        .duplicate = m3g_node_duplicate,
        .is_compatible = m3g_node_is_compatible,
        .apply_animation = m3g_node_apply_animation,
        .animation_storage = m3g_transformable_animation_storage,
    },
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
    n->align[0].target = M3G_NONE;
    n->align[1].target = M3G_NONE;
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

/* ---- alignment bookkeeping -------------------------------------------- */

/* Links slot (whose ref is set) into its reference's referrer list. */
static void link_slot(m3g_align_slot *slot)
{
    slot->next = slot->ref->align_referrers;
    slot->ref->align_referrers = slot;
}

/* Removes slot from its reference's referrer list (slot->ref stays). */
static void unlink_slot(m3g_align_slot *slot)
{
    m3g_align_slot **p = &slot->ref->align_referrers;
    for (; *p; p = &(*p)->next) {
        if (*p == slot) {
            *p = slot->next;
            break;
        }
    }
    slot->next = NULL;
}

static void set_slot(m3g_align_slot *slot, m3g_node *ref, int target)
{
    if (slot->ref)
        unlink_slot(slot);
    slot->ref = ref;
    slot->target = target;
    if (ref)
        link_slot(slot);
}

void m3g_node_destroy(m3g_object *obj)
{
    m3g_node *n = (m3g_node *)obj;
    m3g_align_slot *s, *next;
    int i;
    for (i = 0; i < 2; i++)
        set_slot(&n->align[i], NULL, n->align[i].target);
    /* Whoever aligned to n loses that axis. */
    for (s = n->align_referrers; s; s = next) {
        next = s->next;
        s->ref = NULL;
        s->next = NULL;
        s->target = M3G_NONE;
    }
    n->align_referrers = NULL;
}

m3g_status m3g_node_duplicate(m3g_object *src, m3g_object *dst)
{
    m3g_node *d = (m3g_node *)dst;
    int i;
    (void)src;
    d->parent = NULL;
    /* The byte copy shares src's list links: the copy has no referrers yet,
     * and its own slots join their references' lists. */
    d->align_referrers = NULL;
    for (i = 0; i < 2; i++) {
        d->align[i].next = NULL;
        if (d->align[i].ref)
            link_slot(&d->align[i]);
    }
    return M3G_OK;
}

/* 1 when a is n or one of its ancestors. */
static int is_ancestor_or_self(const m3g_node *a, const m3g_node *n);

/* The position of child below its parent, or -1. */
static int index_in_parent(const m3g_node *child)
{
    const m3g_node *p = child->parent;
    int i, n = m3g_node_subnode_count(p);
    for (i = 0; i < n; i++)
        if (m3g_node_subnode(p, i) == child)
            return i;
    return -1;
}

/* The path is kept on an explicit stack: subtrees can be any depth. */
m3g_status m3g_node_counterpart(const m3g_node *src_root, m3g_node *dst_root,
                                const m3g_node *node, m3g_node **out)
{
    int local[32];
    m3g_stack path;
    const m3g_node *p;
    m3g_node *d = dst_root;

    *out = NULL;
    m3g_stack_init(&path, local, (int)(sizeof local / sizeof local[0]), sizeof local[0]);
    for (p = node; p != src_root; p = p->parent) {
        int k = index_in_parent(p);
        int *slot = k < 0 ? NULL : (int *)m3g_stack_push(&path);
        if (!slot) {
            m3g_stack_release(&path);
            return k < 0 ? M3G_OK : M3G_NO_MEMORY;
        }
        *slot = k;
    }
    for (; path.count && d; path.count--) {
        int k = *(int *)m3g_stack_top(&path);
        d = k < m3g_node_subnode_count(d) ? m3g_node_subnode(d, k) : NULL;
    }
    m3g_stack_release(&path);
    *out = d;
    return M3G_OK;
}

/* Points the alignment references of copy d into the src subtree at their
 * copies. */
static m3g_status remap_one(const m3g_node *src_root, m3g_node *dst_root, const m3g_node *s,
                            m3g_node *d)
{
    int i;
    for (i = 0; i < 2; i++) {
        m3g_node *r = s->align[i].ref;
        if (r && is_ancestor_or_self(src_root, r)) {
            m3g_node *copy;
            m3g_status st = m3g_node_counterpart(src_root, dst_root, r, &copy);
            if (st != M3G_OK)
                return st;
            if (copy && copy != d)
                set_slot(&d->align[i], copy, d->align[i].target);
        }
    }
    return M3G_OK;
}

typedef struct pair_frame {
    const m3g_node *s;
    m3g_node *d;
    int next; /* the next child pair to visit */
} pair_frame;

m3g_status m3g_node_duplicate_alignment(m3g_object *src, m3g_object *dst)
{
    const m3g_node *src_root = (const m3g_node *)src;
    m3g_node *dst_root = (m3g_node *)dst;
    pair_frame local[16];
    m3g_stack stack;
    pair_frame *f;
    m3g_status st;

    /* The src and dst subtrees in step (the same shape: dst was made by
     * duplicating src), depth first with an explicit stack. */
    m3g_stack_init(&stack, local, (int)(sizeof local / sizeof local[0]), sizeof local[0]);
    f = (pair_frame *)m3g_stack_push(&stack);
    f->s = src_root;
    f->d = dst_root;
    f->next = 0;
    st = remap_one(src_root, dst_root, src_root, dst_root);
    while (st == M3G_OK && stack.count) {
        const m3g_node *s, *sc;
        m3g_node *dc;
        f = (pair_frame *)m3g_stack_top(&stack);
        if (f->next >= m3g_node_subnode_count(f->s) || f->next >= m3g_node_subnode_count(f->d)) {
            stack.count--;
            continue;
        }
        s = f->s;
        sc = m3g_node_subnode(s, f->next);
        dc = m3g_node_subnode(f->d, f->next);
        f->next++;
        if (!sc || !dc)
            continue;
        st = remap_one(src_root, dst_root, sc, dc);
        if (st != M3G_OK)
            break;
        f = (pair_frame *)m3g_stack_push(&stack);
        if (!f) {
            st = M3G_NO_MEMORY;
            break;
        }
        f->s = sc;
        f->d = dc;
        f->next = 0;
    }
    m3g_stack_release(&stack);
    return st;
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

static int depth_of(const m3g_node *n)
{
    int d = 0;
    for (; n->parent; n = n->parent)
        d++;
    return d;
}

/* The nearest node that is a or an ancestor of a and b or an ancestor of b,
 * or NULL: in O(depth), not O(depth^2) (chains can be any depth). */
static const m3g_node *common_ancestor(const m3g_node *a, const m3g_node *b)
{
    int da = depth_of(a), db = depth_of(b);
    for (; da > db; da--)
        a = a->parent;
    for (; db > da; db--)
        b = b->parent;
    while (a != b) {
        a = a->parent;
        b = b->parent;
    }
    return a;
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
    common = common_ancestor(n, target);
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

/* ---- alignment ------------------------------------------------------------ */

static int valid_target(int target)
{
    return target >= M3G_NONE && target <= M3G_Z_AXIS;
}

m3g_status m3g_node_set_alignment(m3g_node *n, m3g_node *z_ref, int z_target, m3g_node *y_ref,
                                  int y_target)
{
    if (!valid_target(z_target) || !valid_target(y_target))
        return M3G_INVALID_VALUE;
    if (z_ref == n || y_ref == n)
        return M3G_INVALID_VALUE;
    if (z_ref == y_ref && z_target == y_target && z_target != M3G_NONE)
        return M3G_INVALID_VALUE;
    set_slot(&n->align[0], z_target != M3G_NONE ? z_ref : NULL, z_target);
    set_slot(&n->align[1], y_target != M3G_NONE ? y_ref : NULL, y_target);
    return M3G_OK;
}

/* 0 for M3G_Z_AXIS, 1 for M3G_Y_AXIS, -1 for anything else. */
static int axis_slot(int axis)
{
    return axis == M3G_Z_AXIS ? 0 : axis == M3G_Y_AXIS ? 1 : -1;
}

m3g_status m3g_node_get_alignment_reference(const m3g_node *n, int axis, m3g_node **ref)
{
    int i = axis_slot(axis);
    if (!ref)
        return M3G_NULL_POINTER;
    if (i < 0)
        return M3G_INVALID_VALUE;
    *ref = n->align[i].ref;
    return M3G_OK;
}

m3g_status m3g_node_get_alignment_target(const m3g_node *n, int axis, int *target)
{
    int i = axis_slot(axis);
    if (!target)
        return M3G_NULL_POINTER;
    if (i < 0)
        return M3G_INVALID_VALUE;
    *target = n->align[i].target;
    return M3G_OK;
}

static const m3g_node *root_of(const m3g_node *n)
{
    while (n->parent)
        n = n->parent;
    return n;
}

/* *out <- the transform from r's coordinates to those n's own transform maps
 * into (n's parent's, or for a root n the space above it). */
static m3g_status transform_to_parent_space(m3g_node *n, m3g_node *r, m3g_transform *out)
{
    int found = 0;
    m3g_status st;
    if (n->parent) {
        st = m3g_node_get_transform_to(r, n->parent, out, &found);
    } else {
        m3g_transform c, to_n;
        st = m3g_node_get_transform_to(r, n, &to_n, &found);
        if (st == M3G_OK && found) {
            m3g_transformable_composite(&n->transformable, &c);
            glm_mat4_mul(M3G_MAT4(&c), M3G_MAT4(&to_n), M3G_MAT4(out));
        }
    }
    if (st == M3G_OK && !found)
        st = M3G_INVALID_OPERATION; /* checked before: cannot happen */
    return st;
}

/* The unit direction of `target` of r as seen from n: in n's parent space
 * relative to n's translation, then (with `local`) rotated into n's own
 * orientation. *ok is 0 when it has (nearly) no length. */
static m3g_status target_direction(m3g_node *n, m3g_node *r, int target, int local, vec3 dir,
                                   int *ok)
{
    m3g_transform t;
    vec4 v = {0.0f, 0.0f, 0.0f, 0.0f}, out;
    m3g_status st = transform_to_parent_space(n, r, &t);
    float len;
    *ok = 0;
    if (st != M3G_OK)
        return st;
    switch (target) {
    case M3G_ORIGIN:
        v[3] = 1.0f;
        break;
    case M3G_X_AXIS:
        v[0] = 1.0f;
        break;
    case M3G_Y_AXIS:
        v[1] = 1.0f;
        break;
    default:
        v[2] = 1.0f;
        break;
    }
    glm_mat4_mulv(M3G_MAT4(&t), v, out);
    if (target == M3G_ORIGIN) {
        const float *tr = n->transformable.translation;
        out[0] -= tr[0];
        out[1] -= tr[1];
        out[2] -= tr[2];
    }
    dir[0] = out[0];
    dir[1] = out[1];
    dir[2] = out[2];
    if (local) {
        /* into the node's rotated frame: conj(q) * dir */
        versor inv;
        vec3 r3;
        glm_quat_conjugate(n->transformable.orientation, inv);
        glm_quat_rotatev(inv, dir, r3);
        glm_vec3_copy(r3, dir);
    }
    len = glm_vec3_norm(dir);
    if (!(len > 1e-6f) || !isfinite(len))
        return M3G_OK;
    glm_vec3_scale(dir, 1.0f / len, dir);
    *ok = 1;
    return M3G_OK;
}

/* The shortest rotation taking unit vector a to unit vector b. */
static void rotation_between(vec3 a, vec3 b, versor q)
{
    glm_quat_from_vecs(a, b, q);
    m3g_quat_normalize(q);
}

static m3g_status align_one(m3g_node *n, m3g_node *ref)
{
    m3g_align_slot *z = &n->align[0], *y = &n->align[1];
    const m3g_node *root;
    int i, ok;
    m3g_status st;

    if (z->target == M3G_NONE && y->target == M3G_NONE)
        return M3G_OK;
    root = root_of(n);
    for (i = 0; i < 2; i++) {
        const m3g_node *r = n->align[i].ref;
        if (r && ((r != n && is_ancestor_or_self(n, r)) || root_of(r) != root))
            return M3G_INVALID_OPERATION;
        if (n->align[i].target != M3G_NONE && !r && ref == n)
            return M3G_INVALID_OPERATION;
    }
    if (z->target != M3G_NONE) {
        vec3 dir, src = {0.0f, 0.0f, 1.0f};
        st = target_direction(n, z->ref ? z->ref : ref, z->target, 0, dir, &ok);
        if (st != M3G_OK)
            return st;
        if (ok)
            rotation_between(src, dir, n->transformable.orientation);
    }
    if (y->target != M3G_NONE) {
        vec3 dir, src = {0.0f, 1.0f, 0.0f};
        const int constrained = z->target != M3G_NONE;
        st = target_direction(n, y->ref ? y->ref : ref, y->target, constrained, dir, &ok);
        if (st != M3G_OK)
            return st;
        if (ok && constrained) {
            /* about the node's Z axis only: the projection on its XY plane */
            float xy = sqrtf(dir[0] * dir[0] + dir[1] * dir[1]);
            if (xy > 1e-5f) {
                /* R_z(a) takes +Y to (-sin a, cos a, 0) */
                float half = 0.5f * atan2f(-dir[0] / xy, dir[1] / xy);
                versor rot = {0.0f, 0.0f, sinf(half), cosf(half)}, r;
                glm_quat_mul(n->transformable.orientation, rot, r);
                memcpy(n->transformable.orientation, r, sizeof r);
                m3g_quat_normalize(n->transformable.orientation);
            }
        } else if (ok) {
            rotation_between(src, dir, n->transformable.orientation);
        }
    }
    return M3G_OK;
}

typedef struct align_frame {
    m3g_node *n;
    int next; /* the next child to align */
} align_frame;

/* n, then the nodes below it depth first, with an explicit stack. */
static m3g_status align_subtree(m3g_node *n, m3g_node *ref)
{
    align_frame local[16];
    m3g_stack stack;
    align_frame *f;
    m3g_status st = align_one(n, ref);

    if (st != M3G_OK)
        return st;
    m3g_stack_init(&stack, local, (int)(sizeof local / sizeof local[0]), sizeof local[0]);
    f = (align_frame *)m3g_stack_push(&stack);
    f->n = n;
    f->next = 0;
    while (stack.count) {
        m3g_node *c;
        f = (align_frame *)m3g_stack_top(&stack);
        if (f->next >= m3g_node_subnode_count(f->n)) {
            stack.count--;
            continue;
        }
        c = m3g_node_subnode(f->n, f->next++);
        if (!c)
            continue;
        if ((st = align_one(c, ref)) != M3G_OK)
            break;
        f = (align_frame *)m3g_stack_push(&stack);
        if (!f) {
            st = M3G_NO_MEMORY;
            break;
        }
        f->n = c;
        f->next = 0;
    }
    m3g_stack_release(&stack);
    return st;
}

m3g_status m3g_node_align(m3g_node *n, m3g_node *ref)
{
    if (ref && root_of(ref) != root_of(n))
        return M3G_INVALID_VALUE;
    return align_subtree(n, ref ? ref : n);
}
