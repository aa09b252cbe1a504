/* triangle_strip_array_jni.c - natives of TriangleStripArray (the constructors). */
#include "geometry_jni.h"

/* A copy of a Java int[] (NULL for null; *len its length). Returns 0 with an
 * exception pending on failure. */
static int load_ints(JNIEnv *env, jintArray a, int32_t **out, jsize *len, const char *where)
{
    *out = NULL;
    *len = m3gjni_length(env, a);
    if (a == NULL) {
        return 1;
    }
    *out = (int32_t *)m3gjni_malloc((size_t)(*len > 0 ? *len : 1) * sizeof **out);
    if (*out == NULL) {
        m3gjni_throw_oom(env, where);
        return 0;
    }
    if (*len > 0) {
        (*env)->GetIntArrayRegion(env, a, 0, *len, (jint *)*out);
    }
    return !(*env)->ExceptionCheck(env);
}

JNIEXPORT jlong JNICALL M3GJNI_FN(triangleStripArrayCreateImplicit)(JNIEnv *env, jclass cls,
                                                                    jint first,
                                                                    jintArray jlengths)
{
    (void)cls;
    const char *where = "TriangleStripArray.<init>";
    int32_t *lengths;
    jsize count;
    if (!load_ints(env, jlengths, &lengths, &count, where)) {
        m3gjni_free(lengths);
        return 0;
    }
    m3g_triangle_strip_array *t = NULL;
    m3g_reason why;
    m3g_status s =
        m3g_triangle_strip_array_create_implicit_ex(first, lengths, (int)count, &t, &why);
    m3gjni_check_why(env, s, why, where);
    m3gjni_free(lengths);
    return m3gjni_to_handle(t);
}

JNIEXPORT jlong JNICALL M3GJNI_FN(triangleStripArrayCreateExplicit)(JNIEnv *env, jclass cls,
                                                                    jintArray jindices,
                                                                    jintArray jlengths)
{
    (void)cls;
    const char *where = "TriangleStripArray.<init>";
    int32_t *lengths = NULL, *indices = NULL;
    jsize count, index_count;
    if (!load_ints(env, jlengths, &lengths, &count, where) ||
        !load_ints(env, jindices, &indices, &index_count, where)) {
        m3gjni_free(lengths);
        m3gjni_free(indices);
        return 0;
    }
    m3g_triangle_strip_array *t = NULL;
    m3g_reason why;
    m3g_status s = m3g_triangle_strip_array_create_explicit_ex(
        indices, (int)index_count, lengths, (int)count, &t, &why);
    m3gjni_check_why(env, s, why, where);
    m3gjni_free(lengths);
    m3gjni_free(indices);
    return m3gjni_to_handle(t);
}
