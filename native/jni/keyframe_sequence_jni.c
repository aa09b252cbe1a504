/* keyframe_sequence_jni.c - natives of KeyframeSequence. */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

#include <stdlib.h>

JNIEXPORT jlong JNICALL M3GJNI_FN(keyframeSequenceCreate)(JNIEnv *env, jclass cls,
                                                          jint keyframes, jint components,
                                                          jint interpolation)
{
    (void)cls;
    m3g_keyframe_sequence *ks = NULL;
    m3g_reason why;
    m3g_status s =
        m3g_keyframe_sequence_create_ex(keyframes, components, interpolation, &ks, &why);
    if (!m3gjni_check_why(env, s, why, "KeyframeSequence.<init>")) {
        return 0;
    }
    return m3gjni_to_handle(ks);
}

JNIEXPORT jint JNICALL M3GJNI_FN(keyframeSequenceGetComponentCount)(JNIEnv *env, jclass cls,
                                                                    jobject jk)
{
    (void)cls;
    m3g_keyframe_sequence *k =
        m3gjni_keyframe_sequence(env, jk, "KeyframeSequence.getComponentCount");
    return k == NULL ? 0 : m3g_keyframe_sequence_get_component_count(k);
}

JNIEXPORT jint JNICALL M3GJNI_FN(keyframeSequenceGetKeyframeCount)(JNIEnv *env, jclass cls,
                                                                   jobject jk)
{
    (void)cls;
    m3g_keyframe_sequence *k =
        m3gjni_keyframe_sequence(env, jk, "KeyframeSequence.getKeyframeCount");
    return k == NULL ? 0 : m3g_keyframe_sequence_get_keyframe_count(k);
}

JNIEXPORT jint JNICALL M3GJNI_FN(keyframeSequenceGetInterpolationType)(JNIEnv *env, jclass cls,
                                                                       jobject jk)
{
    (void)cls;
    m3g_keyframe_sequence *k =
        m3gjni_keyframe_sequence(env, jk, "KeyframeSequence.getInterpolationType");
    return k == NULL ? 0 : m3g_keyframe_sequence_get_interpolation_type(k);
}

/* Scratch space for one keyframe value: on the stack for usual sizes. */
typedef struct value_buf {
    float small[16];
    float *p;
} value_buf;

static float *value_buf_get(value_buf *b, jsize n)
{
    b->p = n <= 16 ? b->small : m3gjni_malloc((size_t)n * sizeof(float));
    return b->p;
}

static void value_buf_free(value_buf *b)
{
    if (b->p != b->small) {
        m3gjni_free(b->p);
    }
}

JNIEXPORT void JNICALL M3GJNI_FN(keyframeSequenceSetKeyframe)(JNIEnv *env, jclass cls,
                                                              jobject jk, jint index, jint time,
                                                              jfloatArray value)
{
    (void)cls;
    const char *where = "KeyframeSequence.setKeyframe";
    m3g_keyframe_sequence *k = m3gjni_keyframe_sequence(env, jk, where);
    if (k == NULL) {
        return;
    }
    int comps = m3g_keyframe_sequence_get_component_count(k);
    jsize len = m3gjni_length(env, value);
    /* Elements past the component count are ignored; copy only what is used
     * (the count passed stays < comps exactly when the array is short). */
    jsize n = m3gjni_min(len, comps);
    value_buf b;
    float *v = NULL;
    if (value != NULL) {
        if ((v = value_buf_get(&b, n > 0 ? n : 1)) == NULL) {
            m3gjni_throw_oom(env, where);
            return;
        }
        if (n > 0) {
            (*env)->GetFloatArrayRegion(env, value, 0, n, v);
        }
    }
    m3g_reason why;
    m3g_status s = m3g_keyframe_sequence_set_keyframe_ex(k, index, time, v, (int)n, &why);
    m3gjni_check_why(env, s, why, where);
    if (value != NULL) {
        value_buf_free(&b);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(keyframeSequenceGetKeyframe)(JNIEnv *env, jclass cls,
                                                              jobject jk, jint index,
                                                              jfloatArray value)
{
    (void)cls;
    const char *where = "KeyframeSequence.getKeyframe";
    m3g_keyframe_sequence *k = m3gjni_keyframe_sequence(env, jk, where);
    if (k == NULL) {
        return 0;
    }
    int comps = m3g_keyframe_sequence_get_component_count(k);
    jsize len = m3gjni_length(env, value);
    value_buf b;
    float *v = NULL;
    if (value != NULL && (v = value_buf_get(&b, comps)) == NULL) {
        m3gjni_throw_oom(env, where);
        return 0;
    }
    int time = 0;
    m3g_reason why;
    m3g_status s = m3g_keyframe_sequence_get_keyframe_ex(k, index, v,
                                                         (int)m3gjni_min(len, comps), &time, &why);
    int ok = m3gjni_check_why(env, s, why, where);
    if (ok && value != NULL) {
        (*env)->SetFloatArrayRegion(env, value, 0, comps, v);
    }
    if (value != NULL) {
        value_buf_free(&b);
    }
    return ok ? time : 0;
}

JNIEXPORT void JNICALL M3GJNI_FN(keyframeSequenceSetValidRange)(JNIEnv *env, jclass cls,
                                                                jobject jk, jint first,
                                                                jint last)
{
    (void)cls;
    const char *where = "KeyframeSequence.setValidRange";
    m3g_keyframe_sequence *k = m3gjni_keyframe_sequence(env, jk, where);
    if (k != NULL) {
        m3g_reason why;
        m3g_status s = m3g_keyframe_sequence_set_valid_range_ex(k, first, last, &why);
        m3gjni_check_why(env, s, why, where);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(keyframeSequenceGetValidRangeFirst)(JNIEnv *env, jclass cls,
                                                                     jobject jk)
{
    (void)cls;
    m3g_keyframe_sequence *k =
        m3gjni_keyframe_sequence(env, jk, "KeyframeSequence.getValidRangeFirst");
    return k == NULL ? 0 : m3g_keyframe_sequence_get_valid_range_first(k);
}

JNIEXPORT jint JNICALL M3GJNI_FN(keyframeSequenceGetValidRangeLast)(JNIEnv *env, jclass cls,
                                                                    jobject jk)
{
    (void)cls;
    m3g_keyframe_sequence *k =
        m3gjni_keyframe_sequence(env, jk, "KeyframeSequence.getValidRangeLast");
    return k == NULL ? 0 : m3g_keyframe_sequence_get_valid_range_last(k);
}

JNIEXPORT void JNICALL M3GJNI_FN(keyframeSequenceSetDuration)(JNIEnv *env, jclass cls,
                                                              jobject jk, jint duration)
{
    (void)cls;
    const char *where = "KeyframeSequence.setDuration";
    m3g_keyframe_sequence *k = m3gjni_keyframe_sequence(env, jk, where);
    if (k != NULL) {
        m3g_reason why;
        m3g_status s = m3g_keyframe_sequence_set_duration_ex(k, duration, &why);
        m3gjni_check_why(env, s, why, where);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(keyframeSequenceGetDuration)(JNIEnv *env, jclass cls,
                                                              jobject jk)
{
    (void)cls;
    m3g_keyframe_sequence *k = m3gjni_keyframe_sequence(env, jk, "KeyframeSequence.getDuration");
    return k == NULL ? 0 : m3g_keyframe_sequence_get_duration(k);
}

JNIEXPORT void JNICALL M3GJNI_FN(keyframeSequenceSetRepeatMode)(JNIEnv *env, jclass cls,
                                                                jobject jk, jint mode)
{
    (void)cls;
    const char *where = "KeyframeSequence.setRepeatMode";
    m3g_keyframe_sequence *k = m3gjni_keyframe_sequence(env, jk, where);
    if (k != NULL) {
        m3g_reason why;
        m3g_status s = m3g_keyframe_sequence_set_repeat_mode_ex(k, mode, &why);
        m3gjni_check_why(env, s, why, where);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(keyframeSequenceGetRepeatMode)(JNIEnv *env, jclass cls,
                                                                jobject jk)
{
    (void)cls;
    m3g_keyframe_sequence *k =
        m3gjni_keyframe_sequence(env, jk, "KeyframeSequence.getRepeatMode");
    return k == NULL ? 0 : m3g_keyframe_sequence_get_repeat_mode(k);
}
