/*
 * morphing_mesh.h - MorphingMesh: a Mesh whose base vertex buffer is blended
 * with morph target buffers (spec 6.1): R = B + sum_i w_i (T_i - B) for every
 * array the targets have (positions, normals, colors, texture coordinates)
 * and for the default color; the other arrays and every scale and bias come
 * from the base. Weights are not limited to [0, 1]; morphed colors are
 * clamped to [0, 1].
 *
 * Ownership: as Mesh, plus counted references to the targets (shared, also
 * by duplicate, which copies the weights). getReferences: the Mesh
 * references, then the targets in order.
 *
 * Animation: MORPH_WEIGHTS (any number of components: weights past the value
 * become 0, values past the target count are ignored) and the Node and
 * Transformable properties. animate() follows as Mesh; the targets are not
 * animated.
 */
#ifndef M3G_MORPHING_MESH_H
#define M3G_MORPHING_MESH_H

#include "m3g_reasons.h"
#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * MorphingMesh(VertexBuffer base, VertexBuffer[] targets, IndexBuffer[] /
 * IndexBuffer, Appearance[] / Appearance): the base, submeshes and
 * appearances as m3g_mesh_create. Weights start at 0. Target compatibility
 * is checked when the mesh is morphed (m3g_mesh_get_vertices), since arrays
 * can change afterwards.
 * Errors (in this order, nothing kept; reason): M3G_NULL_POINTER (OUT_NULL;
 * MORPH_TARGETS_NULL; MORPH_TARGET_NULL: a targets[i] NULL; then as Mesh);
 * M3G_INVALID_VALUE (as Mesh; then MORPH_TARGETS_EMPTY: target_count < 1;
 * INVALID_VALUE: a target that is not a VertexBuffer); M3G_NO_MEMORY.
 * The _ex variant also gives the reason (m3g_reasons.h).
 */
M3G_API m3g_status m3g_morphing_mesh_create(m3g_vertex_buffer *base,
                                            m3g_vertex_buffer *const *targets, int target_count,
                                            m3g_index_buffer *const *submeshes,
                                            int submesh_count,
                                            m3g_appearance *const *appearances,
                                            int appearance_count, m3g_morphing_mesh **out);
M3G_API m3g_status m3g_morphing_mesh_create_ex(m3g_vertex_buffer *base,
                                               m3g_vertex_buffer *const *targets,
                                               int target_count,
                                               m3g_index_buffer *const *submeshes,
                                               int submesh_count,
                                               m3g_appearance *const *appearances,
                                               int appearance_count, m3g_morphing_mesh **out,
                                               m3g_reason *why);
/* NULL when obj is not a MorphingMesh. */
M3G_API m3g_morphing_mesh *m3g_as_morphing_mesh(m3g_object *obj);

M3G_API int m3g_morphing_mesh_get_morph_target_count(const m3g_morphing_mesh *mm);
/* *target <- the borrowed target `index`.
 * Errors: M3G_NULL_POINTER (target NULL); M3G_INVALID_INDEX. */
M3G_API m3g_status m3g_morphing_mesh_get_morph_target(const m3g_morphing_mesh *mm, int index,
                                                      m3g_vertex_buffer **target);
/* Sets weight i from weights[i] for every target; values past the target
 * count are ignored.
 * Errors: M3G_NULL_POINTER (weights NULL); M3G_INVALID_VALUE (count < the
 * target count; nothing changes). */
M3G_API m3g_status m3g_morphing_mesh_set_weights(m3g_morphing_mesh *mm, const float *weights,
                                                 int count);
/* weights[0 .. target count - 1] <- the current weights (the rest untouched).
 * Errors: M3G_NULL_POINTER (weights NULL); M3G_INVALID_VALUE (count < the
 * target count). */
M3G_API m3g_status m3g_morphing_mesh_get_weights(const m3g_morphing_mesh *mm, float *weights,
                                                 int count);

#ifdef __cplusplus
}
#endif
#endif
