/* image2d_jni.c - natives of Image2D. */
#include "m3g_jni_errors.h"
#include <stdlib.h>
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

/* A Java byte[] pinned or copied for reading: NULL array -> NULL, length 0. */
typedef struct bytes_in {
    jbyteArray array;
    jbyte *p;
    jsize length;
} bytes_in;

/* 0 with an exception pending when the elements could not be had. */
static int bytes_get(JNIEnv *env, jbyteArray a, bytes_in *b)
{
    b->array = a;
    b->p = NULL;
    b->length = 0;
    if (a == NULL) {
        return 1;
    }
    b->length = (*env)->GetArrayLength(env, a);
    b->p = (*env)->GetByteArrayElements(env, a, NULL);
    return b->p != NULL; /* NULL: OutOfMemoryError pending */
}

static void bytes_release(JNIEnv *env, bytes_in *b)
{
    if (b->p != NULL) {
        (*env)->ReleaseByteArrayElements(env, b->array, b->p, JNI_ABORT);
    }
}

JNIEXPORT jlong JNICALL M3GJNI_FN(image2dCreate)(JNIEnv *env, jclass cls, jint format, jint width,
                                                 jint height)
{
    (void)cls;
    m3g_image2d *img = NULL;
    m3g_reason why;
    m3g_status s = m3g_image2d_create_ex(format, width, height, &img, &why);
    if (!m3gjni_check_why(env, s, why, "Image2D.<init>")) {
        return 0;
    }
    return m3gjni_to_handle(img);
}

JNIEXPORT jlong JNICALL M3GJNI_FN(image2dCreateFromPixels)(JNIEnv *env, jclass cls, jint format,
                                                           jint width, jint height,
                                                           jbyteArray pixels)
{
    (void)cls;
    const char *where = "Image2D.<init>";
    bytes_in px;
    if (!bytes_get(env, pixels, &px)) {
        return 0;
    }
    m3g_image2d *img = NULL;
    m3g_reason why;
    m3g_status s = m3g_image2d_create_from_pixels_ex(format, width, height,
                                                     (const uint8_t *)px.p, (int)px.length, &img,
                                                     &why);
    bytes_release(env, &px);
    return m3gjni_check_why(env, s, why, where) ? m3gjni_to_handle(img) : 0;
}

/* Image2D(int, Object) for a platform image the desktop adapter read as ARGB
 * ints: argb[offset + y * stride + x]. The rows are copied out one by one
 * (no pointer into the Java array is kept). */
JNIEXPORT jlong JNICALL M3GJNI_FN(image2dCreateFromArgb)(JNIEnv *env, jclass cls, jint format,
                                                         jint width, jint height, jintArray argb,
                                                         jint offset, jint stride, jboolean opaque)
{
    (void)cls;
    const char *where = "Image2D.<init>";
    m3g_image2d *img = NULL;
    m3g_status s;
    jsize len;
    uint32_t *buf;
    jint y;
    if (!argb) {
        m3gjni_check(env, M3G_NULL_POINTER, where, "image is null");
        return 0;
    }
    len = (*env)->GetArrayLength(env, argb);
    /* the adapter's geometry must fit the array it came with */
    if (width < 1 || height < 1 || offset < 0 || stride < width ||
        (int64_t)offset + (int64_t)(height - 1) * stride + width > (int64_t)len) {
        m3gjni_check(env, M3G_INVALID_VALUE, where, "image %dx%d does not fit its pixel array",
                     (int)width, (int)height);
        return 0;
    }
    buf = m3gjni_malloc((size_t)width * (size_t)height * sizeof(uint32_t));
    if (!buf) {
        m3gjni_check(env, M3G_NO_MEMORY, where, "no memory for %dx%d pixels", (int)width,
                     (int)height);
        return 0;
    }
    for (y = 0; y < height; y++)
        (*env)->GetIntArrayRegion(env, argb, offset + y * stride, width,
                                  (jint *)(buf + (size_t)y * (size_t)width));
    if (opaque) {
        size_t i;
        for (i = 0; i < (size_t)width * (size_t)height; i++)
            buf[i] |= 0xFF000000u;
    }
    m3g_reason why;
    s = m3g_image2d_create_from_argb_ex(format, width, height, buf, width * height, &img, &why);
    m3gjni_free(buf);
    return m3gjni_check_why(env, s, why, where) ? m3gjni_to_handle(img) : 0;
}

JNIEXPORT jlong JNICALL M3GJNI_FN(image2dCreateFromPalette)(JNIEnv *env, jclass cls, jint format,
                                                            jint width, jint height,
                                                            jbyteArray palette, jbyteArray indices)
{
    (void)cls;
    const char *where = "Image2D.<init>";
    bytes_in pal, idx;
    if (!bytes_get(env, palette, &pal)) {
        return 0;
    }
    if (!bytes_get(env, indices, &idx)) {
        bytes_release(env, &pal);
        return 0;
    }
    m3g_image2d *img = NULL;
    m3g_reason why;
    m3g_status s = m3g_image2d_create_from_palette_ex(
        format, width, height, (const uint8_t *)pal.p, (int)pal.length, (const uint8_t *)idx.p,
        (int)idx.length, &img, &why);
    bytes_release(env, &idx);
    bytes_release(env, &pal);
    return m3gjni_check_why(env, s, why, where) ? m3gjni_to_handle(img) : 0;
}

JNIEXPORT void JNICALL M3GJNI_FN(image2dSet)(JNIEnv *env, jclass cls, jobject ji, jint x, jint y,
                                             jint width, jint height, jbyteArray pixels)
{
    (void)cls;
    const char *where = "Image2D.set";
    m3g_image2d *img = m3gjni_image2d(env, ji, where);
    bytes_in px;
    if (img == NULL || !bytes_get(env, pixels, &px)) {
        return;
    }
    m3g_reason why;
    m3g_status s = m3g_image2d_set_ex(img, x, y, width, height, (const uint8_t *)px.p,
                                      (int)px.length, &why);
    bytes_release(env, &px);
    m3gjni_check_why(env, s, why, where);
}

JNIEXPORT jint JNICALL M3GJNI_FN(image2dGetFormat)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_image2d *o = m3gjni_image2d(env, jo, "Image2D.getFormat");
    return o == NULL ? 0 : m3g_image2d_get_format(o);
}

JNIEXPORT jint JNICALL M3GJNI_FN(image2dGetWidth)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_image2d *o = m3gjni_image2d(env, jo, "Image2D.getWidth");
    return o == NULL ? 0 : m3g_image2d_get_width(o);
}

JNIEXPORT jint JNICALL M3GJNI_FN(image2dGetHeight)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_image2d *o = m3gjni_image2d(env, jo, "Image2D.getHeight");
    return o == NULL ? 0 : m3g_image2d_get_height(o);
}

JNIEXPORT jboolean JNICALL M3GJNI_FN(image2dIsMutable)(JNIEnv *env, jclass cls, jobject jo)
{
    (void)cls;
    m3g_image2d *o = m3gjni_image2d(env, jo, "Image2D.isMutable");
    if (o == NULL) {
        return JNI_FALSE;
    }
    return m3g_image2d_is_mutable(o) ? JNI_TRUE : JNI_FALSE;
}
