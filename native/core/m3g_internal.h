/*
 * m3g_internal.h - what every layer of the core shares: allocation, the
 * object header and the class table. Not installed.
 */
#ifndef M3G_INTERNAL_H
#define M3G_INTERNAL_H

/* Only what the object model needs: each layer includes the public headers
 * of its own classes (an upper layer is not reachable from here). */
#include <m3g/m3g_types.h>
#include <m3g/m3g_memory.h>
#include <m3g/m3g_reasons.h>
#include <m3g/object3d.h>
#include <assert.h>
#include <string.h>

/* The receiver rule (m3g_types.h): a call's receiver is never NULL. That is
 * the caller's contract, checked only here, in debug builds (NDEBUG unset:
 * CMAKE_BUILD_TYPE=Debug), never turned into a status. Arguments that the
 * spec lets be null are checked in the open and give M3G_NULL_POINTER. */
#define M3G_ASSERT(cond) assert(cond)

/* --- allocation (memory.c) ------------------------------------------------ */

/* Zero-filled block of `size` bytes, or NULL. */
void *m3g_alloc(size_t size);
/* Releases a block from m3g_alloc; NULL is ignored. `size` must be the size
 * that was asked for (custom allocators may rely on it). */
void m3g_free(void *block, size_t size);
/* Zero-filled array of n elements of `elem` bytes, or NULL (also on overflow). */
void *m3g_alloc_array(size_t n, size_t elem);
void m3g_free_array(void *block, size_t n, size_t elem);
/* Room for one more element in a growable array of `count` used elements and
 * *capacity allocated (doubling, from 4): returns the array (the same one
 * when it has room, else a copy in a new block, the old one released and
 * *capacity updated), or NULL when out of memory (array and *capacity are
 * then unchanged). Usage: a = m3g_array_grow(a, &cap, n, sizeof *a). */
void *m3g_array_grow(void *array, int *capacity, int count, size_t elem);
/* A scratch block of at least `need` bytes: `block` itself when *size is
 * enough, else a new zeroed block (the old one released, *size updated; the
 * contents are not kept), or NULL when out of memory (block and *size are
 * then unchanged). */
void *m3g_scratch_reserve(void *block, size_t *size, size_t need);

/* A LIFO of `elem`-byte entries for the graph walks (scene graphs can be any
 * depth, the C stack cannot): it starts in a caller's buffer, so shallow
 * graphs allocate nothing, and moves to allocator memory when it outgrows
 * it. Release with m3g_stack_release. */
typedef struct m3g_stack {
    unsigned char *items;
    int count;
    int capacity;
    size_t elem;
    void *local; /* the caller's buffer: never released */
} m3g_stack;
void m3g_stack_init(m3g_stack *s, void *local, int local_capacity, size_t elem);
/* Room for `n` more entries: M3G_OK, or M3G_NO_MEMORY with the stack as it was. */
m3g_status m3g_stack_reserve(m3g_stack *s, int n);
/* The new top entry (uninitialised), or NULL when out of memory. */
void *m3g_stack_push(m3g_stack *s);
/* Entry i from the bottom (0 <= i < count). */
static inline void *m3g_stack_at(m3g_stack *s, int i)
{
    return s->items + (size_t)i * s->elem;
}
static inline void *m3g_stack_top(m3g_stack *s)
{
    return m3g_stack_at(s, s->count - 1);
}
void m3g_stack_release(m3g_stack *s);

/* --- failure reasons (status.c, table in m3g_reasons.h) ------------------ */

/* How a call with an `_ex` variant reports: it clears *why on entry and
 * fails only through m3g_fail, which records the reason (why may be NULL)
 * and returns the reason's status from the table. */
static inline void m3g_why_clear(m3g_reason *why)
{
    if (why)
        *why = M3G_REASON_NONE;
}
m3g_status m3g_fail(m3g_reason *why, m3g_reason reason);
/* A failure passed on from a call that reports a status only (allocation). */
static inline m3g_status m3g_fail_status(m3g_reason *why, m3g_status status)
{
    return m3g_fail(why, m3g_reason_of_status(status));
}

/* --- class table -------------------------------------------------------- */

/* How a class's animation_storage entry takes a value. */
enum {
    M3G_ANIM_STORE_COPY, /* the components copied */
    M3G_ANIM_STORE_QUAT  /* 4 copied, then m3g_quat_normalize */
};

typedef struct m3g_class m3g_class;
struct m3g_class {
    m3g_class_id id;
    const char *name;
    const m3g_class *base; /* NULL for Object3D */
    size_t size;           /* sizeof the concrete struct; 0 for abstract classes */

    /* Releases what the class-specific part owns (not the header). NULL: nothing. */
    void (*destroy)(m3g_object *obj);
    /* Class-specific references (after the animation tracks): writes them to
     * refs when non-NULL, returns their number. NULL: none. */
    int (*get_references)(m3g_object *obj, m3g_object **refs);
    /* Fixes up `dst`, a byte copy of `src` whose header is already done: takes
     * the references and deep copies the class-specific part owns. On error,
     * `dst` must be left destroyable (owned pointers NULL or valid). */
    m3g_status (*duplicate)(m3g_object *src, m3g_object *dst);
    /* 1 when `property` (M3G_ALPHA..M3G_VISIBILITY) is animatable here. */
    int (*is_compatible)(int property);
    /* Writes a blended animation value (`count` components, count valid for
     * the property) with the class's clamping rules. */
    void (*apply_animation)(m3g_object *obj, int property, const float *value, int count);
    /* Where apply_animation would only copy the value of `property`
     * (`count` components) into the object: returns that storage and sets
     * *how (M3G_ANIM_STORE_*), so that animate()'s plan writes it without a
     * call; only for 3 or 4 components. NULL (or no entry): only through
     * apply_animation. The storage lives as long as the object. */
    float *(*animation_storage)(m3g_object *obj, int property, int count, int *how);
    /* The objects animate() follows from this one (spec section 4), in
     * order: count, then each by index (NULL entries are skipped). Whoever
     * changes what these return calls m3g_object_touch. NULL: none. */
    int (*animated_reference_count)(m3g_object *obj);
    m3g_object *(*animated_reference)(m3g_object *obj, int index);

    /* The nodes this object holds below it in the scene graph (a Group's
     * children, a SkinnedMesh's skeleton): the chains that can be any
     * length. duplicate copies them instead of sharing them and destruction
     * releases them, both without recursion, through these entries (the
     * `duplicate` and `destroy` entries leave them alone). Count, then each
     * by index (NULL entries are skipped). NULL: none. */
    int (*subnode_count)(m3g_object *obj);
    m3g_object *(*subnode)(m3g_object *obj, int index);
    /* Makes `copy` (the duplicate of the next subnode of the source, in
     * index order) a subnode of dst, which takes its own reference.
     * Errors: M3G_NO_MEMORY (dst unchanged). */
    m3g_status (*adopt_subnode)(m3g_object *dst, m3g_object *copy);
    /* Removes one subnode (parent link cleared) and hands over the reference
     * obj held on it; NULL when none is left. Called on a dying object
     * before `destroy`; must not allocate. */
    m3g_object *(*detach_subnode)(m3g_object *obj);
    /* Runs when all of dst's subnodes (and theirs) are copies: the fix-ups
     * that need them (bone references). `top` is 1 for the object that
     * m3g_object_duplicate was called on. On error dst stays destroyable. */
    m3g_status (*subnodes_duplicated)(m3g_object *src, m3g_object *dst, int top);
};

/* --- object header -------------------------------------------------------- */

/* animate()'s flattened plan for one root: the header of a block the
 * animation layer (native/anim/anim_plan.c) owns and frees through
 * `release`, so that the core does not link against that layer. */
typedef struct m3g_anim_plan {
    void (*release)(struct m3g_anim_plan *plan);
} m3g_anim_plan;

struct m3g_object {
    const m3g_class *cls;
    int32_t ref_count;
    int32_t user_id;
    m3g_animation_track **tracks; /* owning, sorted by property */
    int track_count;
    int track_capacity;
    float *anim_scratch; /* blend buffer for properties wider than the stack one */
    int anim_scratch_size;
    void *user_object;
    void *peer;
    uint32_t generation; /* bumped by m3g_object_touch */
    /* animate()'s plan when this object is animated as a root (owned; NULL:
     * not built yet). */
    m3g_anim_plan *anim_plan;
    m3g_object *dying_next; /* m3g_object_unref's list of objects to destroy */
};

/* Allocates a zeroed object of cls->size with one reference. NULL on failure. */
m3g_object *m3g_object_new(const m3g_class *cls);
/* 1 when cls is `id` or derives from it. */
int m3g_class_is(const m3g_class *cls, m3g_class_id id);

extern const m3g_class m3g_class_object3d;

/* Records that obj's animation structure changed: its tracks, or the objects
 * its animated_reference entry returns. Cheap; call it on every such change. */
static inline void m3g_object_touch(m3g_object *obj)
{
    obj->generation++;
}

/* Small helpers */
static inline float m3g_clampf(float x, float lo, float hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}
static inline int32_t m3g_min_i32(int32_t a, int32_t b)
{
    return a < b ? a : b;
}
/* Round half away from zero, saturating to the int32 range; NaN gives 0.
 * Inline and without floor(): it runs once per animated track. */
static inline int32_t m3g_round_to_int(double x)
{
    if (x >= 0.0)
        return x < 2147483646.5 ? (int32_t)(x + 0.5) : INT32_MAX;
    if (x < 0.0)
        return x > -2147483647.5 ? -(int32_t)(-x + 0.5) : INT32_MIN;
    return 0; /* NaN */
}
/* Normalises q in place; a (near-)zero quaternion becomes (0,0,0,1). */
void m3g_quat_normalize(float q[4]);

#endif
