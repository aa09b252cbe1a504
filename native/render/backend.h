/*
 * backend.h - the interface between Graphics3D and a GL backend (OSMesa,
 * EGL). Kept free of GL headers: a backend includes its own API's headers
 * (desktop GL for OSMesa), which clash with the GLES ones the emitter uses.
 *
 * A backend's library (libOSMesa, libEGL) is opened at run time with
 * dlopen, never linked: libm3g loads on a machine that has neither, and a
 * backend whose library is missing fails to open with the reason.
 */
#ifndef M3G_RENDER_BACKEND_H
#define M3G_RENDER_BACKEND_H

#include <m3g/graphics3d.h>
#include <stddef.h>

/* Looks a GL entry point up by name in the backend; NULL when missing. */
typedef void (*m3g_gl_proc)(void);
typedef m3g_gl_proc (*m3g_gl_lookup_fn)(void *state, const char *name);

/*
 * A backend owns a GL context and an RGBA8 colour surface with a depth
 * buffer (24 bits where the driver has it); the emitter draws with whatever
 * is current.
 *   open:  opens the backend's library, sets up the display and the context
 *          (no surface yet); *state is the backend's own. On failure nothing
 *          is left open and `reason` (may be NULL) says why in one line.
 *          M3G_INVALID_OPERATION when the library is missing or the driver
 *          refuses, M3G_NO_MEMORY.
 *   begin: makes a width x height surface current (re-created only when the size changes);
 *          contents undefined. Same errors. While a caller's surface is
 *          attached: that surface with its context instead (size ignored).
 *   end:   releases the context (the surface is kept); EGL makes what was
 *          current on the thread before begin current again.
 *   close: destroys everything open, begin and attach created.
 *   lookup: GL entry points by name, core ones included.
 *   attach: (NULL when the backend has no such surfaces) checks a caller's
 *          EGL surface (m3g_graphics3d_bind_egl_surface: its errors, the
 *          clip excepted) and makes begin use it until detach; makes the
 *          context when t->context is EGL_NO_CONTEXT.
 *   detach: back to the backend's own surface; destroys what attach made.
 */
typedef struct m3g_backend_ops {
    m3g_backend id;
    const char *name;
    m3g_status (*open)(void **state, char *reason, size_t reason_size);
    m3g_status (*begin)(void *state, int width, int height);
    void (*end)(void *state);
    void (*close)(void *state);
    m3g_gl_lookup_fn lookup;
    m3g_status (*attach)(void *state, const m3g_egl_target *t);
    void (*detach)(void *state);
} m3g_backend_ops;

#ifdef M3G_HAVE_OSMESA
extern const m3g_backend_ops m3g_backend_osmesa;
#endif
#ifdef M3G_HAVE_EGL
extern const m3g_backend_ops m3g_backend_egl;
#endif

/* --- backend_dl.c: the backends' libraries, opened at run time ------------- */

/*
 * Opens the library named by the environment variable `env_var` when it is
 * set and not empty, else the first of the NULL-terminated `sonames` that
 * loads. The handle into *handle. M3G_INVALID_OPERATION with the loader's
 * message in `reason` when none loads.
 */
m3g_status m3g_dl_open(const char *env_var, const char *const *sonames, void **handle,
                       char *reason, size_t reason_size);
/* The named function of an open library, NULL (and the reason) when it has
 * none. */
m3g_gl_proc m3g_dl_sym(void *handle, const char *name, char *reason, size_t reason_size);
/* Closes what m3g_dl_open opened (the library itself stays mapped: GL
 * drivers do not survive being unloaded and loaded again). NULL ignored. */
void m3g_dl_close(void *handle);
/* snprintf into reason when it is not NULL. */
void m3g_backend_reason(char *reason, size_t reason_size, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

#endif
