/*
 * camera.h - Camera: a Node holding a projection, GENERIC (any matrix),
 * PARALLEL or PERSPECTIVE. The camera looks down its own -Z axis, +Y up.
 *
 * Projections (OpenGL conventions, clip space -w..w in x, y and z):
 *  - PERSPECTIVE (fovy degrees, vertical; aspect = width / height), as
 *    gluPerspective: with f = cot(fovy / 2), row-major
 *      f/aspect 0  0                      0
 *      0        f  0                      0
 *      0        0  (far+near)/(near-far)  2 far near/(near-far)
 *      0        0  -1                     0
 *  - PARALLEL (height of the view volume, width = aspect * height), as
 *    glOrtho(-w/2, w/2, -h/2, h/2, near, far):
 *      2/(aspect h) 0    0               0
 *      0            2/h  0               0
 *      0            0    -2/(far-near)   -(far+near)/(far-near)
 *      0            0    0               1
 *  - GENERIC: the matrix given to m3g_camera_set_generic.
 * A new camera is GENERIC with the identity matrix (the spec lead's
 * default), with parameters fovy 0, aspect 0, near 0, far 0 until a
 * setPerspective/setParallel.
 *
 * Animatable (spec semantics 2.2), besides the Node properties:
 * M3G_FIELD_OF_VIEW (fovy or height: clamped to [0, 180] on a perspective
 * camera, to >= 0 otherwise), M3G_NEAR_DISTANCE and M3G_FAR_DISTANCE (clamped
 * to >= 0 on a perspective camera only). The projection follows the new
 * parameters; on a GENERIC camera they are stored but have no effect.
 * A Camera has no references of its own; animate() follows none.
 */
#ifndef M3G_CAMERA_H
#define M3G_CAMERA_H

#include "m3g_types.h"
#include "transform.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Projection types */
#define M3G_GENERIC 48
#define M3G_PARALLEL 49
#define M3G_PERSPECTIVE 50

/* New Camera (one reference to the caller). Errors: M3G_NULL_POINTER (out
 * NULL); M3G_NO_MEMORY. */
M3G_API m3g_status m3g_camera_create(m3g_camera **out);
/* NULL when obj is not a Camera. */
M3G_API m3g_camera *m3g_as_camera(m3g_object *obj);

/*
 * Perspective projection. near == far is accepted (the matrix then cannot be
 * computed: see m3g_camera_get_projection).
 * Errors (nothing changes): M3G_INVALID_VALUE (fovy <= 0 or >= 180,
 * aspect <= 0, near <= 0, far <= 0, or any argument NaN or infinite).
 */
M3G_API m3g_status m3g_camera_set_perspective(m3g_camera *c, float fovy, float aspect,
                                              float near_distance, float far_distance);
/*
 * Parallel projection; near and far may be any finite values (negative, or
 * near > far). near == far is accepted (see m3g_camera_get_projection).
 * Errors (nothing changes): M3G_INVALID_VALUE (height <= 0, aspect <= 0, or
 * any argument NaN or infinite).
 */
M3G_API m3g_status m3g_camera_set_parallel(m3g_camera *c, float height, float aspect,
                                           float near_distance, float far_distance);
/* GENERIC projection with a copy of *t (any matrix). Errors: M3G_NULL_POINTER. */
M3G_API m3g_status m3g_camera_set_generic(m3g_camera *c, const m3g_transform *t);

/*
 * *type (may be NULL) <- the projection type; with out non-NULL, *out <- the
 * projection matrix.
 * Errors: M3G_ARITHMETIC (out non-NULL and the PERSPECTIVE or PARALLEL matrix
 * cannot be computed: near == far, or a zero field of view or height set by
 * animation; *out unchanged, *type still written).
 */
M3G_API m3g_status m3g_camera_get_projection(const m3g_camera *c, m3g_transform *out, int *type);
/*
 * *type (may be NULL) <- the projection type; with params non-NULL and a
 * PERSPECTIVE or PARALLEL camera, params[0..3] <- fovy (or height), aspect,
 * near, far. A GENERIC camera leaves params untouched.
 * Errors: M3G_INVALID_VALUE (params non-NULL and count < 4; nothing written).
 */
M3G_API m3g_status m3g_camera_get_projection_params(const m3g_camera *c, float *params,
                                                    int count, int *type);

#ifdef __cplusplus
}
#endif
#endif
