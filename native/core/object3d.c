/*
 * object3d.c - Object3D: reference counts, class checks, user ID, user
 * object, peer slot, getReferences, find and duplicate. The animation part of
 * Object3D (tracks, animate) lives in native/anim/animate.c.
 */
#include "m3g_internal.h"

const m3g_class m3g_class_object3d = {
    .id = M3G_CLASS_OBJECT3D,
    .name = "Object3D",
};

static m3g_user_object_hooks g_user_hooks;

void m3g_set_user_object_hooks(const m3g_user_object_hooks *hooks)
{
    if (hooks)
        g_user_hooks = *hooks;
    else
        memset(&g_user_hooks, 0, sizeof g_user_hooks);
}

static void release_user_object(void *user)
{
    if (user && g_user_hooks.release)
        g_user_hooks.release(user, g_user_hooks.ctx);
}

m3g_object *m3g_object_new(const m3g_class *cls)
{
    m3g_object *obj = (m3g_object *)m3g_alloc(cls->size);
    if (!obj)
        return NULL;
    obj->cls = cls;
    obj->ref_count = 1;
    return obj;
}

int m3g_class_is(const m3g_class *cls, m3g_class_id id)
{
    for (; cls; cls = cls->base)
        if (cls->id == id)
            return 1;
    return 0;
}

m3g_object *m3g_object_ref(m3g_object *obj)
{
    if (obj)
        obj->ref_count++;
    return obj;
}

static void destroy_object(m3g_object *obj)
{
    int i;
    if (obj->cls->destroy)
        obj->cls->destroy(obj);
    for (i = 0; i < obj->track_count; i++)
        m3g_object_unref((m3g_object *)obj->tracks[i]);
    m3g_free_array(obj->tracks, (size_t)obj->track_capacity, sizeof *obj->tracks);
    m3g_free_array(obj->anim_scratch, (size_t)obj->anim_scratch_size, sizeof(float));
    if (obj->anim_plan)
        obj->anim_plan->release(obj->anim_plan);
    release_user_object(obj->user_object);
    m3g_free(obj, obj->cls->size);
}

void m3g_object_unref(m3g_object *obj)
{
    m3g_object *dying;
    if (!obj || --obj->ref_count != 0)
        return;
    /* A dying object's subnodes may die with it, theirs too, to any depth:
     * they wait on a list linked through the header (destruction needs no
     * memory) instead of being destroyed by recursion. Taking the front
     * first keeps the children in order, each subtree before the next. */
    obj->dying_next = NULL;
    dying = obj;
    while (dying) {
        m3g_object *x = dying, *sub;
        dying = x->dying_next;
        if (x->cls->detach_subnode) {
            m3g_object *first = NULL, *last = NULL;
            while ((sub = x->cls->detach_subnode(x)) != NULL) {
                if (--sub->ref_count != 0)
                    continue;
                /* detached last to first: prepend, so the first comes first */
                sub->dying_next = first;
                first = sub;
                if (!last)
                    last = sub;
            }
            if (first) {
                last->dying_next = dying;
                dying = first;
            }
        }
        destroy_object(x);
    }
}

int m3g_object_get_ref_count(const m3g_object *obj)
{
    return obj->ref_count;
}

m3g_class_id m3g_object_get_class(const m3g_object *obj)
{
    return obj->cls->id;
}

int m3g_object_is_instance(const m3g_object *obj, m3g_class_id cls)
{
    return obj && m3g_class_is(obj->cls, cls);
}

int32_t m3g_object_get_user_id(const m3g_object *obj)
{
    return obj->user_id;
}

void m3g_object_set_user_id(m3g_object *obj, int32_t user_id)
{
    obj->user_id = user_id;
}

void *m3g_object_get_user_object(const m3g_object *obj)
{
    return obj->user_object;
}

void m3g_object_set_user_object(m3g_object *obj, void *user)
{
    void *old = obj->user_object;
    if (old == user)
        return;
    obj->user_object = user;
    release_user_object(old);
}

void *m3g_object_get_peer(const m3g_object *obj)
{
    return obj->peer;
}

void m3g_object_set_peer(m3g_object *obj, void *peer)
{
    obj->peer = peer;
}

/* Number of direct references; fills refs when non-NULL (caller sized it). */
static int collect_references(m3g_object *obj, m3g_object **refs)
{
    int n = obj->track_count;
    if (refs) {
        int i;
        for (i = 0; i < n; i++)
            refs[i] = (m3g_object *)obj->tracks[i];
    }
    if (obj->cls->get_references)
        n += obj->cls->get_references(obj, refs ? refs + n : NULL);
    return n;
}

m3g_status m3g_object_get_references(m3g_object *obj, m3g_object **refs, int capacity, int *count)
{
    return m3g_object_get_references_ex(obj, refs, capacity, count, NULL);
}

m3g_status m3g_object_get_references_ex(m3g_object *obj, m3g_object **refs, int capacity,
                                        int *count, m3g_reason *why)
{
    int n = collect_references(obj, NULL);
    m3g_why_clear(why);
    if (count)
        *count = n;
    if (refs) {
        if (capacity < n)
            return m3g_fail(why, M3G_REASON_REFERENCES_TOO_SHORT);
        collect_references(obj, refs);
    }
    return M3G_OK;
}

m3g_status m3g_object_find(m3g_object *obj, int32_t user_id, m3g_object **out)
{
    m3g_object *local[64];
    m3g_stack stack;
    m3g_object *found = NULL;
    m3g_status st = M3G_OK;

    if (!out)
        return M3G_NULL_POINTER;
    *out = NULL;

    /* Depth first without recursion: each object's references go on the
     * stack in reverse, so they come off in getReferences order. */
    m3g_stack_init(&stack, local, (int)(sizeof local / sizeof local[0]), sizeof local[0]);
    *(m3g_object **)m3g_stack_push(&stack) = obj;
    while (stack.count && !found) {
        m3g_object *o = *(m3g_object **)m3g_stack_top(&stack);
        m3g_object **refs;
        int n, i;
        stack.count--;
        if (!o)
            continue;
        if (o->user_id == user_id) {
            found = o;
            break;
        }
        n = collect_references(o, NULL);
        if (n == 0)
            continue;
        st = m3g_stack_reserve(&stack, n);
        if (st != M3G_OK)
            break; /* no memory: the caller must not read this as "not found" */
        refs = (m3g_object **)m3g_stack_at(&stack, stack.count);
        collect_references(o, refs);
        for (i = 0; i < n / 2; i++) {
            m3g_object *t = refs[i];
            refs[i] = refs[n - 1 - i];
            refs[n - 1 - i] = t;
        }
        stack.count += n;
    }
    m3g_stack_release(&stack);
    *out = found;
    return st;
}

/* A copy of obj alone: header and class part, not its subnodes. */
static m3g_status copy_one(m3g_object *obj, m3g_object **out)
{
    m3g_object *dst;
    m3g_status st;
    int i;

    *out = NULL;
    dst = (m3g_object *)m3g_alloc(obj->cls->size);
    if (!dst)
        return M3G_NO_MEMORY;
    memcpy(dst, obj, obj->cls->size);

    /* Header: fresh count, own track array and scratch, shared user object.
     * The class fix-up runs first and always leaves dst destroyable, so any
     * failure below is undone by one unref. */
    dst->ref_count = 1;
    dst->peer = NULL;
    dst->tracks = NULL;
    dst->track_count = dst->track_capacity = 0;
    dst->anim_scratch = NULL;
    dst->anim_scratch_size = 0;
    dst->anim_plan = NULL; /* built again on its first animate() */
    dst->user_object = NULL;
    st = obj->cls->duplicate ? obj->cls->duplicate(obj, dst) : M3G_OK;
    if (st == M3G_OK && obj->track_count > 0) {
        dst->tracks = (m3g_animation_track **)m3g_alloc_array((size_t)obj->track_capacity,
                                                               sizeof *dst->tracks);
        if (!dst->tracks) {
            st = M3G_NO_MEMORY;
        } else {
            dst->track_capacity = obj->track_capacity;
            for (i = 0; i < obj->track_count; i++)
                dst->tracks[i] = (m3g_animation_track *)m3g_object_ref((m3g_object *)obj->tracks[i]);
            dst->track_count = obj->track_count;
        }
    }
    if (st == M3G_OK && obj->anim_scratch_size > 0) {
        dst->anim_scratch = (float *)m3g_alloc_array((size_t)obj->anim_scratch_size, sizeof(float));
        if (!dst->anim_scratch)
            st = M3G_NO_MEMORY;
        else
            dst->anim_scratch_size = obj->anim_scratch_size;
    }
    if (st != M3G_OK) {
        m3g_object_unref(dst);
        return st;
    }
    if (obj->user_object)
        dst->user_object = g_user_hooks.retain
                               ? g_user_hooks.retain(obj->user_object, g_user_hooks.ctx)
                               : obj->user_object;
    *out = dst;
    return M3G_OK;
}

typedef struct dup_frame {
    m3g_object *src;
    m3g_object *dst; /* borrowed: the top copy holds it */
    int next;        /* the next subnode of src to copy */
} dup_frame;

m3g_status m3g_object_duplicate(m3g_object *obj, m3g_object **out)
{
    dup_frame local[16];
    m3g_stack stack;
    dup_frame *f;
    m3g_object *top;
    m3g_status st;

    if (!out)
        return M3G_NULL_POINTER;
    *out = NULL;
    M3G_ASSERT(obj);
    st = copy_one(obj, &top);
    if (st != M3G_OK)
        return st;
    /* The subtree below obj, depth first with an explicit stack: each copy
     * joins its parent's copy as soon as it exists, so one unref of `top`
     * undoes everything on failure. */
    m3g_stack_init(&stack, local, (int)(sizeof local / sizeof local[0]), sizeof local[0]);
    f = (dup_frame *)m3g_stack_push(&stack);
    f->src = obj;
    f->dst = top;
    f->next = 0;
    while (st == M3G_OK && stack.count) {
        const m3g_class *cls;
        int n;
        f = (dup_frame *)m3g_stack_top(&stack);
        cls = f->src->cls;
        n = cls->subnode_count ? cls->subnode_count(f->src) : 0;
        if (f->next < n) {
            m3g_object *dst = f->dst, *sub = cls->subnode(f->src, f->next++), *copy;
            if (!sub)
                continue;
            st = copy_one(sub, &copy);
            if (st != M3G_OK)
                break;
            st = cls->adopt_subnode(dst, copy);
            m3g_object_unref(copy); /* dst holds it now, or it goes */
            if (st != M3G_OK)
                break;
            f = (dup_frame *)m3g_stack_push(&stack);
            if (!f) {
                st = M3G_NO_MEMORY;
                break;
            }
            f->src = sub;
            f->dst = copy;
            f->next = 0;
        } else {
            if (cls->subnodes_duplicated)
                st = cls->subnodes_duplicated(f->src, f->dst, stack.count == 1);
            stack.count--;
        }
    }
    m3g_stack_release(&stack);
    if (st != M3G_OK) {
        m3g_object_unref(top);
        return st;
    }
    *out = top;
    return M3G_OK;
}
