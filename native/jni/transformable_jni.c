/* transformable_jni.c - natives of Transformable. */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

typedef m3g_status (*rotate_fn)(m3g_transformable *, float, float, float, float);

static void rotate(JNIEnv *env, jobject jt, rotate_fn fn, const char *where, jfloat angle,
                   jfloat ax, jfloat ay, jfloat az)
{
    m3g_transformable *t = m3gjni_transformable(env, jt, where);
    if (t == NULL) {
        return;
    }
    m3gjni_check(env, fn(t, angle, ax, ay, az), where, "angle %g with a zero axis",
                 (double)angle);
}

JNIEXPORT void JNICALL M3GJNI_FN(transformableSetOrientation)(JNIEnv *env, jclass cls,
                                                              jobject jt, jfloat angle,
                                                              jfloat ax, jfloat ay, jfloat az)
{
    (void)cls;
    rotate(env, jt, m3g_transformable_set_orientation, "Transformable.setOrientation", angle,
           ax, ay, az);
}

JNIEXPORT void JNICALL M3GJNI_FN(transformablePostRotate)(JNIEnv *env, jclass cls, jobject jt,
                                                          jfloat angle, jfloat ax, jfloat ay,
                                                          jfloat az)
{
    (void)cls;
    rotate(env, jt, m3g_transformable_post_rotate, "Transformable.postRotate", angle, ax, ay,
           az);
}

JNIEXPORT void JNICALL M3GJNI_FN(transformablePreRotate)(JNIEnv *env, jclass cls, jobject jt,
                                                         jfloat angle, jfloat ax, jfloat ay,
                                                         jfloat az)
{
    (void)cls;
    rotate(env, jt, m3g_transformable_pre_rotate, "Transformable.preRotate", angle, ax, ay, az);
}

typedef m3g_status (*vec_get_fn)(const m3g_transformable *, float *, int);

/* getOrientation/getScale/getTranslation: n floats out; null -> NPE, short -> IAE (core). */
static void get_vector(JNIEnv *env, jobject jt, jfloatArray out, vec_get_fn fn, jsize n,
                       const char *where)
{
    m3g_transformable *t = m3gjni_transformable(env, jt, where);
    if (t == NULL) {
        return;
    }
    float buf[4];
    jsize len = m3gjni_length(env, out);
    m3g_status s = fn(t, out == NULL ? NULL : buf, (int)m3gjni_min(len, n));
    if (!m3gjni_check(env, s, where, out == NULL ? "array is null" : "array length %d < %d",
                      (int)len, (int)n)) {
        return;
    }
    (*env)->SetFloatArrayRegion(env, out, 0, n, buf);
}

JNIEXPORT void JNICALL M3GJNI_FN(transformableGetOrientation)(JNIEnv *env, jclass cls,
                                                              jobject jt, jfloatArray out)
{
    (void)cls;
    get_vector(env, jt, out, m3g_transformable_get_orientation, 4,
               "Transformable.getOrientation");
}

JNIEXPORT void JNICALL M3GJNI_FN(transformableGetScale)(JNIEnv *env, jclass cls, jobject jt,
                                                        jfloatArray out)
{
    (void)cls;
    get_vector(env, jt, out, m3g_transformable_get_scale, 3, "Transformable.getScale");
}

JNIEXPORT void JNICALL M3GJNI_FN(transformableGetTranslation)(JNIEnv *env, jclass cls,
                                                              jobject jt, jfloatArray out)
{
    (void)cls;
    get_vector(env, jt, out, m3g_transformable_get_translation, 3,
               "Transformable.getTranslation");
}

JNIEXPORT void JNICALL M3GJNI_FN(transformableSetScale)(JNIEnv *env, jclass cls, jobject jt,
                                                        jfloat sx, jfloat sy, jfloat sz)
{
    (void)cls;
    m3g_transformable *t = m3gjni_transformable(env, jt, "Transformable.setScale");
    if (t != NULL) {
        m3g_transformable_set_scale(t, sx, sy, sz);
    }
}

JNIEXPORT void JNICALL M3GJNI_FN(transformableScale)(JNIEnv *env, jclass cls, jobject jt,
                                                     jfloat sx, jfloat sy, jfloat sz)
{
    (void)cls;
    m3g_transformable *t = m3gjni_transformable(env, jt, "Transformable.scale");
    if (t != NULL) {
        m3g_transformable_scale(t, sx, sy, sz);
    }
}

JNIEXPORT void JNICALL M3GJNI_FN(transformableSetTranslation)(JNIEnv *env, jclass cls,
                                                              jobject jt, jfloat tx, jfloat ty,
                                                              jfloat tz)
{
    (void)cls;
    m3g_transformable *t = m3gjni_transformable(env, jt, "Transformable.setTranslation");
    if (t != NULL) {
        m3g_transformable_set_translation(t, tx, ty, tz);
    }
}

JNIEXPORT void JNICALL M3GJNI_FN(transformableTranslate)(JNIEnv *env, jclass cls, jobject jt,
                                                         jfloat tx, jfloat ty, jfloat tz)
{
    (void)cls;
    m3g_transformable *t = m3gjni_transformable(env, jt, "Transformable.translate");
    if (t != NULL) {
        m3g_transformable_translate(t, tx, ty, tz);
    }
}

JNIEXPORT void JNICALL M3GJNI_FN(transformableSetTransform)(JNIEnv *env, jclass cls, jobject jt,
                                                            jfloatArray m)
{
    (void)cls;
    const char *where = "Transformable.setTransform";
    m3g_transformable *t = m3gjni_transformable(env, jt, where);
    if (t == NULL) {
        return;
    }
    m3g_transform mt;
    if (m != NULL && !m3gjni_load_matrix(env, m, &mt)) {
        return;
    }
    /* null resets M to identity (the core does it). */
    m3gjni_check(env, m3g_transformable_set_transform(t, m == NULL ? NULL : &mt), where,
                 "the bottom row of a Node's matrix must be 0 0 0 1");
}

typedef m3g_status (*matrix_get_fn)(const m3g_transformable *, m3g_transform *);

static void get_matrix(JNIEnv *env, jobject jt, jfloatArray m, matrix_get_fn fn,
                       const char *where)
{
    m3g_transformable *t = m3gjni_transformable(env, jt, where);
    if (t == NULL) {
        return;
    }
    m3g_transform mt;
    if (!m3gjni_check(env, fn(t, m == NULL ? NULL : &mt), where,
                      m == NULL ? "transform is null" : NULL)) {
        return;
    }
    m3gjni_store_matrix(env, m, &mt);
}

JNIEXPORT void JNICALL M3GJNI_FN(transformableGetTransform)(JNIEnv *env, jclass cls, jobject jt,
                                                            jfloatArray m)
{
    (void)cls;
    get_matrix(env, jt, m, m3g_transformable_get_transform, "Transformable.getTransform");
}

JNIEXPORT void JNICALL M3GJNI_FN(transformableGetCompositeTransform)(JNIEnv *env, jclass cls,
                                                                     jobject jt, jfloatArray m)
{
    (void)cls;
    get_matrix(env, jt, m, m3g_transformable_get_composite_transform,
               "Transformable.getCompositeTransform");
}
