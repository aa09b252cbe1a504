/* backend_egl.c - the EGL backend: an OpenGL ES 1.1 context on a pbuffer,
 * on Mesa's surfaceless platform when the library has it (no display
 * server needed), else on EGL's default display (devices). */
#include "core/m3g_internal.h"
#include "render/backend.h"
#include <EGL/egl.h>
#include <EGL/eglext.h>

typedef struct egl_state {
    EGLDisplay display;
    EGLConfig config;
    EGLContext context;
    EGLSurface surface;
    int width, height;
} egl_state;

static int has_extension(const char *list, const char *name)
{
    size_t n = strlen(name);
    while (list && *list) {
        const char *end = strchr(list, ' ');
        size_t len = end ? (size_t)(end - list) : strlen(list);
        if (len == n && memcmp(list, name, n) == 0)
            return 1;
        list = end ? end + 1 : NULL;
    }
    return 0;
}

static EGLDisplay get_display(void)
{
#ifdef EGL_PLATFORM_SURFACELESS_MESA
    const char *client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (has_extension(client, "EGL_MESA_platform_surfaceless") &&
        has_extension(client, "EGL_EXT_platform_base")) {
        PFNEGLGETPLATFORMDISPLAYEXTPROC get =
            (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
        if (get) {
            EGLDisplay d = get(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
            if (d != EGL_NO_DISPLAY)
                return d;
        }
    }
#endif
    return eglGetDisplay(EGL_DEFAULT_DISPLAY);
}

static void egl_close(void *state);

static m3g_status egl_open(void **state)
{
    static const EGLint context_attribs[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
    EGLint depth_sizes[2] = {24, 16};
    EGLint major, minor, n = 0;
    int i;
    egl_state *s = (egl_state *)m3g_alloc(sizeof *s);
    if (!s)
        return M3G_NO_MEMORY;
    s->surface = EGL_NO_SURFACE;
    s->context = EGL_NO_CONTEXT;
    s->display = get_display();
    if (s->display == EGL_NO_DISPLAY || !eglInitialize(s->display, &major, &minor)) {
        m3g_free(s, sizeof *s);
        return M3G_INVALID_OPERATION;
    }
    for (i = 0; i < 2 && n < 1; i++) {
        EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                            EGL_OPENGL_ES_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                            EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE,
                            depth_sizes[i], EGL_NONE};
        if (!eglChooseConfig(s->display, attribs, &s->config, 1, &n))
            n = 0;
    }
    if (n < 1 || !eglBindAPI(EGL_OPENGL_ES_API)) {
        egl_close(s);
        return M3G_INVALID_OPERATION;
    }
    s->context = eglCreateContext(s->display, s->config, EGL_NO_CONTEXT, context_attribs);
    if (s->context == EGL_NO_CONTEXT) {
        egl_close(s);
        return M3G_INVALID_OPERATION;
    }
    *state = s;
    return M3G_OK;
}

static m3g_status egl_begin(void *state, int width, int height)
{
    egl_state *s = (egl_state *)state;
    if (s->surface == EGL_NO_SURFACE || s->width != width || s->height != height) {
        EGLint attribs[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
        if (s->surface != EGL_NO_SURFACE) {
            eglMakeCurrent(s->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            eglDestroySurface(s->display, s->surface);
        }
        s->surface = eglCreatePbufferSurface(s->display, s->config, attribs);
        if (s->surface == EGL_NO_SURFACE) {
            s->width = s->height = 0;
            return eglGetError() == EGL_BAD_ALLOC ? M3G_NO_MEMORY : M3G_INVALID_OPERATION;
        }
        s->width = width;
        s->height = height;
    }
    return eglMakeCurrent(s->display, s->surface, s->surface, s->context)
               ? M3G_OK
               : M3G_INVALID_OPERATION;
}

static void egl_end(void *state)
{
    egl_state *s = (egl_state *)state;
    eglMakeCurrent(s->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

static void egl_close(void *state)
{
    egl_state *s = (egl_state *)state;
    eglMakeCurrent(s->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (s->surface != EGL_NO_SURFACE)
        eglDestroySurface(s->display, s->surface);
    if (s->context != EGL_NO_CONTEXT)
        eglDestroyContext(s->display, s->context);
    eglTerminate(s->display);
    m3g_free(s, sizeof *s);
}

/* Core GL ES functions too (EGL 1.5, EGL_KHR_get_all_proc_addresses): the
 * library never links libGLESv1_CM's symbols, which would clash with
 * OSMesa's gl* in the same process. */
static m3g_gl_proc egl_lookup(const char *name)
{
    return (m3g_gl_proc)eglGetProcAddress(name);
}

const m3g_backend_ops m3g_backend_egl = {
    .id = M3G_BACKEND_EGL,
    .name = "egl",
    .open = egl_open,
    .begin = egl_begin,
    .end = egl_end,
    .close = egl_close,
    .lookup = egl_lookup,
};
