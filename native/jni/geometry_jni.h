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

/*
 * Checked downcasts of a peer's handle, with the contract of m3gjni_group:
 * a null peer gives NULL with no exception; a peer of the wrong class (a glue
 * bug) gives NULL with IllegalStateException pending.
 */
#define M3GJNI_GEOMETRY_CAST(type)                                                        \
    static inline m3g_##type *m3gjni_##type(JNIEnv *env, jobject peer, const char *where) \
    {                                                                                     \
        m3g_object *o = m3gjni_object(env, peer);                                         \
        if (o == NULL) {                                                                  \
            return NULL;                                                                  \
        }                                                                                 \
        m3g_##type *r = m3g_as_##type(o);                                                 \
        if (r == NULL) {                                                                  \
            m3gjni_throw_internal(env, where, "peer of an unexpected class");             \
        }                                                                                 \
        return r;                                                                         \
    }

M3GJNI_GEOMETRY_CAST(vertex_array)
M3GJNI_GEOMETRY_CAST(vertex_buffer)
M3GJNI_GEOMETRY_CAST(index_buffer)
M3GJNI_GEOMETRY_CAST(mesh)
M3GJNI_GEOMETRY_CAST(skinned_mesh)
M3GJNI_GEOMETRY_CAST(morphing_mesh)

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
    m3g_object **objs = (m3g_object **)malloc((size_t)(n > 0 ? n : 1) * sizeof *objs);
    if (objs == NULL) {
        m3gjni_throw_oom(env, where);
        return 0;
    }
    for (jsize i = 0; i < n; i++) {
        jobject e = (*env)->GetObjectArrayElement(env, array, i);
        if ((*env)->ExceptionCheck(env)) {
            free(objs);
            return 0;
        }
        objs[i] = m3gjni_object(env, e);
        if (e != NULL) {
            (*env)->DeleteLocalRef(env, e);
        }
        if ((*env)->ExceptionCheck(env)) {
            free(objs);
            return 0;
        }
    }
    *out = objs;
    *count = (int)n;
    return 1;
}

#endif
