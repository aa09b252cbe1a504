/* loader_jni.c - natives of Loader: the native loader (or the glTF importer,
 * which takes the same resolver and user-parameter callback), root peers, and
 * each object's user parameters as a Hashtable<Integer, byte[]> user object. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

#include <m3g/gltf.h>

/* Builds the Hashtable and sets it as obj's user object (a global ref the
 * core owns, as Object3D.setUserObject does). Every local reference it makes
 * is deleted before it returns (it runs once per object with parameters). */
static m3g_status user_parameters(void *ctx, m3g_object *obj, int count, const uint32_t *ids,
                                  const uint8_t *const *data, const uint32_t *lengths)
{
    JNIEnv *env = (JNIEnv *)ctx;
    jclass ht_cls = NULL, int_cls = NULL;
    jmethodID ht_init, put, int_init;
    jobject table = NULL, ref;
    m3g_status st = M3G_NO_MEMORY;
    int i;
    ht_cls = (*env)->FindClass(env, "java/util/Hashtable");
    if (ht_cls == NULL) {
        goto done;
    }
    int_cls = (*env)->FindClass(env, "java/lang/Integer");
    if (int_cls == NULL) {
        goto done;
    }
    ht_init = (*env)->GetMethodID(env, ht_cls, "<init>", "()V");
    put = (*env)->GetMethodID(env, ht_cls, "put",
                              "(Ljava/lang/Object;Ljava/lang/Object;)Ljava/lang/Object;");
    int_init = (*env)->GetMethodID(env, int_cls, "<init>", "(I)V");
    if (ht_init == NULL || put == NULL || int_init == NULL) {
        goto done;
    }
    table = (*env)->NewObject(env, ht_cls, ht_init);
    if (table == NULL) {
        goto done;
    }
    for (i = 0; i < count; i++) {
        jobject key = (*env)->NewObject(env, int_cls, int_init, (jint)ids[i]);
        jbyteArray value = key != NULL ? (*env)->NewByteArray(env, (jsize)lengths[i]) : NULL;
        jobject old = NULL;
        int ok = value != NULL;
        if (ok) {
            (*env)->SetByteArrayRegion(env, value, 0, (jsize)lengths[i],
                                       (const jbyte *)data[i]);
            old = (*env)->CallObjectMethod(env, table, put, key, value);
            ok = !(*env)->ExceptionCheck(env);
        }
        if (old != NULL) {
            (*env)->DeleteLocalRef(env, old);
        }
        if (key != NULL) {
            (*env)->DeleteLocalRef(env, key);
        }
        if (value != NULL) {
            (*env)->DeleteLocalRef(env, value);
        }
        if (!ok) {
            goto done;
        }
    }
    ref = (*env)->NewGlobalRef(env, table);
    if (ref == NULL) {
        goto done;
    }
    m3g_object_set_user_object(obj, (void *)ref);
    st = M3G_OK;
done:
    if (table != NULL) {
        (*env)->DeleteLocalRef(env, table);
    }
    if (int_cls != NULL) {
        (*env)->DeleteLocalRef(env, int_cls);
    }
    if (ht_cls != NULL) {
        (*env)->DeleteLocalRef(env, ht_cls);
    }
    return st;
}

/*
 * The resolver of a load from a resource: each external reference (the
 * loader's normalised URI, relative to the top resource's folder) is read by
 * Loader.readResource(opener, folder + uri), which returns the bytes or
 * throws an IOException that names the places it tried (that reference
 * then fails). The bytes are copied out (no array stays
 * pinned) and the local references deleted at once. A Java exception is
 * cleared and the reference fails; its text is kept for the load's message.
 */
typedef struct resource_resolver {
    JNIEnv *env;
    jclass loader_cls;  /* local reference */
    jmethodID read;     /* static byte[] readResource(Hashtable, String) */
    jobject opener;     /* the Hashtable that opens names (local reference), may be NULL */
    char *folder;       /* "/res/" (m3gjni_malloc'ed, may be "") */
    char thrown[512];   /* the first exception's text, or "" */
} resource_resolver;

static void release_copy(void *ctx, const uint8_t *data, size_t size)
{
    (void)ctx;
    (void)size;
    m3gjni_free((void *)data);
}

/* Clears the pending exception, keeping its toString() (once) in rr->thrown. */
static void take_exception(resource_resolver *rr, const char *path)
{
    JNIEnv *env = rr->env;
    jthrowable t = (*env)->ExceptionOccurred(env);
    jclass tcls;
    jmethodID to_string;
    jstring text = NULL;
    (*env)->ExceptionClear(env);
    if (t == NULL || rr->thrown[0]) {
        if (t != NULL) {
            (*env)->DeleteLocalRef(env, t);
        }
        return;
    }
    snprintf(rr->thrown, sizeof rr->thrown, "reading resource \"%.100s\" threw an exception",
             path);
    tcls = (*env)->GetObjectClass(env, t);
    to_string = tcls != NULL ? (*env)->GetMethodID(env, tcls, "toString", "()Ljava/lang/String;")
                             : NULL;
    if (to_string != NULL) {
        text = (jstring)(*env)->CallObjectMethod(env, t, to_string);
    }
    if ((*env)->ExceptionCheck(env)) {
        (*env)->ExceptionClear(env);
        text = NULL;
    }
    if (text != NULL) {
        const char *c = (*env)->GetStringUTFChars(env, text, NULL);
        if (c != NULL) {
            snprintf(rr->thrown, sizeof rr->thrown, "reading resource \"%.100s\" threw %.380s",
                     path, c);
            (*env)->ReleaseStringUTFChars(env, text, c);
        } else {
            (*env)->ExceptionClear(env);
        }
        (*env)->DeleteLocalRef(env, text);
    }
    if (tcls != NULL) {
        (*env)->DeleteLocalRef(env, tcls);
    }
    (*env)->DeleteLocalRef(env, t);
}

static m3g_status resolve_resource(void *ctx, const char *uri, m3g_loader_blob *out)
{
    resource_resolver *rr = (resource_resolver *)ctx;
    JNIEnv *env = rr->env;
    size_t flen = strlen(rr->folder), ulen = strlen(uri);
    char *path = (char *)m3gjni_malloc(flen + ulen + 1);
    jstring jpath;
    jbyteArray arr;
    jsize len;
    uint8_t *copy;
    if (path == NULL) {
        return M3G_NO_MEMORY;
    }
    memcpy(path, rr->folder, flen);
    memcpy(path + flen, uri, ulen + 1);
    jpath = (*env)->NewStringUTF(env, path);
    if (jpath == NULL) {
        (*env)->ExceptionClear(env);
        m3gjni_free(path);
        return M3G_NO_MEMORY;
    }
    arr = (jbyteArray)(*env)->CallStaticObjectMethod(env, rr->loader_cls, rr->read, rr->opener,
                                                     jpath);
    (*env)->DeleteLocalRef(env, jpath);
    if ((*env)->ExceptionCheck(env)) {
        if (arr != NULL) {
            (*env)->DeleteLocalRef(env, arr);
        }
        take_exception(rr, path);
        m3gjni_free(path);
        return M3G_IO;
    }
    m3gjni_free(path);
    if (arr == NULL) {
        return M3G_IO; /* no such resource */
    }
    len = (*env)->GetArrayLength(env, arr);
    copy = (uint8_t *)m3gjni_malloc(len > 0 ? (size_t)len : 1);
    if (copy == NULL) {
        (*env)->DeleteLocalRef(env, arr);
        return M3G_NO_MEMORY;
    }
    (*env)->GetByteArrayRegion(env, arr, 0, len, (jbyte *)copy);
    (*env)->DeleteLocalRef(env, arr);
    out->data = copy;
    out->size = (size_t)len;
    out->release = release_copy;
    out->release_ctx = NULL;
    return M3G_OK;
}

/* Turns a load result into Object3D[] (or throws). Releases the roots. */
static jobjectArray finish(JNIEnv *env, m3g_status st, m3g_object **roots, int count,
                           const char *error, const char *where)
{
    jclass o3d;
    jobjectArray arr = NULL;
    int i;
    if (st != M3G_OK) {
        if (!(*env)->ExceptionCheck(env)) {
            m3gjni_check(env, st, where, "%s", error[0] ? error : "load failed");
        }
        m3g_loader_free_roots(roots, count);
        return NULL;
    }
    o3d = (*env)->FindClass(env, "javax/microedition/m3g/Object3D");
    if (o3d != NULL) {
        arr = (*env)->NewObjectArray(env, count, o3d, NULL);
    }
    for (i = 0; arr != NULL && i < count; i++) {
        jobject peer = m3gjni_peer(env, roots[i]);
        if (peer == NULL) {
            arr = NULL;
            break;
        }
        (*env)->SetObjectArrayElement(env, arr, i, peer);
        (*env)->DeleteLocalRef(env, peer);
    }
    m3g_loader_free_roots(roots, count);
    return arr;
}

JNIEXPORT jobjectArray JNICALL M3GJNI_FN(loaderLoadBytes)(JNIEnv *env, jclass cls,
                                                          jbyteArray data, jint offset,
                                                          jstring resource_folder,
                                                          jobject opener, jboolean gltf)
{
    (void)cls;
    const char *where = "Loader.load";
    char error[1024];
    m3g_loader_options opts;
    m3g_object **roots = NULL;
    int count = 0;
    jsize len;
    jbyte *bytes;
    m3g_status st;
    resource_resolver rr;
    if (data == NULL) {
        m3gjni_throw_npe(env, where, "data");
        return NULL;
    }
    len = (*env)->GetArrayLength(env, data);
    if (offset < 0 || offset >= len) {
        m3gjni_check(env, M3G_INVALID_INDEX, where, "offset %d outside %d bytes", (int)offset,
                     (int)len);
        return NULL;
    }
    memset(&rr, 0, sizeof rr);
    rr.env = env;
    rr.opener = opener;
    if (resource_folder != NULL) {
        const char *f = (*env)->GetStringUTFChars(env, resource_folder, NULL);
        if (f == NULL) {
            return NULL; /* OutOfMemoryError pending */
        }
        rr.folder = (char *)m3gjni_malloc(strlen(f) + 1);
        if (rr.folder != NULL) {
            memcpy(rr.folder, f, strlen(f) + 1);
        }
        (*env)->ReleaseStringUTFChars(env, resource_folder, f);
        if (rr.folder == NULL) {
            m3gjni_throw_oom(env, where);
            return NULL;
        }
        rr.loader_cls = (*env)->FindClass(env, "javax/microedition/m3g/Loader");
        rr.read = rr.loader_cls != NULL
                      ? (*env)->GetStaticMethodID(env, rr.loader_cls, "readResource",
                                                  "(Ljava/util/Hashtable;Ljava/lang/String;)[B")
                      : NULL;
        if (rr.read == NULL) {
            if (rr.loader_cls != NULL) {
                (*env)->DeleteLocalRef(env, rr.loader_cls);
            }
            m3gjni_free(rr.folder);
            return NULL; /* NoClassDefFoundError / NoSuchMethodError pending */
        }
    }
    bytes = (jbyte *)m3gjni_malloc((size_t)(len - offset));
    if (bytes == NULL) {
        if (rr.loader_cls != NULL) {
            (*env)->DeleteLocalRef(env, rr.loader_cls);
        }
        m3gjni_free(rr.folder);
        m3gjni_throw_oom(env, where);
        return NULL;
    }
    (*env)->GetByteArrayRegion(env, data, offset, len - offset, bytes);
    m3g_loader_options_init(&opts);
    opts.user_parameters = user_parameters;
    opts.user_parameters_ctx = env;
    if (rr.folder != NULL) {
        opts.resolve = resolve_resource;
        opts.resolve_ctx = &rr;
    }
    error[0] = 0;
    if (gltf) {
        /* the same resolver and parameter callback; a build without the
         * importer fails here with M3G_IO naming the missing feature */
        m3g_gltf_options go;
        m3g_gltf_options_init(&go);
        go.loader = opts;
        st = m3g_gltf_import((const uint8_t *)bytes, (size_t)(len - offset), &go, &roots, &count,
                             NULL, error, sizeof error);
    } else {
        st = m3g_loader_load((const uint8_t *)bytes, (size_t)(len - offset), &opts, &roots,
                             &count, error, sizeof error);
    }
    m3gjni_free(bytes);
    if (st != M3G_OK && rr.thrown[0]) {
        size_t n = strlen(error);
        snprintf(error + n, sizeof error - n, "%s%s", n ? "; " : "", rr.thrown);
    }
    if (rr.loader_cls != NULL) {
        (*env)->DeleteLocalRef(env, rr.loader_cls);
    }
    m3gjni_free(rr.folder);
    return finish(env, st, roots, count, error, where);
}
