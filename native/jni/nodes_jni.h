/*
 * nodes_jni.h - helpers shared by the JNI glue of Camera, Light, Sprite3D,
 * RayIntersection, Group.pick and World's camera/background accessors.
 */
#ifndef M3G_NODES_JNI_H
#define M3G_NODES_JNI_H

#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

/* Checked downcasts: m3gjni_camera etc., from m3g_jni_peer.h. */

/* 1 when an exception is pending (an argument was refused). */
static inline int nodesjni_failed(JNIEnv *env)
{
    return (*env)->ExceptionCheck(env) ? 1 : 0;
}

/*
 * RayIntersection keeps its values in a float[] of this layout (the
 * intersected node is a Java field, never stored here):
 *   [0] distance, [1] submesh index,
 *   [2 .. 2+U-1] s per texture unit, [2+U .. 2+2U-1] t per unit,
 *   then the normal (3), then the ray: origin (3), direction (3),
 * with U = M3G_NUM_TEXTURE_UNITS. The Java class sizes its array with
 * rayIntersectionSize().
 */
enum {
    NODESJNI_RI_DISTANCE = 0,
    NODESJNI_RI_SUBMESH = 1,
    NODESJNI_RI_S = 2,
    NODESJNI_RI_T = NODESJNI_RI_S + M3G_NUM_TEXTURE_UNITS,
    NODESJNI_RI_NORMAL = NODESJNI_RI_T + M3G_NUM_TEXTURE_UNITS,
    NODESJNI_RI_RAY = NODESJNI_RI_NORMAL + 3,
    NODESJNI_RI_SIZE = NODESJNI_RI_RAY + 6
};

/* data -> *ri (intersected NULL). A failure leaves an exception pending and
 * returns 0 (the array is always created by RayIntersection, so only a JVM
 * error can fail here). */
static inline int nodesjni_load_ri(JNIEnv *env, jfloatArray data, m3g_ray_intersection *ri)
{
    float v[NODESJNI_RI_SIZE];
    int i;
    (*env)->GetFloatArrayRegion(env, data, 0, NODESJNI_RI_SIZE, v);
    if ((*env)->ExceptionCheck(env)) {
        return 0;
    }
    ri->intersected = NULL;
    ri->distance = v[NODESJNI_RI_DISTANCE];
    ri->submesh_index = (int)v[NODESJNI_RI_SUBMESH];
    for (i = 0; i < M3G_NUM_TEXTURE_UNITS; i++) {
        ri->s[i] = v[NODESJNI_RI_S + i];
        ri->t[i] = v[NODESJNI_RI_T + i];
    }
    for (i = 0; i < 3; i++) {
        ri->normal[i] = v[NODESJNI_RI_NORMAL + i];
    }
    for (i = 0; i < 6; i++) {
        ri->ray[i] = v[NODESJNI_RI_RAY + i];
    }
    return 1;
}

/* *ri -> data (all but the intersected node). Returns 0 with an exception
 * pending on failure. */
static inline int nodesjni_store_ri(JNIEnv *env, jfloatArray data, const m3g_ray_intersection *ri)
{
    float v[NODESJNI_RI_SIZE];
    int i;
    v[NODESJNI_RI_DISTANCE] = ri->distance;
    v[NODESJNI_RI_SUBMESH] = (float)ri->submesh_index;
    for (i = 0; i < M3G_NUM_TEXTURE_UNITS; i++) {
        v[NODESJNI_RI_S + i] = ri->s[i];
        v[NODESJNI_RI_T + i] = ri->t[i];
    }
    for (i = 0; i < 3; i++) {
        v[NODESJNI_RI_NORMAL + i] = ri->normal[i];
    }
    for (i = 0; i < 6; i++) {
        v[NODESJNI_RI_RAY + i] = ri->ray[i];
    }
    (*env)->SetFloatArrayRegion(env, data, 0, NODESJNI_RI_SIZE, v);
    return !(*env)->ExceptionCheck(env);
}

#endif
