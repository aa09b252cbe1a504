/* node_jni.c - natives of Node. */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

JNIEXPORT void JNICALL M3GJNI_FN(nodeSetAlphaFactor)(JNIEnv *env, jclass cls, jobject jn,
                                                     jfloat alpha)
{
    (void)cls;
    const char *where = "Node.setAlphaFactor";
    m3g_node *n = m3gjni_node(env, jn, where);
    if (n != NULL) {
        m3gjni_check(env, m3g_node_set_alpha_factor(n, alpha), where, "alpha %g is not in [0, 1]",
                     (double)alpha);
    }
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(nodeGetAlphaFactor)(JNIEnv *env, jclass cls, jobject jn)
{
    (void)cls;
    m3g_node *n = m3gjni_node(env, jn, "Node.getAlphaFactor");
    return n == NULL ? 0.0f : m3g_node_get_alpha_factor(n);
}

JNIEXPORT void JNICALL M3GJNI_FN(nodeSetRenderingEnable)(JNIEnv *env, jclass cls, jobject jn,
                                                         jboolean enable)
{
    (void)cls;
    m3g_node *n = m3gjni_node(env, jn, "Node.setRenderingEnable");
    if (n != NULL) {
        m3g_node_set_rendering_enable(n, enable ? 1 : 0);
    }
}

JNIEXPORT jboolean JNICALL M3GJNI_FN(nodeIsRenderingEnabled)(JNIEnv *env, jclass cls,
                                                             jobject jn)
{
    (void)cls;
    m3g_node *n = m3gjni_node(env, jn, "Node.isRenderingEnabled");
    return n != NULL && m3g_node_is_rendering_enabled(n) ? JNI_TRUE : JNI_FALSE;
}

JNIEXPORT void JNICALL M3GJNI_FN(nodeSetPickingEnable)(JNIEnv *env, jclass cls, jobject jn,
                                                       jboolean enable)
{
    (void)cls;
    m3g_node *n = m3gjni_node(env, jn, "Node.setPickingEnable");
    if (n != NULL) {
        m3g_node_set_picking_enable(n, enable ? 1 : 0);
    }
}

JNIEXPORT jboolean JNICALL M3GJNI_FN(nodeIsPickingEnabled)(JNIEnv *env, jclass cls, jobject jn)
{
    (void)cls;
    m3g_node *n = m3gjni_node(env, jn, "Node.isPickingEnabled");
    return n != NULL && m3g_node_is_picking_enabled(n) ? JNI_TRUE : JNI_FALSE;
}

JNIEXPORT void JNICALL M3GJNI_FN(nodeSetScope)(JNIEnv *env, jclass cls, jobject jn, jint scope)
{
    (void)cls;
    m3g_node *n = m3gjni_node(env, jn, "Node.setScope");
    if (n != NULL) {
        m3g_node_set_scope(n, scope);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(nodeGetScope)(JNIEnv *env, jclass cls, jobject jn)
{
    (void)cls;
    m3g_node *n = m3gjni_node(env, jn, "Node.getScope");
    return n == NULL ? 0 : m3g_node_get_scope(n);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(nodeGetParent)(JNIEnv *env, jclass cls, jobject jn)
{
    (void)cls;
    m3g_node *n = m3gjni_node(env, jn, "Node.getParent");
    return n == NULL ? NULL : m3gjni_peer(env, M3G_OBJECT(m3g_node_get_parent(n)));
}

JNIEXPORT jboolean JNICALL M3GJNI_FN(nodeGetTransformTo)(JNIEnv *env, jclass cls, jobject jn,
                                                         jobject jtarget, jfloatArray m)
{
    (void)cls;
    const char *where = "Node.getTransformTo";
    m3g_node *n = m3gjni_node(env, jn, where);
    m3g_node *target = m3gjni_node(env, jtarget, where);
    if ((*env)->ExceptionCheck(env)) {
        return JNI_FALSE;
    }
    m3g_transform out;
    int found = 0;
    m3g_status s = m3g_node_get_transform_to(n, target, m == NULL ? NULL : &out, &found);
    const char *detail = s == M3G_ARITHMETIC     ? "a transform on the path to the target is singular"
                         : s != M3G_NULL_POINTER ? NULL
                         : target == NULL        ? "target is null"
                                                 : "transform is null";
    if (!m3gjni_check(env, s, where, detail == NULL ? NULL : "%s", detail)) {
        return JNI_FALSE;
    }
    if (!found) {
        return JNI_FALSE; /* no common ancestor: the Transform is left unchanged */
    }
    return m3gjni_store_matrix(env, m, &out) ? JNI_TRUE : JNI_FALSE;
}
