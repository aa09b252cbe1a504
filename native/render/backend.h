/*
 * backend.h - the interface between Graphics3D and a GL backend (OSMesa,
 * EGL). Kept free of GL headers: a backend includes its own API's headers
 * (desktop GL for OSMesa), which clash with the GLES ones the emitter uses.
 */
#ifndef M3G_RENDER_BACKEND_H
#define M3G_RENDER_BACKEND_H

#include <m3g/graphics3d.h>

/* Looks a GL entry point up by name in the backend; NULL when missing. */
typedef void (*m3g_gl_proc)(void);
typedef m3g_gl_proc (*m3g_gl_lookup_fn)(const char *name);

/*
 * A backend owns a GL context and an RGBA8 colour surface with a depth
 * buffer (24 bits where the driver has it); the emitter draws with whatever
 * is current.
 *   open:  sets up the display and the context (no surface yet); *state is
 *          the backend's own. M3G_INVALID_OPERATION when the driver is
 *          missing or refuses, M3G_NO_MEMORY.
 *   begin: makes a width x height surface current (re-created only when the
 *          size changes); contents undefined. Same errors.
 *   end:   detaches the context from the thread (the surface is kept).
 *   close: destroys everything open and begin created.
 *   lookup: GL entry points by name, core ones included.
 */
typedef struct m3g_backend_ops {
    m3g_backend id;
    const char *name;
    m3g_status (*open)(void **state);
    m3g_status (*begin)(void *state, int width, int height);
    void (*end)(void *state);
    void (*close)(void *state);
    m3g_gl_lookup_fn lookup;
} m3g_backend_ops;

#ifdef M3G_HAVE_OSMESA
extern const m3g_backend_ops m3g_backend_osmesa;
#endif
#ifdef M3G_HAVE_EGL
extern const m3g_backend_ops m3g_backend_egl;
#endif

#endif
