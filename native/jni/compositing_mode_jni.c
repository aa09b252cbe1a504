/* compositing_mode_jni.c - natives of CompositingMode. */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(compositingModeCreate)(JNIEnv *env, jclass cls)
{
    (void)cls;
    m3g_compositing_mode *o = NULL;
    if (!m3gjni_check(env, m3g_compositing_mode_create(&o), "CompositingMode.<init>", NULL)) {
        return 0;
    }
    return m3gjni_to_handle(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(compositingModeSetBlending)(JNIEnv *env, jclass cls, jobject jo,
                                                             jint mode)
{
    (void)cls;
    const char *where = "CompositingMode.setBlending";
    m3g_compositing_mode *o = m3gjni_compositing_mode(env, jo, where);
    if (o != NULL) {
        m3gjni_check(env, m3g_compositing_mode_set_blending(o, mode), where,
                     "mode %d is not one of ALPHA (64) .. REPLACE (68)", (int)mode);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(compositingModeGetBlending)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_compositing_mode *o = m3gjni_compositing_mode(env, jo, "CompositingMode.getBlending");
    return o == NULL ? 0 : m3g_compositing_mode_get_blending(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(compositingModeSetAlphaThreshold)(JNIEnv *env, jclass cls,
                                                                   jobject jo, jfloat threshold)
{
    (void)cls;
    const char *where = "CompositingMode.setAlphaThreshold";
    m3g_compositing_mode *o = m3gjni_compositing_mode(env, jo, where);
    if (o != NULL) {
        m3gjni_check(env, m3g_compositing_mode_set_alpha_threshold(o, threshold), where,
                     "threshold %g outside [0, 1]", (double)threshold);
    }
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(compositingModeGetAlphaThreshold)(JNIEnv *env, jclass cls,
                                                                     jobject jo)
{
    (void)cls;
    m3g_compositing_mode *o = m3gjni_compositing_mode(env, jo, "CompositingMode.getAlphaThreshold");
    return o == NULL ? 0.0f : m3g_compositing_mode_get_alpha_threshold(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(compositingModeSetDepthOffset)(JNIEnv *env, jclass cls, jobject jo,
                                                                jfloat factor, jfloat units)
{
    (void)cls;
    m3g_compositing_mode *o = m3gjni_compositing_mode(env, jo, "CompositingMode.setDepthOffset");
    if (o != NULL) {
        m3g_compositing_mode_set_depth_offset(o, factor, units);
    }
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(compositingModeGetDepthOffsetFactor)(JNIEnv *env, jclass cls,
                                                                        jobject jo)
{
    (void)cls;
    m3g_compositing_mode *o = m3gjni_compositing_mode(env, jo, "CompositingMode.getDepthOffsetFactor");
    return o == NULL ? 0.0f : m3g_compositing_mode_get_depth_offset_factor(o);
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(compositingModeGetDepthOffsetUnits)(JNIEnv *env, jclass cls,
                                                                       jobject jo)
{
    (void)cls;
    m3g_compositing_mode *o = m3gjni_compositing_mode(env, jo, "CompositingMode.getDepthOffsetUnits");
    return o == NULL ? 0.0f : m3g_compositing_mode_get_depth_offset_units(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(compositingModeSetDepthTestEnable)(JNIEnv *env, jclass cls,
                                                                    jobject jo, jboolean enable)
{
    (void)cls;
    m3g_compositing_mode *o = m3gjni_compositing_mode(env, jo, "CompositingMode.setDepthTestEnable");
    if (o != NULL) {
        m3g_compositing_mode_set_depth_test_enable(o, enable != JNI_FALSE);
    }
}

JNIEXPORT jboolean JNICALL M3GJNI_FN(compositingModeIsDepthTestEnabled)(JNIEnv *env, jclass cls,
                                                                        jobject jo)
{
    (void)cls;
    m3g_compositing_mode *o = m3gjni_compositing_mode(env, jo, "CompositingMode.isDepthTestEnabled");
    if (o == NULL) {
        return JNI_FALSE;
    }
    return m3g_compositing_mode_is_depth_test_enabled(o) ? JNI_TRUE : JNI_FALSE;
}

JNIEXPORT void JNICALL M3GJNI_FN(compositingModeSetDepthWriteEnable)(JNIEnv *env, jclass cls,
                                                                     jobject jo, jboolean enable)
{
    (void)cls;
    m3g_compositing_mode *o = m3gjni_compositing_mode(env, jo, "CompositingMode.setDepthWriteEnable");
    if (o != NULL) {
        m3g_compositing_mode_set_depth_write_enable(o, enable != JNI_FALSE);
    }
}

JNIEXPORT jboolean JNICALL M3GJNI_FN(compositingModeIsDepthWriteEnabled)(JNIEnv *env, jclass cls,
                                                                         jobject jo)
{
    (void)cls;
    m3g_compositing_mode *o = m3gjni_compositing_mode(env, jo, "CompositingMode.isDepthWriteEnabled");
    if (o == NULL) {
        return JNI_FALSE;
    }
    return m3g_compositing_mode_is_depth_write_enabled(o) ? JNI_TRUE : JNI_FALSE;
}

JNIEXPORT void JNICALL M3GJNI_FN(compositingModeSetColorWriteEnable)(JNIEnv *env, jclass cls,
                                                                     jobject jo, jboolean enable)
{
    (void)cls;
    m3g_compositing_mode *o = m3gjni_compositing_mode(env, jo, "CompositingMode.setColorWriteEnable");
    if (o != NULL) {
        m3g_compositing_mode_set_color_write_enable(o, enable != JNI_FALSE);
    }
}

JNIEXPORT jboolean JNICALL M3GJNI_FN(compositingModeIsColorWriteEnabled)(JNIEnv *env, jclass cls,
                                                                         jobject jo)
{
    (void)cls;
    m3g_compositing_mode *o = m3gjni_compositing_mode(env, jo, "CompositingMode.isColorWriteEnabled");
    if (o == NULL) {
        return JNI_FALSE;
    }
    return m3g_compositing_mode_is_color_write_enabled(o) ? JNI_TRUE : JNI_FALSE;
}

JNIEXPORT void JNICALL M3GJNI_FN(compositingModeSetAlphaWriteEnable)(JNIEnv *env, jclass cls,
                                                                     jobject jo, jboolean enable)
{
    (void)cls;
    m3g_compositing_mode *o = m3gjni_compositing_mode(env, jo, "CompositingMode.setAlphaWriteEnable");
    if (o != NULL) {
        m3g_compositing_mode_set_alpha_write_enable(o, enable != JNI_FALSE);
    }
}

JNIEXPORT jboolean JNICALL M3GJNI_FN(compositingModeIsAlphaWriteEnabled)(JNIEnv *env, jclass cls,
                                                                         jobject jo)
{
    (void)cls;
    m3g_compositing_mode *o = m3gjni_compositing_mode(env, jo, "CompositingMode.isAlphaWriteEnabled");
    if (o == NULL) {
        return JNI_FALSE;
    }
    return m3g_compositing_mode_is_alpha_write_enabled(o) ? JNI_TRUE : JNI_FALSE;
}
