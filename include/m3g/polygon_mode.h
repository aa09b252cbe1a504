/*
 * polygon_mode.h - PolygonMode: culling, shading, winding and the lighting
 * and perspective-correction flags. Not animatable (animate() does not follow
 * an Appearance's PolygonMode); it has no references.
 */
#ifndef M3G_POLYGON_MODE_H
#define M3G_POLYGON_MODE_H

#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define M3G_CULL_BACK 160
#define M3G_CULL_FRONT 161
#define M3G_CULL_NONE 162
#define M3G_SHADE_FLAT 164
#define M3G_SHADE_SMOOTH 165
#define M3G_WINDING_CCW 168
#define M3G_WINDING_CW 169

/*
 * New PolygonMode (one reference to the caller): M3G_CULL_BACK,
 * M3G_SHADE_SMOOTH, M3G_WINDING_CCW; two-sided lighting, local camera lighting
 * and perspective correction disabled.
 * Errors: M3G_NULL_POINTER (out NULL); M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_polygon_mode_create(m3g_polygon_mode **out);
/* NULL when obj is not a PolygonMode. */
M3G_API m3g_polygon_mode *m3g_as_polygon_mode(m3g_object *obj);

/* Errors: M3G_INVALID_VALUE (not M3G_CULL_BACK, M3G_CULL_FRONT or M3G_CULL_NONE). */
M3G_API m3g_status m3g_polygon_mode_set_culling(m3g_polygon_mode *pm, int mode);
M3G_API int m3g_polygon_mode_get_culling(const m3g_polygon_mode *pm);
/* Errors: M3G_INVALID_VALUE (not M3G_SHADE_FLAT or M3G_SHADE_SMOOTH). */
M3G_API m3g_status m3g_polygon_mode_set_shading(m3g_polygon_mode *pm, int mode);
M3G_API int m3g_polygon_mode_get_shading(const m3g_polygon_mode *pm);
/* Errors: M3G_INVALID_VALUE (not M3G_WINDING_CCW or M3G_WINDING_CW). */
M3G_API m3g_status m3g_polygon_mode_set_winding(m3g_polygon_mode *pm, int mode);
M3G_API int m3g_polygon_mode_get_winding(const m3g_polygon_mode *pm);

/* Enables: any non-zero value is true; the getters return 0 or 1. */
M3G_API void m3g_polygon_mode_set_two_sided_lighting_enable(m3g_polygon_mode *pm, int enable);
M3G_API int m3g_polygon_mode_is_two_sided_lighting_enabled(const m3g_polygon_mode *pm);
M3G_API void m3g_polygon_mode_set_local_camera_lighting_enable(m3g_polygon_mode *pm, int enable);
M3G_API int m3g_polygon_mode_is_local_camera_lighting_enabled(const m3g_polygon_mode *pm);
M3G_API void m3g_polygon_mode_set_perspective_correction_enable(m3g_polygon_mode *pm,
                                                                int enable);
M3G_API int m3g_polygon_mode_is_perspective_correction_enabled(const m3g_polygon_mode *pm);

#ifdef __cplusplus
}
#endif
#endif
