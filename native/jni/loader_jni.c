/* loader_jni.c - natives of Loader: the native loader, root peers, and each
 * object's user parameters as a Hashtable<Integer, byte[]> user object. */
#include <stdlib.h>
#include <string.h>

#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

/* Builds the Hashtable and sets it as obj's user object (a global ref the
 * core owns, as Object3D.setUserObject does). */
static m3g_status user_parameters(void *ctx, m3g_object *obj, int count, const uint32_t *ids,
                                  const uint8_t *const *data, const uint32_t *lengths)
{
    JNIEnv *env = (JNIEnv *)ctx;
    jclass ht_cls = (*env)->FindClass(env, "java/util/Hashtable");
    jclass int_cls = (*env)->FindClass(env, "java/lang/Integer");
    jmethodID ht_init, put, int_init;
    jobject table, ref;
    int i;
    if (ht_cls == NULL || int_cls == NULL) {
        return M3G_NO_MEMORY;
    }
    ht_init = (*env)->GetMethodID(env, ht_cls, "<init>", "()V");
    put = (*env)->GetMethodID(env, ht_cls, "put",
                              "(Ljava/lang/Object;Ljava/lang/Object;)Ljava/lang/Object;");
    int_init = (*env)->GetMethodID(env, int_cls, "<init>", "(I)V");
    if (ht_init == NULL || put == NULL || int_init == NULL) {
        return M3G_NO_MEMORY;
    }
    table = (*env)->NewObject(env, ht_cls, ht_init);
    if (table == NULL) {
        return M3G_NO_MEMORY;
    }
    for (i = 0; i < count; i++) {
        jobject key = (*env)->NewObject(env, int_cls, int_init, (jint)ids[i]);
        jbyteArray value = (*env)->NewByteArray(env, (jsize)lengths[i]);
        if (key == NULL || value == NULL) {
            return M3G_NO_MEMORY;
        }
        (*env)->SetByteArrayRegion(env, value, 0, (jsize)lengths[i], (const jbyte *)data[i]);
        (*env)->CallObjectMethod(env, table, put, key, value);
        if ((*env)->ExceptionCheck(env)) {
            return M3G_NO_MEMORY;
        }
        (*env)->DeleteLocalRef(env, key);
        (*env)->DeleteLocalRef(env, value);
    }
    ref = (*env)->NewGlobalRef(env, table);
    (*env)->DeleteLocalRef(env, table);
    if (ref == NULL) {
        return M3G_NO_MEMORY;
    }
    m3g_object_set_user_object(obj, (void *)ref);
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
                                                          jbyteArray data, jint offset)
{
    (void)cls;
    const char *where = "Loader.load";
    char error[512];
    m3g_loader_options opts;
    m3g_object **roots = NULL;
    int count = 0;
    jsize len;
    jbyte *bytes;
    m3g_status st;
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
    bytes = (jbyte *)malloc((size_t)(len - offset));
    if (bytes == NULL) {
        m3gjni_throw_oom(env, where);
        return NULL;
    }
    (*env)->GetByteArrayRegion(env, data, offset, len - offset, bytes);
    m3g_loader_options_init(&opts);
    opts.user_parameters = user_parameters;
    opts.user_parameters_ctx = env;
    error[0] = 0;
    st = m3g_loader_load((const uint8_t *)bytes, (size_t)(len - offset), &opts, &roots, &count,
                         error, sizeof error);
    free(bytes);
    return finish(env, st, roots, count, error, where);
}

JNIEXPORT jobjectArray JNICALL M3GJNI_FN(loaderLoadFile)(JNIEnv *env, jclass cls, jstring name)
{
    (void)cls;
    const char *where = "Loader.load";
    char error[512];
    m3g_loader_options opts;
    m3g_object **roots = NULL;
    int count = 0;
    const char *path;
    m3g_status st;
    if (name == NULL) {
        m3gjni_throw_npe(env, where, "name");
        return NULL;
    }
    path = (*env)->GetStringUTFChars(env, name, NULL);
    if (path == NULL) {
        return NULL;
    }
    m3g_loader_options_init(&opts);
    opts.user_parameters = user_parameters;
    opts.user_parameters_ctx = env;
    error[0] = 0;
    st = m3g_loader_load_file(path, &opts, &roots, &count, error, sizeof error);
    (*env)->ReleaseStringUTFChars(env, name, path);
    return finish(env, st, roots, count, error, where);
}
