/* world_jni.c - natives of World (camera and background come with their classes). */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"

JNIEXPORT jlong JNICALL M3GJNI_FN(worldCreate)(JNIEnv *env, jclass cls)
{
    (void)cls;
    m3g_world *w = NULL;
    if (!m3gjni_check(env, m3g_world_create(&w), "World.<init>", NULL)) {
        return 0;
    }
    return m3gjni_to_handle(w);
}
