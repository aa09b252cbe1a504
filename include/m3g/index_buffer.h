/*
 * index_buffer.h - IndexBuffer (abstract): the vertex indices of a submesh.
 * TriangleStripArray is the concrete class. Not animatable; no references.
 */
#ifndef M3G_INDEX_BUFFER_H
#define M3G_INDEX_BUFFER_H

#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* NULL when obj is not an IndexBuffer (a TriangleStripArray is one). */
M3G_API m3g_index_buffer *m3g_as_index_buffer(m3g_object *obj);

/* The number of indices getIndices returns: 3 per triangle. */
M3G_API int m3g_index_buffer_get_index_count(const m3g_index_buffer *ib);

/*
 * The primitives as a triangle list, 3 indices per triangle, into
 * indices[0 .. index_count - 1] (the rest untouched). For a
 * TriangleStripArray: strip by strip, triangle j of a strip with indices
 * s[] is (s[j], s[j+1], s[j+2]) for even j and (s[j], s[j+2], s[j+1]) for
 * odd j, so every triangle keeps the winding of the strip's first one.
 * Errors: M3G_NULL_POINTER (indices NULL); M3G_INVALID_VALUE (count <
 * index count; nothing written).
 */
M3G_API m3g_status m3g_index_buffer_get_indices(const m3g_index_buffer *ib, int32_t *indices,
                                                int count);

#ifdef __cplusplus
}
#endif
#endif
