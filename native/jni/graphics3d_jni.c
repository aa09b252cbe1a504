/*
 * graphics3d_jni.c - natives of Graphics3D.
 *
 * The Java singleton holds a handle to a g3djni: the m3g_graphics3d context
 * plus the native copy of a bound pixel target. Pixel targets never pin a
 * Java array across calls: bind copies the clip rectangle of the Java int[]
 * or short[] into a native buffer and binds that (the Graphics' translation
 * becomes the core's origin); release lets the core write into it, copies
 * it back into the Java array and frees it. Between the two the glue holds a global
 * reference to the array (so it stays the same object), never its elements.
 *
 * The context is never destroyed (a singleton for the life of the VM).
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <m3g/graphics3d.h>

#include "m3g_jni_errors.h"
#include "m3g_jni_peer.h"
#include "m3g_jni_util.h"

typedef struct g3djni {
    m3g_graphics3d *g;
    /* A bound pixel target: the native copy of its clip rectangle (the
     * surface pixels x, y, width x height, stride width) and where it came
     * from in the Java array. pixels NULL: none. */
    void *pixels;
    jarray array; /* global reference: an int[] or a short[] */
    int format;   /* m3g_pixel_format */
    jint offset, stride, x, y, width, height;
} g3djni;

/* Must match Native.GRAPHICS3D_PROPERTY_COUNT and Graphics3D.getProperties. */
#define G3DJNI_PROPERTY_COUNT 14


static g3djni *ctx_of(JNIEnv *env, jlong handle, const char *where)
{
    g3djni *c = (g3djni *)(intptr_t)handle;
    if (c == NULL || c->g == NULL) {
        m3gjni_throw_internal(env, where, "no native Graphics3D context");
        return NULL;
    }
    return c;
}

/* 1 when an exception is pending (an argument was refused). */
static int failed(JNIEnv *env)
{
    return (*env)->ExceptionCheck(env) ? 1 : 0;
}

/* A Java matrix (may be null) into *t; returns t, NULL for a null matrix,
 * or NULL with an exception pending (check failed()). */
static const m3g_transform *matrix_in(JNIEnv *env, jfloatArray m, m3g_transform *t)
{
    if (m == NULL || failed(env)) {
        return NULL;
    }
    return m3gjni_load_matrix(env, m, t) ? t : NULL;
}

/* Frees the native copy of a pixel target and drops the array reference. */
static void drop_pixels(JNIEnv *env, g3djni *c)
{
    m3gjni_free(c->pixels);
    c->pixels = NULL;
    if (c->array != NULL) {
        (*env)->DeleteGlobalRef(env, c->array);
        c->array = NULL;
    }
}

/* ---- context and properties ------------------------------------------------ */

/* backend name (-Dorg.openm3g.backend) -> backend; -1 for an unknown name. */
static int parse_backend(const char *name)
{
    if (name == NULL || name[0] == '\0' || strcmp(name, "default") == 0) {
        return M3G_BACKEND_DEFAULT;
    }
    if (strcmp(name, "osmesa") == 0) {
        return M3G_BACKEND_OSMESA;
    }
    if (strcmp(name, "egl") == 0) {
        return M3G_BACKEND_EGL;
    }
    return -1;
}

JNIEXPORT jlong JNICALL M3GJNI_FN(graphics3dCreate)(JNIEnv *env, jclass cls, jstring jname)
{
    (void)cls;
    const char *where = "Graphics3D";
    int backend = M3G_BACKEND_DEFAULT;
    if (jname != NULL) {
        const char *name = (*env)->GetStringUTFChars(env, jname, NULL);
        if (name == NULL) {
            return 0; /* OutOfMemoryError pending */
        }
        backend = parse_backend(name);
        if (backend < 0) {
            /* Not the caller's argument but the VM's configuration: the
             * renderer is unusable, as for a backend that cannot start. */
            m3gjni_check(env, M3G_INVALID_OPERATION, where,
                         "unknown backend \"%.64s\" in -Dorg.openm3g.backend "
                         "(osmesa, egl or default)",
                         name);
        }
        (*env)->ReleaseStringUTFChars(env, jname, name);
        if (backend < 0) {
            return 0;
        }
    }
    g3djni *c = m3gjni_calloc(1, sizeof *c);
    if (c == NULL) {
        m3gjni_throw_oom(env, where);
        return 0;
    }
    char reason[512];
    m3g_status s = m3g_graphics3d_create_reason((m3g_backend)backend, &c->g, reason,
                                                sizeof reason);
    if (s != M3G_OK) {
        m3gjni_free(c);
        if (s == M3G_INVALID_OPERATION) {
            /* reason: not built in, the library that cannot be opened, or the
             * driver's refusal (for default: each backend tried) */
            m3gjni_check(env, s, where,
                         "the %s rendering backend failed to start: %s (choose one with "
                         "-Dorg.openm3g.backend=osmesa|egl)",
                         m3g_backend_name((m3g_backend)backend), reason);
        } else {
            m3gjni_check(env, s, where, "backend %s", m3g_backend_name((m3g_backend)backend));
        }
        return 0;
    }
    return (jlong)(intptr_t)c;
}

JNIEXPORT void JNICALL M3GJNI_FN(graphics3dGetProperties)(JNIEnv *env, jclass cls, jintArray out)
{
    (void)cls;
    m3g_graphics3d_properties p;
    m3g_graphics3d_get_properties(&p);
    jint v[G3DJNI_PROPERTY_COUNT] = {
        p.support_antialiasing,  p.support_true_color,
        p.support_dithering,     p.support_mipmapping,
        p.support_perspective_correction, p.support_local_camera_lighting,
        p.max_lights,            p.max_viewport_width,
        p.max_viewport_height,   p.max_viewport_dimension,
        p.max_texture_dimension, p.max_sprite_crop_dimension,
        p.max_transforms_per_vertex, p.num_texture_units,
    };
    if (out == NULL || (*env)->GetArrayLength(env, out) < G3DJNI_PROPERTY_COUNT) {
        m3gjni_throw_internal(env, "Graphics3D.getProperties", "property array too short");
        return;
    }
    (*env)->SetIntArrayRegion(env, out, 0, G3DJNI_PROPERTY_COUNT, v);
}

/* The backend the context runs on: "osmesa" or "egl" (getProperties). */
JNIEXPORT jstring JNICALL M3GJNI_FN(graphics3dGetBackend)(JNIEnv *env, jclass cls, jlong h)
{
    (void)cls;
    g3djni *c = ctx_of(env, h, "Graphics3D.getProperties");
    if (c == NULL) {
        return NULL;
    }
    return (*env)->NewStringUTF(env, m3g_backend_name(m3g_graphics3d_get_backend(c->g)));
}

/* ---- targets ------------------------------------------------------------------ */

JNIEXPORT void JNICALL M3GJNI_FN(graphics3dBindImage)(JNIEnv *env, jclass cls, jlong h,
                                                      jobject jimage, jboolean depth, jint hints)
{
    (void)cls;
    const char *where = "Graphics3D.bindTarget";
    g3djni *c = ctx_of(env, h, where);
    if (c == NULL) {
        return;
    }
    m3g_image2d *img = m3gjni_image2d(env, jimage, where);
    if (failed(env)) {
        return;
    }
    m3g_reason why;
    m3g_status s = m3g_graphics3d_bind_image_ex(c->g, img, depth ? 1 : 0, hints, &why);
    m3gjni_check_why(env, s, why, where);
}

/* The order of PixelTarget.geometry(). */
enum { GEO_OFFSET, GEO_STRIDE, GEO_WIDTH, GEO_HEIGHT, GEO_FORMAT, GEO_ALPHA, GEO_TX, GEO_TY,
       GEO_CLIP_X, GEO_CLIP_Y, GEO_CLIP_W, GEO_CLIP_H, GEO_COUNT };

/* [lo, hi] of v (64-bit: sums of jints cannot overflow) */
static jlong clamp_j(jlong v, jlong lo, jlong hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

/* Copies rows of the clip between the Java array and c->pixels. */
static void copy_rows(JNIEnv *env, g3djni *c, int to_java)
{
    size_t esize = c->format == M3G_PIXELS_RGB565 ? 2 : 4;
    for (jint r = 0; r < c->height && !failed(env); r++) {
        jsize at = c->offset + (c->y + r) * c->stride + c->x;
        void *row = (char *)c->pixels + (size_t)r * (size_t)c->width * esize;
        if (c->format == M3G_PIXELS_RGB565 && to_java) {
            (*env)->SetShortArrayRegion(env, (jshortArray)c->array, at, c->width, (jshort *)row);
        } else if (c->format == M3G_PIXELS_RGB565) {
            (*env)->GetShortArrayRegion(env, (jshortArray)c->array, at, c->width, (jshort *)row);
        } else if (to_java) {
            (*env)->SetIntArrayRegion(env, (jintArray)c->array, at, c->width, (jint *)row);
        } else {
            (*env)->GetIntArrayRegion(env, (jintArray)c->array, at, c->width, (jint *)row);
        }
    }
}

JNIEXPORT void JNICALL M3GJNI_FN(graphics3dBindPixels)(JNIEnv *env, jclass cls, jlong h,
                                                       jobject jpixels, jintArray jgeo,
                                                       jboolean depth, jint hints)
{
    (void)cls;
    const char *where = "Graphics3D.bindTarget";
    jint geo[GEO_COUNT];
    g3djni *c = ctx_of(env, h, where);
    if (c == NULL) {
        return;
    }
    if (jpixels == NULL) {
        m3gjni_throw_npe(env, where, "the platform target has no pixel array");
        return;
    }
    if (jgeo == NULL || (*env)->GetArrayLength(env, jgeo) != GEO_COUNT) {
        m3gjni_throw_internal(env, where, "bad target geometry");
        return;
    }
    (*env)->GetIntArrayRegion(env, jgeo, 0, GEO_COUNT, geo);
    jclass want = (*env)->FindClass(env, geo[GEO_FORMAT] == M3G_PIXELS_RGB565 ? "[S" : "[I");
    if (want == NULL) {
        return;
    }
    jboolean typed = (*env)->IsInstanceOf(env, jpixels, want);
    (*env)->DeleteLocalRef(env, want);
    if ((geo[GEO_FORMAT] != M3G_PIXELS_ARGB8888 && geo[GEO_FORMAT] != M3G_PIXELS_RGB565) ||
        !typed) {
        m3gjni_check(env, M3G_INVALID_VALUE, where,
                     "the adapter's pixels must be an int[] (ARGB8888) or a short[] (RGB565)");
        return;
    }
    /* The array must hold the surface: the adapter's description is checked
     * here, as the core only sees the native copy. */
    jint offset = geo[GEO_OFFSET], stride = geo[GEO_STRIDE];
    jint width = geo[GEO_WIDTH], height = geo[GEO_HEIGHT];
    jlong len = (*env)->GetArrayLength(env, (jarray)jpixels);
    if (width < 1 || height < 1 || stride < width || offset < 0 ||
        (jlong)offset + (jlong)(height - 1) * stride + width > len) {
        m3gjni_check(env, M3G_INVALID_VALUE, where,
                     "a pixel array of %lld elements cannot hold a %dx%d image at offset %d, "
                     "stride %d",
                     (long long)len, (int)width, (int)height, (int)offset, (int)stride);
        return;
    }
    /* The clip of the translated Graphics on the surface, cut to it. */
    jlong x0 = clamp_j((jlong)geo[GEO_TX] + geo[GEO_CLIP_X], 0, width);
    jlong y0 = clamp_j((jlong)geo[GEO_TY] + geo[GEO_CLIP_Y], 0, height);
    jlong x1 = clamp_j((jlong)geo[GEO_TX] + geo[GEO_CLIP_X] +
                           (geo[GEO_CLIP_W] > 0 ? geo[GEO_CLIP_W] : 0), x0, width);
    jlong y1 = clamp_j((jlong)geo[GEO_TY] + geo[GEO_CLIP_Y] +
                           (geo[GEO_CLIP_H] > 0 ? geo[GEO_CLIP_H] : 0), y0, height);
    if (x1 == x0 || y1 == y0) {
        x1 = x0;
        y1 = y0;
    }
    size_t esize = geo[GEO_FORMAT] == M3G_PIXELS_RGB565 ? 2 : 4;
    size_t n = (size_t)(x1 - x0) * (size_t)(y1 - y0);
    /* An empty clip binds a one-pixel stand-in: the core draws nothing. */
    void *buf = m3gjni_malloc(n > 0 ? n * esize : esize);
    if (buf == NULL) {
        m3gjni_throw_oom(env, where);
        return;
    }
    c->pixels = buf;
    c->array = (jarray)jpixels; /* a local reference until bound */
    c->format = geo[GEO_FORMAT];
    c->offset = offset;
    c->stride = stride;
    c->x = (jint)x0;
    c->y = (jint)y0;
    c->width = (jint)(x1 - x0);
    c->height = (jint)(y1 - y0);
    if (!(hints & M3G_OVERWRITE)) {
        copy_rows(env, c, 0);
    }
    m3g_pixel_target t;
    t.pixels = buf;
    t.format = (m3g_pixel_format)geo[GEO_FORMAT];
    t.alpha = (m3g_pixel_alpha)geo[GEO_ALPHA];
    t.width = n > 0 ? c->width : 1;
    t.height = n > 0 ? c->height : 1;
    t.stride = t.width;
    t.clip_x = t.clip_y = 0;
    t.clip_width = c->width;
    t.clip_height = c->height;
    /* the Graphics' origin relative to the copied rectangle */
    t.origin_x = (int)(geo[GEO_TX] - x0);
    t.origin_y = (int)(geo[GEO_TY] - y0);
    m3g_reason why = M3G_REASON_NONE;
    m3g_status s = failed(env) ? M3G_OK
                               : m3g_graphics3d_bind_pixel_target_ex(c->g, &t, depth ? 1 : 0,
                                                                     hints, &why);
    c->array = NULL;
    if (failed(env) || s != M3G_OK) {
        m3gjni_free(buf);
        c->pixels = NULL;
        if (s != M3G_OK) {
            m3gjni_check_why(env, s, why, where);
        }
        return;
    }
    jarray ref = (jarray)(*env)->NewGlobalRef(env, jpixels);
    if (ref == NULL) {
        m3g_graphics3d_release_target(c->g); /* writes into buf, which is dropped */
        m3gjni_free(buf);
        c->pixels = NULL;
        m3gjni_throw_oom(env, where);
        return;
    }
    c->array = ref;
}

JNIEXPORT void JNICALL M3GJNI_FN(graphics3dReleaseTarget)(JNIEnv *env, jclass cls, jlong h)
{
    (void)cls;
    const char *where = "Graphics3D.releaseTarget";
    g3djni *c = ctx_of(env, h, where);
    if (c == NULL) {
        return;
    }
    m3g_status s = m3g_graphics3d_release_target(c->g);
    if (c->pixels != NULL) {
        /* The core writes the whole clip rectangle: the copy. */
        copy_rows(env, c, 1);
        drop_pixels(env, c);
    }
    m3gjni_check(env, s, where, NULL);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(graphics3dGetTargetImage)(JNIEnv *env, jclass cls, jlong h)
{
    (void)cls;
    g3djni *c = ctx_of(env, h, "Graphics3D.getTarget");
    if (c == NULL) {
        return NULL;
    }
    return m3gjni_peer(env, M3G_OBJECT(m3g_graphics3d_get_target_image(c->g)));
}

JNIEXPORT void JNICALL M3GJNI_FN(graphics3dRefuseTarget)(JNIEnv *env, jclass cls, jlong h)
{
    (void)cls;
    const char *where = "Graphics3D.bindTarget";
    g3djni *c = ctx_of(env, h, where);
    if (c == NULL) {
        return;
    }
    if (m3g_graphics3d_has_target(c->g)) {
        m3gjni_check(env, M3G_INVALID_OPERATION, where, "a target is already bound");
    } else {
        m3gjni_check(env, M3G_INVALID_VALUE, where,
                     "the target is neither a mutable RGB/RGBA Image2D nor an object an "
                     "adapter registered with org.openm3g.embed.Targets draws into (on a "
                     "desktop JVM a BufferedImage of TYPE_INT_ARGB, TYPE_INT_RGB or "
                     "TYPE_USHORT_565_RGB)");
    }
}

JNIEXPORT jboolean JNICALL M3GJNI_FN(graphics3dIsDepthBufferEnabled)(JNIEnv *env, jclass cls,
                                                                     jlong h)
{
    (void)cls;
    g3djni *c = ctx_of(env, h, "Graphics3D.isDepthBufferEnabled");
    return c != NULL && m3g_graphics3d_is_depth_buffer_enabled(c->g) ? JNI_TRUE : JNI_FALSE;
}

JNIEXPORT jint JNICALL M3GJNI_FN(graphics3dGetHints)(JNIEnv *env, jclass cls, jlong h)
{
    (void)cls;
    g3djni *c = ctx_of(env, h, "Graphics3D.getHints");
    return c == NULL ? 0 : m3g_graphics3d_get_hints(c->g);
}

/* ---- viewport and depth range ------------------------------------------------------ */

JNIEXPORT void JNICALL M3GJNI_FN(graphics3dSetViewport)(JNIEnv *env, jclass cls, jlong h, jint x,
                                                        jint y, jint width, jint height)
{
    (void)cls;
    const char *where = "Graphics3D.setViewport";
    g3djni *c = ctx_of(env, h, where);
    if (c != NULL) {
        m3gjni_check(env, m3g_graphics3d_set_viewport(c->g, x, y, width, height), where,
                     "width %d and height %d must be in 1 .. %d", (int)width, (int)height,
                     M3G_MAX_VIEWPORT_DIMENSION);
    }
}

JNIEXPORT jint JNICALL M3GJNI_FN(graphics3dGetViewport)(JNIEnv *env, jclass cls, jlong h,
                                                        jint which)
{
    (void)cls;
    g3djni *c = ctx_of(env, h, "Graphics3D.getViewport");
    if (c == NULL) {
        return 0;
    }
    switch (which) {
    case 0:
        return m3g_graphics3d_get_viewport_x(c->g);
    case 1:
        return m3g_graphics3d_get_viewport_y(c->g);
    case 2:
        return m3g_graphics3d_get_viewport_width(c->g);
    default:
        return m3g_graphics3d_get_viewport_height(c->g);
    }
}

JNIEXPORT void JNICALL M3GJNI_FN(graphics3dSetDepthRange)(JNIEnv *env, jclass cls, jlong h,
                                                          jfloat n, jfloat f)
{
    (void)cls;
    const char *where = "Graphics3D.setDepthRange";
    g3djni *c = ctx_of(env, h, where);
    if (c != NULL) {
        m3gjni_check(env, m3g_graphics3d_set_depth_range(c->g, n, f), where,
                     "near %g and far %g must be in [0, 1]", (double)n, (double)f);
    }
}

JNIEXPORT jfloat JNICALL M3GJNI_FN(graphics3dGetDepthRange)(JNIEnv *env, jclass cls, jlong h,
                                                            jboolean far_value)
{
    (void)cls;
    g3djni *c = ctx_of(env, h, "Graphics3D.getDepthRange");
    if (c == NULL) {
        return 0.0f;
    }
    return far_value ? m3g_graphics3d_get_depth_range_far(c->g)
                     : m3g_graphics3d_get_depth_range_near(c->g);
}

/* ---- camera and lights ---------------------------------------------------------------- */

JNIEXPORT void JNICALL M3GJNI_FN(graphics3dSetCamera)(JNIEnv *env, jclass cls, jlong h,
                                                      jobject jcamera, jfloatArray m)
{
    (void)cls;
    const char *where = "Graphics3D.setCamera";
    g3djni *c = ctx_of(env, h, where);
    m3g_camera *cam = c == NULL ? NULL : m3gjni_camera(env, jcamera, where);
    m3g_transform t;
    const m3g_transform *tp = matrix_in(env, m, &t);
    if (failed(env)) {
        return;
    }
    m3g_status s = m3g_graphics3d_set_camera(c->g, cam, tp);
    m3gjni_check(env, s, where, s == M3G_ARITHMETIC ? "the transform is not invertible" : NULL);
}

JNIEXPORT jobject JNICALL M3GJNI_FN(graphics3dGetCamera)(JNIEnv *env, jclass cls, jlong h,
                                                         jfloatArray m)
{
    (void)cls;
    g3djni *c = ctx_of(env, h, "Graphics3D.getCamera");
    m3g_transform t;
    /* Start from the caller's matrix: it is left as it was if the core has
     * nothing to write (no camera). */
    const m3g_transform *tp = c == NULL ? NULL : matrix_in(env, m, &t);
    if (failed(env)) {
        return NULL;
    }
    m3g_camera *cam = m3g_graphics3d_get_camera(c->g, tp == NULL ? NULL : &t);
    if (tp != NULL && !m3gjni_store_matrix(env, m, &t)) {
        return NULL;
    }
    return m3gjni_peer(env, M3G_OBJECT(cam));
}

JNIEXPORT jint JNICALL M3GJNI_FN(graphics3dAddLight)(JNIEnv *env, jclass cls, jlong h,
                                                     jobject jlight, jfloatArray m)
{
    (void)cls;
    const char *where = "Graphics3D.addLight";
    g3djni *c = ctx_of(env, h, where);
    m3g_light *light = c == NULL ? NULL : m3gjni_light(env, jlight, where);
    m3g_transform t;
    const m3g_transform *tp = matrix_in(env, m, &t);
    if (failed(env)) {
        return -1;
    }
    int index = -1;
    m3g_status s = m3g_graphics3d_add_light(c->g, light, tp, &index);
    if (!m3gjni_check(env, s, where, s == M3G_NULL_POINTER ? "light is null" : NULL)) {
        return -1;
    }
    return index;
}

JNIEXPORT void JNICALL M3GJNI_FN(graphics3dSetLight)(JNIEnv *env, jclass cls, jlong h,
                                                     jint index, jobject jlight, jfloatArray m)
{
    (void)cls;
    const char *where = "Graphics3D.setLight";
    g3djni *c = ctx_of(env, h, where);
    m3g_light *light = c == NULL ? NULL : m3gjni_light(env, jlight, where);
    m3g_transform t;
    const m3g_transform *tp = matrix_in(env, m, &t);
    if (failed(env)) {
        return;
    }
    m3g_status s = m3g_graphics3d_set_light(c->g, index, light, tp);
    m3gjni_check(env, s, where, "index %d, %d lights", (int)index,
                 m3g_graphics3d_get_light_count(c->g));
}

JNIEXPORT jobject JNICALL M3GJNI_FN(graphics3dGetLight)(JNIEnv *env, jclass cls, jlong h,
                                                        jint index, jfloatArray m)
{
    (void)cls;
    const char *where = "Graphics3D.getLight";
    g3djni *c = ctx_of(env, h, where);
    m3g_transform t;
    const m3g_transform *tp = c == NULL ? NULL : matrix_in(env, m, &t);
    if (failed(env)) {
        return NULL;
    }
    m3g_light *light = NULL;
    m3g_status s = m3g_graphics3d_get_light(c->g, index, &light, tp == NULL ? NULL : &t);
    if (!m3gjni_check(env, s, where, "index %d, %d lights", (int)index,
                      m3g_graphics3d_get_light_count(c->g))) {
        return NULL;
    }
    if (tp != NULL && !m3gjni_store_matrix(env, m, &t)) {
        return NULL;
    }
    return m3gjni_peer(env, M3G_OBJECT(light));
}

JNIEXPORT jint JNICALL M3GJNI_FN(graphics3dGetLightCount)(JNIEnv *env, jclass cls, jlong h)
{
    (void)cls;
    g3djni *c = ctx_of(env, h, "Graphics3D.getLightCount");
    return c == NULL ? 0 : m3g_graphics3d_get_light_count(c->g);
}

JNIEXPORT void JNICALL M3GJNI_FN(graphics3dResetLights)(JNIEnv *env, jclass cls, jlong h)
{
    (void)cls;
    g3djni *c = ctx_of(env, h, "Graphics3D.resetLights");
    if (c != NULL) {
        m3g_graphics3d_reset_lights(c->g);
    }
}

/* ---- drawing ----------------------------------------------------------------------------- */

JNIEXPORT void JNICALL M3GJNI_FN(graphics3dClear)(JNIEnv *env, jclass cls, jlong h,
                                                  jobject jbackground)
{
    (void)cls;
    const char *where = "Graphics3D.clear";
    g3djni *c = ctx_of(env, h, where);
    m3g_background *b = c == NULL ? NULL : m3gjni_background(env, jbackground, where);
    if (failed(env)) {
        return;
    }
    m3g_status s = m3g_graphics3d_clear(c->g, b);
    m3gjni_check(env, s, where,
                 s == M3G_INVALID_OPERATION ? "no target is bound"
                 : s == M3G_INVALID_VALUE
                     ? "the background image format does not match the target"
                     : NULL);
}

JNIEXPORT void JNICALL M3GJNI_FN(graphics3dRenderWorld)(JNIEnv *env, jclass cls, jlong h,
                                                        jobject jworld)
{
    (void)cls;
    const char *where = "Graphics3D.render";
    g3djni *c = ctx_of(env, h, where);
    m3g_world *w = c == NULL ? NULL : m3gjni_world(env, jworld, where);
    if (failed(env)) {
        return;
    }
    m3g_reason why = M3G_REASON_NONE;
    m3g_status s = m3g_graphics3d_render_world_ex(c->g, w, &why);
    if (s == M3G_NULL_POINTER) {
        m3gjni_check(env, s, where, "world is null");
    } else if (s != M3G_OK) {
        m3gjni_check_why(env, s, why, where);
    }
}

JNIEXPORT void JNICALL M3GJNI_FN(graphics3dRenderNode)(JNIEnv *env, jclass cls, jlong h,
                                                       jobject jnode, jfloatArray m)
{
    (void)cls;
    const char *where = "Graphics3D.render";
    g3djni *c = ctx_of(env, h, where);
    m3g_node *node = c == NULL ? NULL : m3gjni_node(env, jnode, where);
    m3g_transform t;
    const m3g_transform *tp = matrix_in(env, m, &t);
    if (failed(env)) {
        return;
    }
    m3g_status s = m3g_graphics3d_render_node(c->g, node, tp);
    if (s == M3G_NULL_POINTER) {
        m3gjni_check(env, s, where, "node is null");
    } else if (s == M3G_INVALID_VALUE) {
        m3gjni_check(env, s, where, "the node must be a Mesh, Sprite3D or Group");
    } else if (s == M3G_INVALID_OPERATION) {
        m3gjni_check(env, s, where,
                     m3g_graphics3d_has_target(c->g)
                         ? "no camera set, or vertex data that cannot be drawn"
                         : "no target is bound");
    } else {
        m3gjni_check(env, s, where, NULL);
    }
}

JNIEXPORT void JNICALL M3GJNI_FN(graphics3dRenderVertices)(JNIEnv *env, jclass cls, jlong h,
                                                           jobject jvb, jobject jib,
                                                           jobject jappearance, jfloatArray m,
                                                           jint scope)
{
    (void)cls;
    const char *where = "Graphics3D.render";
    g3djni *c = ctx_of(env, h, where);
    m3g_vertex_buffer *vb = c == NULL ? NULL : m3gjni_vertex_buffer(env, jvb, where);
    m3g_index_buffer *ib = m3gjni_index_buffer(env, jib, where);
    m3g_appearance *app = m3gjni_appearance(env, jappearance, where);
    m3g_transform t;
    const m3g_transform *tp = matrix_in(env, m, &t);
    if (failed(env)) {
        return;
    }
    m3g_status s = m3g_graphics3d_render_vertices(c->g, vb, ib, app, tp, scope);
    if (s == M3G_NULL_POINTER) {
        m3gjni_check(env, s, where, "%s is null",
                     vb == NULL ? "vertices" : ib == NULL ? "triangles" : "appearance");
    } else if (s == M3G_INVALID_OPERATION) {
        m3gjni_check(env, s, where,
                     m3g_graphics3d_has_target(c->g)
                         ? "no camera set, vertices without positions, or indices past the "
                           "vertex buffer"
                         : "no target is bound");
    } else {
        m3gjni_check(env, s, where, NULL);
    }
}
