/* camera_jni.c - natives of Camera. */
#include "nodes_jni.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(cameraCreate)(JNIEnv *env, jclass cls)
{
    (void)cls;
    m3g_camera *c = NULL;
    if (!m3gjni_check(env, m3g_camera_create(&c), "Camera.<init>", NULL)) {
        return 0;
    }
    return m3gjni_to_handle(c);
}

JNIEXPORT void JNICALL M3GJNI_FN(cameraSetPerspective)(JNIEnv *env, jclass cls, jobject jc,
                                                       jfloat fovy, jfloat aspect, jfloat n,
                                                       jfloat f)
{
    (void)cls;
    const char *where = "Camera.setPerspective";
    m3g_camera *c = m3gjni_camera(env, jc, where);
    if (c != NULL) {
        m3gjni_check(env, m3g_camera_set_perspective(c, fovy, aspect, n, f), where,
                     "fovy %g (0 < fovy < 180), aspect %g, near %g, far %g (all > 0)",
                     (double)fovy, (double)aspect, (double)n, (double)f);
    }
}

JNIEXPORT void JNICALL M3GJNI_FN(cameraSetParallel)(JNIEnv *env, jclass cls, jobject jc,
                                                    jfloat height, jfloat aspect, jfloat n,
                                                    jfloat f)
{
    (void)cls;
    const char *where = "Camera.setParallel";
    m3g_camera *c = m3gjni_camera(env, jc, where);
    if (c != NULL) {
        m3gjni_check(env, m3g_camera_set_parallel(c, height, aspect, n, f), where,
                     "height %g and aspect %g must be > 0, near %g and far %g finite",
                     (double)height, (double)aspect, (double)n, (double)f);
    }
}

JNIEXPORT void JNICALL M3GJNI_FN(cameraSetGeneric)(JNIEnv *env, jclass cls, jobject jc,
                                                   jfloatArray m)
{
    (void)cls;
    const char *where = "Camera.setGeneric";
    m3g_camera *c = m3gjni_camera(env, jc, where);
    if (c == NULL) {
        return;
    }
    m3g_transform t;
    if (m != NULL && !m3gjni_load_matrix(env, m, &t)) {
        return;
    }
    m3gjni_check(env, m3g_camera_set_generic(c, m == NULL ? NULL : &t), where,
                 "transform is null");
}

JNIEXPORT jint JNICALL M3GJNI_FN(cameraGetProjectionMatrix)(JNIEnv *env, jclass cls, jobject jc,
                                                            jfloatArray m)
{
    (void)cls;
    const char *where = "Camera.getProjection";
    m3g_camera *c = m3gjni_camera(env, jc, where);
    if (c == NULL) {
        return 0;
    }
    m3g_transform t;
    int type = 0;
    m3g_status s = m3g_camera_get_projection(c, m == NULL ? NULL : &t, &type);
    if (!m3gjni_check(env, s, where, "the projection matrix cannot be computed (near == far?)")) {
        return 0;
    }
    if (m != NULL && !m3gjni_store_matrix(env, m, &t)) {
        return 0;
    }
    return type;
}

JNIEXPORT jint JNICALL M3GJNI_FN(cameraGetProjectionParams)(JNIEnv *env, jclass cls, jobject jc,
                                                            jfloatArray params)
{
    (void)cls;
    const char *where = "Camera.getProjection";
    m3g_camera *c = m3gjni_camera(env, jc, where);
    if (c == NULL) {
        return 0;
    }
    jsize len = m3gjni_length(env, params);
    float v[4];
    int type = 0;
    m3g_status s = m3g_camera_get_projection_params(c, params == NULL ? NULL : v,
                                                    (int)m3gjni_min(len, 4), &type);
    if (!m3gjni_check(env, s, where, "params length %d < 4", (int)len)) {
        return 0;
    }
    if (params != NULL && type != M3G_GENERIC) {
        (*env)->SetFloatArrayRegion(env, params, 0, 4, v);
    }
    return type;
}
