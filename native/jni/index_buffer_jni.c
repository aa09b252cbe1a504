/* index_buffer_jni.c - natives of IndexBuffer (getIndexCount, getIndices). */
#include "geometry_jni.h"

JNIEXPORT jint JNICALL M3GJNI_FN(indexBufferGetIndexCount)(JNIEnv *env, jclass cls, jobject jib)
{
    (void)cls;
    m3g_index_buffer *ib = m3gjni_index_buffer(env, jib, "IndexBuffer.getIndexCount");
    return ib == NULL ? 0 : m3g_index_buffer_get_index_count(ib);
}

JNIEXPORT void JNICALL M3GJNI_FN(indexBufferGetIndices)(JNIEnv *env, jclass cls, jobject jib,
                                                        jintArray indices)
{
    (void)cls;
    const char *where = "IndexBuffer.getIndices";
    m3g_index_buffer *ib = m3gjni_index_buffer(env, jib, where);
    if (ib == NULL) {
        return;
    }
    int n = m3g_index_buffer_get_index_count(ib);
    jsize len = m3gjni_length(env, indices);
    int32_t *buf = NULL;
    if (indices != NULL && len >= n &&
        (buf = (int32_t *)m3gjni_malloc((size_t)(n > 0 ? n : 1) * sizeof *buf)) == NULL) {
        m3gjni_throw_oom(env, where);
        return;
    }
    int32_t dummy = 0;
    m3g_status s = m3g_index_buffer_get_indices(ib, indices == NULL ? NULL : (buf ? buf : &dummy),
                                                (int)len);
    if (m3gjni_check(env, s, where,
                     indices == NULL ? "indices is null" : "indices length %d < index count %d",
                     (int)len, n) &&
        n > 0) {
        (*env)->SetIntArrayRegion(env, indices, 0, n, (const jint *)buf);
    }
    m3gjni_free(buf);
}
