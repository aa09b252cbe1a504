/*
 * keyframe_sequence.h - KeyframeSequence: keyframes (time, value vector),
 * one of five interpolations (M3G_STEP, M3G_LINEAR, M3G_SPLINE, M3G_SLERP,
 * M3G_SQUAD), a repeat mode (M3G_CONSTANT, M3G_LOOP), a valid range that may
 * wrap around (first > last) and a duration (0 = not set).
 *
 * Validity is checked lazily: a sequence whose valid keyframe times decrease
 * in range order, whose last valid time exceeds the duration, or that loops
 * with duration 0, makes m3g_object_animate fail with M3G_INVALID_OPERATION
 * (m3g_object_animate_ex: M3G_REASON_ANIMATE_TIMES_DECREASE,
 * M3G_REASON_ANIMATE_PAST_DURATION, M3G_REASON_ANIMATE_LOOP_NO_DURATION).
 */
#ifndef M3G_KEYFRAME_SEQUENCE_H
#define M3G_KEYFRAME_SEQUENCE_H

#include "m3g_reasons.h"
#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * New sequence with every time and value 0, duration 0, CONSTANT, valid range
 * [0, keyframe_count - 1].
 * Errors (reason): M3G_NULL_POINTER (OUT_NULL); M3G_INVALID_VALUE
 * (KEYFRAME_COUNT: keyframe_count < 1; KEYFRAME_COMPONENTS: component_count
 * < 1; KEYFRAME_INTERPOLATION: unknown interpolation; KEYFRAME_QUATERNION:
 * SLERP/SQUAD with component_count != 4); M3G_NO_MEMORY (NO_MEMORY;
 * KEYFRAME_TOO_LARGE: before anything is allocated, when the keyframes and
 * the caches sampling builds from them would not fit the address space; the
 * largest block is asked for first, so a count too large for memory fails
 * without filling the smaller one).
 * Every call of this header that fails has an _ex variant that also gives
 * the reason (m3g_reasons.h).
 */
M3G_API m3g_status m3g_keyframe_sequence_create(int keyframe_count, int component_count,
                                                int interpolation, m3g_keyframe_sequence **out);
M3G_API m3g_status m3g_keyframe_sequence_create_ex(int keyframe_count, int component_count,
                                                   int interpolation,
                                                   m3g_keyframe_sequence **out, m3g_reason *why);
M3G_API m3g_keyframe_sequence *m3g_as_keyframe_sequence(m3g_object *obj);

M3G_API int m3g_keyframe_sequence_get_component_count(const m3g_keyframe_sequence *ks);
M3G_API int m3g_keyframe_sequence_get_keyframe_count(const m3g_keyframe_sequence *ks);
M3G_API int m3g_keyframe_sequence_get_interpolation_type(const m3g_keyframe_sequence *ks);

/*
 * Sets keyframe `index`. Values beyond component_count are ignored. SLERP and
 * SQUAD keys are normalised (a near-zero quaternion becomes the identity).
 * Errors (in this order; reason): M3G_NULL_POINTER (KEYFRAME_VALUE_NULL);
 * M3G_INVALID_VALUE (KEYFRAME_VALUE_SHORT: value_count < component_count;
 * KEYFRAME_TIME: time < 0); M3G_INVALID_INDEX (KEYFRAME_INDEX).
 */
M3G_API m3g_status m3g_keyframe_sequence_set_keyframe(m3g_keyframe_sequence *ks, int index,
                                                      int time, const float *value,
                                                      int value_count);
M3G_API m3g_status m3g_keyframe_sequence_set_keyframe_ex(m3g_keyframe_sequence *ks, int index,
                                                         int time, const float *value,
                                                         int value_count, m3g_reason *why);
/*
 * *time receives the key time; with value non-NULL the stored value is
 * written. Errors (reason): M3G_INVALID_INDEX (KEYFRAME_INDEX);
 * M3G_INVALID_VALUE (KEYFRAME_VALUE_SHORT: value non-NULL and value_count <
 * component_count).
 */
M3G_API m3g_status m3g_keyframe_sequence_get_keyframe(const m3g_keyframe_sequence *ks, int index,
                                                      float *value, int value_count, int *time);
M3G_API m3g_status m3g_keyframe_sequence_get_keyframe_ex(const m3g_keyframe_sequence *ks,
                                                         int index, float *value,
                                                         int value_count, int *time,
                                                         m3g_reason *why);
/* Errors: M3G_INVALID_INDEX (VALID_RANGE: either index outside
 * [0, keyframe_count - 1]). */
M3G_API m3g_status m3g_keyframe_sequence_set_valid_range(m3g_keyframe_sequence *ks, int first,
                                                         int last);
M3G_API m3g_status m3g_keyframe_sequence_set_valid_range_ex(m3g_keyframe_sequence *ks, int first,
                                                            int last, m3g_reason *why);
M3G_API int m3g_keyframe_sequence_get_valid_range_first(const m3g_keyframe_sequence *ks);
M3G_API int m3g_keyframe_sequence_get_valid_range_last(const m3g_keyframe_sequence *ks);
/* Errors: M3G_INVALID_VALUE (DURATION: duration <= 0). */
M3G_API m3g_status m3g_keyframe_sequence_set_duration(m3g_keyframe_sequence *ks, int duration);
M3G_API m3g_status m3g_keyframe_sequence_set_duration_ex(m3g_keyframe_sequence *ks, int duration,
                                                         m3g_reason *why);
M3G_API int m3g_keyframe_sequence_get_duration(const m3g_keyframe_sequence *ks);
/* Errors: M3G_INVALID_VALUE (REPEAT_MODE: neither M3G_CONSTANT nor M3G_LOOP). */
M3G_API m3g_status m3g_keyframe_sequence_set_repeat_mode(m3g_keyframe_sequence *ks, int mode);
M3G_API m3g_status m3g_keyframe_sequence_set_repeat_mode_ex(m3g_keyframe_sequence *ks, int mode,
                                                            m3g_reason *why);
M3G_API int m3g_keyframe_sequence_get_repeat_mode(const m3g_keyframe_sequence *ks);

/*
 * Samples the sequence at integer sequence time `time` into
 * out[0 .. component_count-1]; *validity (may be NULL) receives the time in
 * sequence units during which the value stays the same (1 while
 * interpolating, M3G_VALIDITY_INFINITE when constant from here on).
 * Errors: M3G_NULL_POINTER (out NULL); M3G_INVALID_VALUE (out_count <
 * component_count); M3G_INVALID_OPERATION (invalid sequence); M3G_NO_MEMORY
 * (the first sample after a change could not build the caches).
 */
M3G_API m3g_status m3g_keyframe_sequence_sample(m3g_keyframe_sequence *ks, int32_t time,
                                                float *out, int out_count, int32_t *validity);

#ifdef __cplusplus
}
#endif
#endif
