/* morphing_mesh_jni.c - natives of MorphingMesh. */
#include "geometry_jni.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(morphingMeshCreate)(JNIEnv *env, jclass cls, jobject jvb,
                                                      jobjectArray jtargets,
                                                      jobjectArray jsubmeshes,
                                                      jobjectArray jappearances)
{
    (void)cls;
    const char *where = "MorphingMesh.<init>";
    m3g_vertex_buffer *vb = m3gjni_vertex_buffer(env, jvb, where);
    if ((*env)->ExceptionCheck(env)) {
        return 0;
    }
    m3g_object **ts = NULL, **ibs = NULL, **aps = NULL;
    int nt = 0, nib = 0, nap = 0;
    m3g_morphing_mesh *m = NULL;
    if (m3gjni_peer_array(env, jtargets, &ts, &nt, where) &&
        m3gjni_peer_array(env, jsubmeshes, &ibs, &nib, where) &&
        m3gjni_peer_array(env, jappearances, &aps, &nap, where)) {
        m3g_reason why;
        m3g_status s = m3g_morphing_mesh_create_ex(vb, (m3g_vertex_buffer *const *)ts, nt,
                                                   (m3g_index_buffer *const *)ibs, nib,
                                                   (m3g_appearance *const *)aps, nap, &m, &why);
        m3gjni_check_why(env, s, why, where);
    }
    m3gjni_free(ts);
    m3gjni_free(ibs);
    m3gjni_free(aps);
    return m3gjni_to_handle(m);
}

JNIEXPORT jint JNICALL M3GJNI_FN(morphingMeshGetMorphTargetCount)(JNIEnv *env, jclass cls,
                                                                  jobject jm)
{
    (void)cls;
    m3g_morphing_mesh *m = m3gjni_morphing_mesh(env, jm, "MorphingMesh.getMorphTargetCount");
    return m == NULL ? 0 : m3g_morphing_mesh_get_morph_target_count(m);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(morphingMeshGetMorphTarget)(JNIEnv *env, jclass cls,
                                                                jobject jm, jint index)
{
    (void)cls;
    const char *where = "MorphingMesh.getMorphTarget";
    m3g_morphing_mesh *m = m3gjni_morphing_mesh(env, jm, where);
    if (m == NULL) {
        return NULL;
    }
    m3g_vertex_buffer *t = NULL;
    if (!m3gjni_check(env, m3g_morphing_mesh_get_morph_target(m, index, &t), where,
                      "index %d, target count %d", (int)index,
                      m3g_morphing_mesh_get_morph_target_count(m))) {
        return NULL;
    }
    return m3gjni_peer(env, (m3g_object *)t);
}

JNIEXPORT void JNICALL M3GJNI_FN(morphingMeshSetWeights)(JNIEnv *env, jclass cls, jobject jm,
                                                         jfloatArray jw)
{
    (void)cls;
    const char *where = "MorphingMesh.setWeights";
    m3g_morphing_mesh *m = m3gjni_morphing_mesh(env, jm, where);
    if (m == NULL) {
        return;
    }
    int n = m3g_morphing_mesh_get_morph_target_count(m);
    jsize len = m3gjni_length(env, jw);
    float *w = NULL;
    if (jw != NULL) {
        jsize copy = m3gjni_min(len, n);
        w = (float *)m3gjni_malloc((size_t)(copy > 0 ? copy : 1) * sizeof *w);
        if (w == NULL) {
            m3gjni_throw_oom(env, where);
            return;
        }
        if (copy > 0) {
            (*env)->GetFloatArrayRegion(env, jw, 0, copy, w);
        }
        len = copy; /* values past the target count are ignored */
    }
    m3g_status s = m3g_morphing_mesh_set_weights(m, w, (int)len);
    m3gjni_check(env, s, where, jw == NULL ? "weights is null" : "weights length %d < %d targets",
                 (int)m3gjni_length(env, jw), n);
    m3gjni_free(w);
}

JNIEXPORT void JNICALL M3GJNI_FN(morphingMeshGetWeights)(JNIEnv *env, jclass cls, jobject jm,
                                                         jfloatArray jw)
{
    (void)cls;
    const char *where = "MorphingMesh.getWeights";
    m3g_morphing_mesh *m = m3gjni_morphing_mesh(env, jm, where);
    if (m == NULL) {
        return;
    }
    int n = m3g_morphing_mesh_get_morph_target_count(m);
    jsize len = m3gjni_length(env, jw);
    float *w = (float *)m3gjni_malloc((size_t)(n > 0 ? n : 1) * sizeof *w);
    if (w == NULL) {
        m3gjni_throw_oom(env, where);
        return;
    }
    m3g_status s = m3g_morphing_mesh_get_weights(m, jw == NULL ? NULL : w, (int)len);
    if (m3gjni_check(env, s, where,
                     jw == NULL ? "weights is null" : "weights length %d < %d targets", (int)len,
                     n)) {
        (*env)->SetFloatArrayRegion(env, jw, 0, n, w);
    }
    m3gjni_free(w);
}
