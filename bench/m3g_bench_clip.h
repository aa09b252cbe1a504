/*
 * m3g_bench_clip.h - a deterministic animation clip for benchmarks, built
 * through the public C API only (no core internals), so an outside harness
 * can link it against libm3g.a and get the same clip as bench_animate.
 *
 * The clip
 *   - A World whose subtree is a hierarchy of `joints` Groups: chains of
 *     M3G_BENCH_CHAIN_LENGTH joints; chain 0 hangs off the World, chain c > 0
 *     hangs off the last joint of chain (c - 1) / 2 (a binary tree of chains,
 *     depth ~ 8 * log2(joints / 8)).
 *   - Each joint has its own KeyframeSequences (none is shared):
 *       M3G_BENCH_TRS kinds (STEP, LINEAR, SPLINE): TRANSLATION (3 components),
 *         ORIENTATION (4) and SCALE (3) tracks, 3 tracks per joint;
 *       orientation-only kinds (SLERP, SQUAD): one ORIENTATION track per joint.
 *   - 121 keys at 30 Hz over 4 s: key i at time (i * 1000 + 15) / 30 ms, that
 *     is 0, 33, 67, 100, ..., 4000; duration 4000; repeat mode LOOP. The last
 *     key repeats the first value, so the loop is seamless.
 *   - Values are smooth random walks from a fixed-seed xorshift32 PRNG (no
 *     libc rand, no trigonometry, so the Java bench rebuilds the same floats
 *     bit for bit), closed into a loop by a linear drift correction (a
 *     "bridge": key 120 equals key 0 exactly): translation starts in
 *     [-1, 1]^3 and moves up to 0.05 per key and axis; scale starts in
 *     [0.8, 1.2]^3 and moves up to 0.02; orientation is a normalised 4-D walk
 *     (start uniform on the sphere, up to 0.05 per component and key, i.e. a
 *     few degrees per key), so neighbouring keys are close and in the same
 *     hemisphere, as in real motion (no SLERP shortcut, no long arcs).
 *     Generation order: joint 0..N-1, then translation, orientation, scale
 *     (those present), then keys 0..120; see m3g_bench_clip.c.
 *   - `controllers` AnimationControllers (default 1), defaults otherwise
 *     (always active, weight 1, speed 1); joint j uses controller j % count.
 *
 * Interpolation per kind (translation/scale, orientation):
 *   M3G_BENCH_STEP    STEP,   STEP     (3 tracks per joint)
 *   M3G_BENCH_LINEAR  LINEAR, SLERP    (3 tracks per joint)
 *   M3G_BENCH_SPLINE  SPLINE, SQUAD    (3 tracks per joint)
 *   M3G_BENCH_SLERP   -,      SLERP    (orientation only, 1 track per joint)
 *   M3G_BENCH_SQUAD   -,      SQUAD    (orientation only, 1 track per joint)
 * m3g_bench_clip_create_ex takes any combination explicitly.
 *
 * Ownership
 *   - *out / clip->world holds ONE reference, owned by the caller; release it
 *     with m3g_object_unref(M3G_OBJECT(world)) (or m3g_bench_clip_destroy).
 *     That frees the whole clip: the World owns the joints (children), a joint
 *     owns its tracks, a track owns its sequence and its controller.
 *   - The generator keeps no reference of its own and no global state; every
 *     other pointer in m3g_bench_clip (controllers, joints) is BORROWED and
 *     valid while the World lives.
 *   - On failure nothing is leaked, *out is NULL, and the first non-OK
 *     status of the core is returned.
 *
 * Sample-time tables (m3g_bench_time_table): caller-owned arrays of world
 * times in ms, deterministic:
 *   M3G_BENCH_TIMES_FORWARD  60 Hz playback, t_k = 7 + (k * 1000 + 30) / 60
 *                            (16.667 ms steps), over several 4 s loops. The
 *                            7 ms phase keeps frames off the 30 Hz keys: at
 *                            phase 0 every other frame would hit a key exactly
 *                            and skip interpolation, flattering the figure;
 *   M3G_BENCH_TIMES_RANDOM   uniform in [0, span of FORWARD) = [0, 16000) for
 *                            the standard length, fixed seed;
 *   M3G_BENCH_TIMES_SAME     one time (1234 ms, between keys) repeated;
 *   M3G_BENCH_TIMES_ON_KEYS  FORWARD without its phase, t_k = (k * 1000 + 30) / 60:
 *                            every other frame falls exactly on a key (the
 *                            sampler adds the key value, no interpolation).
 */
#ifndef M3G_BENCH_CLIP_H
#define M3G_BENCH_CLIP_H

#include <m3g/m3g.h>

#ifdef __cplusplus
extern "C" {
#endif

#define M3G_BENCH_KEY_COUNT 121   /* keys per sequence */
#define M3G_BENCH_KEY_RATE 30     /* Hz */
#define M3G_BENCH_DURATION 4000   /* ms, LOOP */
#define M3G_BENCH_CHAIN_LENGTH 8  /* joints per chain */
#define M3G_BENCH_MAX_CONTROLLERS 8
#define M3G_BENCH_SEED 0x2545F491u /* clip values (xorshift32 state) */

/* xorshift32 (Marsaglia); state must not be 0. */
static inline uint32_t m3g_bench_xorshift32(uint32_t *state)
{
    uint32_t x = *state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    *state = x;
    return x;
}
/* Uniform float in [0, 1) from the top 24 bits. */
static inline float m3g_bench_rand01(uint32_t *state)
{
    return (float)(m3g_bench_xorshift32(state) >> 8) * (1.0f / 16777216.0f);
}

/* Key time of key i (0 .. M3G_BENCH_KEY_COUNT-1): round(i * 1000 / 30). */
static inline int m3g_bench_key_time(int i)
{
    return (i * 1000 + M3G_BENCH_KEY_RATE / 2) / M3G_BENCH_KEY_RATE;
}

typedef enum m3g_bench_kind {
    M3G_BENCH_STEP = 0,
    M3G_BENCH_LINEAR = 1,
    M3G_BENCH_SPLINE = 2,
    M3G_BENCH_SLERP = 3,
    M3G_BENCH_SQUAD = 4,
    M3G_BENCH_KIND_COUNT = 5
} m3g_bench_kind;

/* "step", "linear", "spline", "slerp", "squad"; "?" when out of range. */
const char *m3g_bench_kind_name(int kind);

/* Which tracks each joint gets. */
#define M3G_BENCH_TRACK_TRANSLATION 1
#define M3G_BENCH_TRACK_ORIENTATION 2
#define M3G_BENCH_TRACK_SCALE 4
#define M3G_BENCH_TRACK_TRS 7

typedef struct m3g_bench_clip_config {
    int joints;                 /* >= 1 */
    int tracks;                 /* mask of M3G_BENCH_TRACK_*, not 0 */
    int position_interpolation; /* translation and scale: M3G_STEP/LINEAR/SPLINE */
    int orientation_interpolation; /* M3G_STEP/LINEAR/SPLINE/SLERP/SQUAD */
    int controllers;            /* 1 .. M3G_BENCH_MAX_CONTROLLERS */
    uint32_t seed;              /* PRNG seed, not 0 */
} m3g_bench_clip_config;

/* The configuration of a kind (joints, default seed, one controller).
 * Returns M3G_INVALID_VALUE for an unknown kind or joints < 1. */
m3g_status m3g_bench_clip_config_for_kind(int joints, int kind, m3g_bench_clip_config *cfg);

typedef struct m3g_bench_clip {
    m3g_world *world; /* OWNED: one reference (see Ownership above) */
    m3g_animation_controller *controllers[M3G_BENCH_MAX_CONTROLLERS]; /* borrowed */
    int controller_count;
    int joint_count;
    int tracks_per_joint;
    int track_count;    /* joint_count * tracks_per_joint */
    int keyframe_count; /* per sequence (M3G_BENCH_KEY_COUNT) */
    int duration;       /* M3G_BENCH_DURATION */
} m3g_bench_clip;

/*
 * Builds the clip of `kind` with `joints` joints; *out receives the World
 * (one reference, owned by the caller). Errors: M3G_NULL_POINTER (out NULL),
 * M3G_INVALID_VALUE (joints < 1 or unknown kind), or any status of the core.
 */
m3g_status m3g_bench_clip_create(int joints, int kind, m3g_world **out);

/* As above with an explicit configuration; fills *clip (world owned). */
m3g_status m3g_bench_clip_create_ex(const m3g_bench_clip_config *cfg, m3g_bench_clip *clip);

/* Borrowed joint `index` (0 .. joint_count-1, creation order), or NULL. */
m3g_group *m3g_bench_clip_joint(const m3g_bench_clip *clip, int index);

/* Releases clip->world and clears *clip. NULL or an empty clip is allowed. */
void m3g_bench_clip_destroy(m3g_bench_clip *clip);

/* Sample-time tables ----------------------------------------------------- */

typedef enum m3g_bench_times {
    M3G_BENCH_TIMES_FORWARD = 0,
    M3G_BENCH_TIMES_RANDOM = 1,
    M3G_BENCH_TIMES_SAME = 2,
    M3G_BENCH_TIMES_ON_KEYS = 3,
    M3G_BENCH_TIMES_COUNT = 4
} m3g_bench_times;

/* Entries in each table: 4 loops of 4 s at 60 Hz. */
#define M3G_BENCH_TIME_TABLE_LENGTH 960
#define M3G_BENCH_TIMES_SEED 0x9E3779B9u
#define M3G_BENCH_TIMES_SAME_VALUE 1234 /* 1 ms after key 37 (1233 ms) */
#define M3G_BENCH_TIMES_FORWARD_PHASE 7 /* ms */

/* "forward", "random", "same", "onkeys"; "?" when out of range. */
const char *m3g_bench_times_name(int table);

/*
 * Fills out[0 .. count-1] with table `table` (count may be anything; FORWARD
 * keeps going past 4 loops, RANDOM stays in [0, (count * 1000 + 30) / 60)). The
 * standard tables use count = M3G_BENCH_TIME_TABLE_LENGTH.
 * Returns M3G_INVALID_VALUE for an unknown table or count < 0,
 * M3G_NULL_POINTER for out NULL with count > 0.
 */
m3g_status m3g_bench_time_table(int table, int32_t *out, int count);

#ifdef __cplusplus
}
#endif
#endif
