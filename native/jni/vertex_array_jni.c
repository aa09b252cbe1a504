/* vertex_array_jni.c - natives of VertexArray. */
#include "geometry_jni.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(vertexArrayCreate)(JNIEnv *env, jclass cls, jint vertices,
                                                     jint components, jint size)
{
    (void)cls;
    m3g_vertex_array *va = NULL;
    m3g_status s = m3g_vertex_array_create(vertices, components, size, &va);
    if (!m3gjni_check(env, s, "VertexArray.<init>",
                      "numVertices %d (1..65535), numComponents %d (2..4), componentSize %d "
                      "(1 or 2)",
                      (int)vertices, (int)components, (int)size)) {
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

/* Explains a refused set/get; only runs after the core said no. */
static void range_failed(JNIEnv *env, m3g_status s, const char *where, m3g_vertex_array *va,
                         int size, jint first, jint count, jsize len)
{
    int comps = m3g_vertex_array_get_component_count(va);
    switch (s) {
    case M3G_NULL_POINTER:
        m3gjni_check(env, s, where, "values is null");
        break;
    case M3G_INVALID_OPERATION:
        m3gjni_check(env, s, where, "the array has %d-byte components, the call is for %d-byte ones",
                     m3g_vertex_array_get_component_type(va), size);
        break;
    case M3G_INVALID_INDEX:
        m3gjni_check(env, s, where, "firstVertex %d, numVertices %d, vertex count %d", (int)first,
                     (int)count, m3g_vertex_array_get_vertex_count(va));
        break;
    case M3G_INVALID_VALUE:
        if (count < 0) {
            m3gjni_check(env, s, where, "numVertices %d < 0", (int)count);
        } else {
            m3gjni_check(env, s, where, "values length %d < numVertices %d * %d components",
                         (int)len, (int)count, comps);
        }
        break;
    default:
        m3gjni_check(env, s, where, NULL);
        break;
    }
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
    m3g_status s = m3g_vertex_array_set_bytes(va, first, count,
                                              values == NULL ? NULL : (p ? p : &dummy), (int)len);
    if (p != NULL) {
        (*env)->ReleaseByteArrayElements(env, values, p, JNI_ABORT);
    }
    if (s != M3G_OK) {
        range_failed(env, s, where, va, 1, first, count, len);
    }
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
    m3g_status s = m3g_vertex_array_set_shorts(va, first, count,
                                               values == NULL ? NULL : (p ? p : &dummy), (int)len);
    if (p != NULL) {
        (*env)->ReleaseShortArrayElements(env, values, p, JNI_ABORT);
    }
    if (s != M3G_OK) {
        range_failed(env, s, where, va, 2, first, count, len);
    }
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
    m3g_status s = m3g_vertex_array_get_bytes(va, first, count,
                                              values == NULL ? NULL : (p ? p : &dummy), (int)len);
    if (p != NULL) {
        (*env)->ReleaseByteArrayElements(env, values, p, s == M3G_OK ? 0 : JNI_ABORT);
    }
    if (s != M3G_OK) {
        range_failed(env, s, where, va, 1, first, count, len);
    }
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
    m3g_status s = m3g_vertex_array_get_shorts(va, first, count,
                                               values == NULL ? NULL : (p ? p : &dummy), (int)len);
    if (p != NULL) {
        (*env)->ReleaseShortArrayElements(env, values, p, s == M3G_OK ? 0 : JNI_ABORT);
    }
    if (s != M3G_OK) {
        range_failed(env, s, where, va, 2, first, count, len);
    }
}
