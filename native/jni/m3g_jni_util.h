/* m3g_jni_util.h - small array helpers shared by the *_jni.c files. */
#ifndef M3G_JNI_UTIL_H
#define M3G_JNI_UTIL_H

#include <jni.h>
#include <m3g/m3g.h>

/* Length of a Java array, 0 for null. */
static inline jsize m3gjni_length(JNIEnv *env, jarray a)
{
    return a == NULL ? 0 : (*env)->GetArrayLength(env, a);
}

static inline jsize m3gjni_min(jsize a, jsize b)
{
    return a < b ? a : b;
}

/*
 * A Transform's internal float[16] <-> m3g_transform. The arrays are created
 * by Transform itself (always 16 long); a failure leaves an exception pending
 * and returns 0.
 */
static inline int m3gjni_load_matrix(JNIEnv *env, jfloatArray m, m3g_transform *t)
{
    (*env)->GetFloatArrayRegion(env, m, 0, 16, t->m);
    return !(*env)->ExceptionCheck(env);
}

static inline int m3gjni_store_matrix(JNIEnv *env, jfloatArray m, const m3g_transform *t)
{
    (*env)->SetFloatArrayRegion(env, m, 0, 16, t->m);
    return !(*env)->ExceptionCheck(env);
}

#endif
