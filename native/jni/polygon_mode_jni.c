/* polygon_mode_jni.c - natives of PolygonMode. */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(polygonModeCreate)(JNIEnv *env, jclass cls)
{
    (void)cls;
    m3g_polygon_mode *o = NULL;
    if (!m3gjni_check(env, m3g_polygon_mode_create(&o), "PolygonMode.<init>", NULL)) {
        return 0;
    }
    return m3gjni_to_handle(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(polygonModeSetCulling)(JNIEnv *env, jclass cls, jobject jo,
                                                        jint mode)
{
    (void)cls;
    const char *where = "PolygonMode.setCulling";
    m3g_polygon_mode *o = m3gjni_polygon_mode(env, jo, where);
    if (o != NULL) {
        m3gjni_check(env, m3g_polygon_mode_set_culling(o, mode), where,
                     "mode %d is not CULL_BACK (160), CULL_FRONT (161) or CULL_NONE (162)",
                     (int)mode);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(polygonModeGetCulling)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_polygon_mode *o = m3gjni_polygon_mode(env, jo, "PolygonMode.getCulling");
    return o == NULL ? 0 : m3g_polygon_mode_get_culling(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(polygonModeSetShading)(JNIEnv *env, jclass cls, jobject jo,
                                                        jint mode)
{
    (void)cls;
    const char *where = "PolygonMode.setShading";
    m3g_polygon_mode *o = m3gjni_polygon_mode(env, jo, where);
    if (o != NULL) {
        m3gjni_check(env, m3g_polygon_mode_set_shading(o, mode), where,
                     "mode %d is not SHADE_FLAT (164) or SHADE_SMOOTH (165)", (int)mode);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(polygonModeGetShading)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_polygon_mode *o = m3gjni_polygon_mode(env, jo, "PolygonMode.getShading");
    return o == NULL ? 0 : m3g_polygon_mode_get_shading(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(polygonModeSetWinding)(JNIEnv *env, jclass cls, jobject jo,
                                                        jint mode)
{
    (void)cls;
    const char *where = "PolygonMode.setWinding";
    m3g_polygon_mode *o = m3gjni_polygon_mode(env, jo, where);
    if (o != NULL) {
        m3gjni_check(env, m3g_polygon_mode_set_winding(o, mode), where,
                     "mode %d is not WINDING_CCW (168) or WINDING_CW (169)", (int)mode);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(polygonModeGetWinding)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_polygon_mode *o = m3gjni_polygon_mode(env, jo, "PolygonMode.getWinding");
    return o == NULL ? 0 : m3g_polygon_mode_get_winding(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(polygonModeSetTwoSidedLightingEnable)(JNIEnv *env, jclass cls,
                                                                       jobject jo, jboolean enable)
{
    (void)cls;
    m3g_polygon_mode *o = m3gjni_polygon_mode(env, jo, "PolygonMode.setTwoSidedLightingEnable");
    if (o != NULL) {
        m3g_polygon_mode_set_two_sided_lighting_enable(o, enable != JNI_FALSE);
    }
}

JNIEXPORT jboolean JNICALL M3GJNI_FN(polygonModeIsTwoSidedLightingEnabled)(JNIEnv *env, jclass cls,
                                                                           jobject jo)
{
    (void)cls;
    m3g_polygon_mode *o = m3gjni_polygon_mode(env, jo, "PolygonMode.isTwoSidedLightingEnabled");
    if (o == NULL) {
        return JNI_FALSE;
    }
    return m3g_polygon_mode_is_two_sided_lighting_enabled(o) ? JNI_TRUE : JNI_FALSE;
}

JNIEXPORT void JNICALL M3GJNI_FN(polygonModeSetLocalCameraLightingEnable)(JNIEnv *env, jclass cls,
                                                                          jobject jo,
                                                                          jboolean enable)
{
    (void)cls;
    m3g_polygon_mode *o = m3gjni_polygon_mode(env, jo, "PolygonMode.setLocalCameraLightingEnable");
    if (o != NULL) {
        m3g_polygon_mode_set_local_camera_lighting_enable(o, enable != JNI_FALSE);
    }
}

JNIEXPORT jboolean JNICALL M3GJNI_FN(polygonModeIsLocalCameraLightingEnabled)(JNIEnv *env,
                                                                              jclass cls,
                                                                              jobject jo)
{
    (void)cls;
    m3g_polygon_mode *o = m3gjni_polygon_mode(env, jo, "PolygonMode.isLocalCameraLightingEnabled");
    if (o == NULL) {
        return JNI_FALSE;
    }
    return m3g_polygon_mode_is_local_camera_lighting_enabled(o) ? JNI_TRUE : JNI_FALSE;
}

JNIEXPORT void JNICALL M3GJNI_FN(polygonModeSetPerspectiveCorrectionEnable)(JNIEnv *env, jclass cls,
                                                                            jobject jo,
                                                                            jboolean enable)
{
    (void)cls;
    m3g_polygon_mode *o = m3gjni_polygon_mode(env, jo, "PolygonMode.setPerspectiveCorrectionEnable");
    if (o != NULL) {
        m3g_polygon_mode_set_perspective_correction_enable(o, enable != JNI_FALSE);
    }
}

JNIEXPORT jboolean JNICALL M3GJNI_FN(polygonModeIsPerspectiveCorrectionEnabled)(JNIEnv *env,
                                                                                jclass cls,
                                                                                jobject jo)
{
    (void)cls;
    m3g_polygon_mode *o = m3gjni_polygon_mode(env, jo, "PolygonMode.isPerspectiveCorrectionEnabled");
    if (o == NULL) {
        return JNI_FALSE;
    }
    return m3g_polygon_mode_is_perspective_correction_enabled(o) ? JNI_TRUE : JNI_FALSE;
}
