/* vertex_buffer_jni.c - natives of VertexBuffer. */
#include "geometry_jni.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(vertexBufferCreate)(JNIEnv *env, jclass cls)
{
    (void)cls;
    m3g_vertex_buffer *vb = NULL;
    if (!m3gjni_check(env, m3g_vertex_buffer_create(&vb), "VertexBuffer.<init>", NULL)) {
        return 0;
    }
    return m3gjni_to_handle(vb);
}

JNIEXPORT jint JNICALL M3GJNI_FN(vertexBufferGetVertexCount)(JNIEnv *env, jclass cls,
                                                             jobject jvb)
{
    (void)cls;
    m3g_vertex_buffer *vb = m3gjni_vertex_buffer(env, jvb, "VertexBuffer.getVertexCount");
    return vb == NULL ? 0 : m3g_vertex_buffer_get_vertex_count(vb);
}

/* Copies up to 3 bias values (the most any array uses). */
static jsize load_bias(JNIEnv *env, jfloatArray bias, float out[3])
{
    jsize len = m3gjni_length(env, bias);
    jsize n = m3gjni_min(len, 3);
    if (n > 0) {
        (*env)->GetFloatArrayRegion(env, bias, 0, n, out);
    }
    return len;
}

JNIEXPORT void JNICALL M3GJNI_FN(vertexBufferSetPositions)(JNIEnv *env, jclass cls, jobject jvb,
                                                           jobject jva, jfloat scale,
                                                           jfloatArray bias)
{
    (void)cls;
    const char *where = "VertexBuffer.setPositions";
    m3g_vertex_buffer *vb = m3gjni_vertex_buffer(env, jvb, where);
    m3g_vertex_array *va = m3gjni_vertex_array(env, jva, where);
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    float b[3] = {0, 0, 0};
    jsize len = load_bias(env, bias, b);
    m3g_reason why;
    m3g_status s = m3g_vertex_buffer_set_positions_ex(vb, va, scale, bias == NULL ? NULL : b,
                                                      (int)m3gjni_min(len, 3), &why);
    m3gjni_check_why(env, s, why, where);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(vertexBufferGetPositions)(JNIEnv *env, jclass cls,
                                                              jobject jvb, jfloatArray sb)
{
    (void)cls;
    const char *where = "VertexBuffer.getPositions";
    m3g_vertex_buffer *vb = m3gjni_vertex_buffer(env, jvb, where);
    if (vb == NULL) {
        return NULL;
    }
    jsize len = m3gjni_length(env, sb);
    float out[4];
    m3g_vertex_array *va = NULL;
    m3g_reason why;
    m3g_status s = m3g_vertex_buffer_get_positions_ex(vb, sb == NULL ? NULL : out,
                                                      (int)m3gjni_min(len, 4), &va, &why);
    if (!m3gjni_check_why(env, s, why, where)) {
        return NULL;
    }
    if (sb != NULL && va != NULL) {
        (*env)->SetFloatArrayRegion(env, sb, 0, 4, out);
        if ((*env)->ExceptionCheck(env)) {
            return NULL;
        }
    }
    return m3gjni_peer(env, (m3g_object *)va);
}

JNIEXPORT void JNICALL M3GJNI_FN(vertexBufferSetNormals)(JNIEnv *env, jclass cls, jobject jvb,
                                                         jobject jva)
{
    (void)cls;
    const char *where = "VertexBuffer.setNormals";
    m3g_vertex_buffer *vb = m3gjni_vertex_buffer(env, jvb, where);
    m3g_vertex_array *va = m3gjni_vertex_array(env, jva, where);
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    m3g_reason why;
    m3g_status s = m3g_vertex_buffer_set_normals_ex(vb, va, &why);
    m3gjni_check_why(env, s, why, where);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(vertexBufferGetNormals)(JNIEnv *env, jclass cls, jobject jvb)
{
    (void)cls;
    m3g_vertex_buffer *vb = m3gjni_vertex_buffer(env, jvb, "VertexBuffer.getNormals");
    return vb == NULL ? NULL : m3gjni_peer(env, (m3g_object *)m3g_vertex_buffer_get_normals(vb));
}

JNIEXPORT void JNICALL M3GJNI_FN(vertexBufferSetColors)(JNIEnv *env, jclass cls, jobject jvb,
                                                        jobject jva)
{
    (void)cls;
    const char *where = "VertexBuffer.setColors";
    m3g_vertex_buffer *vb = m3gjni_vertex_buffer(env, jvb, where);
    m3g_vertex_array *va = m3gjni_vertex_array(env, jva, where);
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    m3g_reason why;
    m3g_status s = m3g_vertex_buffer_set_colors_ex(vb, va, &why);
    m3gjni_check_why(env, s, why, where);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(vertexBufferGetColors)(JNIEnv *env, jclass cls, jobject jvb)
{
    (void)cls;
    m3g_vertex_buffer *vb = m3gjni_vertex_buffer(env, jvb, "VertexBuffer.getColors");
    return vb == NULL ? NULL : m3gjni_peer(env, (m3g_object *)m3g_vertex_buffer_get_colors(vb));
}

JNIEXPORT void JNICALL M3GJNI_FN(vertexBufferSetTexCoords)(JNIEnv *env, jclass cls, jobject jvb,
                                                           jint unit, jobject jva, jfloat scale,
                                                           jfloatArray bias)
{
    (void)cls;
    const char *where = "VertexBuffer.setTexCoords";
    m3g_vertex_buffer *vb = m3gjni_vertex_buffer(env, jvb, where);
    m3g_vertex_array *va = m3gjni_vertex_array(env, jva, where);
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    float b[3] = {0, 0, 0};
    jsize len = load_bias(env, bias, b);
    m3g_reason why;
    m3g_status s = m3g_vertex_buffer_set_tex_coords_ex(
        vb, unit, va, scale, bias == NULL ? NULL : b, (int)m3gjni_min(len, 3), &why);
    m3gjni_check_why(env, s, why, where);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(vertexBufferGetTexCoords)(JNIEnv *env, jclass cls,
                                                              jobject jvb, jint unit,
                                                              jfloatArray sb)
{
    (void)cls;
    const char *where = "VertexBuffer.getTexCoords";
    m3g_vertex_buffer *vb = m3gjni_vertex_buffer(env, jvb, where);
    if (vb == NULL) {
        return NULL;
    }
    jsize len = m3gjni_length(env, sb);
    float out[4];
    m3g_vertex_array *va = NULL;
    m3g_reason why;
    m3g_status s = m3g_vertex_buffer_get_tex_coords_ex(vb, unit, sb == NULL ? NULL : out,
                                                       (int)m3gjni_min(len, 4), &va, &why);
    if (!m3gjni_check_why(env, s, why, where)) {
        return NULL;
    }
    if (sb != NULL && va != NULL) {
        (*env)->SetFloatArrayRegion(env, sb, 0, 1 + m3g_vertex_array_get_component_count(va),
                                    out);
        if ((*env)->ExceptionCheck(env)) {
            return NULL;
        }
    }
    return m3gjni_peer(env, (m3g_object *)va);
}

JNIEXPORT void JNICALL M3GJNI_FN(vertexBufferSetDefaultColor)(JNIEnv *env, jclass cls,
                                                              jobject jvb, jint argb)
{
    (void)cls;
    m3g_vertex_buffer *vb = m3gjni_vertex_buffer(env, jvb, "VertexBuffer.setDefaultColor");
    if (vb != NULL) {
        m3g_vertex_buffer_set_default_color(vb, (uint32_t)argb);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(vertexBufferGetDefaultColor)(JNIEnv *env, jclass cls,
                                                              jobject jvb)
{
    (void)cls;
    m3g_vertex_buffer *vb = m3gjni_vertex_buffer(env, jvb, "VertexBuffer.getDefaultColor");
    return vb == NULL ? 0 : (jint)m3g_vertex_buffer_get_default_color(vb);
}
