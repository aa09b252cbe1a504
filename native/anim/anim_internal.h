/*
 * anim_internal.h - the animation layer's structs and the hot-path entry
 * points shared by KeyframeSequence, AnimationTrack and animate().
 */
#ifndef M3G_ANIM_INTERNAL_H
#define M3G_ANIM_INTERNAL_H

#include "m3g_internal.h"
#include <m3g/keyframe_sequence.h>
#include <m3g/animation_controller.h>
#include <m3g/animation_track.h>

/* Blend buffer size kept on the stack; wider properties use the object's
 * anim_scratch, sized when the track is added (never per frame). */
#define M3G_STACK_COMPONENTS 16

enum { KS_DIRTY = 0, KS_VALID = 1, KS_INVALID = 2 };

/* Per-track sampling state: frame-to-frame coherence, never required for
 * correctness (any value gives the right sample). */
typedef struct m3g_ks_cursor {
    int key;             /* last segment hit */
    int64_t loop_offset; /* LOOP: a multiple of loop_period; time - offset is
                          * the looped time while it stays in range */
    int32_t loop_period; /* the duration loop_offset was computed for */
} m3g_ks_cursor;

/* How a segment's quaternions are interpolated (slerp has three regimes). */
enum { SLERP_LERP = 0, SLERP_ARC = 1, SLERP_OPPOSITE = 2 };

/* The slerp set-up of one segment, from one quaternion to the next. */
typedef struct m3g_slerp {
    float theta;   /* SLERP_ARC: the angle between the two (0 otherwise) */
    float inv_sin; /* SLERP_ARC: 1 / sin theta (0 otherwise) */
    int mode;      /* SLERP_LERP, SLERP_ARC, SLERP_OPPOSITE */
} m3g_slerp;

/*
 * Derived cache: one record of floats per valid key, in range order, so that a
 * sample reads two adjacent records (and the times) and nothing else:
 *   [KR_INV_SPAN]                1 / length of the segment starting at the key (0 if empty)
 *   [KR_VALUE .. +C)             the key's value
 *   SPLINE: [KR_TANGENT_OUT(C) .. +C)  outgoing tangent,
 *           [KR_TANGENT_IN(C) .. +C)   incoming tangent
 *   SQUAD:  [KR_SQUAD_A .. +4)   inner quaternion a (outgoing),
 *           [KR_SQUAD_B .. +4)   inner quaternion b (incoming)
 * SLERP and SQUAD keep the slerp set-ups of each segment beside the records,
 * in m3g_keyframe_sequence.slerps (KS_SLERP_* per key).
 */
enum {
    KR_INV_SPAN = 0,
    KR_VALUE = 1,
    KR_SLERP_SIZE = KR_VALUE + 4, /* the floats of a SLERP record */
    KR_SQUAD_A = KR_VALUE + 4,
    KR_SQUAD_B = KR_SQUAD_A + 4,
    KR_SQUAD_SIZE = KR_SQUAD_B + 4 /* the floats of a SQUAD record */
};
#define KR_TANGENT_OUT(c) (KR_VALUE + (c))
#define KR_TANGENT_IN(c) (KR_VALUE + 2 * (c))

/* The slerp set-ups of valid key k: slerps[k * slerps_per_key + KS_SLERP_*]. */
enum {
    KS_SLERP_KEYS = 0,  /* the key -> the next key (SLERP, SQUAD) */
    KS_SLERP_INNER = 1  /* inner quaternion a of the key -> b of the next (SQUAD) */
};

struct m3g_keyframe_sequence {
    m3g_object base;
    int keyframe_count;
    int component_count;
    int interpolation;
    int repeat_mode;
    int duration;
    int first, last;
    int32_t *times;  /* keyframe_count */
    float *values;   /* keyframe_count * component_count */

    /* Derived cache, rebuilt on the first sample after any change (see the
     * record layout above). vtimes aliases times when the valid range is the
     * whole sequence in order. */
    int state;
    m3g_reason invalid_reason; /* KS_INVALID: which check failed */
    int valid_count;
    const int32_t *vtimes;
    int32_t *range_times; /* keyframe_count, allocated when needed */
    float *records;       /* keyframe_count * record_stride */
    int record_stride;
    m3g_slerp *slerps;    /* keyframe_count * slerps_per_key; NULL when 0 */
    int slerps_per_key;   /* SLERP 1, SQUAD 2, else 0 */
    m3g_ks_cursor cursor;  /* for m3g_keyframe_sequence_sample */
};

struct m3g_animation_controller {
    m3g_object base;
    int32_t start, end;
    float weight;
    float speed;
    float ref_sequence_time; /* float, as in the reference: see m3g_controller_position */
    int32_t ref_world_time;
    /* Per-world-time cache for the tracks that share this controller: the
     * rounded sequence time at cached_world_time. Cleared by setSpeed and
     * setPosition, the only calls that change the mapping. */
    int cache_valid;
    int32_t cached_world_time;
    int32_t cached_sequence_time;
    /* How the validity is worked out at cached_world_time, the same for every
     * track (MAPPING_*, see world_validity in animate.c). */
    int cached_mapping;
};

enum {
    MAPPING_GENERAL = 0, /* evaluate the mapping */
    MAPPING_STOPPED = 1, /* speed 0: the sequence time never changes */
    MAPPING_NOT_FINITE = 2, /* speed infinite or NaN */
    MAPPING_EXACT = 3    /* speed 1, every step exact: advances with world time */
};

struct m3g_animation_track {
    m3g_object base;
    m3g_keyframe_sequence *sequence;
    m3g_animation_controller *controller;
    int property;
    m3g_ks_cursor cursor;
};

/*
 * The controller's mapping from world to (unrounded) sequence time, the one
 * place every world-to-sequence conversion goes through (getPosition,
 * setSpeed, animate). It is computed as the reference computes it, in single
 * precision and in its order: both world times converted to float,
 * subtracted, times speed, plus s_ref. Each step is its own float assignment
 * so that each rounds to float: C11 drops excess precision on assignment, and
 * nothing is contracted into a fused multiply-add across statements (ISO mode
 * builds: GCC's default is -ffp-contract=off, Clang contracts only within one
 * expression). The rounding to whole milliseconds is m3g_round_to_int, half
 * away from zero like the reference's m3gRoundToInt (exact for any float).
 */
static inline float m3g_controller_position(const m3g_animation_controller *c, int32_t world_time)
{
    float w = (float)world_time;
    float w_ref = (float)c->ref_world_time;
    float elapsed = w - w_ref;
    float advance = c->speed * elapsed;
    float position = c->ref_sequence_time + advance;
    return position;
}

extern const m3g_class m3g_class_keyframe_sequence;
extern const m3g_class m3g_class_animation_controller;
extern const m3g_class m3g_class_animation_track;

/* Applies obj's own tracks, then animates its animated references (section
 * 4), through obj's flattened plan (anim_plan.c). *validity is lowered, never
 * raised. Errors (*why): those of m3g_object_animate_ex. */
m3g_status m3g_animate_object(m3g_object *obj, int32_t world_time, int32_t *validity,
                              m3g_reason *why);

/* The same through the straightforward walk, with no plan: the reference
 * the plan is tested against, and its fallback. */
m3g_status m3g_animate_reference(m3g_object *obj, int32_t world_time, int32_t *validity,
                                 m3g_reason *why);

/* Visits root, then depth first every object reachable through the animated
 * references (section 4), each before the ones it refers to, with an explicit
 * stack (any depth). An object reached twice is visited twice. Stops at the
 * first visit that fails. Errors: the visit's, M3G_NO_MEMORY (the stack). */
typedef m3g_status (*m3g_anim_visit)(void *ctx, m3g_object *obj, m3g_reason *why);
m3g_status m3g_anim_walk(m3g_object *root, m3g_anim_visit visit, void *ctx, m3g_reason *why);

/* Fills c's per-world-time cache (sequence time and MAPPING_* class) for t. */
void m3g_controller_at(m3g_animation_controller *c, int32_t t);
/* World validity of a sample constant for seq_validity sequence ms from c's
 * cached sequence time at t (after m3g_controller_at(c, t)), bounded by the
 * end of c's active interval. */
int32_t m3g_controller_validity(const m3g_animation_controller *c, int32_t t,
                                int32_t seq_validity);

#endif
