/*
 * skinned_mesh.h - SkinnedMesh: a Mesh whose vertices follow the bones of a
 * skeleton Group (spec 6.2). The skeleton becomes the mesh's only child: its
 * parent is the mesh (m3g_node_get_parent), and it cannot be added to a
 * Group while it belongs to the mesh.
 *
 * Skinning: v' = sum_i w^_i M_i B_i v over the bones influencing the vertex,
 * where v is the scaled and biased position, M_i the current transform from
 * bone i to the mesh, B_i the "at rest" transform from the mesh to bone i
 * captured by the first addTransform of that bone, and w^_i = W_i / sum W
 * (0/0 = 0). Normals use the inverse transpose of M_i B_i. A vertex without
 * bones keeps its scaled and biased position. At most
 * 4 (maxTransformsPerVertex) bones influence a vertex: a fifth replaces the
 * one with the lowest weight when its own weight is higher, else it is
 * dropped for that vertex.
 *
 * Ownership: as Mesh, plus a counted reference to the skeleton; bones are
 * borrowed (they live in the skeleton). getReferences: the Mesh references,
 * then the skeleton. duplicate duplicates the skeleton (a copy has its own
 * bones, mapped to the copy's nodes) and shares the rest.
 *
 * Animation: the Node and Transformable properties; animate() follows as Mesh,
 * then the skeleton.
 */
#ifndef M3G_SKINNED_MESH_H
#define M3G_SKINNED_MESH_H

#include "m3g_reasons.h"
#include "m3g_types.h"
#include "transform.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * SkinnedMesh(VertexBuffer, IndexBuffer[] / IndexBuffer, Appearance[] /
 * Appearance, Group skeleton): the vertex buffer, submeshes and appearances
 * as m3g_mesh_create.
 * Errors (in this order, nothing kept; reason): M3G_NULL_POINTER (OUT_NULL;
 * SKELETON_NULL; then as Mesh); M3G_INVALID_VALUE (as Mesh; then
 * INVALID_VALUE: the skeleton is not a Group; SKELETON_WORLD;
 * SKELETON_HAS_PARENT); M3G_NO_MEMORY.
 * The _ex variant also gives the reason (m3g_reasons.h).
 */
M3G_API m3g_status m3g_skinned_mesh_create(m3g_vertex_buffer *vb,
                                           m3g_index_buffer *const *submeshes, int submesh_count,
                                           m3g_appearance *const *appearances,
                                           int appearance_count, m3g_group *skeleton,
                                           m3g_skinned_mesh **out);
M3G_API m3g_status m3g_skinned_mesh_create_ex(m3g_vertex_buffer *vb,
                                              m3g_index_buffer *const *submeshes,
                                              int submesh_count,
                                              m3g_appearance *const *appearances,
                                              int appearance_count, m3g_group *skeleton,
                                              m3g_skinned_mesh **out, m3g_reason *why);
/* The most distinct bones one SkinnedMesh takes (bones are numbered in 16
 * bits): m3g_skinned_mesh_add_transform of a further bone fails with
 * M3G_NO_MEMORY. */
#define M3G_SKINNED_MESH_MAX_BONES 65535

/* NULL when obj is not a SkinnedMesh. */
M3G_API m3g_skinned_mesh *m3g_as_skinned_mesh(m3g_object *obj);

/* The borrowed skeleton (never NULL). */
M3G_API m3g_group *m3g_skinned_mesh_get_skeleton(const m3g_skinned_mesh *sm);

/*
 * Adds `bone` with `weight` to vertices first_vertex .. first_vertex +
 * vertex_count - 1. Adding a bone again adds to its weight on each vertex.
 * The first call for a bone captures its at-rest transform B (mesh -> bone).
 * Errors (in this order, nothing changes): M3G_NULL_POINTER (bone NULL);
 * M3G_INVALID_VALUE (bone is not the skeleton or a node below it, weight <=
 * 0, or vertex_count <= 0); M3G_INVALID_INDEX (first_vertex < 0, or
 * first_vertex + vertex_count > 65535); M3G_ARITHMETIC (first use of a bone
 * whose transform to the mesh is singular, so B does not exist);
 * M3G_NO_MEMORY (also for a new bone past M3G_SKINNED_MESH_MAX_BONES).
 */
M3G_API m3g_status m3g_skinned_mesh_add_transform(m3g_skinned_mesh *sm, m3g_node *bone,
                                                  int weight, int first_vertex,
                                                  int vertex_count);
/*
 * *out <- B, the at-rest transform (mesh -> bone) of `bone`; unchanged when
 * the bone was never added (as the spec lead's engine).
 * Errors: M3G_NULL_POINTER (bone or out NULL); M3G_INVALID_VALUE (bone is
 * not the skeleton or a node below it).
 */
M3G_API m3g_status m3g_skinned_mesh_get_bone_transform(const m3g_skinned_mesh *sm,
                                                       m3g_node *bone, m3g_transform *out);
/*
 * *count <- the number of vertices `bone` influences (0 when never added).
 * When indices and weights are both non-NULL, also writes the vertex indices
 * in increasing order and their normalised weights W / sum W.
 * Errors: M3G_NULL_POINTER (bone or count NULL); M3G_INVALID_VALUE (bone is
 * not the skeleton or a node below it, or both arrays given and one of the
 * capacities < the count; nothing written).
 */
M3G_API m3g_status m3g_skinned_mesh_get_bone_vertices(const m3g_skinned_mesh *sm,
                                                      m3g_node *bone, int32_t *indices,
                                                      int index_capacity, float *weights,
                                                      int weight_capacity, int *count);

#ifdef __cplusplus
}
#endif
#endif
