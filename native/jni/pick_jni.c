/* pick_jni.c - natives of Group.pick (both forms). A RayIntersection is
 * passed as its float[] (nodes_jni.h), or null; the intersected node is
 * returned (null: no hit) and stored by the Java side. */
#include "nodes_jni.h"

/* Fills data from ri after a hit; returns the intersected node's peer. */
static jobject finish(JNIEnv *env, m3g_status s, int hit, const m3g_ray_intersection *ri,
                      jfloatArray data, const char *where, const char *detail)
{
    if (!m3gjni_check(env, s, where, detail == NULL ? NULL : "%s", detail) || !hit) {
        return NULL;
    }
    if (data != NULL && !nodesjni_store_ri(env, data, ri)) {
        return NULL;
    }
    return m3gjni_peer(env, M3G_OBJECT(ri->intersected));
}

static const char *pick_detail(m3g_status s)
{
    switch (s) {
    case M3G_INVALID_OPERATION:
        return "a Mesh to pick has no positions, indices past its vertices, or cannot be "
               "deformed";
    default:
        return NULL;
    }
}

JNIEXPORT jobject JNICALL M3GJNI_FN(groupPickRay)(JNIEnv *env, jclass cls, jobject jg,
                                                  jint scope, jfloat ox, jfloat oy, jfloat oz,
                                                  jfloat dx, jfloat dy, jfloat dz,
                                                  jfloatArray data)
{
    (void)cls;
    const char *where = "Group.pick";
    m3g_group *g = m3gjni_group(env, jg, where);
    if (g == NULL) {
        return NULL;
    }
    m3g_ray_intersection ri;
    if (data != NULL && !nodesjni_load_ri(env, data, &ri)) {
        return NULL;
    }
    int hit = 0;
    m3g_status s = m3g_group_pick_ray(g, scope, ox, oy, oz, dx, dy, dz, &ri, &hit);
    return finish(env, s, hit, &ri, data, where,
                  s == M3G_INVALID_VALUE ? "the ray direction is (0, 0, 0)" : pick_detail(s));
}

JNIEXPORT jobject JNICALL M3GJNI_FN(groupPickCamera)(JNIEnv *env, jclass cls, jobject jg,
                                                     jint scope, jfloat x, jfloat y,
                                                     jobject jcamera, jfloatArray data)
{
    (void)cls;
    const char *where = "Group.pick";
    m3g_group *g = m3gjni_group(env, jg, where);
    m3g_camera *c = m3gjni_camera(env, jcamera, where);
    if (nodesjni_failed(env) || g == NULL) {
        return NULL;
    }
    m3g_ray_intersection ri;
    if (data != NULL && !nodesjni_load_ri(env, data, &ri)) {
        return NULL;
    }
    int hit = 0;
    m3g_status s = m3g_group_pick_camera(g, scope, x, y, c, &ri, &hit);
    const char *detail =
        s == M3G_NULL_POINTER ? "camera is null"
        : s == M3G_ARITHMETIC ? "the camera's projection or transform cannot be inverted"
        : s == M3G_INVALID_OPERATION
            ? "the camera is not in this group's scene graph, or a Mesh to pick has no "
              "positions, indices past its vertices, or cannot be deformed"
            : NULL;
    return finish(env, s, hit, &ri, data, where, detail);
}
