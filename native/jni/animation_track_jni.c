/* animation_track_jni.c - natives of AnimationTrack. */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(animationTrackCreate)(JNIEnv *env, jclass cls, jobject jks,
                                                        jint property)
{
    (void)cls;
    const char *where = "AnimationTrack.<init>";
    m3g_keyframe_sequence *ks = m3gjni_keyframe_sequence(env, jks, where);
    if ((*env)->ExceptionCheck(env)) {
        return 0;
    }
    m3g_animation_track *t = NULL;
    m3g_status s = m3g_animation_track_create(ks, property, &t);
    if (s == M3G_NULL_POINTER) {
        m3gjni_check(env, s, where, "sequence is null");
        return 0;
    }
    if (s == M3G_INVALID_VALUE) {
        if (property < M3G_ALPHA || property > M3G_VISIBILITY) {
            m3gjni_check(env, s, where, "property %d is not in %d..%d", (int)property, M3G_ALPHA,
                         M3G_VISIBILITY);
        } else {
            m3gjni_check(env, s, where, "a %d-component sequence does not fit property %d",
                         m3g_keyframe_sequence_get_component_count(ks), (int)property);
        }
        return 0;
    }
    if (!m3gjni_check(env, s, where, NULL)) {
        return 0;
    }
    return m3gjni_to_handle(t);
}

JNIEXPORT void JNICALL M3GJNI_FN(animationTrackSetController)(JNIEnv *env, jclass cls,
                                                              jobject jt, jobject jc)
{
    (void)cls;
    const char *where = "AnimationTrack.setController";
    m3g_animation_track *t = m3gjni_animation_track(env, jt, where);
    m3g_animation_controller *c = m3gjni_animation_controller(env, jc, where);
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    m3g_animation_track_set_controller(t, c); /* NULL detaches */
}

JNIEXPORT jobject JNICALL M3GJNI_FN(animationTrackGetController)(JNIEnv *env, jclass cls,
                                                                 jobject jt)
{
    (void)cls;
    m3g_animation_track *t = m3gjni_animation_track(env, jt, "AnimationTrack.getController");
    return t == NULL ? NULL : m3gjni_peer(env, M3G_OBJECT(m3g_animation_track_get_controller(t)));
}

JNIEXPORT jobject JNICALL M3GJNI_FN(animationTrackGetKeyframeSequence)(JNIEnv *env, jclass cls,
                                                                       jobject jt)
{
    (void)cls;
    m3g_animation_track *t =
        m3gjni_animation_track(env, jt, "AnimationTrack.getKeyframeSequence");
    return t == NULL ? NULL
                     : m3gjni_peer(env, M3G_OBJECT(m3g_animation_track_get_keyframe_sequence(t)));
}

JNIEXPORT jint JNICALL M3GJNI_FN(animationTrackGetTargetProperty)(JNIEnv *env, jclass cls,
                                                                  jobject jt)
{
    (void)cls;
    m3g_animation_track *t = m3gjni_animation_track(env, jt, "AnimationTrack.getTargetProperty");
    return t == NULL ? 0 : m3g_animation_track_get_target_property(t);
}
