/*
 * fog.h - Fog: exponential or linear fog with a color.
 *
 * The color is 0x00RRGGBB: the alpha byte is ignored on input and reads back
 * as 0. Animatable (spec semantics 2.2): M3G_COLOR (each component clamped to
 * [0, 1], times 255, rounded half away from zero), M3G_DENSITY (negative
 * values become 0), M3G_NEAR_DISTANCE and M3G_FAR_DISTANCE (not clamped). It
 * has no references.
 */
#ifndef M3G_FOG_H
#define M3G_FOG_H

#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Modes (Fog.LINEAR shares its name with KeyframeSequence.LINEAR, hence the
 * class prefix). */
#define M3G_EXPONENTIAL 80
#define M3G_FOG_LINEAR 81

/*
 * New Fog (one reference to the caller): M3G_FOG_LINEAR, density 1, near 0,
 * far 1, color 0x00000000.
 * Errors: M3G_NULL_POINTER (out NULL); M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_fog_create(m3g_fog **out);
/* NULL when obj is not a Fog. */
M3G_API m3g_fog *m3g_as_fog(m3g_object *obj);

/* Errors: M3G_INVALID_VALUE (not M3G_EXPONENTIAL or M3G_FOG_LINEAR). */
M3G_API m3g_status m3g_fog_set_mode(m3g_fog *f, int mode);
M3G_API int m3g_fog_get_mode(const m3g_fog *f);
/* Density of the exponential mode. Errors: M3G_INVALID_VALUE (negative, or NaN). */
M3G_API m3g_status m3g_fog_set_density(m3g_fog *f, float density);
M3G_API float m3g_fog_get_density(const m3g_fog *f);
/* Distances of the linear mode; any values are accepted (near may equal or
 * exceed far). */
M3G_API void m3g_fog_set_linear(m3g_fog *f, float near_distance, float far_distance);
M3G_API float m3g_fog_get_near_distance(const m3g_fog *f);
M3G_API float m3g_fog_get_far_distance(const m3g_fog *f);
/* rgb as 0x??RRGGBB; the top byte is ignored. */
M3G_API void m3g_fog_set_color(m3g_fog *f, uint32_t rgb);
/* 0x00RRGGBB. */
M3G_API uint32_t m3g_fog_get_color(const m3g_fog *f);

#ifdef __cplusplus
}
#endif
#endif
