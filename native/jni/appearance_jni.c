/* appearance_jni.c - natives of Appearance. */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(appearanceCreate)(JNIEnv *env, jclass cls)
{
    (void)cls;
    m3g_appearance *o = NULL;
    if (!m3gjni_check(env, m3g_appearance_create(&o), "Appearance.<init>", NULL)) {
        return 0;
    }
    return m3gjni_to_handle(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(appearanceSetLayer)(JNIEnv *env, jclass cls, jobject jo,
                                                     jint layer)
{
    (void)cls;
    const char *where = "Appearance.setLayer";
    m3g_appearance *o = m3gjni_appearance(env, jo, where);
    if (o != NULL) {
        m3gjni_check(env, m3g_appearance_set_layer(o, layer), where, "layer %d outside [-63, 63]",
                     (int)layer);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(appearanceGetLayer)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_appearance *o = m3gjni_appearance(env, jo, "Appearance.getLayer");
    return o == NULL ? 0 : m3g_appearance_get_layer(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(appearanceSetCompositingMode)(JNIEnv *env, jclass cls, jobject ja,
                                                               jobject jc)
{
    (void)cls;
    const char *where = "Appearance.setCompositingMode";
    m3g_appearance *a = m3gjni_appearance(env, ja, where);
    m3g_compositing_mode *c = m3gjni_compositing_mode(env, jc, where);
    if (a == NULL || (*env)->ExceptionCheck(env)) {
        return;
    }
    m3gjni_check(env, m3g_appearance_set_compositing_mode(a, c), where, NULL);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(appearanceGetCompositingMode)(JNIEnv *env, jclass cls,
                                                                  jobject ja)
{
    (void)cls;
    m3g_appearance *a = m3gjni_appearance(env, ja, "Appearance.getCompositingMode");
    return a == NULL ? NULL : m3gjni_peer(env, M3G_OBJECT(m3g_appearance_get_compositing_mode(a)));
}

JNIEXPORT void JNICALL M3GJNI_FN(appearanceSetFog)(JNIEnv *env, jclass cls, jobject ja, jobject jc)
{
    (void)cls;
    const char *where = "Appearance.setFog";
    m3g_appearance *a = m3gjni_appearance(env, ja, where);
    m3g_fog *c = m3gjni_fog(env, jc, where);
    if (a == NULL || (*env)->ExceptionCheck(env)) {
        return;
    }
    m3gjni_check(env, m3g_appearance_set_fog(a, c), where, NULL);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(appearanceGetFog)(JNIEnv *env, jclass cls, jobject ja)
{
    (void)cls;
    m3g_appearance *a = m3gjni_appearance(env, ja, "Appearance.getFog");
    return a == NULL ? NULL : m3gjni_peer(env, M3G_OBJECT(m3g_appearance_get_fog(a)));
}

JNIEXPORT void JNICALL M3GJNI_FN(appearanceSetPolygonMode)(JNIEnv *env, jclass cls, jobject ja,
                                                           jobject jc)
{
    (void)cls;
    const char *where = "Appearance.setPolygonMode";
    m3g_appearance *a = m3gjni_appearance(env, ja, where);
    m3g_polygon_mode *c = m3gjni_polygon_mode(env, jc, where);
    if (a == NULL || (*env)->ExceptionCheck(env)) {
        return;
    }
    m3gjni_check(env, m3g_appearance_set_polygon_mode(a, c), where, NULL);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(appearanceGetPolygonMode)(JNIEnv *env, jclass cls, jobject ja)
{
    (void)cls;
    m3g_appearance *a = m3gjni_appearance(env, ja, "Appearance.getPolygonMode");
    return a == NULL ? NULL : m3gjni_peer(env, M3G_OBJECT(m3g_appearance_get_polygon_mode(a)));
}

JNIEXPORT void JNICALL M3GJNI_FN(appearanceSetMaterial)(JNIEnv *env, jclass cls, jobject ja,
                                                        jobject jc)
{
    (void)cls;
    const char *where = "Appearance.setMaterial";
    m3g_appearance *a = m3gjni_appearance(env, ja, where);
    m3g_material *c = m3gjni_material(env, jc, where);
    if (a == NULL || (*env)->ExceptionCheck(env)) {
        return;
    }
    m3gjni_check(env, m3g_appearance_set_material(a, c), where, NULL);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(appearanceGetMaterial)(JNIEnv *env, jclass cls, jobject ja)
{
    (void)cls;
    m3g_appearance *a = m3gjni_appearance(env, ja, "Appearance.getMaterial");
    return a == NULL ? NULL : m3gjni_peer(env, M3G_OBJECT(m3g_appearance_get_material(a)));
}

JNIEXPORT void JNICALL M3GJNI_FN(appearanceSetTexture)(JNIEnv *env, jclass cls, jobject ja,
                                                       jint unit, jobject jt)
{
    (void)cls;
    const char *where = "Appearance.setTexture";
    m3g_appearance *a = m3gjni_appearance(env, ja, where);
    m3g_texture2d *t = m3gjni_texture2d(env, jt, where);
    if (a == NULL || (*env)->ExceptionCheck(env)) {
        return;
    }
    m3gjni_check(env, m3g_appearance_set_texture(a, unit, t), where,
                 "unit %d outside [0, %d]", (int)unit, M3G_NUM_TEXTURE_UNITS - 1);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(appearanceGetTexture)(JNIEnv *env, jclass cls, jobject ja,
                                                          jint unit)
{
    (void)cls;
    const char *where = "Appearance.getTexture";
    m3g_appearance *a = m3gjni_appearance(env, ja, where);
    m3g_texture2d *t = NULL;
    if (a == NULL || !m3gjni_check(env, m3g_appearance_get_texture(a, unit, &t), where,
                                   "unit %d outside [0, %d]", (int)unit,
                                   M3G_NUM_TEXTURE_UNITS - 1)) {
        return NULL;
    }
    return m3gjni_peer(env, M3G_OBJECT(t));
}
