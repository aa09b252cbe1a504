/*
 * material.h - Material: ambient, diffuse, emissive and specular colors,
 * shininess and vertex color tracking, for lighting.
 *
 * Colors are 0xAARRGGBB. Only the diffuse color keeps its alpha (it is the
 * material's alpha); the alpha byte of the other three colors is ignored on
 * input and reads back as 0.
 *
 * Animatable (spec semantics 2.2): M3G_ALPHA (diffuse alpha),
 * M3G_AMBIENT_COLOR, M3G_DIFFUSE_COLOR (diffuse RGB only),
 * M3G_EMISSIVE_COLOR, M3G_SPECULAR_COLOR (each component clamped to [0, 1],
 * times 255, rounded half away from zero) and M3G_SHININESS (clamped to
 * [0, 128]). It has no references.
 */
#ifndef M3G_MATERIAL_H
#define M3G_MATERIAL_H

#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Color targets, OR-able in m3g_material_set_color (Material.AMBIENT shares
 * its name with Light.AMBIENT, hence the class prefix). */
#define M3G_MATERIAL_AMBIENT 1024
#define M3G_DIFFUSE 2048
#define M3G_EMISSIVE 4096
#define M3G_SPECULAR 8192

/*
 * New Material (one reference to the caller): ambient 0x00333333, diffuse
 * 0xFFCCCCCC, emissive 0x00000000, specular 0x00000000, shininess 0, vertex
 * color tracking disabled.
 * Errors: M3G_NULL_POINTER (out NULL); M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_material_create(m3g_material **out);
/* NULL when obj is not a Material. */
M3G_API m3g_material *m3g_as_material(m3g_object *obj);

/*
 * Sets every color named in `targets`, a non-empty OR of M3G_MATERIAL_AMBIENT,
 * M3G_DIFFUSE, M3G_EMISSIVE and M3G_SPECULAR, to argb.
 * Errors: M3G_INVALID_VALUE (targets 0 or with any other bit set; nothing
 * changes).
 */
M3G_API m3g_status m3g_material_set_color(m3g_material *m, int targets, uint32_t argb);
/* *argb <- the color of one target. Errors: M3G_INVALID_VALUE (target is not
 * exactly one of the four); M3G_NULL_POINTER (argb NULL). */
M3G_API m3g_status m3g_material_get_color(const m3g_material *m, int target, uint32_t *argb);
/* Errors: M3G_INVALID_VALUE (outside [0, 128], or NaN). */
M3G_API m3g_status m3g_material_set_shininess(m3g_material *m, float shininess);
M3G_API float m3g_material_get_shininess(const m3g_material *m);
/* Any non-zero value is true; the getter returns 0 or 1. */
M3G_API void m3g_material_set_vertex_color_tracking_enable(m3g_material *m, int enable);
M3G_API int m3g_material_is_vertex_color_tracking_enabled(const m3g_material *m);

#ifdef __cplusplus
}
#endif
#endif
