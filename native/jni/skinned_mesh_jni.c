/* skinned_mesh_jni.c - natives of SkinnedMesh. */
#include "geometry_jni.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(skinnedMeshCreate)(JNIEnv *env, jclass cls, jobject jvb,
                                                     jobjectArray jsubmeshes,
                                                     jobjectArray jappearances,
                                                     jobject jskeleton)
{
    (void)cls;
    const char *where = "SkinnedMesh.<init>";
    m3g_vertex_buffer *vb = m3gjni_vertex_buffer(env, jvb, where);
    m3g_group *skeleton = m3gjni_group(env, jskeleton, where);
    if ((*env)->ExceptionCheck(env)) {
        return 0;
    }
    m3g_object **ibs = NULL, **aps = NULL;
    int nib = 0, nap = 0;
    m3g_skinned_mesh *m = NULL;
    if (m3gjni_peer_array(env, jsubmeshes, &ibs, &nib, where) &&
        m3gjni_peer_array(env, jappearances, &aps, &nap, where)) {
        m3g_reason why;
        m3g_status s =
            m3g_skinned_mesh_create_ex(vb, (m3g_index_buffer *const *)ibs, nib,
                                       (m3g_appearance *const *)aps, nap, skeleton, &m, &why);
        m3gjni_check_why(env, s, why, where);
    }
    m3gjni_free(ibs);
    m3gjni_free(aps);
    return m3gjni_to_handle(m);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(skinnedMeshGetSkeleton)(JNIEnv *env, jclass cls, jobject jm)
{
    (void)cls;
    m3g_skinned_mesh *m = m3gjni_skinned_mesh(env, jm, "SkinnedMesh.getSkeleton");
    return m == NULL ? NULL : m3gjni_peer(env, (m3g_object *)m3g_skinned_mesh_get_skeleton(m));
}

JNIEXPORT void JNICALL M3GJNI_FN(skinnedMeshAddTransform)(JNIEnv *env, jclass cls, jobject jm,
                                                          jobject jbone, jint weight,
                                                          jint first, jint count)
{
    (void)cls;
    const char *where = "SkinnedMesh.addTransform";
    m3g_skinned_mesh *m = m3gjni_skinned_mesh(env, jm, where);
    m3g_node *bone = m3gjni_node(env, jbone, where);
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    m3g_status s = m3g_skinned_mesh_add_transform(m, bone, weight, first, count);
    switch (s) {
    case M3G_OK:
        break;
    case M3G_NULL_POINTER:
        m3gjni_check(env, s, where, "bone is null");
        break;
    case M3G_INVALID_VALUE:
        if (weight <= 0 || count <= 0) {
            m3gjni_check(env, s, where, "weight %d and numVertices %d must be > 0", (int)weight,
                         (int)count);
        } else {
            m3gjni_check(env, s, where, "the bone is not the skeleton of this mesh or below it");
        }
        break;
    case M3G_INVALID_INDEX:
        m3gjni_check(env, s, where, "firstVertex %d, numVertices %d: must stay in 0..65534",
                     (int)first, (int)count);
        break;
    case M3G_ARITHMETIC:
        m3gjni_check(env, s, where, "the bone's transform to the mesh is singular");
        break;
    default:
        m3gjni_check(env, s, where, NULL);
        break;
    }
}

JNIEXPORT void JNICALL M3GJNI_FN(skinnedMeshGetBoneTransform)(JNIEnv *env, jclass cls,
                                                              jobject jm, jobject jbone,
                                                              jfloatArray jt)
{
    (void)cls;
    const char *where = "SkinnedMesh.getBoneTransform";
    m3g_skinned_mesh *m = m3gjni_skinned_mesh(env, jm, where);
    m3g_node *bone = m3gjni_node(env, jbone, where);
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    m3g_transform t;
    if (jt != NULL && !m3gjni_load_matrix(env, jt, &t)) {
        return;
    }
    m3g_status s = m3g_skinned_mesh_get_bone_transform(m, bone, jt == NULL ? NULL : &t);
    if (!m3gjni_check(env, s, where,
                      s == M3G_NULL_POINTER
                          ? (bone == NULL ? "bone is null" : "transform is null")
                          : "the bone is not the skeleton of this mesh or below it")) {
        return;
    }
    m3gjni_store_matrix(env, jt, &t);
}

JNIEXPORT jint JNICALL M3GJNI_FN(skinnedMeshGetBoneVertices)(JNIEnv *env, jclass cls,
                                                             jobject jm, jobject jbone,
                                                             jintArray jindices,
                                                             jfloatArray jweights)
{
    (void)cls;
    const char *where = "SkinnedMesh.getBoneVertices";
    m3g_skinned_mesh *m = m3gjni_skinned_mesh(env, jm, where);
    m3g_node *bone = m3gjni_node(env, jbone, where);
    if ((*env)->ExceptionCheck(env)) {
        return 0;
    }
    int count = 0;
    m3g_status s = m3g_skinned_mesh_get_bone_vertices(m, bone, NULL, 0, NULL, 0, &count);
    if (!m3gjni_check(env, s, where,
                      s == M3G_NULL_POINTER
                          ? "bone is null"
                          : "the bone is not the skeleton of this mesh or below it")) {
        return 0;
    }
    if (jindices == NULL || jweights == NULL || count == 0) {
        return count;
    }
    jsize ni = (*env)->GetArrayLength(env, jindices);
    jsize nw = (*env)->GetArrayLength(env, jweights);
    int32_t *idx = (int32_t *)m3gjni_malloc((size_t)count * sizeof *idx);
    float *w = (float *)m3gjni_malloc((size_t)count * sizeof *w);
    if (idx == NULL || w == NULL) {
        m3gjni_free(idx);
        m3gjni_free(w);
        m3gjni_throw_oom(env, where);
        return 0;
    }
    s = m3g_skinned_mesh_get_bone_vertices(m, bone, idx, (int)ni, w, (int)nw, &count);
    if (m3gjni_check(env, s, where, "indices length %d or weights length %d < %d vertices",
                     (int)ni, (int)nw, count)) {
        (*env)->SetIntArrayRegion(env, jindices, 0, count, (const jint *)idx);
        (*env)->SetFloatArrayRegion(env, jweights, 0, count, w);
    }
    m3gjni_free(idx);
    m3gjni_free(w);
    return (*env)->ExceptionCheck(env) ? 0 : count;
}
