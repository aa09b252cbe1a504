/*
 * transform.h - Transform: a general 4x4 float matrix (not an Object3D).
 *
 * The struct is public so that C callers can keep transforms on the stack.
 * `m` is column-major (cglm's mat4 layout): element (row r, column c) is
 * m[4*c + r]. The Java-facing get/set calls use row-major order.
 * Vectors are columns: v' = M v.
 */
#ifndef M3G_TRANSFORM_H
#define M3G_TRANSFORM_H

#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct m3g_transform {
    float m[16];
} m3g_transform;

M3G_API void m3g_transform_set_identity(m3g_transform *t);
/* Copies src into t. */
M3G_API void m3g_transform_set(m3g_transform *t, const m3g_transform *src);
/* Sets from 16 row-major floats. Errors: M3G_NULL_POINTER, M3G_INVALID_VALUE (count < 16). */
M3G_API m3g_status m3g_transform_set_matrix(m3g_transform *t, const float *matrix, int count);
/* Writes 16 row-major floats. Errors: M3G_NULL_POINTER, M3G_INVALID_VALUE (count < 16). */
M3G_API m3g_status m3g_transform_get(const m3g_transform *t, float *matrix, int count);
/* t <- t^-1. Errors: M3G_ARITHMETIC (singular; t unchanged). */
M3G_API m3g_status m3g_transform_invert(m3g_transform *t);
M3G_API void m3g_transform_transpose(m3g_transform *t);
/* t <- t * b (b may alias t). */
M3G_API void m3g_transform_post_multiply(m3g_transform *t, const m3g_transform *b);
M3G_API void m3g_transform_post_scale(m3g_transform *t, float sx, float sy, float sz);
M3G_API void m3g_transform_post_translate(m3g_transform *t, float tx, float ty, float tz);
/* t <- t * R(angle degrees about axis). Errors: M3G_INVALID_VALUE (angle != 0, zero axis). */
M3G_API m3g_status m3g_transform_post_rotate(m3g_transform *t, float angle, float ax, float ay,
                                             float az);
/* t <- t * R(q), q normalised first. Errors: M3G_INVALID_VALUE (q == 0). */
M3G_API m3g_status m3g_transform_post_rotate_quat(m3g_transform *t, float qx, float qy, float qz,
                                                  float qw);
/* Replaces each 4-tuple of v with M * v.
 * Errors: M3G_NULL_POINTER, M3G_INVALID_VALUE (count % 4 != 0). */
M3G_API m3g_status m3g_transform_transform(const m3g_transform *t, float *v, int count);

#ifdef __cplusplus
}
#endif
#endif
