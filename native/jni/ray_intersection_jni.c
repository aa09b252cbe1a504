/* ray_intersection_jni.c - natives of RayIntersection (its values live in a
 * float[] of the layout in nodes_jni.h). */
#include "nodes_jni.h"

JNIEXPORT jint JNICALL M3GJNI_FN(rayIntersectionSize)(JNIEnv *env, jclass cls)
{
    (void)env;
    (void)cls;
    return NODESJNI_RI_SIZE;
}

JNIEXPORT void JNICALL M3GJNI_FN(rayIntersectionInit)(JNIEnv *env, jclass cls, jfloatArray data)
{
    (void)cls;
    m3g_ray_intersection ri;
    m3g_ray_intersection_init(&ri);
    nodesjni_store_ri(env, data, &ri);
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(rayIntersectionGetDistance)(JNIEnv *env, jclass cls,
                                                               jfloatArray data)
{
    (void)cls;
    m3g_ray_intersection ri;
    return nodesjni_load_ri(env, data, &ri) ? m3g_ray_intersection_get_distance(&ri) : 0.0f;
}

JNIEXPORT jint JNICALL M3GJNI_FN(rayIntersectionGetSubmeshIndex)(JNIEnv *env, jclass cls,
                                                                 jfloatArray data)
{
    (void)cls;
    m3g_ray_intersection ri;
    return nodesjni_load_ri(env, data, &ri) ? m3g_ray_intersection_get_submesh_index(&ri) : 0;
}

/* axis 0, 1, 2: x, y, z */
JNIEXPORT jfloat JNICALL M3GJNI_FN(rayIntersectionGetNormal)(JNIEnv *env, jclass cls,
                                                             jfloatArray data, jint axis)
{
    (void)cls;
    m3g_ray_intersection ri;
    if (!nodesjni_load_ri(env, data, &ri)) {
        return 0.0f;
    }
    return axis == 0   ? m3g_ray_intersection_get_normal_x(&ri)
           : axis == 1 ? m3g_ray_intersection_get_normal_y(&ri)
                       : m3g_ray_intersection_get_normal_z(&ri);
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(rayIntersectionGetTexture)(JNIEnv *env, jclass cls,
                                                              jfloatArray data, jint index,
                                                              jboolean t)
{
    (void)cls;
    const char *where = t ? "RayIntersection.getTextureT" : "RayIntersection.getTextureS";
    m3g_ray_intersection ri;
    float v = 0.0f;
    if (!nodesjni_load_ri(env, data, &ri)) {
        return 0.0f;
    }
    m3g_status s = t ? m3g_ray_intersection_get_texture_t(&ri, index, &v)
                     : m3g_ray_intersection_get_texture_s(&ri, index, &v);
    m3gjni_check(env, s, where, "index %d, texture units %d", (int)index,
                 M3G_NUM_TEXTURE_UNITS);
    return v;
}

JNIEXPORT void JNICALL M3GJNI_FN(rayIntersectionGetRay)(JNIEnv *env, jclass cls,
                                                        jfloatArray data, jfloatArray out)
{
    (void)cls;
    const char *where = "RayIntersection.getRay";
    m3g_ray_intersection ri;
    float v[6];
    if (!nodesjni_load_ri(env, data, &ri)) {
        return;
    }
    jsize len = m3gjni_length(env, out);
    m3g_status s = m3g_ray_intersection_get_ray(&ri, out == NULL ? NULL : v,
                                                (int)m3gjni_min(len, 6));
    if (m3gjni_check(env, s, where, out == NULL ? "ray is null" : "ray length %d < 6",
                     (int)len)) {
        (*env)->SetFloatArrayRegion(env, out, 0, 6, v);
    }
}
