/*
 * transformable.h - Transformable: translation T, orientation R (unit
 * quaternion), scale S and a general matrix M; composite C = T R S M.
 * Angles are in degrees.
 */
#ifndef M3G_TRANSFORMABLE_H
#define M3G_TRANSFORMABLE_H

#include "m3g_types.h"
#include "transform.h"

#ifdef __cplusplus
extern "C" {
#endif

/* NULL when obj is not a Transformable. */
M3G_API m3g_transformable *m3g_as_transformable(m3g_object *obj);

/* Errors (all setters taking an angle): M3G_INVALID_VALUE (angle != 0 with a zero axis). */
M3G_API m3g_status m3g_transformable_set_orientation(m3g_transformable *t, float angle, float ax,
                                                     float ay, float az);
M3G_API m3g_status m3g_transformable_post_rotate(m3g_transformable *t, float angle, float ax,
                                                 float ay, float az);
M3G_API m3g_status m3g_transformable_pre_rotate(m3g_transformable *t, float angle, float ax,
                                                float ay, float az);
/* Writes (angle degrees, ax, ay, az); the axis is (0,0,1) for angle 0.
 * Errors: M3G_NULL_POINTER, M3G_INVALID_VALUE (count < 4). */
M3G_API m3g_status m3g_transformable_get_orientation(const m3g_transformable *t, float *out,
                                                     int count);
/* The orientation as a unit quaternion (x, y, z, w). */
M3G_API void m3g_transformable_get_orientation_quat(const m3g_transformable *t, float out[4]);

M3G_API void m3g_transformable_set_scale(m3g_transformable *t, float sx, float sy, float sz);
M3G_API void m3g_transformable_scale(m3g_transformable *t, float sx, float sy, float sz);
/* Errors: M3G_NULL_POINTER, M3G_INVALID_VALUE (count < 3). */
M3G_API m3g_status m3g_transformable_get_scale(const m3g_transformable *t, float *out, int count);

M3G_API void m3g_transformable_set_translation(m3g_transformable *t, float tx, float ty, float tz);
M3G_API void m3g_transformable_translate(m3g_transformable *t, float tx, float ty, float tz);
/* Errors: M3G_NULL_POINTER, M3G_INVALID_VALUE (count < 3). */
M3G_API m3g_status m3g_transformable_get_translation(const m3g_transformable *t, float *out,
                                                     int count);

/* Sets M; NULL resets it to identity. Errors: M3G_INVALID_VALUE (t is a Node
 * and the bottom row of m is not (0 0 0 1)). */
M3G_API m3g_status m3g_transformable_set_transform(m3g_transformable *t, const m3g_transform *m);
/* Errors: M3G_NULL_POINTER (out NULL). */
M3G_API m3g_status m3g_transformable_get_transform(const m3g_transformable *t, m3g_transform *out);
/* out <- T R S M. Errors: M3G_NULL_POINTER (out NULL). */
M3G_API m3g_status m3g_transformable_get_composite_transform(const m3g_transformable *t,
                                                             m3g_transform *out);

#ifdef __cplusplus
}
#endif
#endif
