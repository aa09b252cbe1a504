/*
 * vertex_buffer.h - VertexBuffer: the vertex arrays of a mesh in their roles
 * (positions with a scale and bias, normals, colors, one set of texture
 * coordinates with a scale and bias per texture unit) and a default color
 * used when there is no color array.
 *
 * Ownership: the buffer holds a counted reference to each array set; the
 * getters return them borrowed; NULL means "none". Arrays are shared, never
 * copied, by buffers and by duplicate. getReferences lists, skipping NULLs:
 * positions, normals, colors, then the texture coordinates by unit.
 *
 * Vertex count: all arrays set must have the same vertex count. The first
 * array set (or the replacement of the only one) fixes it; removing the last
 * array makes it 0.
 *
 * Animation (spec 2.2): COLOR sets the RGB and ALPHA the alpha of the default
 * color, each component as (uint8_t)(255 * clamp(x, 0, 1) + 0.5). No
 * animated references.
 */
#ifndef M3G_VERTEX_BUFFER_H
#define M3G_VERTEX_BUFFER_H

#include "m3g_reasons.h"
#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Texture units: 0 .. M3G_NUM_TEXTURE_UNITS - 1 (same value as appearance.h). */
#ifndef M3G_NUM_TEXTURE_UNITS
#define M3G_NUM_TEXTURE_UNITS 2
#endif

/*
 * New buffer with no arrays, vertex count 0, default color 0xFFFFFFFF
 * (opaque white), position scale 1 and bias 0.
 * Errors: M3G_NULL_POINTER (out NULL); M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_vertex_buffer_create(m3g_vertex_buffer **out);
/* NULL when obj is not a VertexBuffer. */
M3G_API m3g_vertex_buffer *m3g_as_vertex_buffer(m3g_object *obj);

/* The vertex count of the arrays set, 0 with none. */
M3G_API int m3g_vertex_buffer_get_vertex_count(const m3g_vertex_buffer *vb);

/*
 * Positions (3 components) with a uniform scale and a bias (bias_count >= 3
 * values; NULL: 0, 0, 0); positions NULL removes the array and resets the
 * scale to 1 and the bias to 0 (scale and bias are then ignored, bias not
 * checked). A position p is used as scale * p + bias.
 * Errors (nothing changes; reason): M3G_INVALID_VALUE (NOT_VERTEX_ARRAY;
 * POSITIONS_COMPONENTS: not 3 components; POSITIONS_BIAS: bias non-NULL with
 * bias_count < 3; VERTEX_COUNT_DIFFERS: a vertex count different from the
 * other arrays').
 * Every call of this header that fails has an _ex variant that also gives
 * the reason (m3g_reasons.h).
 */
M3G_API m3g_status m3g_vertex_buffer_set_positions(m3g_vertex_buffer *vb,
                                                   m3g_vertex_array *positions, float scale,
                                                   const float *bias, int bias_count);
M3G_API m3g_status m3g_vertex_buffer_set_positions_ex(m3g_vertex_buffer *vb,
                                                      m3g_vertex_array *positions, float scale,
                                                      const float *bias, int bias_count,
                                                      m3g_reason *why);
/*
 * *positions <- the borrowed position array (NULL if none). When that array
 * is not NULL and scale_bias is not NULL, scale_bias[0..3] <- scale, bias x,
 * y, z; with no array, scale_bias is untouched.
 * Errors (reason): M3G_NULL_POINTER (OUT_NULL: positions NULL);
 * M3G_INVALID_VALUE (SCALE_BIAS_SHORT: an array is set, scale_bias non-NULL
 * and count < 4).
 */
M3G_API m3g_status m3g_vertex_buffer_get_positions(const m3g_vertex_buffer *vb,
                                                   float *scale_bias, int count,
                                                   m3g_vertex_array **positions);
M3G_API m3g_status m3g_vertex_buffer_get_positions_ex(const m3g_vertex_buffer *vb,
                                                      float *scale_bias, int count,
                                                      m3g_vertex_array **positions,
                                                      m3g_reason *why);

/* Normals: 3 components; NULL removes. Errors: M3G_INVALID_VALUE
 * (NOT_VERTEX_ARRAY; NORMALS_COMPONENTS: not 3 components;
 * VERTEX_COUNT_DIFFERS). */
M3G_API m3g_status m3g_vertex_buffer_set_normals(m3g_vertex_buffer *vb, m3g_vertex_array *normals);
M3G_API m3g_status m3g_vertex_buffer_set_normals_ex(m3g_vertex_buffer *vb,
                                                    m3g_vertex_array *normals, m3g_reason *why);
M3G_API m3g_vertex_array *m3g_vertex_buffer_get_normals(const m3g_vertex_buffer *vb);

/* Colors: 3 (RGB) or 4 (RGBA) components of size 1, read as unsigned bytes
 * (0xFF = 1.0); NULL removes. Errors: M3G_INVALID_VALUE (NOT_VERTEX_ARRAY;
 * COLORS_FORMAT: component size 2, not 3 or 4 components;
 * VERTEX_COUNT_DIFFERS). */
M3G_API m3g_status m3g_vertex_buffer_set_colors(m3g_vertex_buffer *vb, m3g_vertex_array *colors);
M3G_API m3g_status m3g_vertex_buffer_set_colors_ex(m3g_vertex_buffer *vb, m3g_vertex_array *colors,
                                                   m3g_reason *why);
M3G_API m3g_vertex_array *m3g_vertex_buffer_get_colors(const m3g_vertex_buffer *vb);

/*
 * Texture coordinates of `unit`: 2 or 3 components, used as scale * t + bias
 * (bias: bias_count >= the component count; NULL: 0); NULL removes the
 * array (and resets scale 1, bias 0, bias not checked).
 * Errors (checked in this order, nothing changes; reason): M3G_INVALID_INDEX
 * (TEXTURE_UNIT: unit outside 0 .. M3G_NUM_TEXTURE_UNITS - 1);
 * M3G_INVALID_VALUE (NOT_VERTEX_ARRAY; TEX_COORDS_COMPONENTS: not 2 or 3
 * components; TEX_COORDS_BIAS: bias shorter than the component count;
 * VERTEX_COUNT_DIFFERS).
 */
M3G_API m3g_status m3g_vertex_buffer_set_tex_coords(m3g_vertex_buffer *vb, int unit,
                                                    m3g_vertex_array *tex_coords, float scale,
                                                    const float *bias, int bias_count);
M3G_API m3g_status m3g_vertex_buffer_set_tex_coords_ex(m3g_vertex_buffer *vb, int unit,
                                                       m3g_vertex_array *tex_coords, float scale,
                                                       const float *bias, int bias_count,
                                                       m3g_reason *why);
/*
 * *tex_coords <- the borrowed array of `unit` (NULL if none). When that array
 * is not NULL and scale_bias is not NULL, scale_bias[0 .. components] <-
 * scale, then the bias of each component; with no array, scale_bias is
 * untouched.
 * Errors (reason): M3G_NULL_POINTER (OUT_NULL: tex_coords NULL);
 * M3G_INVALID_INDEX (TEXTURE_UNIT); M3G_INVALID_VALUE (SCALE_BIAS_SHORT: an
 * array is set, scale_bias non-NULL and count < components + 1).
 */
M3G_API m3g_status m3g_vertex_buffer_get_tex_coords(const m3g_vertex_buffer *vb, int unit,
                                                    float *scale_bias, int count,
                                                    m3g_vertex_array **tex_coords);
M3G_API m3g_status m3g_vertex_buffer_get_tex_coords_ex(const m3g_vertex_buffer *vb, int unit,
                                                       float *scale_bias, int count,
                                                       m3g_vertex_array **tex_coords,
                                                       m3g_reason *why);

/* Default color as 0xAARRGGBB, used for every vertex when there is no color
 * array. */
M3G_API void m3g_vertex_buffer_set_default_color(m3g_vertex_buffer *vb, uint32_t argb);
M3G_API uint32_t m3g_vertex_buffer_get_default_color(const m3g_vertex_buffer *vb);

#ifdef __cplusplus
}
#endif
#endif
