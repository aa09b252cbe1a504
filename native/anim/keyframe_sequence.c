/*
 * keyframe_sequence.c - KeyframeSequence: storage, lazy validation, the
 * derived caches (range order, spline tangents, SQUAD inner quaternions) and
 * the sampler with STEP, LINEAR, SPLINE, SLERP and SQUAD.
 */
#include "keyframe_sampler.h"

#include "m3g_cglm.h"
#include <limits.h>
#include <stdint.h>

/* --- object plumbing ------------------------------------------------------- */

/* After any change to the keys, the range, the duration or the mode: the
 * caches are rebuilt on the next sample, and the generation tells the
 * animation plans that copied segments of this sequence (anim_plan.c). */
static void ks_changed(m3g_keyframe_sequence *ks)
{
    ks->state = KS_DIRTY;
    m3g_object_touch(&ks->base);
}

static size_t value_floats(const m3g_keyframe_sequence *ks)
{
    return (size_t)ks->keyframe_count * (size_t)ks->component_count;
}

/* Floats per cache record (layout in anim_internal.h); 64-bit because a
 * SPLINE record of a huge component count does not fit an int. */
static int64_t record_stride(int interpolation, int c)
{
    switch (interpolation) {
    case M3G_SPLINE: return KR_VALUE + 3 * (int64_t)c;
    case M3G_SLERP: return KR_SLERP_SIZE;
    case M3G_SQUAD: return KR_SQUAD_SIZE;
    default: return KR_VALUE + (int64_t)c;
    }
}

/* Slerp set-ups per valid key (KS_SLERP_*). */
static int slerps_per_key(int interpolation)
{
    return interpolation == M3G_SQUAD ? 2 : interpolation == M3G_SLERP ? 1 : 0;
}

/* Whether every block a sequence of these counts may own (times, values, and
 * the range-order times and records prepare builds) fits, in total, in one
 * addressable object: a cheap refusal before any allocation, which also keeps
 * every later size product (size_t, 32 bits on ARM) from overflowing. */
static int fits_address_space(int keyframe_count, int component_count, int interpolation)
{
    int64_t stride = record_stride(interpolation, component_count);
    uint64_t per_key;
    if (stride > INT_MAX)
        return 0;
    per_key = 2 * sizeof(int32_t) + ((uint64_t)component_count + (uint64_t)stride) * sizeof(float) +
              (uint64_t)slerps_per_key(interpolation) * sizeof(m3g_slerp);
    return (uint64_t)keyframe_count <= (uint64_t)PTRDIFF_MAX / per_key;
}

/* Allocates times and values for ks's counts, values (the larger) first: a
 * count too large for memory then fails before the smaller block has been
 * zero-filled. On failure both are NULL. */
static m3g_status alloc_keyframes(m3g_keyframe_sequence *ks)
{
    size_t n = (size_t)ks->keyframe_count;
    ks->times = NULL;
    ks->values = (float *)m3g_alloc_array(value_floats(ks), sizeof(float));
    if (!ks->values)
        return M3G_NO_MEMORY;
    ks->times = (int32_t *)m3g_alloc_array(n, sizeof(int32_t));
    if (!ks->times) {
        m3g_free_array(ks->values, value_floats(ks), sizeof(float));
        ks->values = NULL;
        return M3G_NO_MEMORY;
    }
    return M3G_OK;
}

static size_t record_floats(const m3g_keyframe_sequence *ks)
{
    return (size_t)ks->keyframe_count * (size_t)ks->record_stride;
}

static size_t slerp_count(const m3g_keyframe_sequence *ks)
{
    return (size_t)ks->keyframe_count * (size_t)ks->slerps_per_key;
}

static void ks_destroy(m3g_object *obj)
{
    m3g_keyframe_sequence *ks = (m3g_keyframe_sequence *)obj;
    size_t n = (size_t)ks->keyframe_count;
    m3g_free_array(ks->times, n, sizeof(int32_t));
    m3g_free_array(ks->values, value_floats(ks), sizeof(float));
    m3g_free_array(ks->range_times, n, sizeof(int32_t));
    m3g_free_array(ks->records, record_floats(ks), sizeof(float));
    m3g_free_array(ks->slerps, slerp_count(ks), sizeof *ks->slerps);
}

static m3g_status ks_duplicate(m3g_object *src_obj, m3g_object *dst_obj)
{
    const m3g_keyframe_sequence *src = (const m3g_keyframe_sequence *)src_obj;
    m3g_keyframe_sequence *dst = (m3g_keyframe_sequence *)dst_obj;
    size_t n = (size_t)src->keyframe_count;
    /* Caches are rebuilt on first use; only the keyframes are copied. */
    dst->range_times = NULL;
    dst->records = NULL;
    dst->slerps = NULL;
    dst->state = KS_DIRTY;
    memset(&dst->cursor, 0, sizeof dst->cursor);
    if (alloc_keyframes(dst) != M3G_OK)
        return M3G_NO_MEMORY; /* destroyable: both NULL */
    memcpy(dst->times, src->times, n * sizeof(int32_t));
    memcpy(dst->values, src->values, value_floats(src) * sizeof(float));
    return M3G_OK;
}

const m3g_class m3g_class_keyframe_sequence = {
    .id = M3G_CLASS_KEYFRAME_SEQUENCE,
    .name = "KeyframeSequence",
    .base = &m3g_class_object3d,
    .size = sizeof(m3g_keyframe_sequence),
    .destroy = ks_destroy,
    .duplicate = ks_duplicate,
};

m3g_keyframe_sequence *m3g_as_keyframe_sequence(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_KEYFRAME_SEQUENCE) ? (m3g_keyframe_sequence *)obj
                                                                      : NULL;
}

m3g_status m3g_keyframe_sequence_create(int keyframe_count, int component_count,
                                        int interpolation, m3g_keyframe_sequence **out)
{
    return m3g_keyframe_sequence_create_ex(keyframe_count, component_count, interpolation, out,
                                           NULL);
}

m3g_status m3g_keyframe_sequence_create_ex(int keyframe_count, int component_count,
                                           int interpolation, m3g_keyframe_sequence **out,
                                           m3g_reason *why)
{
    m3g_keyframe_sequence *ks;
    m3g_why_clear(why);
    if (!out)
        return m3g_fail(why, M3G_REASON_OUT_NULL);
    *out = NULL;
    if (keyframe_count < 1)
        return m3g_fail(why, M3G_REASON_KEYFRAME_COUNT);
    if (component_count < 1)
        return m3g_fail(why, M3G_REASON_KEYFRAME_COMPONENTS);
    if (interpolation < M3G_LINEAR || interpolation > M3G_STEP)
        return m3g_fail(why, M3G_REASON_KEYFRAME_INTERPOLATION);
    if ((interpolation == M3G_SLERP || interpolation == M3G_SQUAD) && component_count != 4)
        return m3g_fail(why, M3G_REASON_KEYFRAME_QUATERNION);
    if (!fits_address_space(keyframe_count, component_count, interpolation))
        return m3g_fail(why, M3G_REASON_KEYFRAME_TOO_LARGE);

    ks = (m3g_keyframe_sequence *)m3g_object_new(&m3g_class_keyframe_sequence);
    if (!ks)
        return m3g_fail(why, M3G_REASON_NO_MEMORY);
    ks->keyframe_count = keyframe_count;
    ks->component_count = component_count;
    ks->interpolation = interpolation;
    ks->repeat_mode = M3G_CONSTANT;
    ks->record_stride = (int)record_stride(interpolation, component_count);
    ks->slerps_per_key = slerps_per_key(interpolation);
    ks->first = 0;
    ks->last = keyframe_count - 1;
    if (alloc_keyframes(ks) != M3G_OK) {
        m3g_object_unref(&ks->base);
        return m3g_fail(why, M3G_REASON_NO_MEMORY);
    }
    *out = ks;
    return M3G_OK;
}

int m3g_keyframe_sequence_get_component_count(const m3g_keyframe_sequence *ks)
{
    return ks->component_count;
}
int m3g_keyframe_sequence_get_keyframe_count(const m3g_keyframe_sequence *ks)
{
    return ks->keyframe_count;
}
int m3g_keyframe_sequence_get_interpolation_type(const m3g_keyframe_sequence *ks)
{
    return ks->interpolation;
}

m3g_status m3g_keyframe_sequence_set_keyframe(m3g_keyframe_sequence *ks, int index, int time,
                                              const float *value, int value_count)
{
    return m3g_keyframe_sequence_set_keyframe_ex(ks, index, time, value, value_count, NULL);
}

m3g_status m3g_keyframe_sequence_set_keyframe_ex(m3g_keyframe_sequence *ks, int index, int time,
                                                 const float *value, int value_count,
                                                 m3g_reason *why)
{
    float *dst;
    m3g_why_clear(why);
    if (!value)
        return m3g_fail(why, M3G_REASON_KEYFRAME_VALUE_NULL);
    if (value_count < ks->component_count)
        return m3g_fail(why, M3G_REASON_KEYFRAME_VALUE_SHORT);
    if (time < 0)
        return m3g_fail(why, M3G_REASON_KEYFRAME_TIME);
    if (index < 0 || index >= ks->keyframe_count)
        return m3g_fail(why, M3G_REASON_KEYFRAME_INDEX);
    dst = ks->values + (size_t)index * (size_t)ks->component_count;
    memcpy(dst, value, (size_t)ks->component_count * sizeof(float));
    if (ks->interpolation == M3G_SLERP || ks->interpolation == M3G_SQUAD)
        m3g_quat_normalize(dst);
    ks->times[index] = time;
    ks_changed(ks);
    return M3G_OK;
}

m3g_status m3g_keyframe_sequence_get_keyframe(const m3g_keyframe_sequence *ks, int index,
                                              float *value, int value_count, int *time)
{
    return m3g_keyframe_sequence_get_keyframe_ex(ks, index, value, value_count, time, NULL);
}

m3g_status m3g_keyframe_sequence_get_keyframe_ex(const m3g_keyframe_sequence *ks, int index,
                                                 float *value, int value_count, int *time,
                                                 m3g_reason *why)
{
    m3g_why_clear(why);
    if (index < 0 || index >= ks->keyframe_count)
        return m3g_fail(why, M3G_REASON_KEYFRAME_INDEX);
    if (value) {
        if (value_count < ks->component_count)
            return m3g_fail(why, M3G_REASON_KEYFRAME_VALUE_SHORT);
        memcpy(value, ks->values + (size_t)index * (size_t)ks->component_count,
               (size_t)ks->component_count * sizeof(float));
    }
    if (time)
        *time = ks->times[index];
    return M3G_OK;
}

m3g_status m3g_keyframe_sequence_set_valid_range(m3g_keyframe_sequence *ks, int first, int last)
{
    return m3g_keyframe_sequence_set_valid_range_ex(ks, first, last, NULL);
}

m3g_status m3g_keyframe_sequence_set_valid_range_ex(m3g_keyframe_sequence *ks, int first, int last,
                                                    m3g_reason *why)
{
    m3g_why_clear(why);
    if (first < 0 || first >= ks->keyframe_count || last < 0 || last >= ks->keyframe_count)
        return m3g_fail(why, M3G_REASON_VALID_RANGE);
    ks->first = first;
    ks->last = last;
    ks_changed(ks);
    return M3G_OK;
}
int m3g_keyframe_sequence_get_valid_range_first(const m3g_keyframe_sequence *ks)
{
    return ks->first;
}
int m3g_keyframe_sequence_get_valid_range_last(const m3g_keyframe_sequence *ks)
{
    return ks->last;
}

m3g_status m3g_keyframe_sequence_set_duration(m3g_keyframe_sequence *ks, int duration)
{
    return m3g_keyframe_sequence_set_duration_ex(ks, duration, NULL);
}

m3g_status m3g_keyframe_sequence_set_duration_ex(m3g_keyframe_sequence *ks, int duration,
                                                 m3g_reason *why)
{
    m3g_why_clear(why);
    if (duration <= 0)
        return m3g_fail(why, M3G_REASON_DURATION);
    ks->duration = duration;
    ks_changed(ks);
    return M3G_OK;
}
int m3g_keyframe_sequence_get_duration(const m3g_keyframe_sequence *ks)
{
    return ks->duration;
}

m3g_status m3g_keyframe_sequence_set_repeat_mode(m3g_keyframe_sequence *ks, int mode)
{
    return m3g_keyframe_sequence_set_repeat_mode_ex(ks, mode, NULL);
}

m3g_status m3g_keyframe_sequence_set_repeat_mode_ex(m3g_keyframe_sequence *ks, int mode,
                                                    m3g_reason *why)
{
    m3g_why_clear(why);
    if (mode != M3G_CONSTANT && mode != M3G_LOOP)
        return m3g_fail(why, M3G_REASON_REPEAT_MODE);
    ks->repeat_mode = mode;
    ks_changed(ks); /* end tangents differ between the modes */
    return M3G_OK;
}
int m3g_keyframe_sequence_get_repeat_mode(const m3g_keyframe_sequence *ks)
{
    return ks->repeat_mode;
}

/* --- quaternion helpers (x, y, z, w) ---------------------------------------- */

/* log(q) of a unit quaternion: (atan2(|v|, w) / |v|) v, as a 3-vector. */
static void quat_log(const float q[4], float out[3])
{
    float len = sqrtf(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    float k = len > 1e-7f ? atan2f(len, q[3]) / len : 0.0f;
    out[0] = q[0] * k;
    out[1] = q[1] * k;
    out[2] = q[2] * k;
}

/* exp(u) = (u/|u| sin|u|, cos|u|). */
static void quat_exp(const float u[3], float out[4])
{
    float len = sqrtf(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    float k = len > 1e-7f ? sinf(len) / len : 1.0f;
    out[0] = u[0] * k;
    out[1] = u[1] * k;
    out[2] = u[2] * k;
    out[3] = cosf(len);
}

/* L(a, b) = log(a^-1 b) for unit quaternions. */
static void quat_log_diff(const float a[4], const float b[4], float out[3])
{
    /* copies: cglm takes non-const operands (it writes only dest) */
    versor inv = {-a[0], -a[1], -a[2], a[3]}, bv = {b[0], b[1], b[2], b[3]}, d;
    glm_quat_mul(inv, bv, d);
    quat_log(d, out);
}

/* --- validation and caches --------------------------------------------------- */

static int next_index(const m3g_keyframe_sequence *ks, int i)
{
    if (i == ks->last)
        return ks->first;
    return i == ks->keyframe_count - 1 ? 0 : i + 1;
}

/* Incoming/outgoing tangent factors at valid key k (section 1.5); 0 at the
 * open ends of a CONSTANT sequence and for two zero-length neighbours. */
static void tangent_factors(const m3g_keyframe_sequence *ks, int k, float *f_in, float *f_out)
{
    int n = ks->valid_count;
    int64_t d_prev, d_next;
    if (ks->repeat_mode != M3G_LOOP && (k == 0 || k == n - 1)) {
        *f_in = *f_out = 0.0f;
        return;
    }
    d_prev = segment_length(ks, k == 0 ? n - 1 : k - 1);
    d_next = segment_length(ks, k);
    if (d_prev + d_next == 0) {
        *f_in = *f_out = 0.0f;
        return;
    }
    *f_in = (float)(2.0 * (double)d_prev / (double)(d_prev + d_next));
    *f_out = (float)(2.0 * (double)d_next / (double)(d_prev + d_next));
}

static float *record(m3g_keyframe_sequence *ks, int k)
{
    return ks->records + (size_t)k * (size_t)ks->record_stride;
}

static void build_spline_tangents(m3g_keyframe_sequence *ks)
{
    int n = ks->valid_count, c = ks->component_count, k, i;
    for (k = 0; k < n; k++) {
        const float *prev = record(ks, k == 0 ? n - 1 : k - 1) + KR_VALUE;
        const float *next = record(ks, k == n - 1 ? 0 : k + 1) + KR_VALUE;
        float *t_out = record(ks, k) + KR_TANGENT_OUT(c);
        float *t_in = record(ks, k) + KR_TANGENT_IN(c);
        float f_in, f_out;
        tangent_factors(ks, k, &f_in, &f_out);
        for (i = 0; i < c; i++) {
            float t = 0.5f * (next[i] - prev[i]);
            t_out[i] = f_out * t;
            t_in[i] = f_in * t;
        }
    }
}

/* a_k (outgoing) and b_k (incoming) inner quaternions for SQUAD. */
static void build_squad_quats(m3g_keyframe_sequence *ks)
{
    int n = ks->valid_count, k, i;
    int loop = ks->repeat_mode == M3G_LOOP;
    for (k = 0; k < n; k++) {
        float *rec = record(ks, k);
        float *q = rec + KR_VALUE;
        const float *prev = record(ks, k == 0 ? n - 1 : k - 1) + KR_VALUE;
        const float *next = record(ks, k == n - 1 ? 0 : k + 1) + KR_VALUE;
        float *a = rec + KR_SQUAD_A;
        float *b = rec + KR_SQUAD_B;
        float l_next[3] = {0, 0, 0}, l_prev[3] = {0, 0, 0}, centre[3], u[3];
        versor e;
        float f_in, f_out;
        int has_next = loop || k < n - 1;
        int has_prev = loop || k > 0;
        if (has_next)
            quat_log_diff(q, next, l_next);
        if (has_prev)
            quat_log_diff(prev, q, l_prev);
        tangent_factors(ks, k, &f_in, &f_out);
        for (i = 0; i < 3; i++)
            centre[i] = 0.5f * (l_next[i] + l_prev[i]);
        for (i = 0; i < 3; i++)
            u[i] = 0.5f * (f_out * centre[i] - l_next[i]);
        quat_exp(u, e);
        glm_quat_mul(q, e, a);
        for (i = 0; i < 3; i++)
            u[i] = 0.5f * (l_prev[i] - f_in * centre[i]);
        quat_exp(u, e);
        glm_quat_mul(q, e, b);
    }
}

/* 1/span of every segment and the slerp set-ups (SLERP, SQUAD). */
static void build_segments(m3g_keyframe_sequence *ks)
{
    int n = ks->valid_count, k;
    for (k = 0; k < n; k++) {
        float *rec = record(ks, k);
        float *next = record(ks, k + 1 < n ? k + 1 : 0);
        int64_t span = segment_length(ks, k);
        rec[KR_INV_SPAN] = span > 0 ? (float)(1.0 / (double)span) : 0.0f;
        if (ks->interpolation == M3G_SLERP || ks->interpolation == M3G_SQUAD)
            slerp_setup(rec + KR_VALUE, next + KR_VALUE, ks_slerps(ks, k) + KS_SLERP_KEYS);
        if (ks->interpolation == M3G_SQUAD)
            slerp_setup(rec + KR_SQUAD_A, next + KR_SQUAD_B, ks_slerps(ks, k) + KS_SLERP_INNER);
    }
}

/* Validates and (re)builds the caches. Allocation happens here at most once
 * per sequence; the buffers are sized for the whole sequence and reused. */
static m3g_status ks_invalid(m3g_keyframe_sequence *ks, m3g_reason reason, m3g_reason *why)
{
    ks->state = KS_INVALID;
    ks->invalid_reason = reason;
    return m3g_fail(why, reason);
}

m3g_status m3g_keyframe_sequence_prepare(m3g_keyframe_sequence *ks, m3g_reason *why)
{
    int n = ks->keyframe_count, c = ks->component_count;
    int i, k, count;
    int32_t prev;

    if (ks->state == KS_INVALID)
        return m3g_fail(why, ks->invalid_reason);
    /* Walk the valid range in order: times must never decrease. */
    i = ks->first;
    prev = ks->times[i];
    count = 1;
    while (i != ks->last) {
        i = next_index(ks, i);
        if (ks->times[i] < prev)
            return ks_invalid(ks, M3G_REASON_ANIMATE_TIMES_DECREASE, why);
        prev = ks->times[i];
        count++;
    }
    if (ks->repeat_mode == M3G_LOOP && ks->duration <= 0)
        return ks_invalid(ks, M3G_REASON_ANIMATE_LOOP_NO_DURATION, why);
    if (ks->times[ks->last] > ks->duration)
        return ks_invalid(ks, M3G_REASON_ANIMATE_PAST_DURATION, why);

    if (!ks->records) {
        ks->records = (float *)m3g_alloc_array(record_floats(ks), sizeof(float));
        if (!ks->records)
            return m3g_fail(why, M3G_REASON_NO_MEMORY);
    }
    if (ks->slerps_per_key && !ks->slerps) {
        ks->slerps = (m3g_slerp *)m3g_alloc_array(slerp_count(ks), sizeof *ks->slerps);
        if (!ks->slerps)
            return m3g_fail(why, M3G_REASON_NO_MEMORY);
    }
    if (ks->first == 0 && ks->last == n - 1) {
        ks->vtimes = ks->times;
    } else {
        if (!ks->range_times) {
            ks->range_times = (int32_t *)m3g_alloc_array((size_t)n, sizeof(int32_t));
            if (!ks->range_times)
                return m3g_fail(why, M3G_REASON_NO_MEMORY);
        }
        for (k = 0, i = ks->first; k < count; k++, i = next_index(ks, i))
            ks->range_times[k] = ks->times[i];
        ks->vtimes = ks->range_times;
    }
    ks->valid_count = count;
    for (k = 0, i = ks->first; k < count; k++, i = next_index(ks, i))
        memcpy(record(ks, k) + KR_VALUE, ks->values + (size_t)i * c, (size_t)c * sizeof(float));

    if (ks->interpolation == M3G_SPLINE)
        build_spline_tangents(ks);
    else if (ks->interpolation == M3G_SQUAD)
        build_squad_quats(ks);
    build_segments(ks);
    ks->state = KS_VALID;
    return M3G_OK;
}

m3g_status m3g_keyframe_sequence_sample(m3g_keyframe_sequence *ks, int32_t time, float *out,
                                        int out_count, int32_t *validity)
{
    int32_t v;
    if (!out)
        return M3G_NULL_POINTER;
    if (out_count < ks->component_count)
        return M3G_INVALID_VALUE;
    memset(out, 0, (size_t)ks->component_count * sizeof(float));
    {
        m3g_status st =
            m3g_keyframe_sequence_accumulate(ks, time, 1.0f, out, &ks->cursor, &v, NULL);
        if (st != M3G_OK)
            return st;
    }
    if (validity)
        *validity = v;
    return M3G_OK;
}
