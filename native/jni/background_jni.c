/* background_jni.c - natives of Background. */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(backgroundCreate)(JNIEnv *env, jclass cls)
{
    (void)cls;
    m3g_background *o = NULL;
    if (!m3gjni_check(env, m3g_background_create(&o), "Background.<init>", NULL)) {
        return 0;
    }
    return m3gjni_to_handle(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(backgroundSetColor)(JNIEnv *env, jclass cls, jobject jo, jint argb)
{
    (void)cls;
    m3g_background *o = m3gjni_background(env, jo, "Background.setColor");
    if (o != NULL) {
        m3g_background_set_color(o, (uint32_t)argb);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(backgroundGetColor)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_background *o = m3gjni_background(env, jo, "Background.getColor");
    return o == NULL ? 0 : (jint)m3g_background_get_color(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(backgroundSetImage)(JNIEnv *env, jclass cls, jobject jb,
                                                     jobject jimage)
{
    (void)cls;
    const char *where = "Background.setImage";
    m3g_background *b = m3gjni_background(env, jb, where);
    m3g_image2d *img = m3gjni_image2d(env, jimage, where);
    if (b == NULL || (*env)->ExceptionCheck(env)) {
        return;
    }
    m3gjni_check(env, m3g_background_set_image(b, img), where,
                 "image format %d is neither RGB (99) nor RGBA (100)",
                 img == NULL ? 0 : m3g_image2d_get_format(img));
}

JNIEXPORT jobject JNICALL M3GJNI_FN(backgroundGetImage)(JNIEnv *env, jclass cls, jobject jb)
{
    (void)cls;
    m3g_background *b = m3gjni_background(env, jb, "Background.getImage");
    return b == NULL ? NULL : m3gjni_peer(env, M3G_OBJECT(m3g_background_get_image(b)));
}

JNIEXPORT void JNICALL M3GJNI_FN(backgroundSetImageMode)(JNIEnv *env, jclass cls, jobject jo,
                                                         jint modeX, jint modeY)
{
    (void)cls;
    const char *where = "Background.setImageMode";
    m3g_background *o = m3gjni_background(env, jo, where);
    if (o != NULL) {
        m3gjni_check(env, m3g_background_set_image_mode(o, modeX, modeY), where,
                     "modes (%d, %d): each must be BORDER (32) or REPEAT (33)", (int)modeX,
                     (int)modeY);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(backgroundGetImageModeX)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_background *o = m3gjni_background(env, jo, "Background.getImageModeX");
    return o == NULL ? 0 : m3g_background_get_image_mode_x(o);
}

JNIEXPORT jint JNICALL M3GJNI_FN(backgroundGetImageModeY)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_background *o = m3gjni_background(env, jo, "Background.getImageModeY");
    return o == NULL ? 0 : m3g_background_get_image_mode_y(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(backgroundSetCrop)(JNIEnv *env, jclass cls, jobject jo, jint x,
                                                    jint y, jint width, jint height)
{
    (void)cls;
    const char *where = "Background.setCrop";
    m3g_background *o = m3gjni_background(env, jo, where);
    if (o != NULL) {
        m3gjni_check(env, m3g_background_set_crop(o, x, y, width, height), where,
                     "crop size %dx%d: width and height must be >= 0", (int)width, (int)height);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(backgroundGetCropX)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_background *o = m3gjni_background(env, jo, "Background.getCropX");
    return o == NULL ? 0 : m3g_background_get_crop_x(o);
}

JNIEXPORT jint JNICALL M3GJNI_FN(backgroundGetCropY)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_background *o = m3gjni_background(env, jo, "Background.getCropY");
    return o == NULL ? 0 : m3g_background_get_crop_y(o);
}

JNIEXPORT jint JNICALL M3GJNI_FN(backgroundGetCropWidth)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_background *o = m3gjni_background(env, jo, "Background.getCropWidth");
    return o == NULL ? 0 : m3g_background_get_crop_width(o);
}

JNIEXPORT jint JNICALL M3GJNI_FN(backgroundGetCropHeight)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_background *o = m3gjni_background(env, jo, "Background.getCropHeight");
    return o == NULL ? 0 : m3g_background_get_crop_height(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(backgroundSetColorClearEnable)(JNIEnv *env, jclass cls, jobject jo,
                                                                jboolean enable)
{
    (void)cls;
    m3g_background *o = m3gjni_background(env, jo, "Background.setColorClearEnable");
    if (o != NULL) {
        m3g_background_set_color_clear_enable(o, enable != JNI_FALSE);
    }
}

JNIEXPORT jboolean JNICALL M3GJNI_FN(backgroundIsColorClearEnabled)(JNIEnv *env, jclass cls,
                                                                    jobject jo)
{
    (void)cls;
    m3g_background *o = m3gjni_background(env, jo, "Background.isColorClearEnabled");
    if (o == NULL) {
        return JNI_FALSE;
    }
    return m3g_background_is_color_clear_enabled(o) ? JNI_TRUE : JNI_FALSE;
}

JNIEXPORT void JNICALL M3GJNI_FN(backgroundSetDepthClearEnable)(JNIEnv *env, jclass cls, jobject jo,
                                                                jboolean enable)
{
    (void)cls;
    m3g_background *o = m3gjni_background(env, jo, "Background.setDepthClearEnable");
    if (o != NULL) {
        m3g_background_set_depth_clear_enable(o, enable != JNI_FALSE);
    }
}

JNIEXPORT jboolean JNICALL M3GJNI_FN(backgroundIsDepthClearEnabled)(JNIEnv *env, jclass cls,
                                                                    jobject jo)
{
    (void)cls;
    m3g_background *o = m3gjni_background(env, jo, "Background.isDepthClearEnabled");
    if (o == NULL) {
        return JNI_FALSE;
    }
    return m3g_background_is_depth_clear_enabled(o) ? JNI_TRUE : JNI_FALSE;
}
