/* backend_osmesa.c - the OSMesa backend: Mesa's software rasteriser drawing
 * into memory, no display or GPU needed. libOSMesa is opened at run time
 * (backend_dl.c); its prototypes below are only used for the types. */
#include "m3g_internal.h"
#include "backend.h"
#include <GL/osmesa.h>

/* The OSMesa calls the backend makes, resolved by name. */
#define OSMESA_FUNCTIONS(X)                                                                  \
    X(OSMesaContext, OSMesaCreateContextExt,                                                 \
      (GLenum format, GLint depth, GLint stencil, GLint accum, OSMesaContext share))         \
    X(GLboolean, OSMesaMakeCurrent,                                                          \
      (OSMesaContext ctx, void *buffer, GLenum type, GLsizei width, GLsizei height))         \
    X(void, OSMesaDestroyContext, (OSMesaContext ctx))                                       \
    X(OSMESAproc, OSMesaGetProcAddress, (const char *name))

/* Debian 12 (Mesa 22) ships libOSMesa.so.8; older Mesa had .so.6. Mesa
 * 25.1 dropped OSMesa: then this backend reports the missing library. */
static const char *const sonames[] = {"libOSMesa.so.8", "libOSMesa.so.6", NULL};

typedef struct osmesa_state {
    void *library;
#define OSMESA_FIELD(ret, name, params) ret(GLAPIENTRY *name) params;
    OSMESA_FUNCTIONS(OSMESA_FIELD)
#undef OSMESA_FIELD
    OSMesaContext ctx;
    void *buffer; /* width * height RGBA bytes, the colour surface */
    int width, height;
    int made_current; /* once: the context's one-time state is set */
} osmesa_state;

static void osm_close(void *state);

static m3g_status osm_open(void **state, char *reason, size_t reason_size)
{
    m3g_status st;
    osmesa_state *s = (osmesa_state *)m3g_alloc(sizeof *s);
    if (!s)
        return M3G_NO_MEMORY;
    st = m3g_dl_open("M3G_OSMESA_LIBRARY", sonames, &s->library, reason, reason_size);
    if (st != M3G_OK) {
        m3g_free(s, sizeof *s);
        return st;
    }
#define OSMESA_LOAD(ret, name, params)                                                       \
    s->name = (ret(GLAPIENTRY *) params)m3g_dl_sym(s->library, #name, reason, reason_size);  \
    if (!s->name) {                                                                          \
        osm_close(s);                                                                        \
        return M3G_INVALID_OPERATION;                                                        \
    }
    OSMESA_FUNCTIONS(OSMESA_LOAD)
#undef OSMESA_LOAD
    /* RGBA, 24-bit depth, no stencil or accumulation buffer */
    s->ctx = s->OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!s->ctx) {
        m3g_backend_reason(reason, reason_size, "OSMesaCreateContextExt failed");
        osm_close(s);
        return M3G_INVALID_OPERATION;
    }
    *state = s;
    return M3G_OK;
}

static m3g_status osm_begin(void *state, int width, int height)
{
    osmesa_state *s = (osmesa_state *)state;
    if (s->width != width || s->height != height) {
        void *b = m3g_alloc_array((size_t)width * (size_t)height, 4);
        if (!b)
            return M3G_NO_MEMORY;
        m3g_free_array(s->buffer, (size_t)s->width * (size_t)s->height, 4);
        s->buffer = b;
        s->width = width;
        s->height = height;
    }
    if (!s->OSMesaMakeCurrent(s->ctx, s->buffer, GL_UNSIGNED_BYTE, width, height))
        return M3G_INVALID_OPERATION;
    if (!s->made_current) {
        /* Desktop GL clamps lit vertex colours to [0, 1] before they are
         * interpolated; Mesa's GL ES 1.1 (the EGL backend, and the spec
         * lead's reference) does not, which brightens specular highlights
         * and over-lit vertex colours. Off (ARB_color_buffer_float, GL 3.0),
         * so both backends draw the same pixels. */
        PFNGLCLAMPCOLORPROC clamp =
            (PFNGLCLAMPCOLORPROC)s->OSMesaGetProcAddress("glClampColor");
        if (!clamp)
            clamp = (PFNGLCLAMPCOLORPROC)s->OSMesaGetProcAddress("glClampColorARB");
        if (clamp)
            clamp(GL_CLAMP_VERTEX_COLOR, GL_FALSE);
        s->made_current = 1;
    }
    return M3G_OK;
}

static void osm_end(void *state)
{
    (void)state; /* OSMesa has no "release current"; the next begin rebinds */
}

static void osm_close(void *state)
{
    osmesa_state *s = (osmesa_state *)state;
    if (s->ctx)
        s->OSMesaDestroyContext(s->ctx);
    m3g_free_array(s->buffer, (size_t)s->width * (size_t)s->height, 4);
    m3g_dl_close(s->library);
    m3g_free(s, sizeof *s);
}

static m3g_gl_proc osm_lookup(void *state, const char *name)
{
    return (m3g_gl_proc)((osmesa_state *)state)->OSMesaGetProcAddress(name);
}

const m3g_backend_ops m3g_backend_osmesa = {
    .id = M3G_BACKEND_OSMESA,
    .name = "osmesa",
    .open = osm_open,
    .begin = osm_begin,
    .end = osm_end,
    .close = osm_close,
    .lookup = osm_lookup,
};
