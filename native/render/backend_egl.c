/* backend_egl.c - the EGL backend: an OpenGL ES 1.1 context on a pbuffer,
 * on Mesa's surfaceless platform when the library has it (no display
 * server needed), else on EGL's default display (devices). libEGL is
 * opened at run time (backend_dl.c). */
#include "m3g_internal.h"
#include "backend.h"
#define EGL_EGL_PROTOTYPES 0 /* every call goes through the table below */
#include <EGL/egl.h>
#include <EGL/eglext.h>

/* The EGL calls the backend makes, resolved by name (EGL 1.4 core). */
#define EGL_FUNCTIONS(X)                                                                     \
    X(const char *, eglQueryString, (EGLDisplay dpy, EGLint name))                           \
    X(__eglMustCastToProperFunctionPointerType, eglGetProcAddress, (const char *name))       \
    X(EGLDisplay, eglGetDisplay, (EGLNativeDisplayType id))                                  \
    X(EGLBoolean, eglInitialize, (EGLDisplay dpy, EGLint * major, EGLint * minor))           \
    X(EGLBoolean, eglChooseConfig,                                                           \
      (EGLDisplay dpy, const EGLint *attribs, EGLConfig *configs, EGLint size, EGLint *n))   \
    X(EGLBoolean, eglBindAPI, (EGLenum api))                                                 \
    X(EGLContext, eglCreateContext,                                                          \
      (EGLDisplay dpy, EGLConfig config, EGLContext share, const EGLint *attribs))           \
    X(EGLSurface, eglCreatePbufferSurface,                                                   \
      (EGLDisplay dpy, EGLConfig config, const EGLint *attribs))                             \
    X(EGLBoolean, eglMakeCurrent,                                                            \
      (EGLDisplay dpy, EGLSurface draw, EGLSurface read, EGLContext ctx))                    \
    X(EGLBoolean, eglDestroySurface, (EGLDisplay dpy, EGLSurface surface))                   \
    X(EGLBoolean, eglDestroyContext, (EGLDisplay dpy, EGLContext ctx))                       \
    X(EGLBoolean, eglTerminate, (EGLDisplay dpy))                                            \
    X(EGLint, eglGetError, (void))                                                           \
    X(EGLDisplay, eglGetCurrentDisplay, (void))                                              \
    X(EGLSurface, eglGetCurrentSurface, (EGLint readdraw))                                   \
    X(EGLContext, eglGetCurrentContext, (void))                                              \
    X(EGLBoolean, eglQuerySurface,                                                           \
      (EGLDisplay dpy, EGLSurface surface, EGLint attribute, EGLint * value))                \
    X(EGLBoolean, eglQueryContext,                                                           \
      (EGLDisplay dpy, EGLContext ctx, EGLint attribute, EGLint * value))

/* libEGL.so.1 on Linux (glvnd and Mesa alike); Android has no version. */
static const char *const sonames[] = {"libEGL.so.1", "libEGL.so", NULL};

typedef struct egl_state {
    void *library;
#define EGL_FIELD(ret, name, params) ret(EGLAPIENTRY *name) params;
    EGL_FUNCTIONS(EGL_FIELD)
#undef EGL_FIELD
    EGLDisplay display;
    EGLConfig config;
    EGLContext context;
    EGLSurface surface;
    int width, height;
    int owns_display; /* initialised here, so terminated at close */
    /* what was current on the thread when begin ran (end restores it) */
    EGLDisplay prev_display;
    EGLSurface prev_draw, prev_read;
    EGLContext prev_context;
    /* a caller's surface (attach): begin makes it current with
     * user_context, which attach created when made_context is set */
    EGLDisplay user_display;
    EGLSurface user_surface;
    EGLContext user_context;
    int made_context;
} egl_state;

static const EGLint es1_context_attribs[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};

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

static EGLDisplay get_display(const egl_state *s)
{
#ifdef EGL_PLATFORM_SURFACELESS_MESA
    const char *client = s->eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (has_extension(client, "EGL_MESA_platform_surfaceless") &&
        has_extension(client, "EGL_EXT_platform_base")) {
        PFNEGLGETPLATFORMDISPLAYEXTPROC get =
            (PFNEGLGETPLATFORMDISPLAYEXTPROC)s->eglGetProcAddress("eglGetPlatformDisplayEXT");
        if (get) {
            EGLDisplay d = get(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
            if (d != EGL_NO_DISPLAY)
                return d;
        }
    }
#endif
    return s->eglGetDisplay(EGL_DEFAULT_DISPLAY);
}

static void egl_close(void *state);

/* Fails the open: the reason with EGL's error code, everything closed. */
static m3g_status egl_fail(egl_state *s, const char *what, char *reason, size_t reason_size)
{
    m3g_backend_reason(reason, reason_size, "%s failed (EGL error 0x%04X)", what,
               (unsigned)s->eglGetError());
    egl_close(s);
    return M3G_INVALID_OPERATION;
}

static m3g_status egl_open(void **state, char *reason, size_t reason_size)
{
    EGLint depth_sizes[2] = {24, 16};
    EGLint major, minor, n = 0;
    int i;
    m3g_status st;
    egl_state *s = (egl_state *)m3g_alloc(sizeof *s);
    if (!s)
        return M3G_NO_MEMORY;
    s->display = EGL_NO_DISPLAY;
    s->surface = EGL_NO_SURFACE;
    s->context = EGL_NO_CONTEXT;
    s->user_display = EGL_NO_DISPLAY;
    s->owns_display = 0;
    st = m3g_dl_open("M3G_EGL_LIBRARY", sonames, &s->library, reason, reason_size);
    if (st != M3G_OK) {
        m3g_free(s, sizeof *s);
        return st;
    }
#define EGL_LOAD(ret, name, params)                                                          \
    s->name = (ret(EGLAPIENTRY *) params)m3g_dl_sym(s->library, #name, reason, reason_size); \
    if (!s->name) {                                                                          \
        egl_close(s);                                                                        \
        return M3G_INVALID_OPERATION;                                                        \
    }
    EGL_FUNCTIONS(EGL_LOAD)
#undef EGL_LOAD
    s->display = get_display(s);
    if (s->display == EGL_NO_DISPLAY)
        return egl_fail(s, "eglGetDisplay", reason, reason_size);
    /* A display the VM initialised already (the same EGL_DEFAULT_DISPLAY,
     * or Mesa's one surfaceless display) answers queries: it stays the VM's,
     * not terminated at close. */
    s->owns_display = s->eglQueryString(s->display, EGL_VERSION) == NULL;
    if (!s->eglInitialize(s->display, &major, &minor)) {
        s->display = EGL_NO_DISPLAY; /* nothing to terminate */
        return egl_fail(s, "eglInitialize", reason, reason_size);
    }
    for (i = 0; i < 2 && n < 1; i++) {
        EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                            EGL_OPENGL_ES_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                            EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE,
                            depth_sizes[i], EGL_NONE};
        if (!s->eglChooseConfig(s->display, attribs, &s->config, 1, &n))
            n = 0;
    }
    if (n < 1) {
        m3g_backend_reason(reason, reason_size,
                   "no RGBA8888 pbuffer config for OpenGL ES 1.1 with a depth buffer");
        egl_close(s);
        return M3G_INVALID_OPERATION;
    }
    if (!s->eglBindAPI(EGL_OPENGL_ES_API))
        return egl_fail(s, "eglBindAPI(EGL_OPENGL_ES_API)", reason, reason_size);
    s->context =
        s->eglCreateContext(s->display, s->config, EGL_NO_CONTEXT, es1_context_attribs);
    if (s->context == EGL_NO_CONTEXT)
        return egl_fail(s, "eglCreateContext (OpenGL ES 1.1)", reason, reason_size);
    *state = s;
    return M3G_OK;
}

/* Remembers what is current on this thread (for egl_end). */
static void save_current(egl_state *s)
{
    s->prev_display = s->eglGetCurrentDisplay();
    s->prev_draw = s->eglGetCurrentSurface(EGL_DRAW);
    s->prev_read = s->eglGetCurrentSurface(EGL_READ);
    s->prev_context = s->eglGetCurrentContext();
}

static m3g_status egl_begin(void *state, int width, int height)
{
    egl_state *s = (egl_state *)state;
    save_current(s);
    if (s->user_display != EGL_NO_DISPLAY)
        return s->eglMakeCurrent(s->user_display, s->user_surface, s->user_surface,
                                 s->user_context)
                   ? M3G_OK
                   : M3G_INVALID_OPERATION;
    if (s->surface == EGL_NO_SURFACE || s->width != width || s->height != height) {
        EGLint attribs[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
        if (s->surface != EGL_NO_SURFACE) {
            s->eglMakeCurrent(s->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            s->eglDestroySurface(s->display, s->surface);
        }
        s->surface = s->eglCreatePbufferSurface(s->display, s->config, attribs);
        if (s->surface == EGL_NO_SURFACE) {
            s->width = s->height = 0;
            return s->eglGetError() == EGL_BAD_ALLOC ? M3G_NO_MEMORY : M3G_INVALID_OPERATION;
        }
        s->width = width;
        s->height = height;
    }
    return s->eglMakeCurrent(s->display, s->surface, s->surface, s->context)
               ? M3G_OK
               : M3G_INVALID_OPERATION;
}

static void egl_end(void *state)
{
    egl_state *s = (egl_state *)state;
    if (s->prev_context != EGL_NO_CONTEXT)
        s->eglMakeCurrent(s->prev_display, s->prev_draw, s->prev_read, s->prev_context);
    else
        s->eglMakeCurrent(s->user_display != EGL_NO_DISPLAY ? s->user_display : s->display,
                          EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

/* M3G_INVALID_VALUE for a NULL handle or a size that is not the surface's;
 * M3G_INVALID_OPERATION when EGL refuses the handles. */
static m3g_status egl_attach(void *state, const m3g_egl_target *t)
{
    egl_state *s = (egl_state *)state;
    EGLDisplay d = (EGLDisplay)t->display;
    EGLSurface surface = (EGLSurface)t->surface;
    EGLContext c = (EGLContext)t->context;
    EGLint w = 0, h = 0, id = 0, n = 0, type = 0, version = 0;
    EGLConfig config;
    if (d == EGL_NO_DISPLAY || surface == EGL_NO_SURFACE)
        return M3G_INVALID_VALUE;
    /* EGL checks the handles: a display not initialised, or a surface not
     * of it, fails the query (EGL_BAD_DISPLAY, EGL_BAD_SURFACE) */
    if (!s->eglQuerySurface(d, surface, EGL_WIDTH, &w) ||
        !s->eglQuerySurface(d, surface, EGL_HEIGHT, &h) ||
        !s->eglQuerySurface(d, surface, EGL_CONFIG_ID, &id))
        return M3G_INVALID_OPERATION;
    if (w != t->width || h != t->height)
        return M3G_INVALID_VALUE;
    if (c != EGL_NO_CONTEXT) {
        /* the emitter is OpenGL ES 1.x fixed function */
        if (!s->eglQueryContext(d, c, EGL_CONTEXT_CLIENT_TYPE, &type) ||
            !s->eglQueryContext(d, c, EGL_CONTEXT_CLIENT_VERSION, &version) ||
            type != EGL_OPENGL_ES_API || version != 1)
            return M3G_INVALID_OPERATION;
        s->made_context = 0;
    } else {
        EGLint attribs[] = {EGL_CONFIG_ID, id, EGL_NONE};
        if (!s->eglChooseConfig(d, attribs, &config, 1, &n) || n < 1 ||
            !s->eglBindAPI(EGL_OPENGL_ES_API))
            return M3G_INVALID_OPERATION;
        c = s->eglCreateContext(d, config, EGL_NO_CONTEXT, es1_context_attribs);
        if (c == EGL_NO_CONTEXT)
            return s->eglGetError() == EGL_BAD_ALLOC ? M3G_NO_MEMORY : M3G_INVALID_OPERATION;
        s->made_context = 1;
    }
    s->user_display = d;
    s->user_surface = surface;
    s->user_context = c;
    return M3G_OK;
}

static void egl_detach(void *state)
{
    egl_state *s = (egl_state *)state;
    if (s->user_display != EGL_NO_DISPLAY && s->made_context)
        s->eglDestroyContext(s->user_display, s->user_context);
    s->user_display = EGL_NO_DISPLAY;
    s->made_context = 0;
}

/* Also undoes a partial open: every field is checked. */
static void egl_close(void *state)
{
    egl_state *s = (egl_state *)state;
    if (s->display != EGL_NO_DISPLAY) {
        egl_detach(s);
        /* only when it is ours: a VM's context may be current on it */
        if (s->eglGetCurrentContext() == s->context)
            s->eglMakeCurrent(s->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (s->surface != EGL_NO_SURFACE)
            s->eglDestroySurface(s->display, s->surface);
        if (s->context != EGL_NO_CONTEXT)
            s->eglDestroyContext(s->display, s->context);
        if (s->owns_display)
            s->eglTerminate(s->display);
    }
    m3g_dl_close(s->library);
    m3g_free(s, sizeof *s);
}

/* Core GL ES functions too (EGL 1.5, EGL_KHR_get_all_proc_addresses): the
 * library never links libGLESv1_CM's symbols, which would clash with
 * OSMesa's gl* in the same process. */
static m3g_gl_proc egl_lookup(void *state, const char *name)
{
    return (m3g_gl_proc)((egl_state *)state)->eglGetProcAddress(name);
}

const m3g_backend_ops m3g_backend_egl = {
    .id = M3G_BACKEND_EGL,
    .name = "egl",
    .open = egl_open,
    .begin = egl_begin,
    .end = egl_end,
    .close = egl_close,
    .lookup = egl_lookup,
    .attach = egl_attach,
    .detach = egl_detach,
};
