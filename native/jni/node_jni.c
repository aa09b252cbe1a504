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

/* ---- alignment ------------------------------------------------------------ */

JNIEXPORT void JNICALL M3GJNI_FN(nodeSetAlignment)(JNIEnv *env, jclass cls, jobject jn,
                                                   jobject jzref, jint ztarget, jobject jyref,
                                                   jint ytarget)
{
    (void)cls;
    const char *where = "Node.setAlignment";
    m3g_node *n = m3gjni_node(env, jn, where);
    m3g_node *zref = m3gjni_node(env, jzref, where);
    m3g_node *yref = m3gjni_node(env, jyref, where);
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    m3g_status s = m3g_node_set_alignment(n, zref, ztarget, yref, ytarget);
    const char *detail = (ztarget < M3G_NONE || ztarget > M3G_Z_AXIS || ytarget < M3G_NONE ||
                          ytarget > M3G_Z_AXIS)
                             ? "a target is not NONE, ORIGIN, X_AXIS, Y_AXIS or Z_AXIS"
                         : (zref == n || yref == n) ? "a node cannot be its own reference"
                                                    : "the same reference and target for both axes";
    m3gjni_check(env, s, where, "%s", detail);
}

JNIEXPORT void JNICALL M3GJNI_FN(nodeAlign)(JNIEnv *env, jclass cls, jobject jn, jobject jref)
{
    (void)cls;
    const char *where = "Node.align";
    m3g_node *n = m3gjni_node(env, jn, where);
    m3g_node *ref = m3gjni_node(env, jref, where);
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    m3g_status s = m3g_node_align(n, ref);
    const char *detail = s == M3G_INVALID_VALUE ? "the reference is in another scene graph"
                         : s == M3G_INVALID_OPERATION
                             ? "an alignment reference is below its node, in another scene "
                               "graph, or missing"
                         : s == M3G_ARITHMETIC ? "a transform to a reference is singular"
                                               : NULL;
    m3gjni_check(env, s, where, detail == NULL ? NULL : "%s", detail);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(nodeGetAlignmentReference)(JNIEnv *env, jclass cls,
                                                               jobject jn, jint axis)
{
    (void)cls;
    const char *where = "Node.getAlignmentReference";
    m3g_node *n = m3gjni_node(env, jn, where);
    if (n == NULL) {
        return NULL;
    }
    m3g_node *ref = NULL;
    if (!m3gjni_check(env, m3g_node_get_alignment_reference(n, axis, &ref), where,
                      "axis %d is not Y_AXIS or Z_AXIS", (int)axis)) {
        return NULL;
    }
    return m3gjni_peer(env, M3G_OBJECT(ref));
}

JNIEXPORT jint JNICALL M3GJNI_FN(nodeGetAlignmentTarget)(JNIEnv *env, jclass cls, jobject jn,
                                                         jint axis)
{
    (void)cls;
    const char *where = "Node.getAlignmentTarget";
    m3g_node *n = m3gjni_node(env, jn, where);
    if (n == NULL) {
        return 0;
    }
    int target = 0;
    if (!m3gjni_check(env, m3g_node_get_alignment_target(n, axis, &target), where,
                      "axis %d is not Y_AXIS or Z_AXIS", (int)axis)) {
        return 0;
    }
    return target;
}
