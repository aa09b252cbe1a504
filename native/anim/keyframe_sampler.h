/*
 * keyframe_sampler.h - the KeyframeSequence sampler, inline: it runs once per
 * animated track per animate() call, from animate.c, and from
 * m3g_keyframe_sequence_sample. The caches it reads are built by
 * m3g_keyframe_sequence_prepare (keyframe_sequence.c).
 */
#ifndef M3G_KEYFRAME_SAMPLER_H
#define M3G_KEYFRAME_SAMPLER_H

#include "anim_internal.h"
#include <math.h>

/* Validates the sequence and rebuilds its caches after a change.
 * Errors (*why, may be NULL): M3G_INVALID_OPERATION (invalid sequence: the
 * M3G_REASON_ANIMATE_* row saying which check failed, kept while the
 * sequence is unchanged), M3G_NO_MEMORY. */
m3g_status m3g_keyframe_sequence_prepare(m3g_keyframe_sequence *ks, m3g_reason *why);

/* The slerp set-ups of valid key k (SLERP, SQUAD). */
static inline m3g_slerp *ks_slerps(const m3g_keyframe_sequence *ks, int k)
{
    return ks->slerps + (size_t)k * (size_t)ks->slerps_per_key;
}

/* Slerp set-up for a -> b without a shortest-arc flip (the spec lead's
 * behaviour): nearly equal keys are lerped, nearly opposite ones turn
 * through a perpendicular quaternion. */
static inline void slerp_setup(const float a[4], const float b[4], m3g_slerp *setup)
{
    float c = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    setup->theta = 0.0f;
    setup->inv_sin = 0.0f;
    if (c > 1.0f - 1e-5f) {
        setup->mode = SLERP_LERP;
    } else if (c < -1.0f + 1e-5f) {
        setup->mode = SLERP_OPPOSITE;
    } else {
        setup->mode = SLERP_ARC;
        setup->theta = acosf(c);
        setup->inv_sin = 1.0f / sinf(setup->theta);
    }
}

static inline void slerp_apply(const float a[4], const float b[4], float s,
                               const m3g_slerp *setup, float out[4])
{
    float ka, kb;
    int i;
    if (setup->mode == SLERP_ARC) {
        ka = sinf((1.0f - s) * setup->theta) * setup->inv_sin;
        kb = sinf(s * setup->theta) * setup->inv_sin;
    } else if (setup->mode == SLERP_LERP) {
        ka = 1.0f - s;
        kb = s;
    } else {
        const float pi = 3.14159265358979f;
        float p[4] = {-a[1], a[0], -a[3], a[2]};
        ka = sinf((0.5f - s) * pi);
        kb = sinf(s * pi);
        for (i = 0; i < 4; i++)
            out[i] = ka * a[i] + kb * p[i];
        return;
    }
    for (i = 0; i < 4; i++)
        out[i] = ka * a[i] + kb * b[i];
}

static inline void quat_slerp(const float a[4], const float b[4], float s, float out[4])
{
    m3g_slerp setup;
    slerp_setup(a, b, &setup);
    slerp_apply(a, b, s, &setup, out);
}

/* Length of the segment starting at valid key k (wrapping in LOOP mode). */
static inline int64_t segment_length(const m3g_keyframe_sequence *ks, int k)
{
    const int32_t *t = ks->vtimes;
    if (k < ks->valid_count - 1)
        return (int64_t)t[k + 1] - t[k];
    return ks->repeat_mode == M3G_LOOP ? (int64_t)ks->duration - t[k] + t[0] : 0;
}

/* Last valid key k with vt[k] <= t (t >= vt[0] is guaranteed), starting from
 * the cursor: the same or the next segment in the common case, then a
 * galloping search forward (playback that skips keys), else a binary search. */
static inline int find_segment(const int32_t *vt, int n, int64_t t, int cursor)
{
    int lo, hi;
    if (cursor < 0 || cursor >= n)
        cursor = 0;
    if (vt[cursor] <= t) {
        int step = 1;
        if (cursor + 1 >= n || t < vt[cursor + 1])
            return cursor;
        cursor++;
        if (cursor + 1 >= n || t < vt[cursor + 1])
            return cursor;
        /* vt[cursor + 1] <= t: gallop until a key past t (or the end). */
        lo = cursor + 1;
        for (;;) {
            if (step >= n - lo) { /* no int overflow, even near INT_MAX keys */
                hi = n - 1;
                break;
            }
            hi = lo + step;
            if (vt[hi] > t) {
                hi--;
                break;
            }
            lo = hi;
            step *= 2;
        }
    } else {
        lo = 0;
        hi = cursor - 1;
    }
    /* Invariant: vt[lo] <= t, and the answer is in [lo, hi]. */
    while (lo < hi) {
        int mid = lo + (hi - lo + 1) / 2;
        if (vt[mid] <= t)
            lo = mid;
        else
            hi = mid - 1;
    }
    return lo;
}

/* A finite validity (a time until something changes) as an int32 in
 * [1, INFINITE - 1]: INFINITE would claim it never changes. */
static inline int32_t clamp_validity(int64_t v)
{
    if (v < 1)
        return 1;
    return v >= M3G_VALIDITY_INFINITE ? M3G_VALIDITY_INFINITE - 1 : (int32_t)v;
}

/* LOOP: the looped time of `time`, in [t_0, t_0 + D); cursor->loop_offset
 * (time minus it) spares the division while playback stays within one
 * period. */
static inline int64_t loop_time(const m3g_keyframe_sequence *ks, int32_t time,
                                m3g_ks_cursor *cursor)
{
    const int32_t *vt = ks->vtimes;
    int64_t d = ks->duration;
    int64_t t = (int64_t)time - cursor->loop_offset;
    if (t < vt[0] || t >= vt[0] + d || cursor->loop_period != ks->duration) {
        t = (int64_t)time % d;
        if (t < 0)
            t += d;
        if (t < vt[0])
            t += d;
        cursor->loop_offset = (int64_t)time - t;
        cursor->loop_period = ks->duration;
    }
    return t;
}

/* acc += w v, unrolled for the common widths (3: vectors, 4: quaternions). */
static inline void add_scaled(float *acc, const float *v, float w, int c)
{
    int i;
    if (c == 3) {
        acc[0] += w * v[0];
        acc[1] += w * v[1];
        acc[2] += w * v[2];
    } else if (c == 4) {
        acc[0] += w * v[0];
        acc[1] += w * v[1];
        acc[2] += w * v[2];
        acc[3] += w * v[3];
    } else {
        for (i = 0; i < c; i++)
            acc[i] += w * v[i];
    }
}

/* acc += w lerp(a, b, s), unrolled likewise. */
static inline void add_lerp(float *acc, const float *a, const float *b, float s, float w, int c)
{
    int i;
    if (c == 3) {
        acc[0] += w * (a[0] + s * (b[0] - a[0]));
        acc[1] += w * (a[1] + s * (b[1] - a[1]));
        acc[2] += w * (a[2] + s * (b[2] - a[2]));
    } else {
        for (i = 0; i < c; i++)
            acc[i] += w * (a[i] + s * (b[i] - a[i]));
    }
}

/* acc += w hermite(a, b, t_out, t_in; s): key a's outgoing tangent, key b's
 * incoming one (section 1.5). */
static inline void add_spline(float *acc, const float *a, const float *b, const float *t_out,
                              const float *t_in, float s, float w, int c)
{
    float s2 = s * s, s3 = s2 * s;
    float h00 = 2 * s3 - 3 * s2 + 1, h01 = -2 * s3 + 3 * s2;
    float h10 = s3 - 2 * s2 + s, h11 = s3 - s2;
    int k;
    for (k = 0; k < c; k++)
        acc[k] += w * (h00 * a[k] + h01 * b[k] + h10 * t_out[k] + h11 * t_in[k]);
}

/* acc += w slerp(a, b; s) with the segment's set-up. */
static inline void add_slerp(float *acc, const float *a, const float *b, const m3g_slerp *setup,
                             float s, float w)
{
    float q[4];
    slerp_apply(a, b, s, setup, q);
    add_scaled(acc, q, w, 4);
}

/* acc += w squad(a, b, inner a of a, inner b of b; s). */
static inline void add_squad(float *acc, const float *a, const float *b, const float *qa,
                             const float *qb, const m3g_slerp *keys, const m3g_slerp *inner,
                             float s, float w)
{
    float q1[4], q2[4], q[4];
    slerp_apply(a, b, s, keys, q1);
    slerp_apply(qa, qb, s, inner, q2);
    quat_slerp(q1, q2, 2.0f * s * (1.0f - s), q);
    add_scaled(acc, q, w, 4);
}

/*
 * acc[0..C-1] += weight * value(time) (section 1.4-1.5). *cursor is the
 * track's coherence state (any value is safe). *validity receives the time in
 * sequence units the value stays constant. Errors (*why): those of
 * m3g_keyframe_sequence_prepare, on the first sample after a change.
 */
static inline m3g_status m3g_keyframe_sequence_accumulate(m3g_keyframe_sequence *ks, int32_t time,
                                                          float weight, float *acc,
                                                          m3g_ks_cursor *cursor,
                                                          int32_t *validity, m3g_reason *why)
{
    const int32_t *vt;
    const float *ri, *rj;
    int n, c, i, stride;
    int64_t t, t_i;
    float s;

    if (ks->state != KS_VALID) {
        m3g_status st = m3g_keyframe_sequence_prepare(ks, why);
        if (st != M3G_OK)
            return st;
    }
    vt = ks->vtimes;
    n = ks->valid_count;
    c = ks->component_count;
    stride = ks->record_stride;

    if (ks->repeat_mode == M3G_LOOP) {
        t = loop_time(ks, time, cursor);
    } else {
        t = time;
        if (t < vt[0]) {
            add_scaled(acc, ks->records + KR_VALUE, weight, c);
            *validity = clamp_validity((int64_t)vt[0] - t);
            return M3G_OK;
        }
        if (t >= vt[n - 1]) {
            add_scaled(acc, ks->records + (size_t)(n - 1) * stride + KR_VALUE, weight, c);
            *validity = M3G_VALIDITY_INFINITE;
            return M3G_OK;
        }
    }

    i = find_segment(vt, n, t, cursor->key);
    cursor->key = i;
    t_i = vt[i];
    ri = ks->records + (size_t)i * stride;
    if (t == t_i || ks->interpolation == M3G_STEP) {
        add_scaled(acc, ri + KR_VALUE, weight, c);
        *validity = ks->interpolation == M3G_STEP ? clamp_validity(segment_length(ks, i) - (t - t_i))
                                                  : 1;
        return M3G_OK;
    }
    *validity = 1;
    /* The next record, or the first one for the wrap segment of a loop. */
    rj = i + 1 < n ? ri + stride : ks->records;
    s = (float)(t - t_i) * ri[KR_INV_SPAN];

    switch (ks->interpolation) {
    case M3G_LINEAR:
        add_lerp(acc, ri + KR_VALUE, rj + KR_VALUE, s, weight, c);
        break;
    case M3G_SPLINE:
        add_spline(acc, ri + KR_VALUE, rj + KR_VALUE, ri + KR_TANGENT_OUT(c), rj + KR_TANGENT_IN(c),
                   s, weight, c);
        break;
    case M3G_SLERP:
        add_slerp(acc, ri + KR_VALUE, rj + KR_VALUE, ks_slerps(ks, i) + KS_SLERP_KEYS, s, weight);
        break;
    case M3G_SQUAD: {
        const m3g_slerp *setup = ks_slerps(ks, i);
        add_squad(acc, ri + KR_VALUE, rj + KR_VALUE, ri + KR_SQUAD_A, rj + KR_SQUAD_B,
                  setup + KS_SLERP_KEYS, setup + KS_SLERP_INNER, s, weight);
        break;
    }
    }
    return M3G_OK;
}

#endif
