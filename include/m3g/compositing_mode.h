/*
 * compositing_mode.h - CompositingMode: per-pixel blending, alpha test, depth
 * offset, and the depth test and depth/color/alpha write enables. Not
 * animatable; it has no references.
 */
#ifndef M3G_COMPOSITING_MODE_H
#define M3G_COMPOSITING_MODE_H

#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Blending modes (CompositingMode.ALPHA shares its name with
 * AnimationTrack.ALPHA, hence the class prefix). */
#define M3G_COMPOSITING_MODE_ALPHA 64
#define M3G_ALPHA_ADD 65
#define M3G_MODULATE 66
#define M3G_MODULATE_X2 67
#define M3G_REPLACE 68

/*
 * New CompositingMode (one reference to the caller): blending M3G_REPLACE,
 * alpha threshold 0, depth offset (0, 0), depth test, depth write, color write
 * and alpha write all enabled. Errors: M3G_NULL_POINTER (out NULL);
 * M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_compositing_mode_create(m3g_compositing_mode **out);
/* NULL when obj is not a CompositingMode. */
M3G_API m3g_compositing_mode *m3g_as_compositing_mode(m3g_object *obj);

/* Errors: M3G_INVALID_VALUE (not one of M3G_COMPOSITING_MODE_ALPHA ..
 * M3G_REPLACE, 64..68). */
M3G_API m3g_status m3g_compositing_mode_set_blending(m3g_compositing_mode *cm, int mode);
M3G_API int m3g_compositing_mode_get_blending(const m3g_compositing_mode *cm);
/* Fragments with alpha below the threshold are discarded (0: none).
 * Errors: M3G_INVALID_VALUE (outside [0, 1], or NaN). Stored as given. */
M3G_API m3g_status m3g_compositing_mode_set_alpha_threshold(m3g_compositing_mode *cm,
                                                            float threshold);
M3G_API float m3g_compositing_mode_get_alpha_threshold(const m3g_compositing_mode *cm);
/* Polygon offset (OpenGL glPolygonOffset factor and units); any values. */
M3G_API void m3g_compositing_mode_set_depth_offset(m3g_compositing_mode *cm, float factor,
                                                   float units);
M3G_API float m3g_compositing_mode_get_depth_offset_factor(const m3g_compositing_mode *cm);
M3G_API float m3g_compositing_mode_get_depth_offset_units(const m3g_compositing_mode *cm);

/* Enables: any non-zero value is true; the getters return 0 or 1. */
M3G_API void m3g_compositing_mode_set_depth_test_enable(m3g_compositing_mode *cm, int enable);
M3G_API int m3g_compositing_mode_is_depth_test_enabled(const m3g_compositing_mode *cm);
M3G_API void m3g_compositing_mode_set_depth_write_enable(m3g_compositing_mode *cm, int enable);
M3G_API int m3g_compositing_mode_is_depth_write_enabled(const m3g_compositing_mode *cm);
M3G_API void m3g_compositing_mode_set_color_write_enable(m3g_compositing_mode *cm, int enable);
M3G_API int m3g_compositing_mode_is_color_write_enabled(const m3g_compositing_mode *cm);
M3G_API void m3g_compositing_mode_set_alpha_write_enable(m3g_compositing_mode *cm, int enable);
M3G_API int m3g_compositing_mode_is_alpha_write_enabled(const m3g_compositing_mode *cm);

#ifdef __cplusplus
}
#endif
#endif
