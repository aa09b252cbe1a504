/* sprite3d_jni.c - natives of Sprite3D. */
#include "nodes_jni.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(sprite3dCreate)(JNIEnv *env, jclass cls, jboolean scaled,
                                                  jobject jimage, jobject jappearance)
{
    (void)cls;
    const char *where = "Sprite3D.<init>";
    m3g_image2d *img = m3gjni_image2d(env, jimage, where);
    m3g_appearance *app = m3gjni_appearance(env, jappearance, where);
    if (nodesjni_failed(env)) {
        return 0;
    }
    m3g_sprite3d *s = NULL;
    if (!m3gjni_check(env, m3g_sprite3d_create(scaled ? 1 : 0, img, app, &s), where,
                      img == NULL ? "image is null" : NULL)) {
        return 0;
    }
    return m3gjni_to_handle(s);
}

JNIEXPORT jboolean JNICALL M3GJNI_FN(sprite3dIsScaled)(JNIEnv *env, jclass cls, jobject js)
{
    (void)cls;
    m3g_sprite3d *s = m3gjni_sprite3d(env, js, "Sprite3D.isScaled");
    return s != NULL && m3g_sprite3d_is_scaled(s) ? JNI_TRUE : JNI_FALSE;
}

JNIEXPORT void JNICALL M3GJNI_FN(sprite3dSetImage)(JNIEnv *env, jclass cls, jobject js,
                                                   jobject jimage)
{
    (void)cls;
    const char *where = "Sprite3D.setImage";
    m3g_sprite3d *s = m3gjni_sprite3d(env, js, where);
    m3g_image2d *img = m3gjni_image2d(env, jimage, where);
    if (nodesjni_failed(env)) {
        return;
    }
    m3gjni_check(env, m3g_sprite3d_set_image(s, img), where, "image is null");
}

JNIEXPORT jobject JNICALL M3GJNI_FN(sprite3dGetImage)(JNIEnv *env, jclass cls, jobject js)
{
    (void)cls;
    m3g_sprite3d *s = m3gjni_sprite3d(env, js, "Sprite3D.getImage");
    return s == NULL ? NULL : m3gjni_peer(env, M3G_OBJECT(m3g_sprite3d_get_image(s)));
}

JNIEXPORT void JNICALL M3GJNI_FN(sprite3dSetAppearance)(JNIEnv *env, jclass cls, jobject js,
                                                        jobject jappearance)
{
    (void)cls;
    const char *where = "Sprite3D.setAppearance";
    m3g_sprite3d *s = m3gjni_sprite3d(env, js, where);
    m3g_appearance *app = m3gjni_appearance(env, jappearance, where);
    if (nodesjni_failed(env)) {
        return;
    }
    m3gjni_check(env, m3g_sprite3d_set_appearance(s, app), where, NULL);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(sprite3dGetAppearance)(JNIEnv *env, jclass cls, jobject js)
{
    (void)cls;
    m3g_sprite3d *s = m3gjni_sprite3d(env, js, "Sprite3D.getAppearance");
    return s == NULL ? NULL : m3gjni_peer(env, M3G_OBJECT(m3g_sprite3d_get_appearance(s)));
}

JNIEXPORT void JNICALL M3GJNI_FN(sprite3dSetCrop)(JNIEnv *env, jclass cls, jobject js, jint x,
                                                  jint y, jint w, jint h)
{
    (void)cls;
    const char *where = "Sprite3D.setCrop";
    m3g_sprite3d *s = m3gjni_sprite3d(env, js, where);
    if (s != NULL) {
        m3gjni_check(env, m3g_sprite3d_set_crop(s, x, y, w, h), where,
                     "width %d and height %d must be within +-%d", (int)w, (int)h,
                     M3G_MAX_SPRITE_CROP_DIMENSION);
    }
}

/* 0 x, 1 y, 2 width, 3 height */
JNIEXPORT jint JNICALL M3GJNI_FN(sprite3dGetCrop)(JNIEnv *env, jclass cls, jobject js,
                                                  jint which)
{
    (void)cls;
    m3g_sprite3d *s = m3gjni_sprite3d(env, js, "Sprite3D.getCrop");
    if (s == NULL) {
        return 0;
    }
    switch (which) {
    case 0:
        return m3g_sprite3d_get_crop_x(s);
    case 1:
        return m3g_sprite3d_get_crop_y(s);
    case 2:
        return m3g_sprite3d_get_crop_width(s);
    default:
        return m3g_sprite3d_get_crop_height(s);
    }
}
