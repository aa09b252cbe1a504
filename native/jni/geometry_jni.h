/*
 * geometry_jni.h - helpers shared by the JNI glue of the geometry classes
 * (VertexArray, VertexBuffer, IndexBuffer, TriangleStripArray, Mesh,
 * SkinnedMesh, MorphingMesh, and Transform.transform(VertexArray, ...)).
 */
#ifndef M3G_GEOMETRY_JNI_H
#define M3G_GEOMETRY_JNI_H

#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

#include <stdlib.h>

/* Checked downcasts: m3gjni_vertex_array etc., from m3g_jni_peer.h. */

/*
 * The native objects of a Java array of peers. A null array gives *out NULL
 * and *count 0; otherwise *out (release with free) holds *count entries, NULL
 * for null elements (never a NULL block, even for an empty array). Returns 0
 * with an exception pending on failure (out of memory, a peer without a
 * native object).
 */
static inline int m3gjni_peer_array(JNIEnv *env, jobjectArray array, m3g_object ***out,
                                    int *count, const char *where)
{
    *out = NULL;
    *count = 0;
    if (array == NULL) {
        return 1;
    }
    jsize n = (*env)->GetArrayLength(env, array);
    m3g_object **objs = (m3g_object **)m3gjni_malloc((size_t)(n > 0 ? n : 1) * sizeof *objs);
    if (objs == NULL) {
        m3gjni_throw_oom(env, where);
        return 0;
    }
    for (jsize i = 0; i < n; i++) {
        jobject e = (*env)->GetObjectArrayElement(env, array, i);
        if ((*env)->ExceptionCheck(env)) {
            m3gjni_free(objs);
            return 0;
        }
        objs[i] = m3gjni_object(env, e);
        if (e != NULL) {
            (*env)->DeleteLocalRef(env, e);
        }
        if ((*env)->ExceptionCheck(env)) {
            m3gjni_free(objs);
            return 0;
        }
    }
    *out = objs;
    *count = (int)n;
    return 1;
}

#endif
