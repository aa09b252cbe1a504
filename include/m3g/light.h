/*
 * light.h - Light: an AMBIENT, DIRECTIONAL (the default), OMNI or SPOT light
 * Node with a color, an intensity, distance attenuation (OMNI and SPOT) and a
 * spot cone (SPOT). A directional or spot light shines down its own -Z axis.
 *
 * Defaults: M3G_DIRECTIONAL, color 0x00FFFFFF, intensity 1, attenuation
 * constant 1, linear 0, quadratic 0, spot angle 45 degrees, spot exponent 0.
 *
 * Animatable (spec semantics 2.2), besides the Node properties: M3G_COLOR
 * (each component clamped to [0, 1], times 255, rounded half away from zero),
 * M3G_INTENSITY (not clamped), M3G_SPOT_ANGLE (clamped to [0, 90]) and
 * M3G_SPOT_EXPONENT (clamped to [0, 128]). A Light has no references of its
 * own; animate() follows none.
 */
#ifndef M3G_LIGHT_H
#define M3G_LIGHT_H

#include "m3g_types.h"
#include "transform.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Modes (Light.AMBIENT shares its name with Material.AMBIENT, hence the
 * class prefix). */
#define M3G_LIGHT_AMBIENT 128
#define M3G_DIRECTIONAL 129
#define M3G_OMNI 130
#define M3G_SPOT 131

/* New Light with the defaults above (one reference to the caller).
 * Errors: M3G_NULL_POINTER (out NULL); M3G_NO_MEMORY. */
M3G_API m3g_status m3g_light_create(m3g_light **out);
/* NULL when obj is not a Light. */
M3G_API m3g_light *m3g_as_light(m3g_object *obj);

/* Errors: M3G_INVALID_VALUE (not one of M3G_LIGHT_AMBIENT .. M3G_SPOT, 128..131). */
M3G_API m3g_status m3g_light_set_mode(m3g_light *l, int mode);
M3G_API int m3g_light_get_mode(const m3g_light *l);
/* rgb as 0x??RRGGBB; the top byte is ignored. */
M3G_API void m3g_light_set_color(m3g_light *l, uint32_t rgb);
/* 0x00RRGGBB. */
M3G_API uint32_t m3g_light_get_color(const m3g_light *l);
/* Any value (negative ones subtract light). */
M3G_API void m3g_light_set_intensity(m3g_light *l, float intensity);
M3G_API float m3g_light_get_intensity(const m3g_light *l);
/* Attenuation 1 / (constant + linear d + quadratic d^2) at distance d.
 * Errors (nothing changes): M3G_INVALID_VALUE (any of them negative, NaN or
 * infinite, or all three zero). */
M3G_API m3g_status m3g_light_set_attenuation(m3g_light *l, float constant, float linear,
                                             float quadratic);
M3G_API float m3g_light_get_constant_attenuation(const m3g_light *l);
M3G_API float m3g_light_get_linear_attenuation(const m3g_light *l);
M3G_API float m3g_light_get_quadratic_attenuation(const m3g_light *l);
/* Half-angle of the spot cone in degrees.
 * Errors: M3G_INVALID_VALUE (outside [0, 90], or NaN). */
M3G_API m3g_status m3g_light_set_spot_angle(m3g_light *l, float angle);
M3G_API float m3g_light_get_spot_angle(const m3g_light *l);
/* Errors: M3G_INVALID_VALUE (outside [0, 128], or NaN). */
M3G_API m3g_status m3g_light_set_spot_exponent(m3g_light *l, float exponent);
M3G_API float m3g_light_get_spot_exponent(const m3g_light *l);

#ifdef __cplusplus
}
#endif
#endif
