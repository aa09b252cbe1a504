/* world_jni.c - natives of World. */
#include "nodes_jni.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(worldCreate)(JNIEnv *env, jclass cls)
{
    (void)cls;
    m3g_world *w = NULL;
    if (!m3gjni_check(env, m3g_world_create(&w), "World.<init>", NULL)) {
        return 0;
    }
    return m3gjni_to_handle(w);
}

JNIEXPORT void JNICALL M3GJNI_FN(worldSetActiveCamera)(JNIEnv *env, jclass cls, jobject jw,
                                                       jobject jcamera)
{
    (void)cls;
    const char *where = "World.setActiveCamera";
    m3g_world *w = m3g_as_world(m3gjni_object(env, jw));
    m3g_camera *c = m3gjni_camera(env, jcamera, where);
    if (nodesjni_failed(env)) {
        return;
    }
    if (w == NULL) {
        m3gjni_throw_internal(env, where, "peer of an unexpected class");
        return;
    }
    m3gjni_check(env, m3g_world_set_active_camera(w, c), where, "camera is null");
}

JNIEXPORT jobject JNICALL M3GJNI_FN(worldGetActiveCamera)(JNIEnv *env, jclass cls, jobject jw)
{
    (void)cls;
    m3g_world *w = m3g_as_world(m3gjni_object(env, jw));
    if (w == NULL) {
        if (!nodesjni_failed(env)) {
            m3gjni_throw_internal(env, "World.getActiveCamera", "peer of an unexpected class");
        }
        return NULL;
    }
    return m3gjni_peer(env, M3G_OBJECT(m3g_world_get_active_camera(w)));
}

JNIEXPORT void JNICALL M3GJNI_FN(worldSetBackground)(JNIEnv *env, jclass cls, jobject jw,
                                                     jobject jbackground)
{
    (void)cls;
    const char *where = "World.setBackground";
    m3g_world *w = m3g_as_world(m3gjni_object(env, jw));
    m3g_background *b = m3gjni_background(env, jbackground, where);
    if (nodesjni_failed(env)) {
        return;
    }
    if (w == NULL) {
        m3gjni_throw_internal(env, where, "peer of an unexpected class");
        return;
    }
    m3gjni_check(env, m3g_world_set_background(w, b), where, NULL);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(worldGetBackground)(JNIEnv *env, jclass cls, jobject jw)
{
    (void)cls;
    m3g_world *w = m3g_as_world(m3gjni_object(env, jw));
    if (w == NULL) {
        if (!nodesjni_failed(env)) {
            m3gjni_throw_internal(env, "World.getBackground", "peer of an unexpected class");
        }
        return NULL;
    }
    return m3gjni_peer(env, M3G_OBJECT(m3g_world_get_background(w)));
}
