/* group_jni.c - natives of Group. */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(groupCreate)(JNIEnv *env, jclass cls)
{
    (void)cls;
    m3g_group *g = NULL;
    if (!m3gjni_check(env, m3g_group_create(&g), "Group.<init>", NULL)) {
        return 0;
    }
    return m3gjni_to_handle(g);
}

/* Explains an addChild refusal; only runs after the core said no. */
static const char *add_child_reason(m3g_group *g, m3g_node *child)
{
    if (child == NULL) {
        return "child is null";
    }
    if (M3G_OBJECT(child) == M3G_OBJECT(g)) {
        return "a group cannot be its own child";
    }
    if (m3g_as_world(M3G_OBJECT(child)) != NULL) {
        return "a World cannot be a child";
    }
    if (m3g_node_get_parent(child) != NULL) {
        return "child already has another parent";
    }
    return "child is an ancestor of this group";
}

JNIEXPORT void JNICALL M3GJNI_FN(groupAddChild)(JNIEnv *env, jclass cls, jobject jg,
                                                jobject jchild)
{
    (void)cls;
    const char *where = "Group.addChild";
    m3g_group *g = m3gjni_group(env, jg, where);
    m3g_node *child = m3gjni_node(env, jchild, where);
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    m3g_status s = m3g_group_add_child(g, child);
    if (s == M3G_INVALID_VALUE || s == M3G_NULL_POINTER) {
        m3gjni_check(env, s, where, "%s", add_child_reason(g, child));
    } else {
        m3gjni_check(env, s, where, NULL);
    }
}

JNIEXPORT void JNICALL M3GJNI_FN(groupRemoveChild)(JNIEnv *env, jclass cls, jobject jg,
                                                   jobject jchild)
{
    (void)cls;
    const char *where = "Group.removeChild";
    m3g_group *g = m3gjni_group(env, jg, where);
    m3g_node *child = m3gjni_node(env, jchild, where);
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    m3gjni_check(env, m3g_group_remove_child(g, child), where, NULL);
}

JNIEXPORT jint JNICALL M3GJNI_FN(groupGetChildCount)(JNIEnv *env, jclass cls, jobject jg)
{
    (void)cls;
    m3g_group *g = m3gjni_group(env, jg, "Group.getChildCount");
    return g == NULL ? 0 : m3g_group_get_child_count(g);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(groupGetChild)(JNIEnv *env, jclass cls, jobject jg,
                                                   jint index)
{
    (void)cls;
    const char *where = "Group.getChild";
    m3g_group *g = m3gjni_group(env, jg, where);
    if (g == NULL) {
        return NULL;
    }
    m3g_node *child = NULL;
    if (!m3gjni_check(env, m3g_group_get_child(g, index, &child), where,
                      "index %d, child count %d", (int)index, m3g_group_get_child_count(g))) {
        return NULL;
    }
    return m3gjni_peer(env, M3G_OBJECT(child));
}
