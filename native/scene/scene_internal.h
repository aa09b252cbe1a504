/*
 * scene_internal.h - structs of the scene-graph classes and the class-table
 * entries that derived classes chain to.
 */
#ifndef M3G_SCENE_INTERNAL_H
#define M3G_SCENE_INTERNAL_H

#include "anim_internal.h"
#include "scene_classes.h"
#include "m3g_cglm.h"

/* A column-major m3g_transform seen as cglm's mat4. */
#define M3G_MAT4(t) ((vec4 *)(t)->m)
#define M3G_CMAT4(t) ((vec4 *)(t)->m)

struct m3g_transformable {
    m3g_object base;
    float translation[3];
    float orientation[4]; /* unit quaternion x, y, z, w */
    float scale[3];
    m3g_transform matrix; /* M */
};

/* One axis of a node's alignment (spec section 5.3; node.c). `ref` is a weak
 * reference: not counted (a node may align to its own ancestor, which would
 * make a counted cycle); while non-NULL the slot is linked through `next`
 * into ref->align_referrers, and when the referenced node is destroyed the
 * slot is cleared (ref NULL, target M3G_NONE). */
typedef struct m3g_align_slot {
    m3g_node *ref;
    struct m3g_align_slot *next;
    int32_t target; /* M3G_NONE .. M3G_Z_AXIS */
} m3g_align_slot;

struct m3g_node {
    m3g_transformable transformable;
    m3g_node *parent; /* not counted: the parent holds the child */
    uint16_t alpha;   /* 16-bit fixed point, 65535 = 1.0 */
    uint8_t rendering_enabled;
    uint8_t picking_enabled;
    int32_t scope;
    m3g_align_slot align[2];          /* [0] Z axis, [1] Y axis */
    m3g_align_slot *align_referrers;  /* the slots of other nodes whose ref is this node */
};

struct m3g_group {
    m3g_node node;
    m3g_node **children; /* counted */
    int child_count;
    int child_capacity;
};

struct m3g_world {
    m3g_group group;
    m3g_object *active_camera; /* counted */
    m3g_object *background;    /* counted */
};

/*
 * The class tables of the scene graph. A Transformable's class is an
 * m3g_transformable_class, a Node's an m3g_node_class (a Mesh's an
 * m3g_mesh_class, geometry_internal.h): each embeds its base's table first,
 * so obj->cls of such an object points at the whole table. What a base class
 * needs to know of its subclasses is an entry here, never a class id.
 */
typedef struct m3g_transformable_class {
    m3g_class cls;
    /* 1: setTransform takes any 4x4 matrix (Texture2D: a texture matrix may
     * be projective). 0: only an affine one, bottom row (0 0 0 1) (every
     * Node class, spec 5.1). */
    int general_matrix;
} m3g_transformable_class;

typedef struct m3g_node_class {
    m3g_transformable_class transformable;
    /* 1: a node of this class is always a root and never a Group's child or
     * a skeleton (World). */
    int root_only;
    /* 1 when `holder` (an ancestor of n, of this class) holds references
     * into n's subtree that would dangle if n were taken from its parent (a
     * SkinnedMesh's bones): Group.removeChild refuses that removal (spec
     * 5.4). NULL: never. */
    int (*pins_subtree)(const m3g_node *holder, const m3g_node *n);
} m3g_node_class;

static inline const m3g_transformable_class *m3g_transformable_class_of(const m3g_transformable *t)
{
    return (const m3g_transformable_class *)(const void *)t->base.cls;
}

static inline const m3g_node_class *m3g_node_class_of(const m3g_node *n)
{
    return (const m3g_node_class *)(const void *)n->transformable.base.cls;
}

/* The subnodes of n through its class entries (m3g_internal.h): their
 * number (0 when the class has none) and the index-th one (may be NULL). */
static inline int m3g_node_subnode_count(const m3g_node *n)
{
    const m3g_class *cls = n->transformable.base.cls;
    return cls->subnode_count ? cls->subnode_count((m3g_object *)&n->transformable.base) : 0;
}

static inline m3g_node *m3g_node_subnode(const m3g_node *n, int index)
{
    const m3g_class *cls = n->transformable.base.cls;
    return (m3g_node *)cls->subnode((m3g_object *)&n->transformable.base, index);
}

extern const m3g_transformable_class m3g_class_transformable;
extern const m3g_node_class m3g_class_node;
extern const m3g_node_class m3g_class_group;
extern const m3g_node_class m3g_class_world;

/* Initialises the Transformable part to identity. */
void m3g_transformable_init(m3g_transformable *t);
int m3g_transformable_is_compatible(int property);
void m3g_transformable_apply_animation(m3g_object *obj, int property, const float *v, int n);
float *m3g_transformable_animation_storage(m3g_object *obj, int property, int count, int *how);
/* out <- T R S M (no checks). */
void m3g_transformable_composite(const m3g_transformable *t, m3g_transform *out);

void m3g_node_init(m3g_node *n);
int m3g_node_is_compatible(int property);
void m3g_node_apply_animation(m3g_object *obj, int property, const float *v, int n);

/*
 * Alignment life cycle. Every concrete Node class must:
 * - call m3g_node_destroy from its destroy entry (it unlinks the node's own
 *   alignment references and clears those of the nodes aligned to it);
 * - call m3g_node_duplicate first thing in its duplicate entry, before
 *   anything that can fail (a copy has no parent; it links the copy's
 *   alignment references, so the copy is destroyable);
 * - when it has subnodes (children, a skeleton), call
 *   m3g_node_duplicate_alignment(src, dst) from its subnodes_duplicated
 *   entry for the top copy, so that the copies' alignment references into
 *   the duplicated subtree point at the copies.
 */
void m3g_node_destroy(m3g_object *obj);
m3g_status m3g_node_duplicate(m3g_object *src, m3g_object *dst);
/* Errors: M3G_NO_MEMORY (some references may still point into src's subtree;
 * dst stays destroyable). */
m3g_status m3g_node_duplicate_alignment(m3g_object *src, m3g_object *dst);
/* *out <- the node of dst_root's subtree at the place `node` (src_root or
 * below it) has in src_root's subtree, or NULL when the two subtrees differ
 * in shape there (dst_root is meant to be a duplicate of src_root).
 * Errors: M3G_NO_MEMORY (*out NULL). */
m3g_status m3g_node_counterpart(const m3g_node *src_root, m3g_node *dst_root,
                                const m3g_node *node, m3g_node **out);

void m3g_group_destroy(m3g_object *obj);
int m3g_group_references(m3g_object *obj, m3g_object **refs);
m3g_status m3g_group_duplicate(m3g_object *src, m3g_object *dst);
int m3g_group_animated_reference_count(m3g_object *obj);
m3g_object *m3g_group_animated_reference(m3g_object *obj, int index);
/* The subnode entries of the class table (m3g_internal.h): the children. */
int m3g_group_subnode_count(m3g_object *obj);
m3g_object *m3g_group_subnode(m3g_object *obj, int index);
m3g_status m3g_group_adopt_subnode(m3g_object *dst, m3g_object *copy);
m3g_object *m3g_group_detach_subnode(m3g_object *obj);
m3g_status m3g_group_subnodes_duplicated(m3g_object *src, m3g_object *dst, int top);
/* 1 when child (parentless, not g) is an ancestor of g, the check
 * m3g_group_add_child makes; *steps <- the parent links it followed (0 when
 * child has no subnodes: the tests count them to show the check is cheap). */
int m3g_group_ancestor_check(const m3g_group *g, const m3g_node *child, int *steps);
#define M3G_GROUP_SUBNODE_ENTRIES                                                                  \
    .subnode_count = m3g_group_subnode_count, .subnode = m3g_group_subnode,                        \
    .adopt_subnode = m3g_group_adopt_subnode, .detach_subnode = m3g_group_detach_subnode,          \
    .subnodes_duplicated = m3g_group_subnodes_duplicated

#endif
