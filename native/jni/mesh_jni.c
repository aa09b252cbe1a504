/* mesh_jni.c - natives of Mesh (and the Mesh part of the derived constructors). */
#include "geometry_jni.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(meshCreate)(JNIEnv *env, jclass cls, jobject jvb,
                                              jobjectArray jsubmeshes, jobjectArray jappearances)
{
    (void)cls;
    const char *where = "Mesh.<init>";
    m3g_vertex_buffer *vb = m3gjni_vertex_buffer(env, jvb, where);
    if ((*env)->ExceptionCheck(env)) {
        return 0;
    }
    m3g_object **ibs = NULL, **aps = NULL;
    int nib = 0, nap = 0;
    m3g_mesh *m = NULL;
    if (m3gjni_peer_array(env, jsubmeshes, &ibs, &nib, where) &&
        m3gjni_peer_array(env, jappearances, &aps, &nap, where)) {
        m3g_reason why;
        m3g_status s = m3g_mesh_create_ex(vb, (m3g_index_buffer *const *)ibs, nib,
                                          (m3g_appearance *const *)aps, nap, &m, &why);
        m3gjni_check_why(env, s, why, where);
    }
    m3gjni_free(ibs);
    m3gjni_free(aps);
    return m3gjni_to_handle(m);
}

JNIEXPORT jint JNICALL M3GJNI_FN(meshGetSubmeshCount)(JNIEnv *env, jclass cls, jobject jm)
{
    (void)cls;
    m3g_mesh *m = m3gjni_mesh(env, jm, "Mesh.getSubmeshCount");
    return m == NULL ? 0 : m3g_mesh_get_submesh_count(m);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(meshGetVertexBuffer)(JNIEnv *env, jclass cls, jobject jm)
{
    (void)cls;
    m3g_mesh *m = m3gjni_mesh(env, jm, "Mesh.getVertexBuffer");
    return m == NULL ? NULL : m3gjni_peer(env, (m3g_object *)m3g_mesh_get_vertex_buffer(m));
}

JNIEXPORT jobject JNICALL M3GJNI_FN(meshGetIndexBuffer)(JNIEnv *env, jclass cls, jobject jm,
                                                        jint index)
{
    (void)cls;
    const char *where = "Mesh.getIndexBuffer";
    m3g_mesh *m = m3gjni_mesh(env, jm, where);
    if (m == NULL) {
        return NULL;
    }
    m3g_index_buffer *ib = NULL;
    if (!m3gjni_check(env, m3g_mesh_get_index_buffer(m, index, &ib), where,
                      "index %d, submesh count %d", (int)index, m3g_mesh_get_submesh_count(m))) {
        return NULL;
    }
    return m3gjni_peer(env, (m3g_object *)ib);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(meshGetAppearance)(JNIEnv *env, jclass cls, jobject jm,
                                                       jint index)
{
    (void)cls;
    const char *where = "Mesh.getAppearance";
    m3g_mesh *m = m3gjni_mesh(env, jm, where);
    if (m == NULL) {
        return NULL;
    }
    m3g_appearance *ap = NULL;
    if (!m3gjni_check(env, m3g_mesh_get_appearance(m, index, &ap), where,
                      "index %d, submesh count %d", (int)index, m3g_mesh_get_submesh_count(m))) {
        return NULL;
    }
    return m3gjni_peer(env, (m3g_object *)ap);
}

JNIEXPORT void JNICALL M3GJNI_FN(meshSetAppearance)(JNIEnv *env, jclass cls, jobject jm,
                                                    jint index, jobject jap)
{
    (void)cls;
    const char *where = "Mesh.setAppearance";
    m3g_mesh *m = m3gjni_mesh(env, jm, where);
    m3g_object *ap = m3gjni_object(env, jap);
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    m3g_status s = m3g_mesh_set_appearance(m, index, (m3g_appearance *)ap);
    m3gjni_check(env, s, where,
                 s == M3G_INVALID_INDEX ? "index %d, submesh count %d" : "not an Appearance",
                 (int)index, m3g_mesh_get_submesh_count(m));
}
