/* texture2d_jni.c - natives of Texture2D. */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(texture2dCreate)(JNIEnv *env, jclass cls, jobject jimage)
{
    (void)cls;
    const char *where = "Texture2D.<init>";
    m3g_image2d *img = m3gjni_image2d(env, jimage, where);
    if ((*env)->ExceptionCheck(env)) {
        return 0;
    }
    m3g_texture2d *t = NULL;
    m3g_reason why;
    m3g_status s = m3g_texture2d_create_ex(img, &t, &why);
    if (!m3gjni_check_why(env, s, why, where)) {
        return 0;
    }
    return m3gjni_to_handle(t);
}

JNIEXPORT void JNICALL M3GJNI_FN(texture2dSetImage)(JNIEnv *env, jclass cls, jobject jt,
                                                    jobject jimage)
{
    (void)cls;
    const char *where = "Texture2D.setImage";
    m3g_texture2d *t = m3gjni_texture2d(env, jt, where);
    m3g_image2d *img = m3gjni_image2d(env, jimage, where);
    if (t == NULL || (*env)->ExceptionCheck(env)) {
        return;
    }
    m3g_reason why;
    m3g_status s = m3g_texture2d_set_image_ex(t, img, &why);
    m3gjni_check_why(env, s, why, where);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(texture2dGetImage)(JNIEnv *env, jclass cls, jobject jt)
{
    (void)cls;
    m3g_texture2d *t = m3gjni_texture2d(env, jt, "Texture2D.getImage");
    return t == NULL ? NULL : m3gjni_peer(env, M3G_OBJECT(m3g_texture2d_get_image(t)));
}

JNIEXPORT void JNICALL M3GJNI_FN(texture2dSetBlending)(JNIEnv *env, jclass cls, jobject jo,
                                                       jint func)
{
    (void)cls;
    const char *where = "Texture2D.setBlending";
    m3g_texture2d *o = m3gjni_texture2d(env, jo, where);
    if (o != NULL) {
        m3g_reason why;
        m3g_status s = m3g_texture2d_set_blending_ex(o, func, &why);
        m3gjni_check_why(env, s, why, where);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(texture2dGetBlending)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_texture2d *o = m3gjni_texture2d(env, jo, "Texture2D.getBlending");
    return o == NULL ? 0 : m3g_texture2d_get_blending(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(texture2dSetWrapping)(JNIEnv *env, jclass cls, jobject jo,
                                                       jint wrapS, jint wrapT)
{
    (void)cls;
    const char *where = "Texture2D.setWrapping";
    m3g_texture2d *o = m3gjni_texture2d(env, jo, where);
    if (o != NULL) {
        m3g_reason why;
        m3g_status s = m3g_texture2d_set_wrapping_ex(o, wrapS, wrapT, &why);
        m3gjni_check_why(env, s, why, where);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(texture2dGetWrappingS)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_texture2d *o = m3gjni_texture2d(env, jo, "Texture2D.getWrappingS");
    return o == NULL ? 0 : m3g_texture2d_get_wrapping_s(o);
}

JNIEXPORT jint JNICALL M3GJNI_FN(texture2dGetWrappingT)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_texture2d *o = m3gjni_texture2d(env, jo, "Texture2D.getWrappingT");
    return o == NULL ? 0 : m3g_texture2d_get_wrapping_t(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(texture2dSetFiltering)(JNIEnv *env, jclass cls, jobject jo,
                                                        jint levelFilter, jint imageFilter)
{
    (void)cls;
    const char *where = "Texture2D.setFiltering";
    m3g_texture2d *o = m3gjni_texture2d(env, jo, where);
    if (o != NULL) {
        m3g_reason why;
        m3g_status s = m3g_texture2d_set_filtering_ex(o, levelFilter, imageFilter, &why);
        m3gjni_check_why(env, s, why, where);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(texture2dGetLevelFilter)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_texture2d *o = m3gjni_texture2d(env, jo, "Texture2D.getLevelFilter");
    return o == NULL ? 0 : m3g_texture2d_get_level_filter(o);
}

JNIEXPORT jint JNICALL M3GJNI_FN(texture2dGetImageFilter)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_texture2d *o = m3gjni_texture2d(env, jo, "Texture2D.getImageFilter");
    return o == NULL ? 0 : m3g_texture2d_get_image_filter(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(texture2dSetBlendColor)(JNIEnv *env, jclass cls, jobject jo,
                                                         jint rgb)
{
    (void)cls;
    m3g_texture2d *o = m3gjni_texture2d(env, jo, "Texture2D.setBlendColor");
    if (o != NULL) {
        m3g_texture2d_set_blend_color(o, (uint32_t)rgb);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(texture2dGetBlendColor)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_texture2d *o = m3gjni_texture2d(env, jo, "Texture2D.getBlendColor");
    return o == NULL ? 0 : (jint)m3g_texture2d_get_blend_color(o);
}
