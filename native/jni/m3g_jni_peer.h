/*
 * m3g_jni_peer.h - Java peer identity, handles and user-object hooks.
 *
 * Ownership: every Java peer holds one counted reference to its native
 * object. The object's peer slot holds a JNI weak global reference to the
 * peer (owned by that peer's reclamation record, deleted when the peer is
 * released), so the glue can return the same Java object for the same native
 * object for as long as the peer is reachable.
 */
#ifndef M3G_JNI_PEER_H
#define M3G_JNI_PEER_H

#include <jni.h>
#include <m3g/m3g.h>

#define M3GJNI_FN(name) Java_javax_microedition_m3g_Native_##name

/* The native object of a peer: NULL for a null peer (no exception), or NULL
 * with IllegalStateException pending for a peer that has none. */
m3g_object *m3gjni_object(JNIEnv *env, jobject peer);

/*
 * The Java peer of obj as a new local reference: the existing one if it is
 * still alive, else a new peer of the Java class matching obj's class.
 * NULL for a NULL obj (no exception) or on failure (exception pending).
 * The caller keeps whatever reference it had to obj.
 */
jobject m3gjni_peer(JNIEnv *env, m3g_object *obj);

/*
 * Checked downcasts of a peer's handle. A null peer gives NULL with no
 * exception; a peer of the wrong class gives NULL with IllegalStateException
 * pending (a glue bug: Java typing makes it impossible). Use
 * (*env)->ExceptionCheck to tell the two apart where the argument may be null.
 */
m3g_transformable *m3gjni_transformable(JNIEnv *env, jobject peer, const char *where);
m3g_node *m3gjni_node(JNIEnv *env, jobject peer, const char *where);
m3g_group *m3gjni_group(JNIEnv *env, jobject peer, const char *where);
m3g_keyframe_sequence *m3gjni_keyframe_sequence(JNIEnv *env, jobject peer, const char *where);
m3g_animation_controller *m3gjni_animation_controller(JNIEnv *env, jobject peer,
                                                      const char *where);
m3g_animation_track *m3gjni_animation_track(JNIEnv *env, jobject peer, const char *where);

/* Handle <-> jlong. */
static inline jlong m3gjni_to_handle(const void *obj)
{
    return (jlong)(intptr_t)obj;
}
static inline m3g_object *m3gjni_from_handle(jlong handle)
{
    return (m3g_object *)(intptr_t)handle;
}

#endif
