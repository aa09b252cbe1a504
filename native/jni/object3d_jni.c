/* object3d_jni.c - natives of Object3D (tracks, animate, find, references,
 * duplicate, user ID and user object). */
#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

#include <stdlib.h>

JNIEXPORT void JNICALL M3GJNI_FN(object3dAddAnimationTrack)(JNIEnv *env, jclass cls, jobject jo,
                                                            jobject jt)
{
    (void)cls;
    const char *where = "Object3D.addAnimationTrack";
    m3g_object *o = m3gjni_object(env, jo);
    m3g_animation_track *t = m3gjni_animation_track(env, jt, where);
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    m3g_reason why;
    m3g_status s = m3g_object_add_animation_track_ex(o, t, &why);
    m3gjni_check_why(env, s, why, where);
}

JNIEXPORT void JNICALL M3GJNI_FN(object3dRemoveAnimationTrack)(JNIEnv *env, jclass cls,
                                                               jobject jo, jobject jt)
{
    (void)cls;
    m3g_object *o = m3gjni_object(env, jo);
    m3g_animation_track *t = m3gjni_animation_track(env, jt, "Object3D.removeAnimationTrack");
    if ((*env)->ExceptionCheck(env)) {
        return;
    }
    m3g_object_remove_animation_track(o, t);
}

JNIEXPORT jint JNICALL M3GJNI_FN(object3dGetAnimationTrackCount)(JNIEnv *env, jclass cls,
                                                                 jobject jo)
{
    (void)cls;
    m3g_object *o = m3gjni_object(env, jo);
    return o == NULL ? 0 : m3g_object_get_animation_track_count(o);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(object3dGetAnimationTrack)(JNIEnv *env, jclass cls,
                                                               jobject jo, jint index)
{
    (void)cls;
    m3g_object *o = m3gjni_object(env, jo);
    if (o == NULL) {
        return NULL;
    }
    m3g_animation_track *t = NULL;
    m3g_reason why;
    m3g_status s = m3g_object_get_animation_track_ex(o, index, &t, &why);
    if (!m3gjni_check_why(env, s, why, "Object3D.getAnimationTrack")) {
        return NULL;
    }
    return m3gjni_peer(env, M3G_OBJECT(t));
}

JNIEXPORT jint JNICALL M3GJNI_FN(object3dAnimate)(JNIEnv *env, jclass cls, jobject jo,
                                                  jint world_time)
{
    (void)cls;
    m3g_object *o = m3gjni_object(env, jo);
    if (o == NULL) {
        return 0;
    }
    int32_t validity = 0;
    m3g_reason why;
    m3g_status s = m3g_object_animate_ex(o, world_time, &validity, &why);
    if (!m3gjni_check_why(env, s, why, "Object3D.animate")) {
        return 0;
    }
    return validity;
}

JNIEXPORT jobject JNICALL M3GJNI_FN(object3dDuplicate)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_object *o = m3gjni_object(env, jo);
    if (o == NULL) {
        return NULL;
    }
    m3g_object *copy = NULL;
    m3g_status s = m3g_object_duplicate(o, &copy);
    if (!m3gjni_check(env, s, "Object3D.duplicate", NULL)) {
        return NULL;
    }
    /* A user-object retain hook that ran out of memory may have left an
     * exception; the copy is still dropped below. */
    jobject peer = (*env)->ExceptionCheck(env) ? NULL : m3gjni_peer(env, copy);
    m3g_object_unref(copy); /* the peer holds its own reference */
    return peer;
}

JNIEXPORT jobject JNICALL M3GJNI_FN(object3dFind)(JNIEnv *env, jclass cls, jobject jo,
                                                  jint user_id)
{
    (void)cls;
    m3g_object *o = m3gjni_object(env, jo);
    m3g_object *found = NULL;
    /* Out of memory must not read as "not found" (null). */
    if (o == NULL ||
        !m3gjni_check(env, m3g_object_find(o, user_id, &found), "Object3D.find", NULL)) {
        return NULL;
    }
    return m3gjni_peer(env, found);
}

JNIEXPORT jint JNICALL M3GJNI_FN(object3dGetReferences)(JNIEnv *env, jclass cls, jobject jo,
                                                        jobjectArray jrefs)
{
    (void)cls;
    const char *where = "Object3D.getReferences";
    m3g_object *o = m3gjni_object(env, jo);
    if (o == NULL) {
        return 0;
    }
    int count = 0;
    if (!m3gjni_check(env, m3g_object_get_references(o, NULL, 0, &count), where, NULL)) {
        return 0;
    }
    if (jrefs == NULL) {
        return count;
    }
    jsize len = (*env)->GetArrayLength(env, jrefs);
    /* Room for every reference even when the array is too short, so the
     * core (not the glue) decides the short-array error. */
    m3g_object *small[16];
    m3g_object **refs = small;
    if (count > (int)(sizeof small / sizeof small[0])) {
        refs = m3gjni_malloc((size_t)count * sizeof *refs);
        if (refs == NULL) {
            m3gjni_throw_oom(env, where);
            return 0;
        }
    }
    int filled = 0;
    m3g_reason why;
    m3g_status s =
        m3g_object_get_references_ex(o, refs, len < count ? (int)len : count, &filled, &why);
    if (m3gjni_check_why(env, s, why, where)) {
        /* Borrowed pointers: every one is held by o, which this call's
         * receiver keeps alive, and peer creation never frees objects. */
        for (int i = 0; i < filled && i < count; i++) {
            jobject p = m3gjni_peer(env, refs[i]);
            if (p == NULL) {
                break; /* exception pending */
            }
            (*env)->SetObjectArrayElement(env, jrefs, i, p); /* may raise ArrayStoreException */
            (*env)->DeleteLocalRef(env, p);
            if ((*env)->ExceptionCheck(env)) {
                break;
            }
        }
    }
    if (refs != small) {
        m3gjni_free(refs);
    }
    return (*env)->ExceptionCheck(env) ? 0 : filled;
}

JNIEXPORT jint JNICALL M3GJNI_FN(object3dGetUserID)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_object *o = m3gjni_object(env, jo);
    return o == NULL ? 0 : m3g_object_get_user_id(o);
}

JNIEXPORT void JNICALL M3GJNI_FN(object3dSetUserID)(JNIEnv *env, jclass cls, jobject jo, jint id)
{
    (void)cls;
    m3g_object *o = m3gjni_object(env, jo);
    if (o != NULL) {
        m3g_object_set_user_id(o, id);
    }
}

JNIEXPORT jobject JNICALL M3GJNI_FN(object3dGetUserObject)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_object *o = m3gjni_object(env, jo);
    if (o == NULL) {
        return NULL;
    }
    jobject user = (jobject)m3g_object_get_user_object(o);
    return user == NULL ? NULL : (*env)->NewLocalRef(env, user);
}

JNIEXPORT void JNICALL M3GJNI_FN(object3dSetUserObject)(JNIEnv *env, jclass cls, jobject jo,
                                                        jobject user)
{
    (void)cls;
    /* The core owns the global ref from here on and frees it through the
     * release hook (on replacement and on destruction). */
    m3g_object *o = m3gjni_object(env, jo);
    if (o == NULL) {
        return;
    }
    jobject ref = NULL;
    if (user != NULL) {
        ref = (*env)->NewGlobalRef(env, user);
        if (ref == NULL) {
            m3gjni_throw_oom(env, "Object3D.setUserObject");
            return;
        }
    }
    m3g_object_set_user_object(o, (void *)ref);
}
