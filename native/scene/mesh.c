/* mesh.c - Mesh: a vertex buffer and submeshes (index buffer + appearance);
 * the float vertex data of every Mesh class (m3g_mesh_get_vertices). */
#include "geometry_internal.h"

const m3g_mesh_class m3g_class_mesh = {
    .node.transformable.cls = {
        .id = M3G_CLASS_MESH,
        .name = "Mesh",
        .base = &m3g_class_node.transformable.cls,
        .size = sizeof(m3g_mesh),
        .destroy = m3g_mesh_destroy,
        .get_references = m3g_mesh_references,
        .duplicate = m3g_mesh_duplicate,
        .is_compatible = m3g_node_is_compatible,
        .apply_animation = m3g_node_apply_animation,
        .animation_storage = m3g_transformable_animation_storage,
        .animated_reference_count = m3g_mesh_animated_reference_count,
        .animated_reference = m3g_mesh_animated_reference,
    },
    .vertices = m3g_mesh_convert_vertices,
};

static m3g_object *obj_of(m3g_mesh *m)
{
    return &m->node.transformable.base;
}

m3g_mesh *m3g_as_mesh(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_MESH) ? (m3g_mesh *)obj : NULL;
}

m3g_status m3g_mesh_init(m3g_mesh *m, m3g_vertex_buffer *vb, m3g_index_buffer *const *submeshes,
                         int submesh_count, m3g_appearance *const *appearances,
                         int appearance_count, m3g_reason *why)
{
    int i;
    m3g_node_init(&m->node);
    if (!vb)
        return m3g_fail(why, M3G_REASON_MESH_VERTICES_NULL);
    if (!submeshes)
        return m3g_fail(why, M3G_REASON_MESH_SUBMESHES_NULL);
    for (i = 0; i < submesh_count; i++)
        if (!submeshes[i])
            return m3g_fail(why, M3G_REASON_MESH_SUBMESH_NULL);
    if (submesh_count < 1)
        return m3g_fail(why, M3G_REASON_MESH_SUBMESHES_EMPTY);
    if (appearances && appearance_count < submesh_count)
        return m3g_fail(why, M3G_REASON_MESH_APPEARANCES_SHORT);
    /* The wrong class cannot come from Java (the peers are typed). */
    if (!m3g_object_is_instance((m3g_object *)vb, M3G_CLASS_VERTEX_BUFFER))
        return m3g_fail(why, M3G_REASON_INVALID_VALUE);
    for (i = 0; i < submesh_count; i++) {
        if (!m3g_object_is_instance((m3g_object *)submeshes[i], M3G_CLASS_INDEX_BUFFER))
            return m3g_fail(why, M3G_REASON_INVALID_VALUE);
        if (appearances && appearances[i] &&
            !m3g_object_is_instance((m3g_object *)appearances[i], M3G_CLASS_APPEARANCE))
            return m3g_fail(why, M3G_REASON_INVALID_VALUE);
    }
    m->submeshes = (m3g_index_buffer **)m3g_alloc_array((size_t)submesh_count,
                                                        sizeof *m->submeshes);
    m->appearances = (m3g_object **)m3g_alloc_array((size_t)submesh_count,
                                                    sizeof *m->appearances);
    if (!m->submeshes || !m->appearances) {
        /* m3g_mesh_destroy frees with submesh_count: free here, leave NULLs. */
        m3g_free_array(m->submeshes, (size_t)submesh_count, sizeof *m->submeshes);
        m3g_free_array(m->appearances, (size_t)submesh_count, sizeof *m->appearances);
        m->submeshes = NULL;
        m->appearances = NULL;
        return m3g_fail(why, M3G_REASON_NO_MEMORY);
    }
    m->submesh_count = submesh_count;
    m->vertex_buffer = (m3g_vertex_buffer *)m3g_object_ref((m3g_object *)vb);
    for (i = 0; i < submesh_count; i++) {
        m->submeshes[i] = (m3g_index_buffer *)m3g_object_ref((m3g_object *)submeshes[i]);
        m->appearances[i] = appearances ? m3g_object_ref((m3g_object *)appearances[i]) : NULL;
    }
    return M3G_OK;
}

void m3g_vertex_cache_free(m3g_vertex_cache *c)
{
    int u;
    m3g_free_array(c->positions, (size_t)c->positions_cap, sizeof(float));
    m3g_free_array(c->normals, (size_t)c->normals_cap, sizeof(float));
    m3g_free_array(c->colors, (size_t)c->colors_cap, sizeof(float));
    for (u = 0; u < M3G_NUM_TEXTURE_UNITS; u++)
        m3g_free_array(c->tex_coords[u], (size_t)c->tex_coords_cap[u], sizeof(float));
    memset(c, 0, sizeof *c);
}

void m3g_mesh_destroy(m3g_object *obj)
{
    m3g_mesh *m = (m3g_mesh *)obj;
    int i;
    for (i = 0; i < m->submesh_count; i++) {
        m3g_object_unref((m3g_object *)m->submeshes[i]);
        m3g_object_unref(m->appearances[i]);
    }
    m3g_free_array(m->submeshes, (size_t)m->submesh_count, sizeof *m->submeshes);
    m3g_free_array(m->appearances, (size_t)m->submesh_count, sizeof *m->appearances);
    m3g_object_unref((m3g_object *)m->vertex_buffer);
    m3g_vertex_cache_free(&m->cache);
    m3g_node_destroy(obj);
}

int m3g_mesh_references(m3g_object *obj, m3g_object **refs)
{
    m3g_mesh *m = (m3g_mesh *)obj;
    int i, n = 0;
    if (m->vertex_buffer) {
        if (refs)
            refs[n] = (m3g_object *)m->vertex_buffer;
        n++;
    }
    for (i = 0; i < m->submesh_count; i++) {
        if (refs)
            refs[n] = (m3g_object *)m->submeshes[i];
        n++;
        if (m->appearances[i]) {
            if (refs)
                refs[n] = m->appearances[i];
            n++;
        }
    }
    return n;
}

m3g_status m3g_mesh_duplicate(m3g_object *src_obj, m3g_object *dst_obj)
{
    const m3g_mesh *src = (const m3g_mesh *)src_obj;
    m3g_mesh *dst = (m3g_mesh *)dst_obj;
    int i, n = src->submesh_count;
    m3g_node_duplicate(src_obj, dst_obj);
    /* Destroyable first: the byte copy's pointers are the source's. */
    memset(&dst->cache, 0, sizeof dst->cache);
    dst->submeshes = NULL;
    dst->appearances = NULL;
    dst->submesh_count = 0;
    m3g_object_ref((m3g_object *)dst->vertex_buffer); /* shared */
    dst->submeshes = (m3g_index_buffer **)m3g_alloc_array((size_t)n, sizeof *dst->submeshes);
    dst->appearances = (m3g_object **)m3g_alloc_array((size_t)n, sizeof *dst->appearances);
    if (!dst->submeshes || !dst->appearances) {
        m3g_free_array(dst->submeshes, (size_t)n, sizeof *dst->submeshes);
        m3g_free_array(dst->appearances, (size_t)n, sizeof *dst->appearances);
        dst->submeshes = NULL;
        dst->appearances = NULL;
        return M3G_NO_MEMORY;
    }
    for (i = 0; i < n; i++) {
        dst->submeshes[i] = (m3g_index_buffer *)m3g_object_ref((m3g_object *)src->submeshes[i]);
        dst->appearances[i] = m3g_object_ref(src->appearances[i]);
    }
    dst->submesh_count = n;
    return M3G_OK;
}

/* The vertex buffer, then each submesh's appearance (spec 4). */
int m3g_mesh_animated_reference_count(m3g_object *obj)
{
    return 1 + ((m3g_mesh *)obj)->submesh_count;
}

m3g_object *m3g_mesh_animated_reference(m3g_object *obj, int index)
{
    m3g_mesh *m = (m3g_mesh *)obj;
    return index == 0 ? (m3g_object *)m->vertex_buffer : m->appearances[index - 1];
}

m3g_status m3g_mesh_create(m3g_vertex_buffer *vb, m3g_index_buffer *const *submeshes,
                           int submesh_count, m3g_appearance *const *appearances,
                           int appearance_count, m3g_mesh **out)
{
    return m3g_mesh_create_ex(vb, submeshes, submesh_count, appearances, appearance_count, out,
                              NULL);
}

m3g_status m3g_mesh_create_ex(m3g_vertex_buffer *vb, m3g_index_buffer *const *submeshes,
                              int submesh_count, m3g_appearance *const *appearances,
                              int appearance_count, m3g_mesh **out, m3g_reason *why)
{
    m3g_mesh *m;
    m3g_status st;
    m3g_why_clear(why);
    if (!out)
        return m3g_fail(why, M3G_REASON_OUT_NULL);
    *out = NULL;
    m = (m3g_mesh *)m3g_object_new(&m3g_class_mesh.node.transformable.cls);
    if (!m)
        return m3g_fail(why, M3G_REASON_NO_MEMORY);
    st = m3g_mesh_init(m, vb, submeshes, submesh_count, appearances, appearance_count, why);
    if (st != M3G_OK) {
        m3g_object_unref(obj_of(m));
        return st;
    }
    *out = m;
    return M3G_OK;
}

int m3g_mesh_get_submesh_count(const m3g_mesh *m)
{
    return m->submesh_count;
}

m3g_vertex_buffer *m3g_mesh_get_vertex_buffer(const m3g_mesh *m)
{
    return m->vertex_buffer;
}

m3g_status m3g_mesh_get_index_buffer(const m3g_mesh *m, int index, m3g_index_buffer **ib)
{
    if (!ib)
        return M3G_NULL_POINTER;
    if (index < 0 || index >= m->submesh_count)
        return M3G_INVALID_INDEX;
    *ib = m->submeshes[index];
    return M3G_OK;
}

m3g_status m3g_mesh_get_appearance(const m3g_mesh *m, int index, m3g_appearance **ap)
{
    if (!ap)
        return M3G_NULL_POINTER;
    if (index < 0 || index >= m->submesh_count)
        return M3G_INVALID_INDEX;
    *ap = (m3g_appearance *)m->appearances[index];
    return M3G_OK;
}

m3g_status m3g_mesh_set_appearance(m3g_mesh *m, int index, m3g_appearance *ap)
{
    m3g_object *a = (m3g_object *)ap;
    if (index < 0 || index >= m->submesh_count)
        return M3G_INVALID_INDEX;
    if (a && !m3g_object_is_instance(a, M3G_CLASS_APPEARANCE))
        return M3G_INVALID_VALUE;
    m3g_object_ref(a);
    m3g_object_unref(m->appearances[index]);
    m->appearances[index] = a;
    m3g_object_touch(obj_of(m)); /* an animated reference changed */
    return M3G_OK;
}

/* --- float vertex data ------------------------------------------------------ */

m3g_status m3g_vertex_cache_reserve(float **buf, int *cap, int floats)
{
    size_t size = (size_t)*cap * sizeof(float);
    float *p = (float *)m3g_scratch_reserve(*buf, &size,
                                            (size_t)(floats > 0 ? floats : 1) * sizeof(float));
    if (!p)
        return M3G_NO_MEMORY;
    *buf = p;
    *cap = (int)(size / sizeof(float));
    return M3G_OK;
}

m3g_status m3g_vertex_buffer_convert_positions(const m3g_vertex_buffer *vb, m3g_vertex_cache *cache,
                                           float **out)
{
    const m3g_vertex_array *a = vb->positions;
    m3g_status st;
    *out = NULL;
    if (!a)
        return M3G_OK;
    st = m3g_vertex_cache_reserve(&cache->positions, &cache->positions_cap,
                                  3 * a->vertex_count);
    if (st != M3G_OK)
        return st;
    m3g_deform_convert(a->data, a->component_size, 3, a->vertex_count, vb->position_scale,
                       vb->position_bias, cache->positions);
    *out = cache->positions;
    return M3G_OK;
}

m3g_status m3g_vertex_buffer_convert_normals(const m3g_vertex_buffer *vb, m3g_vertex_cache *cache,
                                           float **out)
{
    const m3g_vertex_array *a = vb->normals;
    m3g_status st;
    *out = NULL;
    if (!a)
        return M3G_OK;
    st = m3g_vertex_cache_reserve(&cache->normals, &cache->normals_cap, 3 * a->vertex_count);
    if (st != M3G_OK)
        return st;
    m3g_deform_convert(a->data, a->component_size, 3, a->vertex_count, 1.0f, NULL,
                       cache->normals);
    *out = cache->normals;
    return M3G_OK;
}

m3g_status m3g_vertex_buffer_convert_colors(const m3g_vertex_buffer *vb, m3g_vertex_cache *cache,
                                           float **out)
{
    const m3g_vertex_array *a = vb->colors;
    m3g_status st;
    *out = NULL;
    if (!a)
        return M3G_OK;
    st = m3g_vertex_cache_reserve(&cache->colors, &cache->colors_cap, 4 * a->vertex_count);
    if (st != M3G_OK)
        return st;
    m3g_deform_colors(a->data, a->component_count, a->vertex_count, cache->colors);
    *out = cache->colors;
    return M3G_OK;
}

m3g_status m3g_vertex_buffer_convert_tex_coords(const m3g_vertex_buffer *vb, m3g_vertex_cache *cache,
                                            int unit, float **out)
{
    const m3g_vertex_array *a = vb->tex_coords[unit];
    m3g_status st;
    *out = NULL;
    if (!a)
        return M3G_OK;
    st = m3g_vertex_cache_reserve(&cache->tex_coords[unit], &cache->tex_coords_cap[unit],
                                  a->component_count * a->vertex_count);
    if (st != M3G_OK)
        return st;
    m3g_deform_convert(a->data, a->component_size, a->component_count, a->vertex_count,
                       vb->tex_coord_scale[unit], vb->tex_coord_bias[unit],
                       cache->tex_coords[unit]);
    *out = cache->tex_coords[unit];
    return M3G_OK;
}

static void default_color(const m3g_vertex_buffer *vb, float out[4])
{
    int i;
    for (i = 0; i < 4; i++)
        out[i] = (float)vb->default_color[i] / 255.0f;
}

/* The plain conversion of the arrays in `what` (no deformation). */
static m3g_status convert(const m3g_vertex_buffer *vb, m3g_vertex_cache *cache, unsigned what,
                          m3g_mesh_vertices *out)
{
    float *p;
    m3g_status st = M3G_OK;
    int u;
    if (what & M3G_MESH_POSITIONS) {
        st = m3g_vertex_buffer_convert_positions(vb, cache, &p);
        out->positions = p;
    }
    if (st == M3G_OK && (what & M3G_MESH_NORMALS)) {
        st = m3g_vertex_buffer_convert_normals(vb, cache, &p);
        out->normals = p;
    }
    if (st == M3G_OK && (what & M3G_MESH_COLORS)) {
        st = m3g_vertex_buffer_convert_colors(vb, cache, &p);
        out->colors = p;
    }
    for (u = 0; st == M3G_OK && (what & M3G_MESH_TEX_COORDS) && u < M3G_NUM_TEXTURE_UNITS; u++) {
        st = m3g_vertex_buffer_convert_tex_coords(vb, cache, u, &p);
        out->tex_coords[u] = p;
        out->tex_coord_components[u] = p ? vb->tex_coords[u]->component_count : 0;
    }
    return st;
}

m3g_status m3g_vertex_buffer_get_vertices(const m3g_vertex_buffer *vb, m3g_vertex_cache *cache,
                                          unsigned what, m3g_mesh_vertices *out)
{
    m3g_status st;
    memset(out, 0, sizeof *out);
    out->vertex_count = vb->vertex_count;
    default_color(vb, out->default_color);
    st = convert(vb, cache, what, out);
    if (st != M3G_OK) {
        memset(out, 0, sizeof *out);
        out->vertex_count = vb->vertex_count;
        default_color(vb, out->default_color);
    }
    return st;
}

m3g_status m3g_mesh_convert_vertices(m3g_mesh *m, unsigned what, m3g_mesh_vertices *out)
{
    return convert(m->vertex_buffer, &m->cache, what, out);
}

m3g_status m3g_mesh_get_vertices(m3g_mesh *m, unsigned what, m3g_mesh_vertices *out)
{
    m3g_status st;
    if (!out)
        return M3G_NULL_POINTER;
    memset(out, 0, sizeof *out);
    M3G_ASSERT(m);
    out->vertex_count = m->vertex_buffer->vertex_count;
    default_color(m->vertex_buffer, out->default_color);
    st = m3g_mesh_class_of(m)->vertices(m, what, out);
    if (st != M3G_OK) {
        int n = out->vertex_count;
        memset(out, 0, sizeof *out);
        out->vertex_count = n;
        default_color(m->vertex_buffer, out->default_color);
    }
    return st;
}
