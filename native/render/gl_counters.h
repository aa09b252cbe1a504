/*
 * gl_counters.h - how many GL calls a Graphics3D made: the ones that set
 * state and the draw calls, counted by the emitter's state shadow
 * (gl_state.h) since the context was created. For the tests and the
 * benchmarks, which link the static library and put native/render on their
 * include path: not part of the public API, not exported by libm3g.so.
 */
#ifndef M3G_GL_COUNTERS_H
#define M3G_GL_COUNTERS_H

#include <m3g/graphics3d.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct m3g_gl_counters {
    uint32_t state_calls; /* enables, modes, parameters, matrices, pointers, binds */
    uint32_t draw_calls;  /* glDrawArrays and glDrawElements */
} m3g_gl_counters;

/* The counts so far (they wrap at 2^32). */
void m3g_graphics3d_get_gl_counters(const m3g_graphics3d *g, m3g_gl_counters *out);

#ifdef __cplusplus
}
#endif

#endif
