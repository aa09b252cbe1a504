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

#include "m3g_jni_errors.h"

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
 * Checked downcasts of a peer's handle, m3gjni_<class>(env, peer, where). A
 * null peer gives NULL with no exception; a peer of the wrong class gives
 * NULL with IllegalStateException pending (a glue bug: Java typing makes it
 * impossible). Use (*env)->ExceptionCheck to tell the two apart where the
 * argument may be null.
 */
#define M3GJNI_CAST(type)                                                                  \
    static inline m3g_##type *m3gjni_##type(JNIEnv *env, jobject peer, const char *where)  \
    {                                                                                      \
        m3g_object *o = m3gjni_object(env, peer);                                          \
        m3g_##type *r;                                                                     \
        if (o == NULL) {                                                                   \
            return NULL;                                                                   \
        }                                                                                  \
        r = m3g_as_##type(o);                                                              \
        if (r == NULL) {                                                                   \
            m3gjni_throw_internal(env, where, "peer of an unexpected class");              \
        }                                                                                  \
        return r;                                                                          \
    }
M3GJNI_CAST(transformable)
M3GJNI_CAST(node)
M3GJNI_CAST(group)
M3GJNI_CAST(world)
M3GJNI_CAST(keyframe_sequence)
M3GJNI_CAST(animation_controller)
M3GJNI_CAST(animation_track)
M3GJNI_CAST(appearance)
M3GJNI_CAST(compositing_mode)
M3GJNI_CAST(polygon_mode)
M3GJNI_CAST(material)
M3GJNI_CAST(fog)
M3GJNI_CAST(image2d)
M3GJNI_CAST(texture2d)
M3GJNI_CAST(background)
M3GJNI_CAST(vertex_array)
M3GJNI_CAST(vertex_buffer)
M3GJNI_CAST(index_buffer)
M3GJNI_CAST(triangle_strip_array)
M3GJNI_CAST(mesh)
M3GJNI_CAST(skinned_mesh)
M3GJNI_CAST(morphing_mesh)
M3GJNI_CAST(camera)
M3GJNI_CAST(light)
M3GJNI_CAST(sprite3d)

/*
 * Installs the core's allocator for the JVM (m3g_jni_memory.c): malloc/free
 * that count the native bytes in use for Native.nativeBytesLive. Called once
 * from JNI_OnLoad, before any object exists.
 */
void m3gjni_install_allocator(void);

/*
 * The glue's own blocks (copies of Java arrays, scratch, pixel targets) from
 * that same counting allocator, so that Native.nativeBytesLive sees them too:
 * drop-in malloc / calloc / free (a size word in front of each block gives
 * release its size). Never call the C library's malloc in the glue.
 */
void *m3gjni_malloc(size_t size);
void *m3gjni_calloc(size_t count, size_t size);
void m3gjni_free(void *block);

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
