/*
 * geometry_internal.h - structs of the geometry classes (VertexArray,
 * VertexBuffer, IndexBuffer, TriangleStripArray, Mesh, SkinnedMesh,
 * MorphingMesh), the deformation kernels of deform.c, and the read access
 * other parts of the core (picking, rendering) use.
 *
 * Read access for picking and rendering (all borrowed, no reference taken):
 *   - a mesh's vertex buffer, submesh index buffers and appearances:
 *     m3g_mesh->vertex_buffer, ->submeshes[i], ->appearances[i], or the
 *     public m3g_mesh_get_* calls;
 *   - the vertices a mesh is drawn and picked with, skinned or morphed for a
 *     SkinnedMesh or MorphingMesh, as floats in the mesh's coordinates:
 *     m3g_mesh_get_vertices (public, mesh.h);
 *   - the triangles of an index buffer: m3g_index_buffer_first_triangle /
 *     m3g_index_buffer_next_triangle below (no allocation), or the public
 *     m3g_index_buffer_get_indices (a triangle list);
 *   - a vertex buffer's raw arrays with their scale and bias: the struct
 *     fields below, or m3g_vertex_buffer_get_positions / _get_tex_coords;
 *   - the raw components of a vertex array: m3g_vertex_array_component().
 * Not installed.
 */
#ifndef M3G_GEOMETRY_INTERNAL_H
#define M3G_GEOMETRY_INTERNAL_H

/* The Mesh classes need only scene_internal.h; io/writer.c takes the
 * Camera, Light and Sprite3D structs from here. */
#include "nodes_internal.h"

/* --- VertexArray ------------------------------------------------------------ */

struct m3g_vertex_array {
    m3g_object base;
    int vertex_count;    /* 1 .. 65535 */
    int component_count; /* 2 .. 4 */
    int component_size;  /* 1 (int8_t) or 2 (int16_t) */
    void *data;          /* vertex_count * component_count values, packed */
    uint32_t version;    /* bumped by every set */
};

/* Raw component c of vertex v (no checks). */
static inline int m3g_vertex_array_component(const m3g_vertex_array *va, int v, int c)
{
    size_t i = (size_t)v * (size_t)va->component_count + (size_t)c;
    return va->component_size == 1 ? ((const int8_t *)va->data)[i]
                                   : ((const int16_t *)va->data)[i];
}

/* --- VertexBuffer ----------------------------------------------------------- */

#ifndef M3G_NUM_TEXTURE_UNITS
#define M3G_NUM_TEXTURE_UNITS 2
#endif

struct m3g_vertex_buffer {
    m3g_object base;
    m3g_vertex_array *positions; /* counted, all five; NULL = none */
    m3g_vertex_array *normals;
    m3g_vertex_array *colors;
    m3g_vertex_array *tex_coords[M3G_NUM_TEXTURE_UNITS];
    float position_scale;
    float position_bias[3];
    float tex_coord_scale[M3G_NUM_TEXTURE_UNITS];
    float tex_coord_bias[M3G_NUM_TEXTURE_UNITS][3]; /* [2] is 0 for 2-component arrays */
    uint8_t default_color[4]; /* R, G, B, A */
    int vertex_count;         /* of the arrays set; 0 when none */
};

/* --- IndexBuffer, TriangleStripArray ----------------------------------------- */

/* IndexBuffer is abstract; TriangleStripArray is its only concrete class.
 * The strips are stored in the index buffer part so that IndexBuffer
 * operations need no dispatch. */
struct m3g_index_buffer {
    m3g_object base;
    int strip_count;
    int32_t *strip_lengths;  /* strip_count, each >= 3 */
    int strip_index_count;   /* sum of the strip lengths */
    uint16_t *indices;       /* strip_index_count explicit indices, or NULL: implicit */
    int first_index;         /* implicit: strip index k is first_index + k */
    int triangle_count;      /* sum of (length - 2) */
    int max_index;           /* largest index used */
    /* m3g_index_buffer_draw_list's cache: NULL until first asked for, rebuilt
     * when the object's generation moved on since */
    uint16_t *draw_list;       /* draw_list_count indices */
    int draw_list_count;
    int draw_list_strip;       /* 1: one joined strip, 0: a triangle list */
    uint32_t draw_list_generation;
};

struct m3g_triangle_strip_array {
    m3g_index_buffer ib;
};

extern const m3g_class m3g_class_index_buffer;
extern const m3g_class m3g_class_triangle_strip_array;

/* Index k (0 .. strip_index_count - 1) of the strips laid end to end. */
static inline int m3g_index_buffer_strip_index(const m3g_index_buffer *ib, int k)
{
    return ib->indices ? (int)ib->indices[k] : ib->first_index + k;
}

/*
 * Triangle iteration without allocation:
 *     m3g_triangle_iter it;
 *     int32_t tri[3];
 *     for (m3g_index_buffer_first_triangle(ib, &it);
 *          m3g_index_buffer_next_triangle(&it, tri);)
 *         ...;
 * Triangles come in getIndices order: strip by strip, triangle j of a strip
 * (strip indices s[]) is (s[j], s[j+1], s[j+2]) for even j and
 * (s[j], s[j+2], s[j+1]) for odd j, so all of them keep the winding of the
 * strip's first triangle. it.triangle is the index of the triangle returned
 * (0 .. triangle_count - 1), it.strip_triangle its index within its strip.
 */
typedef struct m3g_triangle_iter {
    const m3g_index_buffer *ib;
    int strip;          /* current strip */
    int strip_start;    /* offset of its first index */
    int next;           /* next triangle within the strip */
    int triangle;       /* overall index of the last triangle returned */
    int strip_triangle; /* index of the last triangle returned within its strip */
} m3g_triangle_iter;

static inline void m3g_index_buffer_first_triangle(const m3g_index_buffer *ib,
                                                   m3g_triangle_iter *it)
{
    it->ib = ib;
    it->strip = 0;
    it->strip_start = 0;
    it->next = 0;
    it->triangle = -1;
    it->strip_triangle = -1;
}

/* Writes the next triangle's indices; 0 when there are no more. */
static inline int m3g_index_buffer_next_triangle(m3g_triangle_iter *it, int32_t tri[3])
{
    const m3g_index_buffer *ib = it->ib;
    int j, base;
    while (it->strip < ib->strip_count && it->next >= ib->strip_lengths[it->strip] - 2) {
        it->strip_start += ib->strip_lengths[it->strip];
        it->strip++;
        it->next = 0;
    }
    if (it->strip >= ib->strip_count)
        return 0;
    j = it->next++;
    base = it->strip_start + j;
    tri[0] = m3g_index_buffer_strip_index(ib, base);
    tri[1] = m3g_index_buffer_strip_index(ib, base + 1 + (j & 1));
    tri[2] = m3g_index_buffer_strip_index(ib, base + 2 - (j & 1));
    it->triangle++;
    it->strip_triangle = j;
    return 1;
}

/*
 * The strips as one index array, so that a renderer draws a submesh with one
 * call however many strips it has: whichever is shorter of
 *   - a triangle list: triangle j of a strip s[] is (s[j], s[j+1], s[j+2])
 *     for even j and (s[j+1], s[j], s[j+2]) for odd j, the vertex order
 *     OpenGL gives a strip's triangles (same winding, and the last vertex,
 *     the provoking one of flat shading, is s[j+2] in both). (getIndices'
 *     order differs in the odd triangles' provoking vertex, see the
 *     iterator above.)
 *   - one strip: the strips joined by triangles with a repeated index (no
 *     area, no pixels), each strip starting at an even position so that
 *     its triangles keep their parity.
 * Either draws exactly the pixels of the strips. Built on the first call and
 * kept, owned by ib, until ib changes (its generation).
 * M3G_NO_MEMORY: nothing built, *out untouched.
 */
typedef struct m3g_draw_list {
    const uint16_t *indices;
    int count;
    int strip; /* 1: one triangle strip, 0: a triangle list */
} m3g_draw_list;
m3g_status m3g_index_buffer_draw_list(m3g_index_buffer *ib, m3g_draw_list *out);

/* --- Mesh ------------------------------------------------------------------- */

/* Float vertex data a mesh hands out through m3g_mesh_get_vertices: owned by
 * the mesh, grown when needed, never shrunk (no allocation per call once
 * sized). Capacities count floats. */
typedef struct m3g_vertex_cache {
    float *positions;
    float *normals;
    float *colors;
    float *tex_coords[M3G_NUM_TEXTURE_UNITS];
    int positions_cap, normals_cap, colors_cap;
    int tex_coords_cap[M3G_NUM_TEXTURE_UNITS];
} m3g_vertex_cache;

struct m3g_mesh {
    m3g_node node;
    m3g_vertex_buffer *vertex_buffer; /* counted, never NULL */
    int submesh_count;                /* >= 1 */
    m3g_index_buffer **submeshes;     /* counted, never NULL */
    m3g_object **appearances;         /* counted Appearances, may be NULL */
    m3g_vertex_cache cache;
};

/* --- SkinnedMesh ------------------------------------------------------------ */

/* Influences kept per vertex (Graphics3D maxTransformsPerVertex). */
#define M3G_MAX_TRANSFORMS_PER_VERTEX 4

typedef struct m3g_bone {
    m3g_node *node;          /* not counted: it lives in the skeleton the mesh holds */
    m3g_transform at_rest;   /* B: mesh -> bone, captured by the first addTransform */
} m3g_bone;

struct m3g_skinned_mesh {
    m3g_mesh mesh;
    m3g_group *skeleton; /* counted; its parent pointer is this mesh */
    m3g_bone *bones;     /* in order of first addTransform */
    int bone_count, bone_capacity;
    /* Per vertex 0 .. weighted_count - 1, M3G_MAX_TRANSFORMS_PER_VERTEX slots
     * each; the used slots (weight > 0) come first. */
    int weighted_count, weighted_capacity;
    uint16_t *influence_bone;
    uint32_t *influence_weight; /* summed addTransform weights, saturating */
    /* Derived from the above when weights_dirty, for m3g_deform_skin: the
     * matrix slot of each influence slot, as its offset in bone_matrices
     * (M3G_SKIN_MATRIX_FLOATS * slot), and the normalised weights
     * W / sum W (unused: the zero slot, 0; none: the identity slot, 1). */
    uint32_t *influence_offset; /* up to 32 * (bone_count + 1) = 2^21 */
    float *influence_norm;
    int weights_dirty;
    /* scratch: M3G_SKIN_MATRIX_FLOATS floats per bone, then the zero and the
     * identity slot (deform.c layout) */
    float *bone_matrices;
    int bone_matrices_cap;
};

/* --- MorphingMesh ------------------------------------------------------------ */

struct m3g_morphing_mesh {
    m3g_mesh mesh;
    int target_count;             /* >= 1 */
    m3g_vertex_buffer **targets;  /* counted, never NULL */
    float *weights;               /* target_count, default 0 */
    float *scratch_weights;       /* target_count: the weights of the targets used */
    const void **scratch_arrays;  /* target_count: their arrays */
};

/* The class table of the Mesh classes (see m3g_node_class). */
typedef struct m3g_mesh_class {
    m3g_node_class node;
    /* m3g_mesh_get_vertices for this class: fills `out` (zeroed, with
     * vertex_count and the vertex buffer's default colour set) with the
     * arrays of `what` as the mesh is drawn and picked (skinned, morphed).
     * On error m3g_mesh_get_vertices clears `out` again. Errors as
     * m3g_mesh_get_vertices. */
    m3g_status (*vertices)(m3g_mesh *m, unsigned what, m3g_mesh_vertices *out);
} m3g_mesh_class;

static inline const m3g_mesh_class *m3g_mesh_class_of(const m3g_mesh *m)
{
    return (const m3g_mesh_class *)(const void *)m->node.transformable.base.cls;
}

extern const m3g_mesh_class m3g_class_mesh;
extern const m3g_mesh_class m3g_class_skinned_mesh;
extern const m3g_mesh_class m3g_class_morphing_mesh;

/* --- shared by mesh.c, skinned_mesh.c, morphing_mesh.c ------------------------ */

/* Fills `m` (zeroed by m3g_object_new) as a Mesh: checks and takes the
 * references. On error `m` is left destroyable by m3g_mesh_destroy.
 * Errors as m3g_mesh_create. */
m3g_status m3g_mesh_init(m3g_mesh *m, m3g_vertex_buffer *vb, m3g_index_buffer *const *submeshes,
                         int submesh_count, m3g_appearance *const *appearances,
                         int appearance_count, m3g_reason *why);
void m3g_mesh_destroy(m3g_object *obj);
int m3g_mesh_references(m3g_object *obj, m3g_object **refs);
m3g_status m3g_mesh_duplicate(m3g_object *src, m3g_object *dst);
int m3g_mesh_animated_reference_count(m3g_object *obj);
m3g_object *m3g_mesh_animated_reference(m3g_object *obj, int index);

/* Ensures *buf holds at least `floats` floats (contents not kept). */
m3g_status m3g_vertex_cache_reserve(float **buf, int *cap, int floats);

/* Releases a cache's buffers and zeroes it. */
void m3g_vertex_cache_free(m3g_vertex_cache *cache);

/* The plain conversions of a vertex buffer's arrays into `cache` (scale and
 * bias applied; *out NULL when the array is absent). Meshes use them for the
 * arrays they do not deform. Errors: M3G_NO_MEMORY. */
m3g_status m3g_vertex_buffer_convert_positions(const m3g_vertex_buffer *vb, m3g_vertex_cache *cache,
                                               float **out);
m3g_status m3g_vertex_buffer_convert_normals(const m3g_vertex_buffer *vb, m3g_vertex_cache *cache,
                                             float **out);
m3g_status m3g_vertex_buffer_convert_colors(const m3g_vertex_buffer *vb, m3g_vertex_cache *cache,
                                            float **out);
m3g_status m3g_vertex_buffer_convert_tex_coords(const m3g_vertex_buffer *vb, m3g_vertex_cache *cache,
                                                int unit, float **out);
/* m3g_mesh_get_vertices for a bare vertex buffer (immediate-mode rendering):
 * the arrays of `what`, undeformed, into `cache`. Errors: M3G_NO_MEMORY
 * (*out then holds NULLs). */
m3g_status m3g_vertex_buffer_get_vertices(const m3g_vertex_buffer *vb, m3g_vertex_cache *cache,
                                          unsigned what, m3g_mesh_vertices *out);

/* The Mesh class's vertices entry: the arrays of `what`, undeformed, into
 * the mesh's cache (the derived classes use it for the arrays they do not
 * deform). Errors: M3G_NO_MEMORY. */
m3g_status m3g_mesh_convert_vertices(m3g_mesh *m, unsigned what, m3g_mesh_vertices *out);

/* --- deform.c: the kernels ----------------------------------------------------- */

/* Raw components -> floats: out[i * comps + c] = scale * raw + bias[c]
 * (bias may be NULL: 0). `size` is the component size (1, 2). Colors use
 * m3g_deform_colors instead (unsigned bytes). */
void m3g_deform_convert(const void *raw, int size, int comps, int vertex_count, float scale,
                        const float *bias, float *out);
/* Unsigned byte colors (3 or 4 components) -> 4 floats 0..1 per vertex
 * (alpha 1 for 3-component colors). */
void m3g_deform_colors(const void *raw, int comps, int vertex_count, float *out);

/*
 * Per-bone matrices of one skinning pass, M3G_SKIN_MATRIX_FLOATS floats per
 * bone (deform.c's layout: columns padded to 4 lanes):
 *   P = (M B) S as a 3x4 affine matrix (S: the position scale and bias, so
 *       P maps raw positions);
 *   N = the inverse transpose of the upper 3x3 of M B (its cofactor matrix,
 *       i.e. det times that, when M B is singular).
 * `mb` is M B, column-major 4x4.
 */
#define M3G_SKIN_MATRIX_FLOATS 32
void m3g_deform_bone_matrices(const float mb[16], float scale, const float bias[3], float *out);
/* The two slots after the bones: `zero` (all 0: what unused influence slots
 * point at) and `identity` (P = S, N = I: the slot of a vertex without
 * influences, weight 1). */
void m3g_deform_fixed_matrices(float scale, const float bias[3], float *zero, float *identity);

/*
 * Skinning: for each vertex v < weighted_count, with the matrices at
 * matrices + offsets[4v+j] (M3G_SKIN_MATRIX_FLOATS * the slot) and weights
 * weights[4v+j] (unused slots: the zero matrix, weight 0; no influence: the
 * identity slot, weight 1), the used slots first:
 *   position = (sum_j w_j P_j) raw, normal = (sum_j w_j N_j) raw;
 * for the vertices past weighted_count: position = scale * raw + bias,
 * normal = raw normal.
 * raw_normals NULL: no normals (out_normals unused). Outputs 3 floats per
 * vertex; out_positions NULL: positions not computed.
 */
typedef struct m3g_skin_job {
    int vertex_count;
    const void *raw_positions; int position_size; /* 3 components */
    float scale; const float *bias;
    const void *raw_normals; int normal_size;     /* 3 components */
    const uint32_t *offsets;
    const float *weights;
    int weighted_count;                           /* vertices with influence data */
    const float *matrices;                        /* M3G_SKIN_MATRIX_FLOATS per slot */
    float *out_positions;
    float *out_normals;
} m3g_skin_job;
void m3g_deform_skin(const m3g_skin_job *job);

/*
 * Morphing of one array: for every value i (vertex_count * comps of them)
 *   R = B + sum_j w_j (T_j - B), then out = scale * R + bias[c] (bias may be
 * NULL). base and targets[j] are raw arrays of component size `size`
 * (1: signed bytes). Colors: m3g_deform_morph_colors.
 */
void m3g_deform_morph(const void *base, const void *const *targets, const float *weights,
                      int target_count, int size, int comps, int vertex_count, float scale,
                      const float *bias, float *out);
/* As m3g_deform_morph on unsigned byte colors, then /255, clamped to [0, 1],
 * 4 floats per vertex (alpha 1 for 3-component colors). */
void m3g_deform_morph_colors(const void *base, const void *const *targets,
                             const float *weights, int target_count, int comps,
                             int vertex_count, float *out);

#endif
