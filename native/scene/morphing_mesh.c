/* morphing_mesh.c - MorphingMesh: a Mesh blended with morph target vertex
 * buffers (spec 6.1); MORPH_WEIGHTS animation. The arithmetic is deform.c's. */
#include "geometry_internal.h"

static m3g_object *obj_of(m3g_morphing_mesh *mm)
{
    return &mm->mesh.node.transformable.base;
}

static void free_targets(m3g_morphing_mesh *mm)
{
    size_t n = (size_t)mm->target_count;
    int i;
    for (i = 0; mm->targets && i < mm->target_count; i++)
        m3g_object_unref((m3g_object *)mm->targets[i]);
    m3g_free_array(mm->targets, n, sizeof *mm->targets);
    m3g_free_array(mm->weights, n, sizeof *mm->weights);
    m3g_free_array(mm->scratch_weights, n, sizeof *mm->scratch_weights);
    m3g_free_array((void *)mm->scratch_arrays, n, sizeof *mm->scratch_arrays);
    mm->targets = NULL;
    mm->weights = NULL;
    mm->scratch_weights = NULL;
    mm->scratch_arrays = NULL;
    mm->target_count = 0;
}

static void morphing_mesh_destroy(m3g_object *obj)
{
    free_targets((m3g_morphing_mesh *)obj);
    m3g_mesh_destroy(obj);
}

static int morphing_mesh_references(m3g_object *obj, m3g_object **refs)
{
    m3g_morphing_mesh *mm = (m3g_morphing_mesh *)obj;
    int i, n = m3g_mesh_references(obj, refs);
    for (i = 0; i < mm->target_count; i++) {
        if (refs)
            refs[n] = (m3g_object *)mm->targets[i];
        n++;
    }
    return n;
}

/* Allocates the per-target arrays (targets NULL-filled, weights 0) for n
 * targets. On failure all are NULL and target_count 0. */
static m3g_status alloc_targets(m3g_morphing_mesh *mm, int n)
{
    mm->targets = (m3g_vertex_buffer **)m3g_alloc_array((size_t)n, sizeof *mm->targets);
    mm->weights = (float *)m3g_alloc_array((size_t)n, sizeof *mm->weights);
    mm->scratch_weights = (float *)m3g_alloc_array((size_t)n, sizeof *mm->scratch_weights);
    mm->scratch_arrays = (const void **)m3g_alloc_array((size_t)n, sizeof *mm->scratch_arrays);
    mm->target_count = n;
    if (!mm->targets || !mm->weights || !mm->scratch_weights || !mm->scratch_arrays) {
        free_targets(mm);
        return M3G_NO_MEMORY;
    }
    return M3G_OK;
}

static m3g_status morphing_mesh_duplicate(m3g_object *src_obj, m3g_object *dst_obj)
{
    const m3g_morphing_mesh *src = (const m3g_morphing_mesh *)src_obj;
    m3g_morphing_mesh *dst = (m3g_morphing_mesh *)dst_obj;
    m3g_status st;
    int i;
    dst->targets = NULL;
    dst->weights = NULL;
    dst->scratch_weights = NULL;
    dst->scratch_arrays = NULL;
    dst->target_count = 0;
    st = m3g_mesh_duplicate(src_obj, dst_obj);
    if (st != M3G_OK)
        return st;
    st = alloc_targets(dst, src->target_count);
    if (st != M3G_OK)
        return st;
    for (i = 0; i < src->target_count; i++) {
        dst->targets[i] = (m3g_vertex_buffer *)m3g_object_ref((m3g_object *)src->targets[i]);
        dst->weights[i] = src->weights[i];
    }
    return M3G_OK;
}

static int morphing_mesh_is_compatible(int property)
{
    return property == M3G_MORPH_WEIGHTS || m3g_node_is_compatible(property);
}

static void morphing_mesh_apply_animation(m3g_object *obj, int property, const float *v, int n)
{
    m3g_morphing_mesh *mm = (m3g_morphing_mesh *)obj;
    int i;
    if (property != M3G_MORPH_WEIGHTS) {
        m3g_node_apply_animation(obj, property, v, n);
        return;
    }
    for (i = 0; i < mm->target_count; i++)
        mm->weights[i] = i < n ? v[i] : 0.0f;
}

static m3g_status morphing_mesh_vertices(m3g_mesh *m, unsigned what, m3g_mesh_vertices *out);

const m3g_mesh_class m3g_class_morphing_mesh = {
    .node.transformable.cls = {
        .id = M3G_CLASS_MORPHING_MESH,
        .name = "MorphingMesh",
        .base = &m3g_class_mesh.node.transformable.cls,
        .size = sizeof(m3g_morphing_mesh),
        .destroy = morphing_mesh_destroy,
        .get_references = morphing_mesh_references,
        .duplicate = morphing_mesh_duplicate,
        .is_compatible = morphing_mesh_is_compatible,
        .apply_animation = morphing_mesh_apply_animation,
        .animation_storage = m3g_transformable_animation_storage,
        /* As Mesh: the targets are not animated (spec 4). */
        .animated_reference_count = m3g_mesh_animated_reference_count,
        .animated_reference = m3g_mesh_animated_reference,
    },
    .vertices = morphing_mesh_vertices,
};

m3g_morphing_mesh *m3g_as_morphing_mesh(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_MORPHING_MESH) ? (m3g_morphing_mesh *)obj
                                                                : NULL;
}

m3g_status m3g_morphing_mesh_create(m3g_vertex_buffer *base, m3g_vertex_buffer *const *targets,
                                    int target_count, m3g_index_buffer *const *submeshes,
                                    int submesh_count, m3g_appearance *const *appearances,
                                    int appearance_count, m3g_morphing_mesh **out)
{
    return m3g_morphing_mesh_create_ex(base, targets, target_count, submeshes, submesh_count,
                                       appearances, appearance_count, out, NULL);
}

m3g_status m3g_morphing_mesh_create_ex(m3g_vertex_buffer *base,
                                       m3g_vertex_buffer *const *targets, int target_count,
                                       m3g_index_buffer *const *submeshes, int submesh_count,
                                       m3g_appearance *const *appearances, int appearance_count,
                                       m3g_morphing_mesh **out, m3g_reason *why)
{
    m3g_morphing_mesh *mm;
    m3g_status st;
    int i;
    m3g_why_clear(why);
    if (!out)
        return m3g_fail(why, M3G_REASON_OUT_NULL);
    *out = NULL;
    if (!targets)
        return m3g_fail(why, M3G_REASON_MORPH_TARGETS_NULL);
    for (i = 0; i < target_count; i++)
        if (!targets[i])
            return m3g_fail(why, M3G_REASON_MORPH_TARGET_NULL);
    mm = (m3g_morphing_mesh *)m3g_object_new(&m3g_class_morphing_mesh.node.transformable.cls);
    if (!mm)
        return m3g_fail(why, M3G_REASON_NO_MEMORY);
    st = m3g_mesh_init(&mm->mesh, base, submeshes, submesh_count, appearances, appearance_count,
                       why);
    if (st == M3G_OK && target_count < 1)
        st = m3g_fail(why, M3G_REASON_MORPH_TARGETS_EMPTY);
    for (i = 0; st == M3G_OK && i < target_count; i++)
        if (!m3g_object_is_instance((m3g_object *)targets[i], M3G_CLASS_VERTEX_BUFFER))
            st = m3g_fail(why, M3G_REASON_INVALID_VALUE);
    if (st == M3G_OK && (st = alloc_targets(mm, target_count)) != M3G_OK)
        m3g_fail_status(why, st);
    if (st != M3G_OK) {
        m3g_object_unref(obj_of(mm));
        return st;
    }
    for (i = 0; i < target_count; i++)
        mm->targets[i] = (m3g_vertex_buffer *)m3g_object_ref((m3g_object *)targets[i]);
    *out = mm;
    return M3G_OK;
}

int m3g_morphing_mesh_get_morph_target_count(const m3g_morphing_mesh *mm)
{
    return mm->target_count;
}

m3g_status m3g_morphing_mesh_get_morph_target(const m3g_morphing_mesh *mm, int index,
                                              m3g_vertex_buffer **target)
{
    if (!target)
        return M3G_NULL_POINTER;
    if (index < 0 || index >= mm->target_count)
        return M3G_INVALID_INDEX;
    *target = mm->targets[index];
    return M3G_OK;
}

m3g_status m3g_morphing_mesh_set_weights(m3g_morphing_mesh *mm, const float *weights, int count)
{
    if (!weights)
        return M3G_NULL_POINTER;
    if (count < mm->target_count)
        return M3G_INVALID_VALUE;
    memcpy(mm->weights, weights, (size_t)mm->target_count * sizeof *weights);
    return M3G_OK;
}

m3g_status m3g_morphing_mesh_get_weights(const m3g_morphing_mesh *mm, float *weights, int count)
{
    if (!weights)
        return M3G_NULL_POINTER;
    if (count < mm->target_count)
        return M3G_INVALID_VALUE;
    memcpy(weights, mm->weights, (size_t)mm->target_count * sizeof *weights);
    return M3G_OK;
}

/* --- morphing ----------------------------------------------------------------- */

/* The array in slot `which` (0 positions, 1 normals, 2 colors, 3 + u texture
 * coordinates of unit u) of a vertex buffer. */
static const m3g_vertex_array *array_of(const m3g_vertex_buffer *vb, int which)
{
    switch (which) {
    case 0:
        return vb->positions;
    case 1:
        return vb->normals;
    case 2:
        return vb->colors;
    default:
        return vb->tex_coords[which - 3];
    }
}

/*
 * Checks slot `which` of every target against the base array and gathers the
 * targets that take part (weight != 0) into the scratch arrays. *used <- their
 * number; *morphed <- 1 when the targets have the array (0: use the base).
 */
static m3g_status gather(m3g_morphing_mesh *mm, int which, int *used, int *morphed)
{
    const m3g_vertex_array *b = array_of(mm->mesh.vertex_buffer, which);
    int i, have = 0;
    *used = 0;
    *morphed = 0;
    for (i = 0; i < mm->target_count; i++) {
        const m3g_vertex_array *t = array_of(mm->targets[i], which);
        if (!t)
            continue;
        have++;
        if (!b || t->vertex_count != b->vertex_count ||
            t->component_count != b->component_count || t->component_size != b->component_size)
            return M3G_INVALID_OPERATION;
        if (mm->weights[i] != 0.0f) {
            mm->scratch_arrays[*used] = t->data;
            mm->scratch_weights[*used] = mm->weights[i];
            (*used)++;
        }
    }
    if (have != 0 && have != mm->target_count)
        return M3G_INVALID_OPERATION;
    *morphed = have != 0;
    return M3G_OK;
}

/* The vertices entry: every array of `what` morphed, and the default
 * colour. */
static m3g_status morphing_mesh_vertices(m3g_mesh *m, unsigned what, m3g_mesh_vertices *out)
{
    m3g_morphing_mesh *mm = (m3g_morphing_mesh *)m;
    const m3g_vertex_buffer *vb = m->vertex_buffer;
    static const unsigned flag[3 + M3G_NUM_TEXTURE_UNITS] = {
        M3G_MESH_POSITIONS, M3G_MESH_NORMALS, M3G_MESH_COLORS, M3G_MESH_TEX_COORDS,
        M3G_MESH_TEX_COORDS};
    int which, i;

    /* Every check first: a bad target fails the call whatever was asked. */
    for (which = 0; which < 3 + M3G_NUM_TEXTURE_UNITS; which++) {
        int used, morphed;
        m3g_status st = gather(mm, which, &used, &morphed);
        if (st != M3G_OK)
            return st;
    }
    for (which = 0; which < 3 + M3G_NUM_TEXTURE_UNITS; which++) {
        const m3g_vertex_array *b = array_of(vb, which);
        float **buf;
        int *cap, comps, used, morphed;
        m3g_status st;
        if (!(what & flag[which]) || !b)
            continue;
        gather(mm, which, &used, &morphed);
        comps = which == 2 ? 4 : b->component_count;
        switch (which) {
        case 0:
            buf = &m->cache.positions;
            cap = &m->cache.positions_cap;
            break;
        case 1:
            buf = &m->cache.normals;
            cap = &m->cache.normals_cap;
            break;
        case 2:
            buf = &m->cache.colors;
            cap = &m->cache.colors_cap;
            break;
        default:
            buf = &m->cache.tex_coords[which - 3];
            cap = &m->cache.tex_coords_cap[which - 3];
            break;
        }
        st = m3g_vertex_cache_reserve(buf, cap, comps * b->vertex_count);
        if (st != M3G_OK)
            return st;
        if (which == 2) {
            m3g_deform_morph_colors(b->data, mm->scratch_arrays, mm->scratch_weights,
                                    morphed ? used : 0, b->component_count, b->vertex_count,
                                    *buf);
        } else {
            float scale = 1.0f;
            const float *bias = NULL;
            if (which == 0) {
                scale = vb->position_scale;
                bias = vb->position_bias;
            } else if (which >= 3) {
                scale = vb->tex_coord_scale[which - 3];
                bias = vb->tex_coord_bias[which - 3];
            }
            m3g_deform_morph(b->data, mm->scratch_arrays, mm->scratch_weights,
                             morphed ? used : 0, b->component_size, b->component_count,
                             b->vertex_count, scale, bias, *buf);
        }
        switch (which) {
        case 0:
            out->positions = *buf;
            break;
        case 1:
            out->normals = *buf;
            break;
        case 2:
            out->colors = *buf;
            break;
        default:
            out->tex_coords[which - 3] = *buf;
            out->tex_coord_components[which - 3] = comps;
            break;
        }
    }

    /* The default color: R = B + sum w_i (T_i - B), per channel, clamped. */
    for (i = 0; i < 4; i++) {
        float base = (float)vb->default_color[i];
        float r = base;
        int j;
        for (j = 0; j < mm->target_count; j++)
            r += mm->weights[j] * ((float)mm->targets[j]->default_color[i] - base);
        out->default_color[i] = m3g_clampf(r / 255.0f, 0.0f, 1.0f);
    }
    return M3G_OK;
}
