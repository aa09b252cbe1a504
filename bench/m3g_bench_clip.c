/*
 * m3g_bench_clip.c - deterministic benchmark clip (see m3g_bench_clip.h).
 * Public C API only. bench/java/AnimateBench.java mirrors the value
 * generation below operation for operation; keep the two in step.
 */
#include "m3g_bench_clip.h"

#include <math.h>
#include <string.h>

#define KEYS M3G_BENCH_KEY_COUNT

const char *m3g_bench_kind_name(int kind)
{
    static const char *const names[M3G_BENCH_KIND_COUNT] = {"step", "linear", "spline", "slerp",
                                                            "squad"};
    return (kind >= 0 && kind < M3G_BENCH_KIND_COUNT) ? names[kind] : "?";
}

const char *m3g_bench_times_name(int table)
{
    static const char *const names[M3G_BENCH_TIMES_COUNT] = {"forward", "random", "same",
                                                              "onkeys"};
    return (table >= 0 && table < M3G_BENCH_TIMES_COUNT) ? names[table] : "?";
}

m3g_status m3g_bench_clip_config_for_kind(int joints, int kind, m3g_bench_clip_config *cfg)
{
    if (!cfg)
        return M3G_NULL_POINTER;
    if (joints < 1)
        return M3G_INVALID_VALUE;
    memset(cfg, 0, sizeof *cfg);
    cfg->joints = joints;
    cfg->controllers = 1;
    cfg->seed = M3G_BENCH_SEED;
    switch (kind) {
    case M3G_BENCH_STEP:
        cfg->tracks = M3G_BENCH_TRACK_TRS;
        cfg->position_interpolation = M3G_STEP;
        cfg->orientation_interpolation = M3G_STEP;
        break;
    case M3G_BENCH_LINEAR:
        cfg->tracks = M3G_BENCH_TRACK_TRS;
        cfg->position_interpolation = M3G_LINEAR;
        cfg->orientation_interpolation = M3G_SLERP;
        break;
    case M3G_BENCH_SPLINE:
        cfg->tracks = M3G_BENCH_TRACK_TRS;
        cfg->position_interpolation = M3G_SPLINE;
        cfg->orientation_interpolation = M3G_SQUAD;
        break;
    case M3G_BENCH_SLERP:
        cfg->tracks = M3G_BENCH_TRACK_ORIENTATION;
        cfg->position_interpolation = M3G_LINEAR; /* unused */
        cfg->orientation_interpolation = M3G_SLERP;
        break;
    case M3G_BENCH_SQUAD:
        cfg->tracks = M3G_BENCH_TRACK_ORIENTATION;
        cfg->position_interpolation = M3G_SPLINE; /* unused */
        cfg->orientation_interpolation = M3G_SQUAD;
        break;
    default:
        return M3G_INVALID_VALUE;
    }
    return M3G_OK;
}

/* Value generation ------------------------------------------------------- */

/* Uniform in [-1, 1). */
static float rand_signed(uint32_t *s)
{
    return m3g_bench_rand01(s) * 2.0f - 1.0f;
}

/* Random walk of `n` components over KEYS keys: start + step * U[-1,1) per key,
 * then the bridge correction so that key KEYS-1 equals key 0 exactly. */
static void walk(uint32_t *s, float *v, int n, float start_centre, float start_half_range,
                 float step)
{
    for (int c = 0; c < n; c++)
        v[c] = start_centre + start_half_range * rand_signed(s);
    for (int k = 1; k < KEYS; k++)
        for (int c = 0; c < n; c++)
            v[k * n + c] = v[(k - 1) * n + c] + step * rand_signed(s);
    for (int c = 0; c < n; c++) {
        float e = v[(KEYS - 1) * n + c] - v[c];
        for (int k = 1; k < KEYS - 1; k++)
            v[k * n + c] -= e * (float)k / (float)(KEYS - 1);
        v[(KEYS - 1) * n + c] = v[c];
    }
}

static void normalize4(float *q)
{
    float len = sqrtf(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (len < 1e-6f) {
        q[0] = q[1] = q[2] = 0.0f;
        q[3] = 1.0f;
        return;
    }
    float inv = 1.0f / len;
    for (int c = 0; c < 4; c++)
        q[c] *= inv;
}

static void gen_translation(uint32_t *s, float *v) { walk(s, v, 3, 0.0f, 1.0f, 0.05f); }
static void gen_scale(uint32_t *s, float *v) { walk(s, v, 3, 1.0f, 0.2f, 0.02f); }

static void gen_orientation(uint32_t *s, float *v)
{
    /* Start on the sphere: rejection-sample a vector of length in [0.25, 1]. */
    float p[4];
    for (;;) {
        float l2 = 0.0f;
        for (int c = 0; c < 4; c++) {
            p[c] = rand_signed(s);
            l2 += p[c] * p[c];
        }
        if (l2 >= 0.0625f && l2 <= 1.0f)
            break;
    }
    normalize4(p);
    for (int c = 0; c < 4; c++)
        v[c] = p[c];
    for (int k = 1; k < KEYS; k++)
        for (int c = 0; c < 4; c++)
            v[k * 4 + c] = v[(k - 1) * 4 + c] + 0.05f * rand_signed(s);
    for (int c = 0; c < 4; c++) {
        float e = v[(KEYS - 1) * 4 + c] - v[c];
        for (int k = 1; k < KEYS - 1; k++)
            v[k * 4 + c] -= e * (float)k / (float)(KEYS - 1);
        v[(KEYS - 1) * 4 + c] = v[c];
    }
    for (int k = 1; k < KEYS - 1; k++)
        normalize4(&v[k * 4]);
}

/* Scene construction ------------------------------------------------------ */

static m3g_status add_track(m3g_group *joint, int property, int interpolation, const float *values,
                            int components, m3g_animation_controller *controller)
{
    m3g_keyframe_sequence *ks = NULL;
    m3g_animation_track *track = NULL;
    m3g_status st = m3g_keyframe_sequence_create(KEYS, components, interpolation, &ks);
    for (int k = 0; st == M3G_OK && k < KEYS; k++)
        st = m3g_keyframe_sequence_set_keyframe(ks, k, m3g_bench_key_time(k),
                                                &values[k * components], components);
    if (st == M3G_OK)
        st = m3g_keyframe_sequence_set_duration(ks, M3G_BENCH_DURATION);
    if (st == M3G_OK)
        st = m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP);
    if (st == M3G_OK)
        st = m3g_animation_track_create(ks, property, &track);
    if (st == M3G_OK) {
        m3g_animation_track_set_controller(track, controller);
        st = m3g_object_add_animation_track(M3G_OBJECT(joint), track);
    }
    /* The track owns the sequence, the joint owns the track. */
    m3g_object_unref(M3G_OBJECT(track));
    m3g_object_unref(M3G_OBJECT(ks));
    return st;
}

/* The node joint `index` hangs off (see the header), borrowed. */
static m3g_node *parent_of(const m3g_bench_clip *clip, int index, int *child_slot)
{
    int chain = index / M3G_BENCH_CHAIN_LENGTH, pos = index % M3G_BENCH_CHAIN_LENGTH;
    if (pos > 0) {
        *child_slot = 0;
        return M3G_NODE(m3g_bench_clip_joint(clip, index - 1));
    }
    if (chain == 0) {
        *child_slot = 0;
        return M3G_NODE(clip->world);
    }
    int pc = (chain - 1) / 2;
    *child_slot = (chain - 1) % 2;
    return M3G_NODE(m3g_bench_clip_joint(clip, pc * M3G_BENCH_CHAIN_LENGTH +
                                                   M3G_BENCH_CHAIN_LENGTH - 1));
}

m3g_group *m3g_bench_clip_joint(const m3g_bench_clip *clip, int index)
{
    if (!clip || !clip->world || index < 0 || index >= clip->joint_count)
        return NULL;
    int slot;
    m3g_node *parent = parent_of(clip, index, &slot);
    m3g_node *child = NULL;
    if (!parent || m3g_group_get_child(m3g_as_group(M3G_OBJECT(parent)), slot, &child) != M3G_OK)
        return NULL;
    return m3g_as_group(M3G_OBJECT(child));
}

static int valid_interpolation(int i, int allow_quat)
{
    return i == M3G_STEP || i == M3G_LINEAR || i == M3G_SPLINE ||
           (allow_quat && (i == M3G_SLERP || i == M3G_SQUAD));
}

m3g_status m3g_bench_clip_create_ex(const m3g_bench_clip_config *cfg, m3g_bench_clip *clip)
{
    if (!cfg || !clip)
        return M3G_NULL_POINTER;
    memset(clip, 0, sizeof *clip);
    if (cfg->joints < 1 || (cfg->tracks & M3G_BENCH_TRACK_TRS) == 0 ||
        (cfg->tracks & ~M3G_BENCH_TRACK_TRS) != 0 || cfg->controllers < 1 ||
        cfg->controllers > M3G_BENCH_MAX_CONTROLLERS || cfg->seed == 0 ||
        !valid_interpolation(cfg->orientation_interpolation, 1) ||
        ((cfg->tracks & (M3G_BENCH_TRACK_TRANSLATION | M3G_BENCH_TRACK_SCALE)) &&
         !valid_interpolation(cfg->position_interpolation, 0)))
        return M3G_INVALID_VALUE;

    m3g_bench_clip c;
    memset(&c, 0, sizeof c);
    c.keyframe_count = KEYS;
    c.duration = M3G_BENCH_DURATION;
    for (int t = 1; t <= M3G_BENCH_TRACK_SCALE; t <<= 1)
        c.tracks_per_joint += (cfg->tracks & t) != 0;

    m3g_status st = m3g_world_create(&c.world);
    if (st != M3G_OK) {
        c.world = NULL;
        return st;
    }
    /* Controllers: the tracks own them; the creation reference is dropped
     * at the end (also on failure). */
    for (int i = 0; st == M3G_OK && i < cfg->controllers; i++) {
        st = m3g_animation_controller_create(&c.controllers[i]);
        if (st == M3G_OK)
            c.controller_count++;
        else
            c.controllers[i] = NULL;
    }

    float values[KEYS * 4];
    uint32_t rng = cfg->seed;
    for (int j = 0; st == M3G_OK && j < cfg->joints; j++) {
        m3g_group *joint = NULL;
        st = m3g_group_create(&joint);
        if (st != M3G_OK)
            break;
        m3g_object_set_user_id(M3G_OBJECT(joint), j + 1);
        int slot;
        c.joint_count = j; /* parent_of may look up joints 0..j-1 */
        m3g_node *parent = parent_of(&c, j, &slot);
        st = parent ? m3g_group_add_child(m3g_as_group(M3G_OBJECT(parent)), M3G_NODE(joint))
                    : M3G_INVALID_OPERATION;
        m3g_object_unref(M3G_OBJECT(joint)); /* the parent owns it now */
        if (st != M3G_OK)
            break;
        c.joint_count = j + 1;
        m3g_animation_controller *ctl = c.controllers[j % c.controller_count];
        if (cfg->tracks & M3G_BENCH_TRACK_TRANSLATION) {
            gen_translation(&rng, values);
            st = add_track(joint, M3G_TRANSLATION, cfg->position_interpolation, values, 3, ctl);
        }
        if (st == M3G_OK && (cfg->tracks & M3G_BENCH_TRACK_ORIENTATION)) {
            gen_orientation(&rng, values);
            st = add_track(joint, M3G_ORIENTATION, cfg->orientation_interpolation, values, 4, ctl);
        }
        if (st == M3G_OK && (cfg->tracks & M3G_BENCH_TRACK_SCALE)) {
            gen_scale(&rng, values);
            st = add_track(joint, M3G_SCALE, cfg->position_interpolation, values, 3, ctl);
        }
    }
    for (int i = 0; i < c.controller_count; i++)
        m3g_object_unref(M3G_OBJECT(c.controllers[i]));
    if (st != M3G_OK) {
        /* Frees every joint, track, sequence and controller created so far. */
        m3g_object_unref(M3G_OBJECT(c.world));
        return st;
    }
    c.track_count = c.joint_count * c.tracks_per_joint;
    *clip = c;
    return M3G_OK;
}

m3g_status m3g_bench_clip_create(int joints, int kind, m3g_world **out)
{
    if (!out)
        return M3G_NULL_POINTER;
    *out = NULL;
    m3g_bench_clip_config cfg;
    m3g_status st = m3g_bench_clip_config_for_kind(joints, kind, &cfg);
    if (st != M3G_OK)
        return st;
    m3g_bench_clip clip;
    st = m3g_bench_clip_create_ex(&cfg, &clip);
    if (st == M3G_OK)
        *out = clip.world;
    return st;
}

void m3g_bench_clip_destroy(m3g_bench_clip *clip)
{
    if (!clip)
        return;
    m3g_object_unref(M3G_OBJECT(clip->world));
    memset(clip, 0, sizeof *clip);
}

/* Time tables -------------------------------------------------------------- */

m3g_status m3g_bench_time_table(int table, int32_t *out, int count)
{
    if (count < 0 || table < 0 || table >= M3G_BENCH_TIMES_COUNT)
        return M3G_INVALID_VALUE;
    if (count > 0 && !out)
        return M3G_NULL_POINTER;
    uint32_t rng = M3G_BENCH_TIMES_SEED;
    uint32_t span = (uint32_t)(((int64_t)count * 1000 + 30) / 60);
    for (int k = 0; k < count; k++) {
        switch (table) {
        case M3G_BENCH_TIMES_FORWARD:
            out[k] = M3G_BENCH_TIMES_FORWARD_PHASE + (int32_t)(((int64_t)k * 1000 + 30) / 60);
            break;
        case M3G_BENCH_TIMES_ON_KEYS:
            out[k] = (int32_t)(((int64_t)k * 1000 + 30) / 60);
            break;
        case M3G_BENCH_TIMES_RANDOM:
            out[k] = span ? (int32_t)(m3g_bench_xorshift32(&rng) % span) : 0;
            break;
        default:
            out[k] = M3G_BENCH_TIMES_SAME_VALUE;
            break;
        }
    }
    return M3G_OK;
}
