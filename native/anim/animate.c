/*
 * animate.c - the animation part of Object3D: the sorted track list, the
 * controller mapping and validity shared by both animate() paths, and the
 * straightforward path: the walk over the animated references, per property
 * the weighted sum of the active tracks' samples handed to the class's apply
 * entry. animate() itself replays the root's flattened plan (anim_plan.c);
 * this path is its reference (tests) and its fallback.
 */
#include "keyframe_sampler.h"

m3g_status m3g_object_add_animation_track(m3g_object *obj, m3g_animation_track *track)
{
    return m3g_object_add_animation_track_ex(obj, track, NULL);
}

m3g_status m3g_object_add_animation_track_ex(m3g_object *obj, m3g_animation_track *track,
                                             m3g_reason *why)
{
    int i, pos, count;
    m3g_why_clear(why);
    if (!track)
        return m3g_fail(why, M3G_REASON_TRACK_NULL);
    if (!obj->cls->is_compatible || !obj->cls->is_compatible(track->property))
        return m3g_fail(why, M3G_REASON_TRACK_NOT_ANIMATABLE);
    count = track->sequence->component_count;
    for (i = 0; i < obj->track_count; i++) {
        const m3g_animation_track *t = obj->tracks[i];
        if (t == track)
            return m3g_fail(why, M3G_REASON_TRACK_ALREADY_ATTACHED);
        if (t->property == track->property && t->sequence->component_count != count)
            return m3g_fail(why, M3G_REASON_TRACK_COMPONENTS_DIFFER);
    }
    if (count > M3G_STACK_COMPONENTS && count > obj->anim_scratch_size) {
        float *s = (float *)m3g_alloc_array((size_t)count, sizeof(float));
        if (!s)
            return m3g_fail(why, M3G_REASON_NO_MEMORY);
        m3g_free_array(obj->anim_scratch, (size_t)obj->anim_scratch_size, sizeof(float));
        obj->anim_scratch = s;
        obj->anim_scratch_size = count;
    }
    {
        m3g_animation_track **a = (m3g_animation_track **)m3g_array_grow(
            obj->tracks, &obj->track_capacity, obj->track_count, sizeof *a);
        if (!a)
            return m3g_fail(why, M3G_REASON_NO_MEMORY);
        obj->tracks = a;
    }
    /* After every track of a lower or equal property: same-property tracks
     * stay adjacent and in insertion order. */
    for (pos = obj->track_count; pos > 0 && obj->tracks[pos - 1]->property > track->property; pos--)
        obj->tracks[pos] = obj->tracks[pos - 1];
    obj->tracks[pos] = (m3g_animation_track *)m3g_object_ref(&track->base);
    obj->track_count++;
    m3g_object_touch(obj);
    return M3G_OK;
}

void m3g_object_remove_animation_track(m3g_object *obj, m3g_animation_track *track)
{
    int i;
    if (!track)
        return;
    for (i = 0; i < obj->track_count; i++) {
        if (obj->tracks[i] == track) {
            memmove(obj->tracks + i, obj->tracks + i + 1,
                    (size_t)(obj->track_count - i - 1) * sizeof *obj->tracks);
            obj->track_count--;
            m3g_object_touch(obj);
            m3g_object_unref(&track->base);
            return;
        }
    }
}

int m3g_object_get_animation_track_count(const m3g_object *obj)
{
    return obj->track_count;
}

m3g_status m3g_object_get_animation_track(const m3g_object *obj, int index,
                                          m3g_animation_track **track)
{
    return m3g_object_get_animation_track_ex(obj, index, track, NULL);
}

m3g_status m3g_object_get_animation_track_ex(const m3g_object *obj, int index,
                                             m3g_animation_track **track, m3g_reason *why)
{
    m3g_why_clear(why);
    if (index < 0 || index >= obj->track_count)
        return m3g_fail(why, M3G_REASON_TRACK_INDEX);
    if (track)
        *track = obj->tracks[index];
    return M3G_OK;
}

/* The controller's sequence time at world time w, rounded to the
 * millisecond the track samples (section 3). */
static int32_t sequence_time(const m3g_animation_controller *c, int32_t w)
{
    return m3g_round_to_int(m3g_controller_position(c, w));
}

/* Whether the sample taken at rounded sequence time r, constant for sequence
 * times [r, r + seq_validity), is still what world time w gives. Backwards
 * the sampler's forward-looking figure says nothing: only r itself counts. */
static int same_sample(const m3g_animation_controller *c, int32_t w, int32_t r,
                       int32_t seq_validity)
{
    int32_t s = sequence_time(c, w);
    return c->speed > 0.0f ? (int64_t)s < (int64_t)r + seq_validity : s >= r;
}

/*
 * World time from t for which the track's sample stays the one taken at
 * rounded sequence time r (the largest v, or a smaller one, such that
 * t .. t + v - 1 all give it). A stopped controller never changes it. The
 * float mapping is monotonic in world time, so the sample holds up to the
 * first world time that leaves the window and no further check is needed
 * below it; but it is not linear (it rounds at each step, and past 2^24 it
 * moves in steps of several milliseconds), so the division only estimates
 * that world time and the mapping itself confirms it. World times past
 * INT32_MAX do not exist, so the search stops there. c's per-time cache must
 * be the one for t.
 */
#define EXACT_SPAN (1 << 22)

/* The mapping's MAPPING_* class at world time t: it depends on the controller
 * and t only, so it is worked out once per controller and world time. The
 * common case, MAPPING_EXACT: speed 1, a whole s_ref and times within 2^22
 * keep every float step exact up to 2^24, so the sequence time advances
 * exactly with the world time (for windows up to 2^22). */
static int mapping_class(const m3g_animation_controller *c, int32_t t)
{
    if (c->speed == 0.0f)
        return MAPPING_STOPPED;
    if (!isfinite(c->speed))
        return MAPPING_NOT_FINITE;
    if (c->speed == 1.0f && fabsf(c->ref_sequence_time) <= EXACT_SPAN &&
        c->ref_sequence_time == floorf(c->ref_sequence_time) && t >= -EXACT_SPAN &&
        t <= EXACT_SPAN && c->ref_world_time >= -EXACT_SPAN && c->ref_world_time <= EXACT_SPAN)
        return MAPPING_EXACT;
    return MAPPING_GENERAL;
}

void m3g_controller_at(m3g_animation_controller *c, int32_t t)
{
    if (!c->cache_valid || c->cached_world_time != t) {
        c->cached_sequence_time = sequence_time(c, t);
        c->cached_world_time = t;
        c->cached_mapping = mapping_class(c, t);
        c->cache_valid = 1;
    }
}

static int32_t world_validity(const m3g_animation_controller *c, int32_t t, int32_t r,
                              int32_t seq_validity)
{
    const float speed = c->speed;
    const int mapping = c->cached_mapping; /* mapping_class(c, t) */
    const int64_t limit = (int64_t)INT32_MAX - t + 1; /* covers t .. INT32_MAX */
    double x, edge, d;
    int64_t v, lo, hi;

    if (mapping == MAPPING_STOPPED)
        return M3G_VALIDITY_INFINITE;
    if (mapping == MAPPING_NOT_FINITE)
        return 1;
    if (speed > 0.0f && seq_validity == M3G_VALIDITY_INFINITE)
        return M3G_VALIDITY_INFINITE;
    if (mapping == MAPPING_EXACT && seq_validity <= EXACT_SPAN)
        return seq_validity;
    /* The unrounded position where the rounding leaves the window. */
    x = m3g_controller_position(c, t);
    edge = speed > 0.0f ? (double)r + seq_validity - 0.5 : (double)r - 0.5;
    d = ceil((edge - x) / speed);
    if (d >= (double)limit)
        v = limit;
    else if (d >= 1.0)
        v = (int64_t)d;
    else
        v = 1; /* also a NaN position (NaN s_ref) */
    /* One past the estimate absorbs its rounding (the same sample at t + v
     * means the same at every earlier time too); else confirm the estimate,
     * or search below it. */
    if (v < limit && same_sample(c, (int32_t)(t + v), r, seq_validity)) {
        v++;
    } else if (!same_sample(c, (int32_t)(t + v - 1), r, seq_validity)) {
        /* same at t + lo - 1 (lo = 1: t itself), not at t + hi - 1 */
        lo = 1;
        hi = v;
        while (hi - lo > 1) {
            int64_t mid = lo + (hi - lo) / 2;
            if (same_sample(c, (int32_t)(t + mid - 1), r, seq_validity))
                lo = mid;
            else
                hi = mid;
        }
        v = lo;
    }
    return clamp_validity(v);
}

int32_t m3g_controller_validity(const m3g_animation_controller *c, int32_t t,
                                int32_t seq_validity)
{
    int32_t v = world_validity(c, t, c->cached_sequence_time, seq_validity);
    if (c->start != c->end)
        v = m3g_min_i32(v, clamp_validity((int64_t)c->end - t));
    return v;
}

/* One track's weighted sample into acc (section 3 and 4). */
static m3g_status contribute(m3g_animation_track *track, int32_t t, float *acc, float *weight_sum,
                             int32_t *validity, m3g_reason *why)
{
    m3g_animation_controller *c = track->controller;
    int32_t seq_validity;
    m3g_status st;

    if (!c)
        return M3G_OK;
    if (c->start != c->end) {
        if (t < c->start) {
            *validity = m3g_min_i32(*validity, clamp_validity((int64_t)c->start - t));
            return M3G_OK;
        }
        if (t >= c->end)
            return M3G_OK;
    }
    if (!(c->weight > 0.0f))
        return M3G_OK;
    m3g_controller_at(c, t);
    st = m3g_keyframe_sequence_accumulate(track->sequence, c->cached_sequence_time, c->weight, acc,
                                          &track->cursor, &seq_validity, why);
    if (st != M3G_OK)
        return st;
    *weight_sum += c->weight;
    *validity = m3g_min_i32(*validity, m3g_controller_validity(c, t, seq_validity));
    return M3G_OK;
}

static m3g_status apply_tracks(m3g_object *obj, int32_t t, int32_t *validity, m3g_reason *why)
{
    float stack_acc[M3G_STACK_COMPONENTS];
    int i = 0, n = obj->track_count;

    while (i < n) {
        int property = obj->tracks[i]->property;
        int count = obj->tracks[i]->sequence->component_count;
        float *acc = count > M3G_STACK_COMPONENTS ? obj->anim_scratch : stack_acc;
        float weight_sum = 0.0f;
        int k;
        /* Most properties have at most 4 components: clear those inline. */
        acc[0] = acc[1] = acc[2] = acc[3] = 0.0f;
        for (k = 4; k < count; k++)
            acc[k] = 0.0f;
        for (; i < n && obj->tracks[i]->property == property; i++) {
            m3g_status st = contribute(obj->tracks[i], t, acc, &weight_sum, validity, why);
            if (st != M3G_OK)
                return st;
        }
        /* No active contributor: the property keeps its value. */
        if (weight_sum > 0.0f)
            obj->cls->apply_animation(obj, property, acc, count);
    }
    return M3G_OK;
}

typedef struct anim_frame {
    m3g_object *obj;
    int next; /* the next animated reference to follow */
} anim_frame;

m3g_status m3g_anim_walk(m3g_object *root, m3g_anim_visit visit, void *ctx, m3g_reason *why)
{
    anim_frame local[16];
    m3g_stack stack;
    anim_frame *f;
    m3g_status st;

    m3g_stack_init(&stack, local, (int)(sizeof local / sizeof local[0]), sizeof local[0]);
    f = (anim_frame *)m3g_stack_push(&stack);
    f->obj = root;
    f->next = 0;
    st = visit(ctx, root, why);
    while (st == M3G_OK && stack.count) {
        const m3g_class *cls;
        m3g_object *ref;
        f = (anim_frame *)m3g_stack_top(&stack);
        cls = f->obj->cls;
        if (!cls->animated_reference_count || f->next >= cls->animated_reference_count(f->obj)) {
            stack.count--;
            continue;
        }
        ref = cls->animated_reference(f->obj, f->next++);
        if (!ref)
            continue;
        f = (anim_frame *)m3g_stack_push(&stack);
        if (!f) {
            st = m3g_fail(why, M3G_REASON_NO_MEMORY);
            break;
        }
        f->obj = ref;
        f->next = 0;
        st = visit(ctx, ref, why);
    }
    m3g_stack_release(&stack);
    return st;
}

typedef struct reference_ctx {
    int32_t world_time;
    int32_t *validity;
} reference_ctx;

static m3g_status reference_visit(void *ctx, m3g_object *obj, m3g_reason *why)
{
    reference_ctx *r = (reference_ctx *)ctx;
    return obj->track_count ? apply_tracks(obj, r->world_time, r->validity, why) : M3G_OK;
}

m3g_status m3g_animate_reference(m3g_object *obj, int32_t world_time, int32_t *validity,
                                 m3g_reason *why)
{
    reference_ctx r;
    m3g_why_clear(why);
    r.world_time = world_time;
    r.validity = validity;
    return m3g_anim_walk(obj, reference_visit, &r, why);
}

m3g_status m3g_object_animate(m3g_object *obj, int32_t world_time, int32_t *validity)
{
    return m3g_object_animate_ex(obj, world_time, validity, NULL);
}

m3g_status m3g_object_animate_ex(m3g_object *obj, int32_t world_time, int32_t *validity,
                                 m3g_reason *why)
{
    int32_t v = M3G_VALIDITY_INFINITE;
    m3g_status st;
    M3G_ASSERT(obj);
    m3g_why_clear(why);
    st = m3g_animate_object(obj, world_time, &v, why);
    if (validity)
        *validity = v;
    return st;
}
