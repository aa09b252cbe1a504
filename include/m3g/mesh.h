/*
 * mesh.h - Mesh: a Node drawn as one VertexBuffer and one or more submeshes,
 * each an IndexBuffer with an Appearance (NULL: the submesh is not drawn or
 * picked).
 *
 * Ownership: the mesh holds counted references to its vertex buffer, index
 * buffers and appearances (shared, never copied: duplicate shares them all).
 * getReferences lists the vertex buffer, then for each submesh its index
 * buffer and its appearance (when not NULL).
 *
 * Animation: the Node and Transformable properties only (spec 2.1). animate()
 * follows the vertex buffer, then each submesh's appearance (spec 4).
 *
 * Also m3g_mesh_get_vertices: the float vertex data a mesh is drawn and
 * picked with, skinned or morphed for the derived classes.
 */
#ifndef M3G_MESH_H
#define M3G_MESH_H

#include "m3g_reasons.h"
#include "m3g_types.h"
#include "transform.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * Mesh(VertexBuffer, IndexBuffer[], Appearance[]) - and, with counts of 1,
 * Mesh(VertexBuffer, IndexBuffer, Appearance). appearances NULL gives every
 * submesh a NULL appearance; otherwise appearance_count must be at least
 * submesh_count (extra appearances are ignored) and any element may be NULL.
 * Errors (in this order, nothing kept; reason): M3G_NULL_POINTER (OUT_NULL;
 * MESH_VERTICES_NULL: vb NULL; MESH_SUBMESHES_NULL; MESH_SUBMESH_NULL: a
 * submeshes[i] NULL); M3G_INVALID_VALUE (MESH_SUBMESHES_EMPTY: submesh_count
 * < 1; MESH_APPEARANCES_SHORT: appearances non-NULL with appearance_count <
 * submesh_count; INVALID_VALUE: an object of the wrong class); M3G_NO_MEMORY.
 * The _ex variant also gives the reason (m3g_reasons.h).
 */
M3G_API m3g_status m3g_mesh_create(m3g_vertex_buffer *vb, m3g_index_buffer *const *submeshes,
                                   int submesh_count, m3g_appearance *const *appearances,
                                   int appearance_count, m3g_mesh **out);
M3G_API m3g_status m3g_mesh_create_ex(m3g_vertex_buffer *vb, m3g_index_buffer *const *submeshes,
                                      int submesh_count, m3g_appearance *const *appearances,
                                      int appearance_count, m3g_mesh **out, m3g_reason *why);
/* NULL when obj is not a Mesh (SkinnedMesh and MorphingMesh are Meshes). */
M3G_API m3g_mesh *m3g_as_mesh(m3g_object *obj);

M3G_API int m3g_mesh_get_submesh_count(const m3g_mesh *m);
/* The borrowed vertex buffer (never NULL). */
M3G_API m3g_vertex_buffer *m3g_mesh_get_vertex_buffer(const m3g_mesh *m);
/* *ib <- the borrowed index buffer of submesh `index`.
 * Errors: M3G_NULL_POINTER (ib NULL); M3G_INVALID_INDEX. */
M3G_API m3g_status m3g_mesh_get_index_buffer(const m3g_mesh *m, int index,
                                             m3g_index_buffer **ib);
/* *ap <- the borrowed appearance of submesh `index` (may be NULL).
 * Errors: M3G_NULL_POINTER (ap NULL); M3G_INVALID_INDEX. */
M3G_API m3g_status m3g_mesh_get_appearance(const m3g_mesh *m, int index, m3g_appearance **ap);
/* Replaces the appearance of submesh `index` (NULL allowed).
 * Errors: M3G_INVALID_INDEX; M3G_INVALID_VALUE (not an Appearance). */
M3G_API m3g_status m3g_mesh_set_appearance(m3g_mesh *m, int index, m3g_appearance *ap);

/* --- vertex data as drawn and picked --------------------------------------- */

/* Flags of m3g_mesh_get_vertices: which arrays to compute. */
#define M3G_MESH_POSITIONS 1u
#define M3G_MESH_NORMALS 2u
#define M3G_MESH_COLORS 4u
#define M3G_MESH_TEX_COORDS 8u
#define M3G_MESH_ALL_VERTEX_DATA 15u

#ifndef M3G_NUM_TEXTURE_UNITS
#define M3G_NUM_TEXTURE_UNITS 2
#endif

/*
 * Float vertex data. The arrays are owned by the mesh, one buffer per kind
 * (positions, normals, colors, each unit's texture coordinates): an array
 * stays valid and unchanged until the next m3g_mesh_get_vertices on the same
 * mesh that asks for that kind, or the mesh's destruction (so positions
 * fetched first stay valid while normals are fetched next). An array not
 * asked for, or absent from the vertex buffer, is NULL.
 */
typedef struct m3g_mesh_vertices {
    int vertex_count;
    /* 3 per vertex, in the mesh's coordinates: position scale and bias
     * applied, then skinned (SkinnedMesh) or morphed (MorphingMesh). */
    const float *positions;
    /* 3 per vertex, in the raw integer units of the normal array, not
     * normalised (skinned with the inverse transpose, or morphed). */
    const float *normals;
    /* 4 per vertex (R, G, B, A in 0..1; A = 1 for an RGB array), or NULL:
     * every vertex has default_color. */
    const float *colors;
    /* The vertex buffer's default color in 0..1 (R, G, B, A); morphed for a
     * MorphingMesh. Always filled. Node alpha factors are not applied. */
    float default_color[4];
    /* tex_coord_components[u] (2 or 3) per vertex, scale and bias applied
     * (and morphed), or NULL. */
    const float *tex_coords[M3G_NUM_TEXTURE_UNITS];
    int tex_coord_components[M3G_NUM_TEXTURE_UNITS];
} m3g_mesh_vertices;

/*
 * Computes the arrays of `what` (M3G_MESH_* flags) for mesh `m` of any Mesh
 * class from the current state (vertex arrays, bone transforms, morph
 * weights): a plain Mesh converts its arrays, a SkinnedMesh skins positions
 * and normals (spec 6.2), a MorphingMesh morphs every array its targets have
 * and the default color (spec 6.1). The buffers are kept by the mesh and
 * reused: no allocation once they have been sized for the vertex count.
 * Errors: M3G_NULL_POINTER (out NULL); M3G_INVALID_OPERATION
 * (SkinnedMesh: positions or normals asked for while addTransform covered
 * vertices past the vertex buffer's vertex count; MorphingMesh: a target
 * has an array the base lacks, some targets have an array and some do not,
 * or a target array differs from the base one in vertex count, component
 * count or size); M3G_NO_MEMORY (*out then holds NULLs).
 */
M3G_API m3g_status m3g_mesh_get_vertices(m3g_mesh *m, unsigned what, m3g_mesh_vertices *out);

#ifdef __cplusplus
}
#endif
#endif
