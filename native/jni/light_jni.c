/* light_jni.c - natives of Light. */
#include "nodes_jni.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(lightCreate)(JNIEnv *env, jclass cls)
{
    (void)cls;
    m3g_light *l = NULL;
    if (!m3gjni_check(env, m3g_light_create(&l), "Light.<init>", NULL)) {
        return 0;
    }
    return m3gjni_to_handle(l);
}

JNIEXPORT void JNICALL M3GJNI_FN(lightSetMode)(JNIEnv *env, jclass cls, jobject jl, jint mode)
{
    (void)cls;
    const char *where = "Light.setMode";
    m3g_light *l = m3gjni_light(env, jl, where);
    if (l != NULL) {
        m3gjni_check(env, m3g_light_set_mode(l, mode), where,
                     "mode %d is not AMBIENT, DIRECTIONAL, OMNI or SPOT", (int)mode);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(lightGetMode)(JNIEnv *env, jclass cls, jobject jl)
{
    (void)cls;
    m3g_light *l = m3gjni_light(env, jl, "Light.getMode");
    return l == NULL ? 0 : m3g_light_get_mode(l);
}

JNIEXPORT void JNICALL M3GJNI_FN(lightSetColor)(JNIEnv *env, jclass cls, jobject jl, jint rgb)
{
    (void)cls;
    m3g_light *l = m3gjni_light(env, jl, "Light.setColor");
    if (l != NULL) {
        m3g_light_set_color(l, (uint32_t)rgb);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(lightGetColor)(JNIEnv *env, jclass cls, jobject jl)
{
    (void)cls;
    m3g_light *l = m3gjni_light(env, jl, "Light.getColor");
    return l == NULL ? 0 : (jint)m3g_light_get_color(l);
}

JNIEXPORT void JNICALL M3GJNI_FN(lightSetIntensity)(JNIEnv *env, jclass cls, jobject jl,
                                                    jfloat intensity)
{
    (void)cls;
    m3g_light *l = m3gjni_light(env, jl, "Light.setIntensity");
    if (l != NULL) {
        m3g_light_set_intensity(l, intensity);
    }
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(lightGetIntensity)(JNIEnv *env, jclass cls, jobject jl)
{
    (void)cls;
    m3g_light *l = m3gjni_light(env, jl, "Light.getIntensity");
    return l == NULL ? 0.0f : m3g_light_get_intensity(l);
}

JNIEXPORT void JNICALL M3GJNI_FN(lightSetAttenuation)(JNIEnv *env, jclass cls, jobject jl,
                                                      jfloat c, jfloat lin, jfloat q)
{
    (void)cls;
    const char *where = "Light.setAttenuation";
    m3g_light *l = m3gjni_light(env, jl, where);
    if (l != NULL) {
        m3gjni_check(env, m3g_light_set_attenuation(l, c, lin, q), where,
                     "constant %g, linear %g, quadratic %g: none may be negative, not all zero",
                     (double)c, (double)lin, (double)q);
    }
}

/* 0 constant, 1 linear, 2 quadratic */
JNIEXPORT jfloat JNICALL M3GJNI_FN(lightGetAttenuation)(JNIEnv *env, jclass cls, jobject jl,
                                                        jint which)
{
    (void)cls;
    m3g_light *l = m3gjni_light(env, jl, "Light.getAttenuation");
    if (l == NULL) {
        return 0.0f;
    }
    return which == 0   ? m3g_light_get_constant_attenuation(l)
           : which == 1 ? m3g_light_get_linear_attenuation(l)
                        : m3g_light_get_quadratic_attenuation(l);
}

JNIEXPORT void JNICALL M3GJNI_FN(lightSetSpotAngle)(JNIEnv *env, jclass cls, jobject jl,
                                                    jfloat angle)
{
    (void)cls;
    const char *where = "Light.setSpotAngle";
    m3g_light *l = m3gjni_light(env, jl, where);
    if (l != NULL) {
        m3gjni_check(env, m3g_light_set_spot_angle(l, angle), where,
                     "angle %g is not in [0, 90]", (double)angle);
    }
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(lightGetSpotAngle)(JNIEnv *env, jclass cls, jobject jl)
{
    (void)cls;
    m3g_light *l = m3gjni_light(env, jl, "Light.getSpotAngle");
    return l == NULL ? 0.0f : m3g_light_get_spot_angle(l);
}

JNIEXPORT void JNICALL M3GJNI_FN(lightSetSpotExponent)(JNIEnv *env, jclass cls, jobject jl,
                                                       jfloat exponent)
{
    (void)cls;
    const char *where = "Light.setSpotExponent";
    m3g_light *l = m3gjni_light(env, jl, where);
    if (l != NULL) {
        m3gjni_check(env, m3g_light_set_spot_exponent(l, exponent), where,
                     "exponent %g is not in [0, 128]", (double)exponent);
    }
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(lightGetSpotExponent)(JNIEnv *env, jclass cls, jobject jl)
{
    (void)cls;
    m3g_light *l = m3gjni_light(env, jl, "Light.getSpotExponent");
    return l == NULL ? 0.0f : m3g_light_get_spot_exponent(l);
}
