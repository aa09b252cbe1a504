/*
 * transform_jni.c - natives of Transform. The matrix lives in the Java
 * Transform (float[16], the m3g_transform layout); each call copies it in,
 * lets the core operate, and copies it back.
 *
 * These natives take no lock (Native.java declares them without
 * synchronized): they touch only the Java arrays they are given and values
 * on the C stack, the core's matrix math keeps no state, and they allocate
 * nothing (so not even the allocator's counters are shared). The exception:
 * transformTransformVertexArray reads a VertexArray and allocates, and stays
 * synchronized.
 */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"
#include "geometry_jni.h" /* transform(VertexArray, ...) */

/* Loads the receiver's matrix; NPE for a missing one (never from Transform itself). */
static int load(JNIEnv *env, jfloatArray m, m3g_transform *t, const char *where)
{
    if (m == NULL) {
        m3gjni_throw_npe(env, where, "no matrix");
        return 0;
    }
    return m3gjni_load_matrix(env, m, t);
}

JNIEXPORT void JNICALL M3GJNI_FN(transformSetIdentity)(JNIEnv *env, jclass cls, jfloatArray m)
{
    (void)cls;
    m3g_transform t;
    m3g_transform_set_identity(&t);
    if (m == NULL) {
        m3gjni_throw_npe(env, "Transform.setIdentity", "no matrix");
        return;
    }
    m3gjni_store_matrix(env, m, &t);
}

JNIEXPORT void JNICALL M3GJNI_FN(transformSet)(JNIEnv *env, jclass cls, jfloatArray m,
                                               jfloatArray src)
{
    (void)cls;
    const char *where = "Transform.set";
    if (src == NULL) {
        m3gjni_throw_npe(env, where, "transform is null");
        return;
    }
    m3g_transform s, t;
    if (!load(env, src, &s, where)) {
        return;
    }
    m3g_transform_set(&t, &s);
    if (m == NULL) {
        m3gjni_throw_npe(env, where, "no matrix");
        return;
    }
    m3gjni_store_matrix(env, m, &t);
}

JNIEXPORT void JNICALL M3GJNI_FN(transformSetMatrix)(JNIEnv *env, jclass cls, jfloatArray m,
                                                     jfloatArray row_major)
{
    (void)cls;
    const char *where = "Transform.set";
    m3g_transform t;
    if (!load(env, m, &t, where)) {
        return;
    }
    jsize len = m3gjni_length(env, row_major);
    float buf[16];
    jsize n = m3gjni_min(len, 16);
    if (n > 0) {
        (*env)->GetFloatArrayRegion(env, row_major, 0, n, buf);
    }
    m3g_status s = m3g_transform_set_matrix(&t, row_major == NULL ? NULL : buf, (int)n);
    if (!m3gjni_check(env, s, where,
                      row_major == NULL ? "matrix is null" : "array length %d < 16", (int)len)) {
        return;
    }
    m3gjni_store_matrix(env, m, &t);
}

JNIEXPORT void JNICALL M3GJNI_FN(transformGet)(JNIEnv *env, jclass cls, jfloatArray m,
                                               jfloatArray row_major)
{
    (void)cls;
    const char *where = "Transform.get";
    m3g_transform t;
    if (!load(env, m, &t, where)) {
        return;
    }
    jsize len = m3gjni_length(env, row_major);
    float buf[16];
    m3g_status s = m3g_transform_get(&t, row_major == NULL ? NULL : buf, (int)m3gjni_min(len, 16));
    if (!m3gjni_check(env, s, where,
                      row_major == NULL ? "matrix is null" : "array length %d < 16", (int)len)) {
        return;
    }
    (*env)->SetFloatArrayRegion(env, row_major, 0, 16, buf);
}

JNIEXPORT void JNICALL M3GJNI_FN(transformInvert)(JNIEnv *env, jclass cls, jfloatArray m)
{
    (void)cls;
    const char *where = "Transform.invert";
    m3g_transform t;
    if (!load(env, m, &t, where)) {
        return;
    }
    if (m3gjni_check(env, m3g_transform_invert(&t), where, "the matrix is singular")) {
        m3gjni_store_matrix(env, m, &t);
    }
}

JNIEXPORT void JNICALL M3GJNI_FN(transformTranspose)(JNIEnv *env, jclass cls, jfloatArray m)
{
    (void)cls;
    m3g_transform t;
    if (!load(env, m, &t, "Transform.transpose")) {
        return;
    }
    m3g_transform_transpose(&t);
    m3gjni_store_matrix(env, m, &t);
}

JNIEXPORT void JNICALL M3GJNI_FN(transformPostMultiply)(JNIEnv *env, jclass cls, jfloatArray m,
                                                        jfloatArray b)
{
    (void)cls;
    const char *where = "Transform.postMultiply";
    if (b == NULL) {
        m3gjni_throw_npe(env, where, "transform is null");
        return;
    }
    m3g_transform t, tb;
    if (!load(env, m, &t, where) || !load(env, b, &tb, where)) {
        return;
    }
    m3g_transform_post_multiply(&t, &tb);
    m3gjni_store_matrix(env, m, &t);
}

JNIEXPORT void JNICALL M3GJNI_FN(transformPostScale)(JNIEnv *env, jclass cls, jfloatArray m,
                                                     jfloat sx, jfloat sy, jfloat sz)
{
    (void)cls;
    m3g_transform t;
    if (!load(env, m, &t, "Transform.postScale")) {
        return;
    }
    m3g_transform_post_scale(&t, sx, sy, sz);
    m3gjni_store_matrix(env, m, &t);
}

JNIEXPORT void JNICALL M3GJNI_FN(transformPostTranslate)(JNIEnv *env, jclass cls, jfloatArray m,
                                                         jfloat tx, jfloat ty, jfloat tz)
{
    (void)cls;
    m3g_transform t;
    if (!load(env, m, &t, "Transform.postTranslate")) {
        return;
    }
    m3g_transform_post_translate(&t, tx, ty, tz);
    m3gjni_store_matrix(env, m, &t);
}

JNIEXPORT void JNICALL M3GJNI_FN(transformPostRotate)(JNIEnv *env, jclass cls, jfloatArray m,
                                                      jfloat angle, jfloat ax, jfloat ay,
                                                      jfloat az)
{
    (void)cls;
    const char *where = "Transform.postRotate";
    m3g_transform t;
    if (!load(env, m, &t, where)) {
        return;
    }
    if (m3gjni_check(env, m3g_transform_post_rotate(&t, angle, ax, ay, az), where,
                     "angle %g with a zero axis", (double)angle)) {
        m3gjni_store_matrix(env, m, &t);
    }
}

JNIEXPORT void JNICALL M3GJNI_FN(transformPostRotateQuat)(JNIEnv *env, jclass cls,
                                                          jfloatArray m, jfloat qx, jfloat qy,
                                                          jfloat qz, jfloat qw)
{
    (void)cls;
    const char *where = "Transform.postRotateQuat";
    m3g_transform t;
    if (!load(env, m, &t, where)) {
        return;
    }
    if (m3gjni_check(env, m3g_transform_post_rotate_quat(&t, qx, qy, qz, qw), where,
                     "zero quaternion")) {
        m3gjni_store_matrix(env, m, &t);
    }
}

JNIEXPORT void JNICALL M3GJNI_FN(transformTransform)(JNIEnv *env, jclass cls, jfloatArray m,
                                                     jfloatArray v)
{
    (void)cls;
    const char *where = "Transform.transform";
    m3g_transform t;
    if (!load(env, m, &t, where)) {
        return;
    }
    float buf[1024]; /* a multiple of 4: whole vectors per chunk */
    if (v == NULL) {
        m3gjni_check(env, m3g_transform_transform(&t, NULL, 0), where, "vectors are null");
        return;
    }
    jsize len = (*env)->GetArrayLength(env, v);
    if (len % 4 != 0) {
        /* Let the core judge the length (same residue mod 4, no data). */
        m3gjni_check(env, m3g_transform_transform(&t, buf, (int)(len % 4)), where,
                     "array length %d is not a multiple of 4", (int)len);
        return;
    }
    /* Chunks, so a huge array needs no native allocation. */
    jsize done = 0;
    do {
        jsize n = m3gjni_min(len - done, (jsize)(sizeof buf / sizeof buf[0]));
        if (n > 0) {
            (*env)->GetFloatArrayRegion(env, v, done, n, buf);
        }
        if (!m3gjni_check(env, m3g_transform_transform(&t, buf, (int)n), where, NULL)) {
            return;
        }
        if (n > 0) {
            (*env)->SetFloatArrayRegion(env, v, done, n, buf);
        }
        done += n;
    } while (done < len);
}

JNIEXPORT void JNICALL M3GJNI_FN(transformTransformVertexArray)(JNIEnv *env, jclass cls,
                                                                jfloatArray m, jobject jin,
                                                                jfloatArray out, jboolean w)
{
    (void)cls;
    const char *where = "Transform.transform";
    m3g_transform t;
    if (!load(env, m, &t, where)) {
        return;
    }
    m3g_vertex_array *in = m3gjni_vertex_array(env, jin, where);
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    jsize len = m3gjni_length(env, out);
    int n = in != NULL ? 4 * m3g_vertex_array_get_vertex_count(in) : 0;
    float dummy[4];
    float *buf = NULL;
    if (in != NULL && out != NULL && len >= n && m3g_vertex_array_get_component_count(in) != 4 &&
        (buf = (float *)m3gjni_malloc((size_t)n * sizeof *buf)) == NULL) {
        m3gjni_throw_oom(env, where);
        return;
    }
    /* The core judges every argument; buf is only needed when it can succeed. */
    float *dst = out == NULL ? NULL : (buf != NULL ? buf : dummy);
    m3g_status s = m3g_transform_transform_vertex_array(&t, in, dst, (int)len, w == JNI_TRUE);
    if (m3gjni_check(env, s, where,
                     in == NULL    ? "vertexArray is null"
                     : out == NULL ? "out is null"
                                   : "out length %d < 4 * %d vertices, or a 4-component array",
                     (int)len, n / 4)) {
        (*env)->SetFloatArrayRegion(env, out, 0, n, buf);
    }
    m3gjni_free(buf);
}
