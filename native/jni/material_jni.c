/* material_jni.c - natives of Material. */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(materialCreate)(JNIEnv *env, jclass cls)
{
    (void)cls;
    m3g_material *o = NULL;
    if (!m3gjni_check(env, m3g_material_create(&o), "Material.<init>", NULL)) {
        return 0;
    }
    return m3gjni_to_handle(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(materialSetColor)(JNIEnv *env, jclass cls, jobject jo, jint target,
                                                   jint argb)
{
    (void)cls;
    const char *where = "Material.setColor";
    m3g_material *o = m3gjni_material(env, jo, where);
    if (o != NULL) {
        m3gjni_check(env, m3g_material_set_color(o, target, (uint32_t)argb), where,
                     "target %d is not a non-empty OR of AMBIENT, DIFFUSE, EMISSIVE, SPECULAR",
                     (int)target);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(materialGetColor)(JNIEnv *env, jclass cls, jobject jo, jint target)
{
    (void)cls;
    const char *where = "Material.getColor";
    m3g_material *o = m3gjni_material(env, jo, where);
    uint32_t argb = 0;
    if (o == NULL ||
        !m3gjni_check(env, m3g_material_get_color(o, target, &argb), where,
                      "target %d is not one of AMBIENT, DIFFUSE, EMISSIVE, SPECULAR",
                      (int)target)) {
        return 0;
    }
    return (jint)argb;
}

JNIEXPORT void JNICALL M3GJNI_FN(materialSetShininess)(JNIEnv *env, jclass cls, jobject jo,
                                                       jfloat shininess)
{
    (void)cls;
    const char *where = "Material.setShininess";
    m3g_material *o = m3gjni_material(env, jo, where);
    if (o != NULL) {
        m3gjni_check(env, m3g_material_set_shininess(o, shininess), where,
                     "shininess %g outside [0, 128]", (double)shininess);
    }
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(materialGetShininess)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_material *o = m3gjni_material(env, jo, "Material.getShininess");
    return o == NULL ? 0.0f : m3g_material_get_shininess(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(materialSetVertexColorTrackingEnable)(JNIEnv *env, jclass cls,
                                                                       jobject jo, jboolean enable)
{
    (void)cls;
    m3g_material *o = m3gjni_material(env, jo, "Material.setVertexColorTrackingEnable");
    if (o != NULL) {
        m3g_material_set_vertex_color_tracking_enable(o, enable != JNI_FALSE);
    }
}

JNIEXPORT jboolean JNICALL M3GJNI_FN(materialIsVertexColorTrackingEnabled)(JNIEnv *env, jclass cls,
                                                                           jobject jo)
{
    (void)cls;
    m3g_material *o = m3gjni_material(env, jo, "Material.isVertexColorTrackingEnabled");
    if (o == NULL) {
        return JNI_FALSE;
    }
    return m3g_material_is_vertex_color_tracking_enabled(o) ? JNI_TRUE : JNI_FALSE;
}
