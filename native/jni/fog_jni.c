/* fog_jni.c - natives of Fog. */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(fogCreate)(JNIEnv *env, jclass cls)
{
    (void)cls;
    m3g_fog *o = NULL;
    if (!m3gjni_check(env, m3g_fog_create(&o), "Fog.<init>", NULL)) {
        return 0;
    }
    return m3gjni_to_handle(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(fogSetMode)(JNIEnv *env, jclass cls, jobject jo, jint mode)
{
    (void)cls;
    const char *where = "Fog.setMode";
    m3g_fog *o = m3gjni_fog(env, jo, where);
    if (o != NULL) {
        m3gjni_check(env, m3g_fog_set_mode(o, mode), where,
                     "mode %d is not EXPONENTIAL (80) or LINEAR (81)", (int)mode);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(fogGetMode)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_fog *o = m3gjni_fog(env, jo, "Fog.getMode");
    return o == NULL ? 0 : m3g_fog_get_mode(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(fogSetDensity)(JNIEnv *env, jclass cls, jobject jo, jfloat density)
{
    (void)cls;
    const char *where = "Fog.setDensity";
    m3g_fog *o = m3gjni_fog(env, jo, where);
    if (o != NULL) {
        m3gjni_check(env, m3g_fog_set_density(o, density), where, "density %g < 0",
                     (double)density);
    }
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(fogGetDensity)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_fog *o = m3gjni_fog(env, jo, "Fog.getDensity");
    return o == NULL ? 0.0f : m3g_fog_get_density(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(fogSetLinear)(JNIEnv *env, jclass cls, jobject jo,
                                               jfloat nearDistance, jfloat farDistance)
{
    (void)cls;
    m3g_fog *o = m3gjni_fog(env, jo, "Fog.setLinear");
    if (o != NULL) {
        m3g_fog_set_linear(o, nearDistance, farDistance);
    }
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(fogGetNearDistance)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_fog *o = m3gjni_fog(env, jo, "Fog.getNearDistance");
    return o == NULL ? 0.0f : m3g_fog_get_near_distance(o);
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(fogGetFarDistance)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_fog *o = m3gjni_fog(env, jo, "Fog.getFarDistance");
    return o == NULL ? 0.0f : m3g_fog_get_far_distance(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(fogSetColor)(JNIEnv *env, jclass cls, jobject jo, jint rgb)
{
    (void)cls;
    m3g_fog *o = m3gjni_fog(env, jo, "Fog.setColor");
    if (o != NULL) {
        m3g_fog_set_color(o, (uint32_t)rgb);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(fogGetColor)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_fog *o = m3gjni_fog(env, jo, "Fog.getColor");
    return o == NULL ? 0 : (jint)m3g_fog_get_color(o);
}
