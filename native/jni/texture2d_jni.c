/* texture2d_jni.c - natives of Texture2D. */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

/* Why the core refused an image (only called after it did). */
static void image_refused(JNIEnv *env, m3g_status s, const char *where, m3g_image2d *img)
{
    if (img == NULL) {
        m3gjni_check(env, s, where, "image is null");
    } else {
        m3gjni_check(env, s, where,
                     "image is %dx%d: width and height must be powers of two up to %d",
                     m3g_image2d_get_width(img), m3g_image2d_get_height(img),
                     M3G_MAX_TEXTURE_DIMENSION);
    }
}

JNIEXPORT jlong JNICALL M3GJNI_FN(texture2dCreate)(JNIEnv *env, jclass cls, jobject jimage)
{
    (void)cls;
    const char *where = "Texture2D.<init>";
    m3g_image2d *img = m3gjni_image2d(env, jimage, where);
    if ((*env)->ExceptionCheck(env)) {
        return 0;
    }
    m3g_texture2d *t = NULL;
    m3g_status s = m3g_texture2d_create(img, &t);
    if (s != M3G_OK) {
        image_refused(env, s, where, img);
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
    m3g_status s = m3g_texture2d_set_image(t, img);
    if (s != M3G_OK) {
        image_refused(env, s, where, img);
    }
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
        m3gjni_check(env, m3g_texture2d_set_blending(o, func), where,
                     "func %d is not one of FUNC_ADD (224) .. FUNC_REPLACE (228)", (int)func);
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
        m3gjni_check(env, m3g_texture2d_set_wrapping(o, wrapS, wrapT), where,
                     "wrapping (%d, %d): each must be WRAP_CLAMP (240) or WRAP_REPEAT (241)",
                     (int)wrapS, (int)wrapT);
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
        m3gjni_check(env, m3g_texture2d_set_filtering(o, levelFilter, imageFilter), where,
                     "filtering (%d, %d): level must be FILTER_BASE_LEVEL (208), FILTER_LINEAR "
                     "(209) or FILTER_NEAREST (210), image FILTER_LINEAR or FILTER_NEAREST",
                     (int)levelFilter, (int)imageFilter);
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
