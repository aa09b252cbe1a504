/* vertex_array_jni.c - natives of VertexArray. */
#include "geometry_jni.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(vertexArrayCreate)(JNIEnv *env, jclass cls, jint vertices,
                                                     jint components, jint size)
{
    (void)cls;
    m3g_vertex_array *va = NULL;
    m3g_reason why;
    m3g_status s = m3g_vertex_array_create_ex(vertices, components, size, &va, &why);
    if (!m3gjni_check_why(env, s, why, "VertexArray.<init>")) {
        return 0;
    }
    return m3gjni_to_handle(va);
}

JNIEXPORT jint JNICALL M3GJNI_FN(vertexArrayGetVertexCount)(JNIEnv *env, jclass cls, jobject jva)
{
    (void)cls;
    m3g_vertex_array *va = m3gjni_vertex_array(env, jva, "VertexArray.getVertexCount");
    return va == NULL ? 0 : m3g_vertex_array_get_vertex_count(va);
}

JNIEXPORT jint JNICALL M3GJNI_FN(vertexArrayGetComponentCount)(JNIEnv *env, jclass cls,
                                                               jobject jva)
{
    (void)cls;
    m3g_vertex_array *va = m3gjni_vertex_array(env, jva, "VertexArray.getComponentCount");
    return va == NULL ? 0 : m3g_vertex_array_get_component_count(va);
}

JNIEXPORT jint JNICALL M3GJNI_FN(vertexArrayGetComponentType)(JNIEnv *env, jclass cls,
                                                              jobject jva)
{
    (void)cls;
    m3g_vertex_array *va = m3gjni_vertex_array(env, jva, "VertexArray.getComponentType");
    return va == NULL ? 0 : m3g_vertex_array_get_component_type(va);
}

JNIEXPORT void JNICALL M3GJNI_FN(vertexArraySetBytes)(JNIEnv *env, jclass cls, jobject jva,
                                                      jint first, jint count, jbyteArray values)
{
    (void)cls;
    const char *where = "VertexArray.set";
    m3g_vertex_array *va = m3gjni_vertex_array(env, jva, where);
    if (va == NULL) {
        return;
    }
    jsize len = m3gjni_length(env, values);
    jbyte *p = NULL;
    if (values != NULL && (p = (*env)->GetByteArrayElements(env, values, NULL)) == NULL) {
        return; /* OutOfMemoryError pending */
    }
    jbyte dummy = 0;
    m3g_reason why;
    m3g_status s = m3g_vertex_array_set_bytes_ex(
        va, first, count, values == NULL ? NULL : (p ? p : &dummy), (int)len, &why);
    if (p != NULL) {
        (*env)->ReleaseByteArrayElements(env, values, p, JNI_ABORT);
    }
    m3gjni_check_why(env, s, why, where);
}

JNIEXPORT void JNICALL M3GJNI_FN(vertexArraySetShorts)(JNIEnv *env, jclass cls, jobject jva,
                                                       jint first, jint count,
                                                       jshortArray values)
{
    (void)cls;
    const char *where = "VertexArray.set";
    m3g_vertex_array *va = m3gjni_vertex_array(env, jva, where);
    if (va == NULL) {
        return;
    }
    jsize len = m3gjni_length(env, values);
    jshort *p = NULL;
    if (values != NULL && (p = (*env)->GetShortArrayElements(env, values, NULL)) == NULL) {
        return;
    }
    jshort dummy = 0;
    m3g_reason why;
    m3g_status s = m3g_vertex_array_set_shorts_ex(
        va, first, count, values == NULL ? NULL : (p ? p : &dummy), (int)len, &why);
    if (p != NULL) {
        (*env)->ReleaseShortArrayElements(env, values, p, JNI_ABORT);
    }
    m3gjni_check_why(env, s, why, where);
}

JNIEXPORT void JNICALL M3GJNI_FN(vertexArrayGetBytes)(JNIEnv *env, jclass cls, jobject jva,
                                                      jint first, jint count, jbyteArray values)
{
    (void)cls;
    const char *where = "VertexArray.get";
    m3g_vertex_array *va = m3gjni_vertex_array(env, jva, where);
    if (va == NULL) {
        return;
    }
    jsize len = m3gjni_length(env, values);
    jbyte *p = NULL;
    if (values != NULL && (p = (*env)->GetByteArrayElements(env, values, NULL)) == NULL) {
        return;
    }
    jbyte dummy = 0;
    m3g_reason why;
    m3g_status s = m3g_vertex_array_get_bytes_ex(
        va, first, count, values == NULL ? NULL : (p ? p : &dummy), (int)len, &why);
    if (p != NULL) {
        (*env)->ReleaseByteArrayElements(env, values, p, s == M3G_OK ? 0 : JNI_ABORT);
    }
    m3gjni_check_why(env, s, why, where);
}

JNIEXPORT void JNICALL M3GJNI_FN(vertexArrayGetShorts)(JNIEnv *env, jclass cls, jobject jva,
                                                       jint first, jint count,
                                                       jshortArray values)
{
    (void)cls;
    const char *where = "VertexArray.get";
    m3g_vertex_array *va = m3gjni_vertex_array(env, jva, where);
    if (va == NULL) {
        return;
    }
    jsize len = m3gjni_length(env, values);
    jshort *p = NULL;
    if (values != NULL && (p = (*env)->GetShortArrayElements(env, values, NULL)) == NULL) {
        return;
    }
    jshort dummy = 0;
    m3g_reason why;
    m3g_status s = m3g_vertex_array_get_shorts_ex(
        va, first, count, values == NULL ? NULL : (p ? p : &dummy), (int)len, &why);
    if (p != NULL) {
        (*env)->ReleaseShortArrayElements(env, values, p, s == M3G_OK ? 0 : JNI_ABORT);
    }
    m3gjni_check_why(env, s, why, where);
}
