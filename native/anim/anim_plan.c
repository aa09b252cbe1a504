/*
 * anim_plan.c - animate()'s flattened plan per root (DESIGN.md, "Animation
 * plan"). Built on the first animate() of a root and after any change to
 * what it reaches, it holds:
 *  - the generations of everything it copied from (checked in visiting
 *    order before each use);
 *  - the distinct controllers, mapped once per call into their own array;
 *  - one accumulator per (reached object, property) in one float array;
 *  - the tracks, grouped by (blend rank, interpolation, component count),
 *    each with its current segment copied into contiguous hot data: a window
 *    of sequence times, 1/span, the key values or spline/SQUAD
 *    coefficients. The sequence is read again only when the time leaves the
 *    window.
 * Every sample is worked out with the same inline functions, the same
 * operands and in the same order as the straightforward path
 * (m3g_animate_reference), so the results are bit-identical.
 */
#include "keyframe_sampler.h"

#include <stdlib.h>

/* How a group's tracks are sampled. FAM_SLOW: through the sequence every
 * call (STEP, more than 4 components). */
enum { FAM_LINEAR, FAM_SPLINE, FAM_SLERP, FAM_SQUAD, FAM_SLOW };

#define HOT_COMPONENTS 4 /* widest property the hot data holds */

/* The per-family loops are instantiated with constants (family, width),
 * which only forced inlining guarantees; a build for size lets the compiler
 * choose. */
#if defined(__GNUC__) && !defined(M3G_OPTIMISE_SIZE)
#define HOT_INLINE __attribute__((always_inline))
#else
#define HOT_INLINE
#endif

typedef struct plan_check {
    /* The object's generation word (borrowed; the object is alive while
     * every check before it holds). */
    const uint32_t *word;
    uint32_t generation;
} plan_check;

/* Checks read ahead: the objects are scattered over the heap, and on a
 * large scene their words miss the caches. A prefetch of a freed object's
 * address is harmless (it never faults), so the read-ahead needs no check. */
#define CHECK_AHEAD 8
#if defined(__GNUC__)
#define PREFETCH(addr) __builtin_prefetch(addr)
#else
#define PREFETCH(addr) ((void)0)
#endif

/* One controller's mapping at this call's world time. */
typedef struct plan_ctl {
    m3g_animation_controller *c; /* borrowed, held by a checked track */
    int32_t seq_time;            /* rounded sequence time */
    float weight;
    int32_t v1;  /* world validity of a sample constant for 1 sequence ms */
    int active;  /* inside the active interval with a weight > 0 */
    int sampled; /* some track of it was sampled at seq validity 1 */
} plan_ctl;

/* The hot part every track has: the current segment as a window of
 * sequence times lo <= time < lo + span (span 0: no window yet). */
typedef struct plan_seg {
    int64_t lo;     /* sequence time of the segment's first key */
    int64_t span;   /* the segment's length (> 0) */
    float inv_span; /* the sequence's 1 / span for that segment */
    int32_t acc;    /* first float of the accumulator */
    int32_t ctl;    /* index into the controllers */
    int32_t slot;   /* index of the accumulator */
    /* The only track of its property: its sample goes straight to the
     * class's storage (plan_slot.store), as `how` says; NULL: blended in
     * the accumulator, written back after every track. */
    float *direct;
    int32_t how;
} plan_seg;

/* Per family: the segment's operands, as the sampler reads them. */
typedef struct hot_linear {
    plan_seg s;
    float a[HOT_COMPONENTS], d[HOT_COMPONENTS]; /* key value, next minus it */
} hot_linear;
typedef struct hot_spline {
    plan_seg s;
    float a[HOT_COMPONENTS], b[HOT_COMPONENTS];
    float t_out[HOT_COMPONENTS], t_in[HOT_COMPONENTS];
} hot_spline;
typedef struct hot_slerp {
    plan_seg s;
    float a[4], b[4];
    m3g_slerp keys;
} hot_slerp;
typedef struct hot_squad {
    plan_seg s;
    float a[4], b[4], qa[4], qb[4];
    m3g_slerp keys, inner;
} hot_squad;

/* The cold part: read only when a time leaves the window. */
typedef struct plan_cold {
    m3g_keyframe_sequence *ks; /* borrowed, held by a checked track */
    m3g_ks_cursor cursor;
} plan_cold;

typedef struct plan_group {
    int rank, family, count; /* count: components */
    int n;                   /* tracks */
    void *hot;               /* n hot_* of the family (plan_seg for FAM_SLOW) */
    size_t hot_size;
    plan_cold *cold;
} plan_group;

/* One property of one reached object: where its blend is summed. */
typedef struct plan_slot {
    m3g_object *obj;
    int property;
    int count;
    int32_t acc;
    /* The class's storage for the value (animation_storage): written
     * directly, as `how` says; NULL: through apply_animation. */
    float *store;
    int how;
    int tracks; /* tracks of the property with a controller */
} plan_slot;

typedef struct plan {
    m3g_anim_plan head;
    /* A reached sequence is invalid: animate through the walk, which fails
     * where and as the straightforward path does, until something changes. */
    int reference_only;
    plan_check *checks;
    int check_count, check_capacity;
    plan_ctl *ctls;
    int ctl_count;
    plan_group *groups;
    int group_count;
    plan_slot *slots;
    int slot_count, slot_capacity;
    int32_t *blended; /* the slots with no direct track: written back */
    int blended_count;
    /* Per slot: the call that last added to it. A slot whose stamp is not
     * this call's holds nothing yet: the first sample is added to a zero
     * (0 + x, as the walk's cleared blend buffer does: -0 becomes +0), so
     * nothing is cleared per call. */
    uint32_t *stamp;
    uint32_t call;
    float *acc;
    int acc_count;
} plan;

/* ---- lifetime ----------------------------------------------------------- */

static void plan_release(m3g_anim_plan *head)
{
    plan *p = (plan *)head;
    int g;
    for (g = 0; g < p->group_count; g++) {
        m3g_free_array(p->groups[g].hot, (size_t)p->groups[g].n, p->groups[g].hot_size);
        m3g_free_array(p->groups[g].cold, (size_t)p->groups[g].n, sizeof(plan_cold));
    }
    m3g_free_array(p->groups, (size_t)p->group_count, sizeof *p->groups);
    m3g_free_array(p->checks, (size_t)p->check_capacity, sizeof *p->checks);
    m3g_free_array(p->ctls, (size_t)p->ctl_count, sizeof *p->ctls);
    m3g_free_array(p->slots, (size_t)p->slot_capacity, sizeof *p->slots);
    m3g_free_array(p->blended, (size_t)p->blended_count, sizeof *p->blended);
    m3g_free_array(p->stamp, (size_t)p->slot_count, sizeof *p->stamp);
    m3g_free_array(p->acc, (size_t)p->acc_count, sizeof(float));
    m3g_free(p, sizeof *p);
}

/*
 * Whether nothing the plan copied has changed: checked in visiting order,
 * stopping at the first change. Every object reaches the list through objects
 * listed before it (a track after its object, a sequence after its track, an
 * animated reference after its referrer), so while those are unchanged it is
 * still referenced, hence alive, and reading its generation is safe.
 */
static int plan_is_current(const plan *p)
{
    const plan_check *c = p->checks;
    int i, n = p->check_count;
    for (i = 0; i < n; i++) {
        if (i + CHECK_AHEAD < n)
            PREFETCH(c[i + CHECK_AHEAD].word);
        if (*c[i].word != c[i].generation)
            return 0;
    }
    return 1;
}

/* ---- building ----------------------------------------------------------- */

/* One track as gathered, before the grouping. */
typedef struct gathered {
    m3g_animation_track *track;
    int slot, rank, family, count, order;
    int ctl;
} gathered;

typedef struct build_ctx {
    plan *p;
    gathered *tracks;
    int track_count, track_capacity;
    m3g_animation_controller **ctls; /* sorted, distinct (after gathering) */
    int ctl_count;
} build_ctx;

static m3g_status add_check(plan *p, m3g_object *obj)
{
    plan_check *c = (plan_check *)m3g_array_grow(p->checks, &p->check_capacity, p->check_count,
                                                 sizeof *c);
    if (!c)
        return M3G_NO_MEMORY;
    p->checks = c;
    c[p->check_count].word = &obj->generation;
    c[p->check_count].generation = obj->generation;
    p->check_count++;
    return M3G_OK;
}

static int family_of(const m3g_keyframe_sequence *ks)
{
    switch (ks->interpolation) {
    case M3G_LINEAR:
        return ks->component_count <= HOT_COMPONENTS ? FAM_LINEAR : FAM_SLOW;
    case M3G_SPLINE:
        return ks->component_count <= HOT_COMPONENTS ? FAM_SPLINE : FAM_SLOW;
    case M3G_SLERP:
        return FAM_SLERP;
    case M3G_SQUAD:
        return FAM_SQUAD;
    default:
        return FAM_SLOW;
    }
}

/* The walk's visit: obj's checks, then a slot per property that has tracks
 * with a controller, and those tracks (a track without one never samples). */
static m3g_status gather_visit(void *vctx, m3g_object *obj, m3g_reason *why)
{
    build_ctx *b = (build_ctx *)vctx;
    plan *p = b->p;
    int i = 0, n = obj->track_count;
    m3g_status st = add_check(p, obj);
    (void)why;
    while (st == M3G_OK && i < n) {
        int property = obj->tracks[i]->property, rank = 0;
        for (; st == M3G_OK && i < n && obj->tracks[i]->property == property; i++) {
            m3g_animation_track *t = obj->tracks[i];
            gathered *g;
            st = add_check(p, &t->base);
            if (st == M3G_OK)
                st = add_check(p, &t->sequence->base);
            if (st != M3G_OK || !t->controller)
                continue;
            if (rank == 0) {
                plan_slot *s = (plan_slot *)m3g_array_grow(p->slots, &p->slot_capacity,
                                                           p->slot_count, sizeof *s);
                if (!s) {
                    st = M3G_NO_MEMORY;
                    break;
                }
                p->slots = s;
                s[p->slot_count].obj = obj;
                s[p->slot_count].property = property;
                s[p->slot_count].count = t->sequence->component_count;
                s[p->slot_count].acc = p->acc_count;
                s[p->slot_count].store =
                    obj->cls->animation_storage
                        ? obj->cls->animation_storage(obj, property,
                                                      t->sequence->component_count,
                                                      &s[p->slot_count].how)
                        : NULL;
                /* at least 4 floats: the hot path clears 4 at once */
                p->acc_count += t->sequence->component_count > HOT_COMPONENTS
                                    ? t->sequence->component_count
                                    : HOT_COMPONENTS;
                p->slot_count++;
            }
            g = (gathered *)m3g_array_grow(b->tracks, &b->track_capacity, b->track_count,
                                           sizeof *g);
            if (!g) {
                st = M3G_NO_MEMORY;
                break;
            }
            b->tracks = g;
            g += b->track_count;
            g->track = t;
            g->slot = p->slot_count - 1;
            g->rank = rank++;
            g->family = family_of(t->sequence);
            g->count = t->sequence->component_count;
            g->order = b->track_count;
            g->ctl = -1;
            b->track_count++;
        }
        if (st == M3G_OK && rank > 0)
            p->slots[p->slot_count - 1].tracks = rank;
    }
    return st == M3G_OK ? M3G_OK : m3g_fail(why, M3G_REASON_NO_MEMORY);
}

static int compare_pointers(const void *a, const void *b)
{
    uintptr_t x = (uintptr_t) * (void *const *)a, y = (uintptr_t) * (void *const *)b;
    return x < y ? -1 : x > y;
}

/* Group order: blend rank first, so that every accumulator receives its
 * tracks' samples in the order the straightforward path adds them; then
 * family and width; then gathering order. */
static int compare_gathered(const void *va, const void *vb)
{
    const gathered *a = (const gathered *)va, *b = (const gathered *)vb;
    if (a->rank != b->rank)
        return a->rank < b->rank ? -1 : 1;
    if (a->family != b->family)
        return a->family < b->family ? -1 : 1;
    if (a->count != b->count)
        return a->count < b->count ? -1 : 1;
    return a->order < b->order ? -1 : a->order > b->order;
}

static int same_group(const gathered *a, const gathered *b)
{
    return a->rank == b->rank && a->family == b->family && a->count == b->count;
}

static inline size_t hot_size(int family)
{
    switch (family) {
    case FAM_LINEAR: return sizeof(hot_linear);
    case FAM_SPLINE: return sizeof(hot_spline);
    case FAM_SLERP: return sizeof(hot_slerp);
    case FAM_SQUAD: return sizeof(hot_squad);
    default: return sizeof(plan_seg);
    }
}

/* The distinct controllers, sorted, and each track's index among them. */
static m3g_status map_controllers(build_ctx *b)
{
    plan *p = b->p;
    int i, n = 0;
    m3g_animation_controller **c;
    if (b->track_count == 0)
        return M3G_OK;
    c = (m3g_animation_controller **)m3g_alloc_array((size_t)b->track_count, sizeof *c);
    if (!c)
        return M3G_NO_MEMORY;
    b->ctls = c;
    for (i = 0; i < b->track_count; i++)
        c[i] = b->tracks[i].track->controller;
    qsort(c, (size_t)b->track_count, sizeof *c, compare_pointers);
    for (i = 0; i < b->track_count; i++)
        if (n == 0 || c[n - 1] != c[i])
            c[n++] = c[i];
    b->ctl_count = n;
    for (i = 0; i < b->track_count; i++) {
        m3g_animation_controller *key = b->tracks[i].track->controller;
        m3g_animation_controller **hit = (m3g_animation_controller **)bsearch(
            &key, c, (size_t)n, sizeof *c, compare_pointers);
        b->tracks[i].ctl = (int)(hit - c);
    }
    p->ctls = (plan_ctl *)m3g_alloc_array((size_t)n, sizeof *p->ctls);
    if (!p->ctls)
        return M3G_NO_MEMORY;
    p->ctl_count = n;
    for (i = 0; i < n; i++)
        p->ctls[i].c = c[i];
    return M3G_OK;
}

/* A property whose only track writes the class's storage itself. */
static int slot_is_direct(const plan_slot *s)
{
    return s->tracks == 1 && s->store;
}

/* The groups, their hot data with no window yet (the first call fills it). */
static m3g_status make_groups(build_ctx *b)
{
    plan *p = b->p;
    int i, g, count = 0;
    if (b->track_count == 0)
        return M3G_OK; /* b->tracks is NULL: not even qsort may see it */
    qsort(b->tracks, (size_t)b->track_count, sizeof *b->tracks, compare_gathered);
    for (i = 0; i < b->track_count; i++)
        if (i == 0 || !same_group(&b->tracks[i - 1], &b->tracks[i]))
            count++;
    if (count == 0)
        return M3G_OK;
    p->groups = (plan_group *)m3g_alloc_array((size_t)count, sizeof *p->groups);
    if (!p->groups)
        return M3G_NO_MEMORY;
    p->group_count = count;
    for (i = 0, g = -1; i < b->track_count; i++) {
        const gathered *t = &b->tracks[i];
        plan_group *grp;
        plan_seg *s;
        if (i == 0 || !same_group(&b->tracks[i - 1], t)) {
            int j = i;
            grp = &p->groups[++g];
            grp->rank = t->rank;
            grp->family = t->family;
            grp->count = t->count;
            while (j < b->track_count && same_group(&b->tracks[j], t))
                j++;
            grp->hot_size = hot_size(t->family);
            grp->hot = m3g_alloc_array((size_t)(j - i), grp->hot_size);
            grp->cold = (plan_cold *)m3g_alloc_array((size_t)(j - i), sizeof *grp->cold);
            if (!grp->hot || !grp->cold) {
                m3g_free_array(grp->hot, (size_t)(j - i), grp->hot_size);
                m3g_free_array(grp->cold, (size_t)(j - i), sizeof *grp->cold);
                grp->hot = NULL;
                grp->cold = NULL;
                return M3G_NO_MEMORY;
            }
            grp->n = 0;
        }
        grp = &p->groups[g];
        s = (plan_seg *)((char *)grp->hot + (size_t)grp->n * grp->hot_size);
        s->acc = p->slots[t->slot].acc;
        s->ctl = t->ctl;
        s->slot = t->slot;
        s->direct = slot_is_direct(&p->slots[t->slot]) ? p->slots[t->slot].store : NULL;
        s->how = p->slots[t->slot].how;
        grp->cold[grp->n].ks = t->track->sequence;
        grp->n++;
    }
    return M3G_OK;
}

/* The slots written back after the tracks: those of two or more tracks, or
 * of a class without animation_storage. */
static m3g_status list_blended(plan *p)
{
    int i, n = 0;
    for (i = 0; i < p->slot_count; i++)
        n += !slot_is_direct(&p->slots[i]);
    if (n == 0)
        return M3G_OK;
    p->blended = (int32_t *)m3g_alloc_array((size_t)n, sizeof *p->blended);
    if (!p->blended)
        return M3G_NO_MEMORY;
    for (i = 0; i < p->slot_count; i++)
        if (!slot_is_direct(&p->slots[i]))
            p->blended[p->blended_count++] = i;
    return M3G_OK;
}

/*
 * Builds root's plan into *out. A reached sequence that is invalid makes a
 * reference-only plan (checks only). Errors: M3G_NO_MEMORY (nothing built,
 * *out NULL), also when a sequence's caches could not be built.
 */
static m3g_status plan_build(m3g_object *root, plan **out, m3g_reason *why)
{
    build_ctx b;
    plan *p;
    m3g_status st;
    int i;

    *out = NULL;
    memset(&b, 0, sizeof b);
    p = (plan *)m3g_alloc(sizeof *p);
    if (!p)
        return m3g_fail(why, M3G_REASON_NO_MEMORY);
    memset(p, 0, sizeof *p);
    p->head.release = plan_release;
    b.p = p;
    st = m3g_anim_walk(root, gather_visit, &b, why);
    for (i = 0; st == M3G_OK && i < b.track_count; i++) {
        m3g_keyframe_sequence *ks = b.tracks[i].track->sequence;
        if (ks->state != KS_VALID) {
            m3g_status ps = m3g_keyframe_sequence_prepare(ks, NULL);
            if (ps == M3G_INVALID_OPERATION)
                p->reference_only = 1;
            else if (ps != M3G_OK)
                st = ps;
        }
    }
    if (st == M3G_OK && !p->reference_only) {
        st = map_controllers(&b);
        if (st == M3G_OK)
            st = make_groups(&b);
        if (st == M3G_OK && p->slot_count) {
            p->stamp = (uint32_t *)m3g_alloc_array((size_t)p->slot_count, sizeof *p->stamp);
            p->acc = (float *)m3g_alloc_array((size_t)p->acc_count, sizeof(float));
            if (!p->stamp || !p->acc)
                st = M3G_NO_MEMORY;
        }
        if (st == M3G_OK)
            st = list_blended(p);
    }
    m3g_free_array(b.tracks, (size_t)b.track_capacity, sizeof *b.tracks);
    m3g_free_array(b.ctls, (size_t)b.track_count, sizeof *b.ctls);
    if (st != M3G_OK) {
        plan_release(&p->head);
        return m3g_fail(why, M3G_REASON_NO_MEMORY);
    }
    *out = p;
    return M3G_OK;
}

/* ---- sampling ----------------------------------------------------------- */

/*
 * Forward playback's miss: `time` lies in the segment after s's window,
 * which starts where the window ends. While a window is set, cursor->key is
 * its key and (LOOP) cursor->loop_offset its offset, so this finds what the
 * loop time and the search would: the next key when its segment is not
 * empty (the search skips empty ones), or the first key one period later
 * after the wrap segment of a loop. Returns that segment's first record
 * (*next: the record after it) with s's window moved to it, else NULL
 * (anything else takes locate).
 */
static inline const float *next_segment(m3g_keyframe_sequence *ks, m3g_ks_cursor *cursor,
                                        int32_t time, plan_seg *s, const float **next)
{
    int n = ks->valid_count, k = cursor->key + 1, wraps = k == n;
    int64_t lo = s->lo + s->span, span;
    const float *ri;
    if (wraps && ks->repeat_mode == M3G_LOOP)
        k = 0;
    if (k >= n || (k == n - 1 && ks->repeat_mode != M3G_LOOP) || time < lo)
        return NULL;
    span = segment_length(ks, k);
    if (span <= 0 || time - lo >= span)
        return NULL;
    if (wraps)
        cursor->loop_offset += ks->duration;
    cursor->key = k;
    ri = ks->records + (size_t)k * (size_t)ks->record_stride;
    s->lo = lo;
    s->span = span;
    s->inv_span = ri[KR_INV_SPAN];
    *next = k + 1 < n ? ri + ks->record_stride : ks->records;
    return ri;
}

/*
 * Finds sequence time `time` in ks as the straightforward sampler does
 * (looped time, then the segment from the cursor). When it falls inside an
 * interpolating segment, sets s's window to that segment and returns the
 * segment's first record (*next: the record after it); else returns NULL
 * with no window (before the first or after the last key of a CONSTANT
 * sequence), and the track is sampled through the sequence.
 */
static const float *locate(m3g_keyframe_sequence *ks, m3g_ks_cursor *cursor, int32_t time,
                           plan_seg *s, const float **next)
{
    const int32_t *vt = ks->vtimes;
    int n = ks->valid_count, i;
    int64_t t, offset = 0, span;
    const float *ri;
    s->span = 0; /* no window until one is found: next_segment's invariant */
    if (ks->repeat_mode == M3G_LOOP) {
        t = loop_time(ks, time, cursor);
        offset = (int64_t)time - t;
    } else {
        t = time;
        if (t < vt[0] || t >= vt[n - 1])
            return NULL;
    }
    i = find_segment(vt, n, t, cursor->key);
    cursor->key = i;
    span = segment_length(ks, i);
    if (span <= 0) /* t lies in [vt[i], vt[i] + span): never, kept safe */
        return NULL;
    ri = ks->records + (size_t)i * (size_t)ks->record_stride;
    s->lo = offset + vt[i];
    s->span = span;
    s->inv_span = ri[KR_INV_SPAN];
    *next = i + 1 < n ? ri + ks->record_stride : ks->records;
    return ri;
}

/* Offset of `time` in s's window, or -1 when it is outside. */
static inline int64_t window_offset(const plan_seg *s, int32_t time)
{
    int64_t d = (int64_t)time - s->lo;
    return (uint64_t)d < (uint64_t)s->span ? d : -1;
}

static void copy4(float *dst, const float *src, int c)
{
    int k;
    for (k = 0; k < c; k++)
        dst[k] = src[k];
}

/* Refills a track's hot data for `time`: 0 when no window applies. Inlined
 * into each family's loop (family and c are constants there): half of the
 * calls of forward playback at 60 Hz over 30 Hz keys miss the window. */
HOT_INLINE
static inline int refill(int family, int c, void *hot, plan_cold *cold, int32_t time)
{
    plan_seg *s = (plan_seg *)hot;
    const float *rj, *ri = NULL;
    int k;
    if (s->span > 0)
        ri = next_segment(cold->ks, &cold->cursor, time, s, &rj);
    if (!ri)
        ri = locate(cold->ks, &cold->cursor, time, s, &rj);
    if (!ri)
        return 0;
    switch (family) {
    case FAM_LINEAR: {
        hot_linear *h = (hot_linear *)hot;
        for (k = 0; k < c; k++) {
            h->a[k] = ri[KR_VALUE + k];
            h->d[k] = rj[KR_VALUE + k] - ri[KR_VALUE + k];
        }
        break;
    }
    case FAM_SPLINE: {
        hot_spline *h = (hot_spline *)hot;
        copy4(h->a, ri + KR_VALUE, c);
        copy4(h->b, rj + KR_VALUE, c);
        copy4(h->t_out, ri + KR_TANGENT_OUT(c), c);
        copy4(h->t_in, rj + KR_TANGENT_IN(c), c);
        break;
    }
    case FAM_SLERP: {
        hot_slerp *h = (hot_slerp *)hot;
        int i = cold->cursor.key; /* ri's key (locate) */
        copy4(h->a, ri + KR_VALUE, 4);
        copy4(h->b, rj + KR_VALUE, 4);
        h->keys = ks_slerps(cold->ks, i)[KS_SLERP_KEYS];
        break;
    }
    case FAM_SQUAD: {
        hot_squad *h = (hot_squad *)hot;
        int i = cold->cursor.key; /* ri's key (locate) */
        copy4(h->a, ri + KR_VALUE, 4);
        copy4(h->b, rj + KR_VALUE, 4);
        copy4(h->qa, ri + KR_SQUAD_A, 4);
        copy4(h->qb, rj + KR_SQUAD_B, 4);
        h->keys = ks_slerps(cold->ks, i)[KS_SLERP_KEYS];
        h->inner = ks_slerps(cold->ks, i)[KS_SLERP_INNER];
        break;
    }
    default:
        s->span = 0;
        return 0;
    }
    return 1;
}

typedef struct run_state {
    plan *p;
    int32_t world_time;
    int32_t validity;
} run_state;

/* The accumulator of s's slot for this call, cleared on its first use (at
 * least HOT_COMPONENTS floats, see gather_visit). */
static inline float *take_slot(plan *p, const plan_seg *s, int count)
{
    float *o = p->acc + s->acc;
    if (p->stamp[s->slot] != p->call) {
        int k;
        p->stamp[s->slot] = p->call;
        o[0] = o[1] = o[2] = o[3] = 0.0f;
        for (k = HOT_COMPONENTS; k < count; k++)
            o[k] = 0.0f;
    }
    return o;
}

/* Value v (c = 3 or 4 components: animation_storage's) into a class's
 * storage o, as its apply_animation would write it. */
static inline void store_value(float *o, int how, const float *v, int c)
{
    o[0] = v[0];
    o[1] = v[1];
    o[2] = v[2];
    if (c == 4)
        o[3] = v[3];
    if (how == M3G_ANIM_STORE_QUAT)
        m3g_quat_normalize(o);
}

/* A track with no window: through the sequence, with its own validity. */
static m3g_status sample_slow(run_state *r, const plan_seg *s, plan_cold *cold,
                              const plan_ctl *k)
{
    int32_t seq_validity;
    float sum[HOT_COMPONENTS] = {0.0f, 0.0f, 0.0f, 0.0f};
    float *o = s->direct ? sum : take_slot(r->p, s, cold->ks->component_count);
    m3g_status st = m3g_keyframe_sequence_accumulate(cold->ks, k->seq_time, k->weight, o,
                                                     &cold->cursor, &seq_validity, NULL);
    if (st != M3G_OK)
        return st; /* not reached: every sequence was prepared, and a change rebuilds */
    if (s->direct)
        store_value(s->direct, s->how, sum, cold->ks->component_count);
    r->validity = m3g_min_i32(r->validity,
                              m3g_controller_validity(k->c, r->world_time, seq_validity));
    return M3G_OK;
}

/*
 * One group's tracks, for one family and width (constants after inlining, so
 * that the per-track loop has no dispatch). The window test and the refill
 * are per track; the arithmetic is the sampler's own (keyframe_sampler.h) on
 * the hot copies of the same operands. At the window's first time the key
 * value itself is added, as the sampler does (t == t_i).
 */
HOT_INLINE
static inline m3g_status run_tracks(run_state *r, plan_group *g, const int family, const int c)
{
    plan *p = r->p;
    plan_ctl *ctls = p->ctls;
    char *hot = (char *)g->hot;
    const size_t size = hot_size(family); /* a constant here */
    int i;

    for (i = 0; i < g->n; i++, hot += size) {
        plan_seg *s = (plan_seg *)hot;
        plan_ctl *k = &ctls[s->ctl];
        int64_t d;
        float w, t, *o, sum[HOT_COMPONENTS];
        if (!k->active)
            continue;
        d = window_offset(s, k->seq_time);
        if (d < 0) {
            if (!refill(family, c, hot, &g->cold[i], k->seq_time)) {
                m3g_status st = sample_slow(r, s, &g->cold[i], k);
                if (st != M3G_OK)
                    return st;
                continue;
            }
            d = (int64_t)k->seq_time - s->lo;
        }
        k->sampled = 1;
        w = k->weight;
        if (s->direct) { /* summed from 0, as in a cleared accumulator */
            sum[0] = sum[1] = sum[2] = sum[3] = 0.0f;
            o = sum;
        } else {
            o = take_slot(p, s, c);
        }
        /* d < span < 2^31: the same value, hence the same float, as the
         * sampler's int64 offset; unused when d == 0 */
        t = (float)(int32_t)d * s->inv_span;
        if (family == FAM_LINEAR) {
            const hot_linear *h = (const hot_linear *)hot;
            int m;
            if (d == 0) {
                add_scaled(o, h->a, w, c);
            } else if (c == 3) { /* add_lerp's formula, b - a kept in d */
                o[0] += w * (h->a[0] + t * h->d[0]);
                o[1] += w * (h->a[1] + t * h->d[1]);
                o[2] += w * (h->a[2] + t * h->d[2]);
            } else {
                for (m = 0; m < c; m++)
                    o[m] += w * (h->a[m] + t * h->d[m]);
            }
        } else if (family == FAM_SPLINE) {
            const hot_spline *h = (const hot_spline *)hot;
            if (d == 0)
                add_scaled(o, h->a, w, c);
            else
                add_spline(o, h->a, h->b, h->t_out, h->t_in, t, w, c);
        } else if (family == FAM_SLERP) {
            const hot_slerp *h = (const hot_slerp *)hot;
            if (d == 0)
                add_scaled(o, h->a, w, 4);
            else
                add_slerp(o, h->a, h->b, &h->keys, t, w);
        } else {
            const hot_squad *h = (const hot_squad *)hot;
            if (d == 0)
                add_scaled(o, h->a, w, 4);
            else
                add_squad(o, h->a, h->b, h->qa, h->qb, &h->keys, &h->inner, t, w);
        }
        if (s->direct)
            store_value(s->direct, s->how, sum, c); /* summed from 0 as in an accumulator */
    }
    return M3G_OK;
}

static m3g_status run_group(run_state *r, plan_group *g)
{
    switch (g->family) {
    case FAM_LINEAR:
        if (g->count == 3)
            return run_tracks(r, g, FAM_LINEAR, 3);
        if (g->count == 4)
            return run_tracks(r, g, FAM_LINEAR, 4);
        return run_tracks(r, g, FAM_LINEAR, g->count);
    case FAM_SPLINE:
        if (g->count == 3)
            return run_tracks(r, g, FAM_SPLINE, 3);
        return run_tracks(r, g, FAM_SPLINE, g->count);
    case FAM_SLERP:
        return run_tracks(r, g, FAM_SLERP, 4);
    default:
        return run_tracks(r, g, FAM_SQUAD, 4);
    }
}

/* The slow family: every track through its sequence. */
static m3g_status run_slow_group(run_state *r, plan_group *g)
{
    const plan_seg *s = (const plan_seg *)g->hot;
    int i;
    for (i = 0; i < g->n; i++) {
        const plan_ctl *k = &r->p->ctls[s[i].ctl];
        if (k->active) {
            m3g_status st = sample_slow(r, &s[i], &g->cold[i], k);
            if (st != M3G_OK)
                return st;
        }
    }
    return M3G_OK;
}

/* Each controller's mapping at t, once (what contribute() works out per
 * track: the interval, the weight, the rounded sequence time). */
static void map_at(run_state *r, int32_t t)
{
    plan *p = r->p;
    int i;
    for (i = 0; i < p->ctl_count; i++) {
        plan_ctl *k = &p->ctls[i];
        m3g_animation_controller *c = k->c;
        k->active = 0;
        k->sampled = 0;
        if (c->start != c->end) {
            if (t < c->start) {
                r->validity = m3g_min_i32(r->validity, clamp_validity((int64_t)c->start - t));
                continue;
            }
            if (t >= c->end)
                continue;
        }
        if (!(c->weight > 0.0f))
            continue;
        m3g_controller_at(c, t);
        k->seq_time = c->cached_sequence_time;
        k->weight = c->weight;
        k->v1 = m3g_controller_validity(c, t, 1);
        k->active = 1;
    }
}

static m3g_status plan_run(plan *p, int32_t t, int32_t *validity)
{
    run_state r;
    int i;
    r.p = p;
    r.world_time = t;
    r.validity = *validity;
    map_at(&r, t);
    if (++p->call == 0) { /* wrapped: no stale stamp may look current */
        if (p->slot_count)
            memset(p->stamp, 0, (size_t)p->slot_count * sizeof *p->stamp);
        p->call = 1;
    }
    for (i = 0; i < p->group_count; i++) {
        plan_group *g = &p->groups[i];
        m3g_status st = g->family == FAM_SLOW ? run_slow_group(&r, g) : run_group(&r, g);
        if (st != M3G_OK)
            return st;
    }
    for (i = 0; i < p->ctl_count; i++)
        if (p->ctls[i].sampled)
            r.validity = m3g_min_i32(r.validity, p->ctls[i].v1);
    /* Write-back: a property none of whose tracks is active keeps its value. */
    for (i = 0; i < p->blended_count; i++) {
        const plan_slot *s = &p->slots[p->blended[i]];
        if (p->stamp[p->blended[i]] != p->call)
            continue;
        if (s->store)
            store_value(s->store, s->how, p->acc + s->acc, s->count);
        else
            s->obj->cls->apply_animation(s->obj, s->property, p->acc + s->acc, s->count);
    }
    *validity = r.validity;
    return M3G_OK;
}

/* ---- entry -------------------------------------------------------------- */

m3g_status m3g_animate_object(m3g_object *obj, int32_t world_time, int32_t *validity,
                              m3g_reason *why)
{
    plan *p = (plan *)obj->anim_plan;
    if (!p || !plan_is_current(p)) {
        if (p)
            plan_release(&p->head);
        obj->anim_plan = NULL;
        /* Without memory for a plan the call fails before writing
         * anything; the next call tries again. */
        if (plan_build(obj, &p, why) != M3G_OK)
            return M3G_NO_MEMORY;
        obj->anim_plan = &p->head;
    }
    if (p->reference_only)
        return m3g_animate_reference(obj, world_time, validity, why);
    return plan_run(p, world_time, validity);
}
