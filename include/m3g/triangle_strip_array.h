/*
 * triangle_strip_array.h - TriangleStripArray: an IndexBuffer of triangle
 * strips, either implicit (consecutive indices from a first index) or with
 * explicit indices. Immutable after creation. Use the m3g_index_buffer_*
 * calls (index_buffer.h, through M3G_INDEX_BUFFER()) for its indices.
 * duplicate copies the strips.
 */
#ifndef M3G_TRIANGLE_STRIP_ARRAY_H
#define M3G_TRIANGLE_STRIP_ARRAY_H

#include "m3g_reasons.h"
#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * TriangleStripArray(int firstIndex, int[] stripLengths): strip_count strips
 * with strip_lengths[i] indices each; the strips use the indices
 * first_index, first_index + 1, ... in order.
 * Errors (in this order; reason): M3G_NULL_POINTER (OUT_NULL;
 * STRIP_LENGTHS_NULL); M3G_INVALID_VALUE (STRIP_LENGTHS_EMPTY: strip_count
 * < 1; STRIP_TOO_SHORT: a length < 3); M3G_INVALID_INDEX (STRIP_FIRST_INDEX:
 * first_index < 0, or first_index + the sum of the lengths > 65536, i.e. a
 * last index above 65535); M3G_NO_MEMORY.
 * The _ex variants also give the reason (m3g_reasons.h).
 */
M3G_API m3g_status m3g_triangle_strip_array_create_implicit(int first_index,
                                                            const int32_t *strip_lengths,
                                                            int strip_count,
                                                            m3g_triangle_strip_array **out);
M3G_API m3g_status m3g_triangle_strip_array_create_implicit_ex(int first_index,
                                                               const int32_t *strip_lengths,
                                                               int strip_count,
                                                               m3g_triangle_strip_array **out,
                                                               m3g_reason *why);
/*
 * TriangleStripArray(int[] indices, int[] stripLengths): the strips take
 * their indices from indices[0 .. sum of the lengths - 1] in order; extra
 * indices are ignored.
 * Errors (in this order; reason): M3G_NULL_POINTER (OUT_NULL;
 * STRIP_LENGTHS_NULL; STRIP_INDICES_NULL); M3G_INVALID_VALUE
 * (STRIP_LENGTHS_EMPTY: strip_count < 1; STRIP_TOO_SHORT: a length < 3;
 * STRIP_INDICES_SHORT: index_count < the sum of the lengths);
 * M3G_INVALID_INDEX (STRIP_INDEX: an index used outside 0..65535);
 * M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_triangle_strip_array_create_explicit(const int32_t *indices,
                                                            int index_count,
                                                            const int32_t *strip_lengths,
                                                            int strip_count,
                                                            m3g_triangle_strip_array **out);
M3G_API m3g_status m3g_triangle_strip_array_create_explicit_ex(const int32_t *indices,
                                                               int index_count,
                                                               const int32_t *strip_lengths,
                                                               int strip_count,
                                                               m3g_triangle_strip_array **out,
                                                               m3g_reason *why);
/* NULL when obj is not a TriangleStripArray. */
M3G_API m3g_triangle_strip_array *m3g_as_triangle_strip_array(m3g_object *obj);

#ifdef __cplusplus
}
#endif
#endif
