/* skinned_mesh.c - SkinnedMesh: a Mesh with a skeleton Group child, bones
 * with at-rest transforms, per-vertex influences (spec 6.2). The skinning
 * arithmetic is deform.c's. */
#include "geometry_internal.h"

#define SLOTS M3G_MAX_TRANSFORMS_PER_VERTEX

static m3g_object *obj_of(m3g_skinned_mesh *sm)
{
    return &sm->mesh.node.transformable.base;
}

static m3g_node *skeleton_node(const m3g_skinned_mesh *sm)
{
    return &sm->skeleton->node;
}

static void free_vertex_data(m3g_skinned_mesh *sm)
{
    size_t cap = (size_t)sm->weighted_capacity;
    m3g_free_array(sm->influence_bone, cap * SLOTS, sizeof *sm->influence_bone);
    m3g_free_array(sm->influence_weight, cap * SLOTS, sizeof *sm->influence_weight);
    m3g_free_array(sm->influence_norm, cap * SLOTS, sizeof *sm->influence_norm);
    m3g_free_array(sm->influence_offset, cap * SLOTS, sizeof *sm->influence_offset);
    sm->influence_bone = NULL;
    sm->influence_weight = NULL;
    sm->influence_norm = NULL;
    sm->influence_offset = NULL;
    sm->weighted_capacity = sm->weighted_count = 0;
}

static void skinned_mesh_destroy(m3g_object *obj)
{
    m3g_skinned_mesh *sm = (m3g_skinned_mesh *)obj;
    /* The skeleton was released before (skinned_mesh_detach_subnode). */
    m3g_free_array(sm->bones, (size_t)sm->bone_capacity, sizeof *sm->bones);
    m3g_free_array(sm->bone_matrices, (size_t)sm->bone_matrices_cap, sizeof(float));
    free_vertex_data(sm);
    m3g_mesh_destroy(obj);
}

static int skinned_mesh_references(m3g_object *obj, m3g_object **refs)
{
    m3g_skinned_mesh *sm = (m3g_skinned_mesh *)obj;
    int n = m3g_mesh_references(obj, refs);
    if (sm->skeleton) {
        if (refs)
            refs[n] = (m3g_object *)sm->skeleton;
        n++;
    }
    return n;
}

/* Allocates the per-vertex arrays for `cap` vertices, keeping the first
 * sm->weighted_count vertices' data. Nothing changes on failure. */
static m3g_status grow_vertex_data(m3g_skinned_mesh *sm, int cap)
{
    size_t n = (size_t)cap, keep = (size_t)sm->weighted_count;
    uint16_t *bones = (uint16_t *)m3g_alloc_array(n * SLOTS, sizeof *bones);
    uint32_t *weights = (uint32_t *)m3g_alloc_array(n * SLOTS, sizeof *weights);
    float *norm = (float *)m3g_alloc_array(n * SLOTS, sizeof *norm);
    uint32_t *slots = (uint32_t *)m3g_alloc_array(n * SLOTS, sizeof *slots);
    if (!bones || !weights || !norm || !slots) {
        m3g_free_array(bones, n * SLOTS, sizeof *bones);
        m3g_free_array(weights, n * SLOTS, sizeof *weights);
        m3g_free_array(norm, n * SLOTS, sizeof *norm);
        m3g_free_array(slots, n * SLOTS, sizeof *slots);
        return M3G_NO_MEMORY;
    }
    if (keep) {
        memcpy(bones, sm->influence_bone, keep * SLOTS * sizeof *bones);
        memcpy(weights, sm->influence_weight, keep * SLOTS * sizeof *weights);
        memcpy(norm, sm->influence_norm, keep * SLOTS * sizeof *norm);
        memcpy(slots, sm->influence_offset, keep * SLOTS * sizeof *slots);
    }
    {
        int count = sm->weighted_count;
        free_vertex_data(sm);
        sm->weighted_count = count;
    }
    sm->influence_bone = bones;
    sm->influence_weight = weights;
    sm->influence_norm = norm;
    sm->influence_offset = slots;
    sm->weighted_capacity = cap;
    return M3G_OK;
}

/* A capacity of at least `needed` vertices: doubling, so that adding
 * transforms vertex by vertex stays linear, within 1..65535. */
static int grown_capacity(const m3g_skinned_mesh *sm, int needed)
{
    int cap = sm->weighted_capacity ? 2 * sm->weighted_capacity : 64;
    if (cap < needed)
        cap = needed;
    return cap > M3G_MAX_VERTEX_COUNT ? M3G_MAX_VERTEX_COUNT : cap;
}

static m3g_status skinned_mesh_duplicate(m3g_object *src_obj, m3g_object *dst_obj)
{
    const m3g_skinned_mesh *src = (const m3g_skinned_mesh *)src_obj;
    m3g_skinned_mesh *dst = (m3g_skinned_mesh *)dst_obj;
    m3g_status st;

    /* Destroyable first: nothing of the source's is owned yet. The skeleton
     * is copied afterwards by m3g_object_duplicate's walk (subnode entries),
     * the bones once it is there (skinned_mesh_subnodes_duplicated). */
    dst->skeleton = NULL;
    dst->bones = NULL;
    dst->bone_count = dst->bone_capacity = 0;
    dst->influence_bone = NULL;
    dst->influence_weight = NULL;
    dst->influence_norm = NULL;
    dst->influence_offset = NULL;
    dst->weighted_count = dst->weighted_capacity = 0;
    dst->bone_matrices = NULL;
    dst->bone_matrices_cap = 0;
    dst->weights_dirty = 1;
    st = m3g_mesh_duplicate(src_obj, dst_obj);
    if (st != M3G_OK)
        return st;
    if (src->weighted_count) {
        size_t n = (size_t)src->weighted_count;
        st = grow_vertex_data(dst, src->weighted_count);
        if (st != M3G_OK)
            return st;
        memcpy(dst->influence_bone, src->influence_bone, n * SLOTS * sizeof *dst->influence_bone);
        memcpy(dst->influence_weight, src->influence_weight,
               n * SLOTS * sizeof *dst->influence_weight);
        dst->weighted_count = src->weighted_count;
    }
    return M3G_OK;
}

/* The skeleton is the one subnode. */
static int skinned_mesh_subnode_count(m3g_object *obj)
{
    return ((m3g_skinned_mesh *)obj)->skeleton ? 1 : 0;
}

static m3g_object *skinned_mesh_subnode(m3g_object *obj, int index)
{
    (void)index;
    return (m3g_object *)((m3g_skinned_mesh *)obj)->skeleton;
}

static m3g_status skinned_mesh_adopt_subnode(m3g_object *dst_obj, m3g_object *copy)
{
    m3g_skinned_mesh *dst = (m3g_skinned_mesh *)dst_obj;
    /* A copy gets its own skeleton (a node has one parent). */
    dst->skeleton = (m3g_group *)m3g_object_ref(copy);
    skeleton_node(dst)->parent = &dst->mesh.node;
    return M3G_OK;
}

static m3g_object *skinned_mesh_detach_subnode(m3g_object *obj)
{
    m3g_skinned_mesh *sm = (m3g_skinned_mesh *)obj;
    m3g_object *sk = (m3g_object *)sm->skeleton;
    if (sk) {
        skeleton_node(sm)->parent = NULL;
        sm->skeleton = NULL;
    }
    return sk;
}

static m3g_status skinned_mesh_subnodes_duplicated(m3g_object *src_obj, m3g_object *dst_obj,
                                                   int top)
{
    const m3g_skinned_mesh *src = (const m3g_skinned_mesh *)src_obj;
    m3g_skinned_mesh *dst = (m3g_skinned_mesh *)dst_obj;
    int i;

    /* Alignment references into the skeleton now point at the copies. */
    if (top) {
        m3g_status st = m3g_node_duplicate_alignment(src_obj, dst_obj);
        if (st != M3G_OK)
            return st;
    }
    if (src->bone_count && dst->skeleton) {
        dst->bones = (m3g_bone *)m3g_alloc_array((size_t)src->bone_count, sizeof *dst->bones);
        if (!dst->bones)
            return M3G_NO_MEMORY;
        dst->bone_capacity = src->bone_count;
        for (i = 0; i < src->bone_count; i++) {
            m3g_status st = m3g_node_counterpart(skeleton_node(src), skeleton_node(dst),
                                                 src->bones[i].node, &dst->bones[i].node);
            if (st != M3G_OK)
                return st;
            dst->bones[i].at_rest = src->bones[i].at_rest;
            if (!dst->bones[i].node)
                return M3G_NO_MEMORY; /* unreachable: a duplicate has the same shape */
        }
        dst->bone_count = src->bone_count;
    }
    return M3G_OK;
}

/* As Mesh, then the skeleton. */
static int skinned_mesh_animated_reference_count(m3g_object *obj)
{
    return m3g_mesh_animated_reference_count(obj) + 1;
}

static m3g_object *skinned_mesh_animated_reference(m3g_object *obj, int index)
{
    m3g_skinned_mesh *sm = (m3g_skinned_mesh *)obj;
    return index < m3g_mesh_animated_reference_count(obj)
               ? m3g_mesh_animated_reference(obj, index)
               : (m3g_object *)sm->skeleton;
}

/* The pins_subtree entry: removing n from its parent would take a bone away
 * (n, or a node below it, is a bone of sm). */
static int skinned_mesh_pins_subtree(const m3g_node *holder, const m3g_node *n)
{
    const m3g_skinned_mesh *sm = (const m3g_skinned_mesh *)holder;
    int i;
    for (i = 0; i < sm->bone_count; i++) {
        const m3g_node *x;
        for (x = sm->bones[i].node; x && x != holder; x = x->parent)
            if (x == n)
                return 1;
    }
    return 0;
}

static m3g_status skinned_mesh_vertices(m3g_mesh *m, unsigned what, m3g_mesh_vertices *out);

const m3g_mesh_class m3g_class_skinned_mesh = {
    .node.transformable.cls = {
        .id = M3G_CLASS_SKINNED_MESH,
        .name = "SkinnedMesh",
        .base = &m3g_class_mesh.node.transformable.cls,
        .size = sizeof(m3g_skinned_mesh),
        .destroy = skinned_mesh_destroy,
        .get_references = skinned_mesh_references,
        .duplicate = skinned_mesh_duplicate,
        .is_compatible = m3g_node_is_compatible,
        .apply_animation = m3g_node_apply_animation,
        .animation_storage = m3g_transformable_animation_storage,
        .animated_reference_count = skinned_mesh_animated_reference_count,
        .animated_reference = skinned_mesh_animated_reference,
        .subnode_count = skinned_mesh_subnode_count,
        .subnode = skinned_mesh_subnode,
        .adopt_subnode = skinned_mesh_adopt_subnode,
        .detach_subnode = skinned_mesh_detach_subnode,
        .subnodes_duplicated = skinned_mesh_subnodes_duplicated,
    },
    .node.pins_subtree = skinned_mesh_pins_subtree,
    .vertices = skinned_mesh_vertices,
};

m3g_skinned_mesh *m3g_as_skinned_mesh(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_SKINNED_MESH) ? (m3g_skinned_mesh *)obj : NULL;
}

m3g_status m3g_skinned_mesh_create(m3g_vertex_buffer *vb, m3g_index_buffer *const *submeshes,
                                   int submesh_count, m3g_appearance *const *appearances,
                                   int appearance_count, m3g_group *skeleton,
                                   m3g_skinned_mesh **out)
{
    return m3g_skinned_mesh_create_ex(vb, submeshes, submesh_count, appearances,
                                      appearance_count, skeleton, out, NULL);
}

m3g_status m3g_skinned_mesh_create_ex(m3g_vertex_buffer *vb, m3g_index_buffer *const *submeshes,
                                      int submesh_count, m3g_appearance *const *appearances,
                                      int appearance_count, m3g_group *skeleton,
                                      m3g_skinned_mesh **out, m3g_reason *why)
{
    m3g_skinned_mesh *sm;
    m3g_object *sk = (m3g_object *)skeleton;
    m3g_status st;
    m3g_why_clear(why);
    if (!out)
        return m3g_fail(why, M3G_REASON_OUT_NULL);
    *out = NULL;
    if (!skeleton)
        return m3g_fail(why, M3G_REASON_SKELETON_NULL);
    sm = (m3g_skinned_mesh *)m3g_object_new(&m3g_class_skinned_mesh.node.transformable.cls);
    if (!sm)
        return m3g_fail(why, M3G_REASON_NO_MEMORY);
    sm->weights_dirty = 1;
    st = m3g_mesh_init(&sm->mesh, vb, submeshes, submesh_count, appearances, appearance_count,
                       why);
    if (st == M3G_OK) {
        if (!m3g_object_is_instance(sk, M3G_CLASS_GROUP))
            st = m3g_fail(why, M3G_REASON_INVALID_VALUE);
        else if (m3g_node_class_of(&skeleton->node)->root_only)
            st = m3g_fail(why, M3G_REASON_SKELETON_WORLD);
        else if (skeleton->node.parent)
            st = m3g_fail(why, M3G_REASON_SKELETON_HAS_PARENT);
    }
    if (st != M3G_OK) {
        m3g_object_unref(obj_of(sm));
        return st;
    }
    sm->skeleton = (m3g_group *)m3g_object_ref(sk);
    skeleton->node.parent = &sm->mesh.node;
    *out = sm;
    return M3G_OK;
}

m3g_group *m3g_skinned_mesh_get_skeleton(const m3g_skinned_mesh *sm)
{
    return sm->skeleton;
}

/* 1 when n is the skeleton or below it. */
static int in_skeleton(const m3g_skinned_mesh *sm, const m3g_node *n)
{
    const m3g_node *sk = &sm->skeleton->node;
    for (; n; n = n->parent)
        if (n == sk)
            return 1;
    return 0;
}

static int find_bone(const m3g_skinned_mesh *sm, const m3g_node *n)
{
    int i;
    for (i = 0; i < sm->bone_count; i++)
        if (sm->bones[i].node == n)
            return i;
    return -1;
}

/* One more influence of bone `bi` with weight `w` on vertex v. */
static void add_influence(m3g_skinned_mesh *sm, int v, int bi, uint32_t w)
{
    uint16_t *b = sm->influence_bone + (size_t)v * SLOTS;
    uint32_t *wt = sm->influence_weight + (size_t)v * SLOTS;
    int j, jmin = 0;
    for (j = 0; j < SLOTS && wt[j] > 0; j++) {
        if (b[j] == bi) {
            wt[j] = wt[j] > UINT32_MAX - w ? UINT32_MAX : wt[j] + w;
            return;
        }
    }
    if (j < SLOTS) { /* the first free slot: the used ones stay first */
        b[j] = (uint16_t)bi;
        wt[j] = w;
        return;
    }
    for (j = 1; j < SLOTS; j++)
        if (wt[j] < wt[jmin])
            jmin = j;
    if (wt[jmin] < w) {
        b[jmin] = (uint16_t)bi;
        wt[jmin] = w;
    }
}

m3g_status m3g_skinned_mesh_add_transform(m3g_skinned_mesh *sm, m3g_node *bone, int weight,
                                          int first_vertex, int vertex_count)
{
    m3g_node *self = &sm->mesh.node;
    int bi, v, last;
    m3g_status st;

    if (!bone)
        return M3G_NULL_POINTER;
    if (!in_skeleton(sm, bone) || weight <= 0 || vertex_count <= 0)
        return M3G_INVALID_VALUE;
    if (first_vertex < 0 || (int64_t)first_vertex + vertex_count > M3G_MAX_VERTEX_COUNT)
        return M3G_INVALID_INDEX;
    last = first_vertex + vertex_count;

    /* Everything that can fail first, so that a failure changes nothing. */
    bi = find_bone(sm, bone);
    if (bi < 0) {
        m3g_transform at_rest;
        int found = 0;
        if (sm->bone_count >= M3G_SKINNED_MESH_MAX_BONES)
            return M3G_NO_MEMORY;
        st = m3g_node_get_transform_to(self, bone, &at_rest, &found);
        if (st != M3G_OK)
            return st;
        {
            m3g_bone *a = (m3g_bone *)m3g_array_grow(sm->bones, &sm->bone_capacity,
                                                     sm->bone_count, sizeof *a);
            if (!a)
                return M3G_NO_MEMORY;
            sm->bones = a;
        }
        if (last > sm->weighted_capacity) {
            st = grow_vertex_data(sm, grown_capacity(sm, last));
            if (st != M3G_OK)
                return st;
        }
        bi = sm->bone_count++;
        sm->bones[bi].node = bone;
        sm->bones[bi].at_rest = at_rest;
    } else if (last > sm->weighted_capacity) {
        st = grow_vertex_data(sm, grown_capacity(sm, last));
        if (st != M3G_OK)
            return st;
    }
    if (last > sm->weighted_count)
        sm->weighted_count = last;
    for (v = first_vertex; v < last; v++)
        add_influence(sm, v, bi, (uint32_t)weight);
    sm->weights_dirty = 1;
    return M3G_OK;
}

m3g_status m3g_skinned_mesh_get_bone_transform(const m3g_skinned_mesh *sm, m3g_node *bone,
                                               m3g_transform *out)
{
    int bi;
    if (!bone || !out)
        return M3G_NULL_POINTER;
    if (!in_skeleton(sm, bone))
        return M3G_INVALID_VALUE;
    bi = find_bone(sm, bone);
    if (bi >= 0)
        *out = sm->bones[bi].at_rest;
    return M3G_OK;
}

m3g_status m3g_skinned_mesh_get_bone_vertices(const m3g_skinned_mesh *sm, m3g_node *bone,
                                              int32_t *indices, int index_capacity,
                                              float *weights, int weight_capacity, int *count)
{
    int bi, v, j, n = 0;
    if (!bone || !count)
        return M3G_NULL_POINTER;
    if (!in_skeleton(sm, bone))
        return M3G_INVALID_VALUE;
    bi = find_bone(sm, bone);
    if (bi >= 0)
        for (v = 0; v < sm->weighted_count; v++)
            for (j = 0; j < SLOTS && sm->influence_weight[(size_t)v * SLOTS + j] > 0; j++)
                if (sm->influence_bone[(size_t)v * SLOTS + j] == bi)
                    n++;
    *count = n;
    if (!indices || !weights || n == 0)
        return M3G_OK;
    if (index_capacity < n || weight_capacity < n)
        return M3G_INVALID_VALUE;
    n = 0;
    for (v = 0; v < sm->weighted_count; v++) {
        const uint32_t *wt = sm->influence_weight + (size_t)v * SLOTS;
        const uint16_t *b = sm->influence_bone + (size_t)v * SLOTS;
        double sum = 0.0;
        int hit = -1;
        for (j = 0; j < SLOTS && wt[j] > 0; j++) {
            sum += wt[j];
            if (b[j] == bi)
                hit = j;
        }
        if (hit >= 0) {
            indices[n] = v;
            weights[n] = (float)(wt[hit] / sum);
            n++;
        }
    }
    return M3G_OK;
}

/* --- skinning ----------------------------------------------------------------- */

/* The skinning kernel's slots and weights (geometry_internal.h). The zero
 * and identity matrices sit after the bones, so their slots move with
 * bone_count; adding a bone sets weights_dirty. */
static void normalize_weights(m3g_skinned_mesh *sm)
{
    const uint32_t zero = (uint32_t)sm->bone_count, identity = zero + 1;
    int v, j;
    for (v = 0; v < sm->weighted_count; v++) {
        const uint32_t *wt = sm->influence_weight + (size_t)v * SLOTS;
        const uint16_t *b = sm->influence_bone + (size_t)v * SLOTS;
        float *nw = sm->influence_norm + (size_t)v * SLOTS;
        uint32_t *sl = sm->influence_offset + (size_t)v * SLOTS;
        double sum = 0.0;
        int k = 0;
        for (j = 0; j < SLOTS && wt[j] > 0; j++, k++)
            sum += wt[j];
        for (j = 0; j < SLOTS; j++) {
            nw[j] = j < k ? (float)(wt[j] / sum) : 0.0f;
            sl[j] = M3G_SKIN_MATRIX_FLOATS * (j < k ? b[j] : zero);
        }
        if (k == 0) {
            nw[0] = 1.0f;
            sl[0] = M3G_SKIN_MATRIX_FLOATS * identity;
        }
    }
    sm->weights_dirty = 0;
}

/* The skinned positions and normals (each when asked for and present) into
 * the mesh's cache; *out_* NULL for those not computed. */
static m3g_status skin(m3g_skinned_mesh *sm, int positions, int normals, float **out_positions,
                       float **out_normals)
{
    m3g_mesh *m = &sm->mesh;
    const m3g_vertex_buffer *vb = m->vertex_buffer;
    const m3g_vertex_array *pa = positions ? vb->positions : NULL;
    const m3g_vertex_array *na = normals ? vb->normals : NULL;
    static const float zero_bias[3] = {0.0f, 0.0f, 0.0f};
    const float *bias = pa ? vb->position_bias : zero_bias;
    float scale = pa ? vb->position_scale : 1.0f;
    m3g_skin_job job;
    m3g_status st;
    int i, n = vb->vertex_count;

    *out_positions = NULL;
    *out_normals = NULL;
    if (!pa && !na)
        return M3G_OK;
    if (sm->weighted_count > n)
        return M3G_INVALID_OPERATION;
    if (pa) {
        st = m3g_vertex_cache_reserve(&m->cache.positions, &m->cache.positions_cap, 3 * n);
        if (st != M3G_OK)
            return st;
    }
    if (na) {
        st = m3g_vertex_cache_reserve(&m->cache.normals, &m->cache.normals_cap, 3 * n);
        if (st != M3G_OK)
            return st;
    }
    st = m3g_vertex_cache_reserve(&sm->bone_matrices, &sm->bone_matrices_cap,
                                  M3G_SKIN_MATRIX_FLOATS * (sm->bone_count + 2));
    if (st != M3G_OK)
        return st;
    if (sm->weights_dirty)
        normalize_weights(sm);

    /* Per bone: M (bone -> mesh, now) times B (mesh -> bone, at rest). */
    for (i = 0; i < sm->bone_count; i++) {
        m3g_transform mb;
        int found = 0;
        st = m3g_node_get_transform_to(sm->bones[i].node, &m->node, &mb, &found);
        if (st != M3G_OK)
            return st;
        if (!found)
            m3g_transform_set_identity(&mb); /* unreachable: bones stay below the mesh */
        m3g_transform_post_multiply(&mb, &sm->bones[i].at_rest);
        m3g_deform_bone_matrices(mb.m, scale, bias,
                                 sm->bone_matrices + M3G_SKIN_MATRIX_FLOATS * (size_t)i);
    }
    m3g_deform_fixed_matrices(scale, bias,
                              sm->bone_matrices + M3G_SKIN_MATRIX_FLOATS * (size_t)i,
                              sm->bone_matrices + M3G_SKIN_MATRIX_FLOATS * (size_t)(i + 1));

    job.vertex_count = n;
    job.raw_positions = pa ? pa->data : NULL;
    job.position_size = pa ? pa->component_size : 1;
    job.scale = scale;
    job.bias = bias;
    job.raw_normals = na ? na->data : NULL;
    job.normal_size = na ? na->component_size : 1;
    job.offsets = sm->influence_offset;
    job.weights = sm->influence_norm;
    job.weighted_count = sm->weighted_count;
    job.matrices = sm->bone_matrices;
    job.out_positions = pa ? m->cache.positions : NULL;
    job.out_normals = na ? m->cache.normals : NULL;
    m3g_deform_skin(&job);
    *out_positions = job.out_positions;
    *out_normals = job.out_normals;
    return M3G_OK;
}

/* The vertices entry: positions and normals skinned, the rest as Mesh. */
static m3g_status skinned_mesh_vertices(m3g_mesh *m, unsigned what, m3g_mesh_vertices *out)
{
    float *pos = NULL, *nrm = NULL;
    m3g_status st = skin((m3g_skinned_mesh *)m, (what & M3G_MESH_POSITIONS) != 0,
                         (what & M3G_MESH_NORMALS) != 0, &pos, &nrm);
    out->positions = pos;
    out->normals = nrm;
    if (st == M3G_OK)
        st = m3g_mesh_convert_vertices(m, what & ~(M3G_MESH_POSITIONS | M3G_MESH_NORMALS), out);
    return st;
}
