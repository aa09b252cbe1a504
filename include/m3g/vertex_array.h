/*
 * vertex_array.h - VertexArray: vertex_count vectors of 2 to 4 integer
 * components, each a signed 8-bit (component size 1) or 16-bit (size 2)
 * value, all 0 on creation. A VertexBuffer gives an array its role
 * (positions, normals, colors, texture coordinates); one array may serve any
 * number of buffers and roles. Not animatable; no references.
 *
 * Also Transform.transform(VertexArray, float[], boolean).
 */
#ifndef M3G_VERTEX_ARRAY_H
#define M3G_VERTEX_ARRAY_H

#include "m3g_reasons.h"
#include "m3g_types.h"
#include "transform.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Limits of the constructor. */
#define M3G_MAX_VERTEX_COUNT 65535

/*
 * New array, every component 0 (one reference to the caller).
 * Errors (reason): M3G_NULL_POINTER (OUT_NULL); M3G_INVALID_VALUE
 * (VERTEX_COUNT: vertex_count outside 1..65535; VERTEX_COMPONENTS:
 * component_count outside 2..4; VERTEX_COMPONENT_SIZE: component_size
 * neither 1 nor 2); M3G_NO_MEMORY.
 * Every call of this header that fails has an _ex variant that also gives
 * the reason (m3g_reasons.h).
 */
M3G_API m3g_status m3g_vertex_array_create(int vertex_count, int component_count,
                                           int component_size, m3g_vertex_array **out);
M3G_API m3g_status m3g_vertex_array_create_ex(int vertex_count, int component_count,
                                              int component_size, m3g_vertex_array **out,
                                              m3g_reason *why);
/* NULL when obj is not a VertexArray. */
M3G_API m3g_vertex_array *m3g_as_vertex_array(m3g_object *obj);

M3G_API int m3g_vertex_array_get_vertex_count(const m3g_vertex_array *va);
M3G_API int m3g_vertex_array_get_component_count(const m3g_vertex_array *va);
/* The component size in bytes: 1 or 2 (Java getComponentType). */
M3G_API int m3g_vertex_array_get_component_type(const m3g_vertex_array *va);

/*
 * set(first_vertex, vertex_count, values): copies vertex_count *
 * component_count values into vertices first_vertex .. first_vertex +
 * vertex_count - 1. The _bytes variants are for component size 1, the
 * _shorts variants for size 2. value_count is the length of `values`;
 * values past vertex_count * component_count are ignored. vertex_count 0
 * copies nothing.
 * Errors, checked in this order (nothing changes on error; reason after the
 * status):
 *   M3G_NULL_POINTER    VERTEX_VALUES_NULL: values NULL;
 *   M3G_INVALID_OPERATION VERTEX_WRONG_TYPE: the array's component size is
 *                       not the call's (as the spec lead's engine:
 *                       IllegalStateException);
 *   M3G_INVALID_VALUE   VERTEX_RANGE_COUNT: vertex_count < 0;
 *   M3G_INVALID_INDEX   VERTEX_RANGE: first_vertex < 0 or first_vertex +
 *                       vertex_count > the array's vertex count;
 *   M3G_INVALID_VALUE   VERTEX_VALUES_SHORT: value_count < vertex_count *
 *                       component_count.
 */
M3G_API m3g_status m3g_vertex_array_set_bytes(m3g_vertex_array *va, int first_vertex,
                                              int vertex_count, const int8_t *values,
                                              int value_count);
M3G_API m3g_status m3g_vertex_array_set_bytes_ex(m3g_vertex_array *va, int first_vertex,
                                                 int vertex_count, const int8_t *values,
                                                 int value_count, m3g_reason *why);
M3G_API m3g_status m3g_vertex_array_set_shorts(m3g_vertex_array *va, int first_vertex,
                                               int vertex_count, const int16_t *values,
                                               int value_count);
M3G_API m3g_status m3g_vertex_array_set_shorts_ex(m3g_vertex_array *va, int first_vertex,
                                                  int vertex_count, const int16_t *values,
                                                  int value_count, m3g_reason *why);
/* get(...): the reverse copy into values, with the same checks, errors and
 * reasons; values past vertex_count * component_count are left untouched. */
M3G_API m3g_status m3g_vertex_array_get_bytes(const m3g_vertex_array *va, int first_vertex,
                                              int vertex_count, int8_t *values, int value_count);
M3G_API m3g_status m3g_vertex_array_get_bytes_ex(const m3g_vertex_array *va, int first_vertex,
                                                 int vertex_count, int8_t *values,
                                                 int value_count, m3g_reason *why);
M3G_API m3g_status m3g_vertex_array_get_shorts(const m3g_vertex_array *va, int first_vertex,
                                               int vertex_count, int16_t *values,
                                               int value_count);
M3G_API m3g_status m3g_vertex_array_get_shorts_ex(const m3g_vertex_array *va, int first_vertex,
                                                  int vertex_count, int16_t *values,
                                                  int value_count, m3g_reason *why);

/*
 * Transform.transform(VertexArray in, float[] out, boolean W) (spec 5.2):
 * each vertex i of `in`, read as the column (x, y, z, w) with z = 0 for a
 * 2-component array and w = 1 when `w` is non-zero else 0, is replaced by
 * t * (x, y, z, w) in out[4i .. 4i+3]. Raw integer components are used (no
 * scale or bias). Values of `out` past 4 * vertex count are untouched.
 * Errors: M3G_NULL_POINTER (in or out NULL); M3G_INVALID_VALUE (in has 4
 * components, or out_count < 4 * vertex count; out unchanged).
 */
M3G_API m3g_status m3g_transform_transform_vertex_array(const m3g_transform *t,
                                                        const m3g_vertex_array *in, float *out,
                                                        int out_count, int w);

#ifdef __cplusplus
}
#endif
#endif
