/* animation_controller_jni.c - natives of AnimationController. */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(animationControllerCreate)(JNIEnv *env, jclass cls)
{
    (void)cls;
    m3g_animation_controller *c = NULL;
    if (!m3gjni_check(env, m3g_animation_controller_create(&c), "AnimationController.<init>",
                      NULL)) {
        return 0;
    }
    return m3gjni_to_handle(c);
}

JNIEXPORT void JNICALL M3GJNI_FN(animationControllerSetActiveInterval)(JNIEnv *env, jclass cls,
                                                                       jobject jc, jint start,
                                                                       jint end)
{
    (void)cls;
    const char *where = "AnimationController.setActiveInterval";
    m3g_animation_controller *c = m3gjni_animation_controller(env, jc, where);
    if (c != NULL) {
        m3gjni_check(env, m3g_animation_controller_set_active_interval(c, start, end), where,
                     "start %d > end %d", (int)start, (int)end);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(animationControllerGetActiveIntervalStart)(JNIEnv *env,
                                                                            jclass cls,
                                                                            jobject jc)
{
    (void)cls;
    m3g_animation_controller *c =
        m3gjni_animation_controller(env, jc, "AnimationController.getActiveIntervalStart");
    return c == NULL ? 0 : m3g_animation_controller_get_active_interval_start(c);
}

JNIEXPORT jint JNICALL M3GJNI_FN(animationControllerGetActiveIntervalEnd)(JNIEnv *env,
                                                                          jclass cls,
                                                                          jobject jc)
{
    (void)cls;
    m3g_animation_controller *c =
        m3gjni_animation_controller(env, jc, "AnimationController.getActiveIntervalEnd");
    return c == NULL ? 0 : m3g_animation_controller_get_active_interval_end(c);
}

JNIEXPORT void JNICALL M3GJNI_FN(animationControllerSetWeight)(JNIEnv *env, jclass cls,
                                                               jobject jc, jfloat weight)
{
    (void)cls;
    const char *where = "AnimationController.setWeight";
    m3g_animation_controller *c = m3gjni_animation_controller(env, jc, where);
    if (c != NULL) {
        m3gjni_check(env, m3g_animation_controller_set_weight(c, weight), where,
                     "weight %g < 0", (double)weight);
    }
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(animationControllerGetWeight)(JNIEnv *env, jclass cls,
                                                                 jobject jc)
{
    (void)cls;
    m3g_animation_controller *c =
        m3gjni_animation_controller(env, jc, "AnimationController.getWeight");
    return c == NULL ? 0.0f : m3g_animation_controller_get_weight(c);
}

JNIEXPORT void JNICALL M3GJNI_FN(animationControllerSetSpeed)(JNIEnv *env, jclass cls,
                                                              jobject jc, jfloat speed,
                                                              jint world_time)
{
    (void)cls;
    m3g_animation_controller *c =
        m3gjni_animation_controller(env, jc, "AnimationController.setSpeed");
    if (c != NULL) {
        m3g_animation_controller_set_speed(c, speed, world_time);
    }
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(animationControllerGetSpeed)(JNIEnv *env, jclass cls,
                                                                jobject jc)
{
    (void)cls;
    m3g_animation_controller *c =
        m3gjni_animation_controller(env, jc, "AnimationController.getSpeed");
    return c == NULL ? 0.0f : m3g_animation_controller_get_speed(c);
}

JNIEXPORT void JNICALL M3GJNI_FN(animationControllerSetPosition)(JNIEnv *env, jclass cls,
                                                                 jobject jc,
                                                                 jfloat sequence_time,
                                                                 jint world_time)
{
    (void)cls;
    m3g_animation_controller *c =
        m3gjni_animation_controller(env, jc, "AnimationController.setPosition");
    if (c != NULL) {
        m3g_animation_controller_set_position(c, sequence_time, world_time);
    }
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(animationControllerGetPosition)(JNIEnv *env, jclass cls,
                                                                   jobject jc, jint world_time)
{
    (void)cls;
    m3g_animation_controller *c =
        m3gjni_animation_controller(env, jc, "AnimationController.getPosition");
    return c == NULL ? 0.0f : m3g_animation_controller_get_position(c, world_time);
}

JNIEXPORT jint JNICALL M3GJNI_FN(animationControllerGetRefWorldTime)(JNIEnv *env, jclass cls,
                                                                     jobject jc)
{
    (void)cls;
    m3g_animation_controller *c =
        m3gjni_animation_controller(env, jc, "AnimationController.getRefWorldTime");
    return c == NULL ? 0 : m3g_animation_controller_get_ref_world_time(c);
}
