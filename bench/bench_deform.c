/*
 * bench_deform.c - the CPU deformation of the geometry classes and animate()
 * on a mixed scene, through the public C API only.
 *
 *   skin:    ns per vertex of m3g_mesh_get_vertices(skinned mesh, positions +
 *            normals) with 1, 2 and 4 bone influences per vertex, 16-bit
 *            positions and normals, 32 bones turned away from their rest pose,
 *            10k and 100k vertices. A VertexArray holds at most 65535
 *            vertices, so 100k is two meshes of 50k (figures are per vertex
 *            over both).
 *   morph:   ns per vertex of m3g_mesh_get_vertices(morphing mesh, positions +
 *            normals) with 2 and 8 targets, all weights non-zero, 10k and 100k
 *            vertices (100k as above).
 *   animate: ns per animate() call and per track on a World holding every
 *            animated class there is: Groups (TRANSLATION, ORIENTATION),
 *            Meshes whose Appearance has a Material (DIFFUSE_COLOR,
 *            SHININESS), a Fog (DENSITY) and a Texture2D (COLOR), their
 *            VertexBuffers (COLOR, ALPHA), a MorphingMesh (MORPH_WEIGHTS), a
 *            SkinnedMesh with a skeleton of animated bones (ORIENTATION), a
 *            Camera (FIELD_OF_VIEW), a Light (INTENSITY, COLOR), a Sprite3D
 *            (CROP, ALPHA) and the Background (COLOR); LINEAR/SLERP keys,
 *            LOOP, sampled at 60 Hz off the keys.
 *
 * Each cell warms up, calibrates, then times --runs runs and prints the
 * median (and the best run). A measurement, not a test: it never fails on
 * speed. It exits non-zero only when the core returns an error, a sanity
 * check of the deformed values fails, or objects leak.
 */
#define _POSIX_C_SOURCE 200809L
#include "bench_util.h"

#include <math.h>

/* --- timing ------------------------------------------------------------------ */

typedef m3g_status (*bench_fn)(void *ctx, int iteration);

typedef struct timing {
    double ns_call, best_ns, allocs_per_call;
} timing;

/* Times fn: warm-up/calibration, then o->runs runs; the first error stops it. */
static m3g_status time_cell(bench_fn fn, void *ctx, const bench_options *o, timing *out)
{
    int64_t warm_budget = (int64_t)(o->cell_ms * 0.15e6);
    int64_t t0 = bench_now_ns(), t1 = t0, calls = 0;
    int it = 0;
    m3g_status st;
    do {
        st = fn(ctx, it++);
        if (st != M3G_OK)
            return st;
        calls++;
        t1 = bench_now_ns();
    } while (!o->quick && calls < 10000 && t1 - t0 < warm_budget);
    double est = (double)(t1 - t0) / (double)calls;
    if (est < 1.0)
        est = 1.0;
    int64_t per_run = (int64_t)(o->cell_ms * 1e6 / o->runs / est);
    if (per_run < 1)
        per_run = 1;
    if (o->quick)
        per_run = 2;
    double ns[101];
    int64_t a0 = bench_alloc.allocs;
    for (int r = 0; r < o->runs; r++) {
        int64_t s = bench_now_ns();
        for (int64_t i = 0; i < per_run; i++) {
            st = fn(ctx, it++);
            if (st != M3G_OK)
                return st;
        }
        ns[r] = (double)(bench_now_ns() - s) / (double)per_run;
    }
    out->allocs_per_call = (double)(bench_alloc.allocs - a0) / (double)(per_run * o->runs);
    out->best_ns = ns[0];
    for (int r = 1; r < o->runs; r++)
        if (ns[r] < out->best_ns)
            out->best_ns = ns[r];
    out->ns_call = bench_median(ns, o->runs);
    return M3G_OK;
}

/* --- shared builders ------------------------------------------------------------- */

static uint32_t rng_state = 0x9E3779B9u;
static uint32_t rng(void)
{
    uint32_t x = rng_state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    return rng_state = x;
}
/* A value in [-range, range]. */
static int16_t rnd16(int range)
{
    return (int16_t)((int)(rng() % (uint32_t)(2 * range + 1)) - range);
}

/* A 3-component 16-bit array of n random values in [-range, range]. */
static m3g_status random_array(int n, int range, m3g_vertex_array **out)
{
    m3g_status st = m3g_vertex_array_create(n, 3, 2, out);
    if (st != M3G_OK)
        return st;
    int16_t *v = (int16_t *)malloc((size_t)n * 3 * sizeof *v);
    if (!v) {
        m3g_object_unref(M3G_OBJECT(*out));
        *out = NULL;
        return M3G_NO_MEMORY;
    }
    for (int i = 0; i < 3 * n; i++)
        v[i] = rnd16(range);
    st = m3g_vertex_array_set_shorts(*out, 0, n, v, 3 * n);
    free(v);
    return st;
}

/* A vertex buffer of n random positions (scale 1/256) and normals. */
static m3g_status random_buffer(int n, m3g_vertex_buffer **out)
{
    m3g_vertex_array *p = NULL, *nr = NULL;
    static const float bias[3] = {0.5f, -0.25f, 1.0f};
    m3g_status st = m3g_vertex_buffer_create(out);
    if (st == M3G_OK)
        st = random_array(n, 8000, &p);
    if (st == M3G_OK)
        st = random_array(n, 32000, &nr);
    if (st == M3G_OK)
        st = m3g_vertex_buffer_set_positions(*out, p, 1.0f / 256.0f, bias, 3);
    if (st == M3G_OK)
        st = m3g_vertex_buffer_set_normals(*out, nr);
    m3g_object_unref(M3G_OBJECT(p));
    m3g_object_unref(M3G_OBJECT(nr));
    if (st != M3G_OK) {
        m3g_object_unref(M3G_OBJECT(*out));
        *out = NULL;
    }
    return st;
}

static m3g_status one_strip(m3g_triangle_strip_array **out)
{
    const int32_t len[1] = {3};
    return m3g_triangle_strip_array_create_implicit(0, len, 1, out);
}

/* --- skinning ----------------------------------------------------------------------- */

#define BONES 32
#define MAX_PARTS 2

typedef struct skin_cell {
    int parts;
    m3g_skinned_mesh *mesh[MAX_PARTS];
    m3g_group *bones[MAX_PARTS][BONES];
} skin_cell;

static m3g_status skin_run(void *ctx, int iteration)
{
    skin_cell *c = (skin_cell *)ctx;
    (void)iteration;
    for (int p = 0; p < c->parts; p++) {
        m3g_mesh_vertices v;
        m3g_status st = m3g_mesh_get_vertices(M3G_MESH(c->mesh[p]),
                                              M3G_MESH_POSITIONS | M3G_MESH_NORMALS, &v);
        if (st != M3G_OK)
            return st;
        bench_sink += v.positions[0] + v.normals[0];
    }
    return M3G_OK;
}

static void skin_free(skin_cell *c)
{
    for (int p = 0; p < MAX_PARTS; p++)
        m3g_object_unref(M3G_OBJECT(c->mesh[p]));
}

/*
 * One skinned mesh of n vertices with `k` influences per vertex: a chain-free
 * skeleton of BONES Groups (each a child of the skeleton), vertex v weighted
 * by bones (v + 7j) % BONES with weight j + 1. Checks that at rest the
 * skinned positions are the scaled and biased ones (sum of w^ M B v with
 * M B = I), then turns every bone.
 */
static m3g_status skin_part(int n, int k, m3g_skinned_mesh **out, m3g_group **bones, int *bad)
{
    m3g_vertex_buffer *vb = NULL;
    m3g_triangle_strip_array *ib = NULL;
    m3g_group *skeleton = NULL;
    m3g_status st = random_buffer(n, &vb);
    if (st == M3G_OK)
        st = one_strip(&ib);
    if (st == M3G_OK)
        st = m3g_group_create(&skeleton);
    if (st == M3G_OK) {
        m3g_index_buffer *i = M3G_INDEX_BUFFER(ib);
        st = m3g_skinned_mesh_create(vb, &i, 1, NULL, 0, skeleton, out);
    }
    for (int b = 0; st == M3G_OK && b < BONES; b++) {
        st = m3g_group_create(&bones[b]);
        if (st == M3G_OK) {
            m3g_transformable_set_translation(M3G_TRANSFORMABLE(bones[b]), (float)(b % 4),
                                              (float)(b / 8), 0.0f);
            st = m3g_group_add_child(skeleton, M3G_NODE(bones[b]));
            m3g_object_unref(M3G_OBJECT(bones[b])); /* the skeleton holds it */
        }
    }
    /* Influence j of a vertex in block b (BONES blocks of n / BONES
     * vertices) is bone (b + 7j) % BONES with weight j + 1. */
    for (int j = 0; st == M3G_OK && j < k; j++)
        for (int b = 0; st == M3G_OK && b < BONES; b++) {
            int first = (int)((int64_t)n * b / BONES), last = (int)((int64_t)n * (b + 1) / BONES);
            if (last > first)
                st = m3g_skinned_mesh_add_transform(*out, M3G_NODE(bones[(b + 7 * j) % BONES]),
                                                    j + 1, first, last - first);
        }
    if (st == M3G_OK) {
        /* At rest: every M B is the identity, so positions = scale * raw + bias. */
        m3g_mesh_vertices sv;
        m3g_vertex_array *pa = NULL;
        float sb[4];
        int16_t raw[3];
        st = m3g_mesh_get_vertices(M3G_MESH(*out), M3G_MESH_POSITIONS, &sv);
        if (st == M3G_OK)
            st = m3g_vertex_buffer_get_positions(vb, sb, 4, &pa);
        for (int v = 0; st == M3G_OK && v < n; v += n / 7 + 1) {
            st = m3g_vertex_array_get_shorts(pa, v, 1, raw, 3);
            for (int c = 0; st == M3G_OK && c < 3; c++) {
                double want = sb[0] * raw[c] + sb[1 + c];
                if (fabs(sv.positions[3 * v + c] - want) > 1e-3 * (1.0 + fabs(want))) {
                    printf("  sanity: skinned vertex %d component %d at rest: %g, want %g  "
                           "<-- MISMATCH\n",
                           v, c, sv.positions[3 * v + c], want);
                    (*bad)++;
                    break;
                }
            }
        }
    }
    for (int b = 0; st == M3G_OK && b < BONES; b++)
        st = m3g_transformable_set_orientation(M3G_TRANSFORMABLE(bones[b]), 10.0f + b, 0.3f,
                                               1.0f, 0.2f);
    m3g_object_unref(M3G_OBJECT(vb));
    m3g_object_unref(M3G_OBJECT(ib));
    m3g_object_unref(M3G_OBJECT(skeleton));
    if (st != M3G_OK) {
        m3g_object_unref(M3G_OBJECT(*out));
        *out = NULL;
    }
    return st;
}

/* --- morphing ------------------------------------------------------------------------ */

#define MAX_TARGETS 8

typedef struct morph_cell {
    int parts;
    m3g_morphing_mesh *mesh[MAX_PARTS];
} morph_cell;

static m3g_status morph_run(void *ctx, int iteration)
{
    morph_cell *c = (morph_cell *)ctx;
    (void)iteration;
    for (int p = 0; p < c->parts; p++) {
        m3g_mesh_vertices v;
        m3g_status st = m3g_mesh_get_vertices(M3G_MESH(c->mesh[p]),
                                              M3G_MESH_POSITIONS | M3G_MESH_NORMALS, &v);
        if (st != M3G_OK)
            return st;
        bench_sink += v.positions[0] + v.normals[0];
    }
    return M3G_OK;
}

static void morph_free(morph_cell *c)
{
    for (int p = 0; p < MAX_PARTS; p++)
        m3g_object_unref(M3G_OBJECT(c->mesh[p]));
}

/* One morphing mesh of n vertices and `targets` random targets (positions and
 * normals), weights 1 / (targets + 1) each. Checks one vertex against
 * R = B + sum w (T - B) worked from the raw arrays. */
static m3g_status morph_part(int n, int targets, m3g_morphing_mesh **out, int *bad)
{
    m3g_vertex_buffer *base = NULL, *ts[MAX_TARGETS] = {NULL};
    m3g_triangle_strip_array *ib = NULL;
    float w[MAX_TARGETS];
    m3g_status st = random_buffer(n, &base);
    for (int t = 0; st == M3G_OK && t < targets; t++)
        st = random_buffer(n, &ts[t]);
    if (st == M3G_OK)
        st = one_strip(&ib);
    if (st == M3G_OK) {
        m3g_index_buffer *i = M3G_INDEX_BUFFER(ib);
        st = m3g_morphing_mesh_create(base, ts, targets, &i, 1, NULL, 0, out);
    }
    for (int t = 0; t < targets; t++)
        w[t] = 1.0f / (float)(targets + 1);
    if (st == M3G_OK)
        st = m3g_morphing_mesh_set_weights(*out, w, targets);
    if (st == M3G_OK) {
        m3g_mesh_vertices mv;
        const int v = n / 2;
        int16_t b[3], tv[3];
        float sb[4];
        m3g_vertex_array *pa = NULL;
        double want[3];
        st = m3g_mesh_get_vertices(M3G_MESH(*out), M3G_MESH_POSITIONS, &mv);
        if (st == M3G_OK)
            st = m3g_vertex_buffer_get_positions(base, sb, 4, &pa);
        if (st == M3G_OK)
            st = m3g_vertex_array_get_shorts(pa, v, 1, b, 3);
        for (int c = 0; c < 3; c++)
            want[c] = b[c];
        for (int t = 0; st == M3G_OK && t < targets; t++) {
            m3g_vertex_array *ta = NULL;
            st = m3g_vertex_buffer_get_positions(ts[t], NULL, 0, &ta);
            if (st == M3G_OK)
                st = m3g_vertex_array_get_shorts(ta, v, 1, tv, 3);
            for (int c = 0; c < 3; c++)
                want[c] += w[t] * (tv[c] - b[c]);
        }
        for (int c = 0; st == M3G_OK && c < 3; c++) {
            double x = sb[0] * want[c] + sb[1 + c];
            if (fabs(mv.positions[3 * v + c] - x) > 1e-3 * (1.0 + fabs(x))) {
                printf("  sanity: morphed vertex %d component %d: %g, want %g  <-- MISMATCH\n", v,
                       c, mv.positions[3 * v + c], x);
                (*bad)++;
            }
        }
    }
    m3g_object_unref(M3G_OBJECT(base));
    for (int t = 0; t < targets; t++)
        m3g_object_unref(M3G_OBJECT(ts[t]));
    m3g_object_unref(M3G_OBJECT(ib));
    if (st != M3G_OK) {
        m3g_object_unref(M3G_OBJECT(*out));
        *out = NULL;
    }
    return st;
}

/* --- animate() on a mixed World ------------------------------------------------------- */

typedef struct world_cell {
    m3g_world *world;
    m3g_animation_controller *controller; /* borrowed (the tracks hold it) */
    int tracks;
} world_cell;

/* A LOOP track of 5 keys, 250 ms apart, on obj's property: LINEAR values
 * value[c] * (1 + key / 4), or for ORIENTATION SLERP quaternions about an
 * axis turning with the key. */
static m3g_status add_track(world_cell *w, m3g_object *obj, int property, int comps,
                            const float *value)
{
    m3g_keyframe_sequence *ks = NULL;
    m3g_animation_track *t = NULL;
    int quat = property == M3G_ORIENTATION;
    m3g_status st = m3g_keyframe_sequence_create(5, comps, quat ? M3G_SLERP : M3G_LINEAR, &ks);
    for (int k = 0; st == M3G_OK && k < 5; k++) {
        float v[16];
        for (int c = 0; c < comps; c++)
            v[c] = quat ? (c == 3 ? 1.0f : 0.2f * (float)(k + c)) : value[c] * (1 + k / 4.0f);
        st = m3g_keyframe_sequence_set_keyframe(ks, k, k * 250, v, comps);
    }
    if (st == M3G_OK)
        st = m3g_keyframe_sequence_set_duration(ks, 1250);
    if (st == M3G_OK)
        st = m3g_keyframe_sequence_set_repeat_mode(ks, M3G_LOOP);
    if (st == M3G_OK)
        st = m3g_animation_track_create(ks, property, &t);
    if (st == M3G_OK)
        m3g_animation_track_set_controller(t, w->controller);
    if (st == M3G_OK)
        st = m3g_object_add_animation_track(obj, t);
    if (st == M3G_OK)
        w->tracks++;
    m3g_object_unref(M3G_OBJECT(t));
    m3g_object_unref(M3G_OBJECT(ks));
    return st;
}

static const float one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
static const float half[4] = {0.5f, 0.25f, 0.75f, 0.5f};

/* A Mesh, SkinnedMesh or MorphingMesh (kind 0, 1, 2) with an Appearance
 * (Material, Fog, Texture2D) and animated parts, added to parent. */
static m3g_status add_mesh(world_cell *w, m3g_group *parent, int kind, m3g_image2d *image)
{
    m3g_vertex_buffer *vb = NULL, *target = NULL;
    m3g_triangle_strip_array *ib = NULL;
    m3g_appearance *ap = NULL;
    m3g_material *mat = NULL;
    m3g_fog *fog = NULL;
    m3g_texture2d *tex = NULL;
    m3g_group *skeleton = NULL;
    m3g_object *mesh = NULL;
    m3g_status st = random_buffer(64, &vb);
    if (st == M3G_OK)
        st = one_strip(&ib);
    if (st == M3G_OK)
        st = m3g_appearance_create(&ap);
    if (st == M3G_OK)
        st = m3g_material_create(&mat);
    if (st == M3G_OK)
        st = m3g_fog_create(&fog);
    if (st == M3G_OK)
        st = m3g_texture2d_create(image, &tex);
    if (st == M3G_OK)
        st = m3g_appearance_set_material(ap, mat);
    if (st == M3G_OK)
        st = m3g_appearance_set_fog(ap, fog);
    if (st == M3G_OK)
        st = m3g_appearance_set_texture(ap, 0, tex);
    if (st == M3G_OK) {
        m3g_index_buffer *i = M3G_INDEX_BUFFER(ib);
        m3g_appearance *a = ap;
        if (kind == 0) {
            st = m3g_mesh_create(vb, &i, 1, &a, 1, (m3g_mesh **)&mesh);
        } else if (kind == 1) {
            st = m3g_group_create(&skeleton);
            if (st == M3G_OK)
                st = m3g_skinned_mesh_create(vb, &i, 1, &a, 1, skeleton,
                                             (m3g_skinned_mesh **)&mesh);
            for (int b = 0; st == M3G_OK && b < 4; b++) {
                m3g_group *bone = NULL;
                st = m3g_group_create(&bone);
                if (st == M3G_OK)
                    st = m3g_group_add_child(skeleton, M3G_NODE(bone));
                if (st == M3G_OK)
                    st = m3g_skinned_mesh_add_transform((m3g_skinned_mesh *)mesh, M3G_NODE(bone),
                                                        1, 16 * b, 16);
                if (st == M3G_OK)
                    st = add_track(w, M3G_OBJECT(bone), M3G_ORIENTATION, 4, NULL);
                m3g_object_unref(M3G_OBJECT(bone));
            }
        } else {
            st = random_buffer(64, &target);
            if (st == M3G_OK)
                st = m3g_morphing_mesh_create(vb, &target, 1, &i, 1, &a, 1,
                                              (m3g_morphing_mesh **)&mesh);
            if (st == M3G_OK)
                st = add_track(w, mesh, M3G_MORPH_WEIGHTS, 1, half);
        }
    }
    if (st == M3G_OK)
        st = m3g_group_add_child(parent, M3G_NODE(mesh));
    if (st == M3G_OK)
        st = add_track(w, M3G_OBJECT(mat), M3G_DIFFUSE_COLOR, 3, half);
    if (st == M3G_OK)
        st = add_track(w, M3G_OBJECT(mat), M3G_SHININESS, 1, one);
    if (st == M3G_OK)
        st = add_track(w, M3G_OBJECT(fog), M3G_DENSITY, 1, half);
    if (st == M3G_OK)
        st = add_track(w, M3G_OBJECT(tex), M3G_COLOR, 3, half);
    if (st == M3G_OK)
        st = add_track(w, M3G_OBJECT(vb), M3G_COLOR, 3, half);
    if (st == M3G_OK)
        st = add_track(w, M3G_OBJECT(vb), M3G_ALPHA, 1, half);
    m3g_object_unref(mesh);
    m3g_object_unref(M3G_OBJECT(skeleton));
    m3g_object_unref(M3G_OBJECT(target));
    m3g_object_unref(M3G_OBJECT(vb));
    m3g_object_unref(M3G_OBJECT(ib));
    m3g_object_unref(M3G_OBJECT(ap));
    m3g_object_unref(M3G_OBJECT(mat));
    m3g_object_unref(M3G_OBJECT(fog));
    m3g_object_unref(M3G_OBJECT(tex));
    return st;
}

/* A World of `groups` animated Groups, each holding a mesh (kinds in turn),
 * plus a Camera, a Light, a Sprite3D and a Background. */
static m3g_status world_build(int groups, world_cell *w)
{
    m3g_camera *cam = NULL;
    m3g_light *light = NULL;
    m3g_background *bg = NULL;
    m3g_image2d *image = NULL;
    m3g_appearance *sap = NULL;
    m3g_sprite3d *sprite = NULL;
    m3g_status st;
    memset(w, 0, sizeof *w);
    st = m3g_world_create(&w->world);
    if (st == M3G_OK)
        st = m3g_animation_controller_create(&w->controller);
    if (st == M3G_OK)
        st = m3g_image2d_create(M3G_RGB, 8, 8, &image);
    for (int g = 0; st == M3G_OK && g < groups; g++) {
        m3g_group *grp = NULL;
        st = m3g_group_create(&grp);
        if (st == M3G_OK)
            st = m3g_group_add_child(M3G_GROUP(w->world), M3G_NODE(grp));
        if (st == M3G_OK)
            st = add_track(w, M3G_OBJECT(grp), M3G_TRANSLATION, 3, half);
        if (st == M3G_OK)
            st = add_track(w, M3G_OBJECT(grp), M3G_ORIENTATION, 4, NULL);
        if (st == M3G_OK)
            st = add_mesh(w, grp, g % 3, image);
        m3g_object_unref(M3G_OBJECT(grp));
    }
    if (st == M3G_OK)
        st = m3g_camera_create(&cam);
    if (st == M3G_OK)
        st = m3g_camera_set_perspective(cam, 60.0f, 1.0f, 0.1f, 100.0f);
    if (st == M3G_OK)
        st = m3g_group_add_child(M3G_GROUP(w->world), M3G_NODE(cam));
    if (st == M3G_OK)
        st = m3g_world_set_active_camera(w->world, cam);
    if (st == M3G_OK) {
        const float fov[1] = {50.0f};
        st = add_track(w, M3G_OBJECT(cam), M3G_FIELD_OF_VIEW, 1, fov);
    }
    if (st == M3G_OK)
        st = m3g_light_create(&light);
    if (st == M3G_OK)
        st = m3g_group_add_child(M3G_GROUP(w->world), M3G_NODE(light));
    if (st == M3G_OK)
        st = add_track(w, M3G_OBJECT(light), M3G_INTENSITY, 1, one);
    if (st == M3G_OK)
        st = add_track(w, M3G_OBJECT(light), M3G_COLOR, 3, half);
    if (st == M3G_OK)
        st = m3g_appearance_create(&sap);
    if (st == M3G_OK)
        st = m3g_sprite3d_create(1, image, sap, &sprite);
    if (st == M3G_OK)
        st = m3g_group_add_child(M3G_GROUP(w->world), M3G_NODE(sprite));
    if (st == M3G_OK) {
        const float crop[4] = {1, 1, 6, 6};
        st = add_track(w, M3G_OBJECT(sprite), M3G_CROP, 4, crop);
    }
    if (st == M3G_OK)
        st = add_track(w, M3G_OBJECT(sprite), M3G_ALPHA, 1, half);
    if (st == M3G_OK)
        st = m3g_background_create(&bg);
    if (st == M3G_OK)
        st = m3g_world_set_background(w->world, bg);
    if (st == M3G_OK)
        st = add_track(w, M3G_OBJECT(bg), M3G_COLOR, 3, half);
    m3g_object_unref(M3G_OBJECT(cam));
    m3g_object_unref(M3G_OBJECT(light));
    m3g_object_unref(M3G_OBJECT(bg));
    m3g_object_unref(M3G_OBJECT(image));
    m3g_object_unref(M3G_OBJECT(sap));
    m3g_object_unref(M3G_OBJECT(sprite));
    m3g_object_unref(M3G_OBJECT(w->controller)); /* the tracks hold it */
    if (st != M3G_OK) {
        m3g_object_unref(M3G_OBJECT(w->world));
        w->world = NULL;
    }
    return st;
}

static m3g_status world_run(void *ctx, int iteration)
{
    world_cell *w = (world_cell *)ctx;
    int32_t validity = 0;
    /* 60 Hz frames with a 7 ms phase (never exactly on a 250 ms key). */
    m3g_status st = m3g_object_animate(M3G_OBJECT(w->world),
                                       7 + (int32_t)(((int64_t)iteration * 1000 + 30) / 60),
                                       &validity);
    bench_sink += validity;
    return st;
}

/* --- main ------------------------------------------------------------------------------ */

static void report_error(const char *what, m3g_status st, int *failures)
{
    printf("  %s failed: %s\n", what, m3g_status_string(st));
    (*failures)++;
}

/* --skin=K: only the skinning cells with K influences (for profiling one). */
static int parse_skin_only(const char *arg, void *ctx)
{
    if (strncmp(arg, "--skin=", 7) != 0)
        return 1;
    *(int *)ctx = atoi(arg + 7);
    return *(int *)ctx >= 1 && *(int *)ctx <= 4 ? 0 : 1;
}

int main(int argc, char **argv)
{
    bench_install_allocator();
    bench_options o;
    int skin_only = 0;
    int pr = bench_parse(argc, argv, &o, parse_skin_only, &skin_only);
    if (pr != 0) {
        bench_usage(argv[0], " [--skin=K]\n  --skin=K     only the skinning cells with K influences");
        return pr > 0 ? 0 : 2;
    }
    static const int sizes[2] = {10000, 100000};
    static const int influences[3] = {1, 2, 4};
    static const int target_counts[2] = {2, 8};
    int failures = 0, bad = 0;

    printf("bench_deform: m3g_mesh_get_vertices (positions + normals) and animate() on a mixed "
           "World\n  median of %d runs, ~%.0f ms/cell%s\n\n",
           o.runs, o.cell_ms, o.quick ? "  [--quick: figures are NOT meaningful]" : "");
    printf("%-8s %8s %10s %10s %10s %12s %10s\n", "deform", "vertices", "per vertex", "ns/vertex",
           "best", "ms/call", "alloc/call");
    for (int si = 0; si < 2; si++) {
        int n = sizes[si], parts = n > 65535 ? 2 : 1;
        for (int ki = 0; ki < 3; ki++) {
            skin_cell c;
            timing t;
            m3g_status st = M3G_OK;
            if (skin_only && skin_only != influences[ki])
                continue;
            memset(&c, 0, sizeof c);
            c.parts = parts;
            for (int p = 0; st == M3G_OK && p < parts; p++)
                st = skin_part(n / parts, influences[ki], &c.mesh[p], c.bones[p], &bad);
            if (st == M3G_OK)
                st = time_cell(skin_run, &c, &o, &t);
            if (st != M3G_OK)
                report_error("skinning", st, &failures);
            else
                printf("%-8s %8d %7d bone%s %10.2f %10.2f %12.3f %10.2f\n", "skin", n,
                       influences[ki], influences[ki] > 1 ? "s" : " ", t.ns_call / n,
                       t.best_ns / n, t.ns_call / 1e6, t.allocs_per_call);
            skin_free(&c);
        }
        for (int ti = 0; ti < 2 && !skin_only; ti++) {
            morph_cell c;
            timing t;
            m3g_status st = M3G_OK;
            memset(&c, 0, sizeof c);
            c.parts = parts;
            for (int p = 0; st == M3G_OK && p < parts; p++)
                st = morph_part(n / parts, target_counts[ti], &c.mesh[p], &bad);
            if (st == M3G_OK)
                st = time_cell(morph_run, &c, &o, &t);
            if (st != M3G_OK)
                report_error("morphing", st, &failures);
            else
                printf("%-8s %8d %4d targets %10.2f %10.2f %12.3f %10.2f\n", "morph", n,
                       target_counts[ti], t.ns_call / n, t.best_ns / n, t.ns_call / 1e6,
                       t.allocs_per_call);
            morph_free(&c);
        }
    }

    if (!skin_only)
        printf("\n%-8s %8s %8s %12s %10s %10s %10s\n", "animate", "groups", "tracks", "ns/animate",
           "ns/track", "best", "alloc/call");
    static const int world_sizes[2] = {16, 256};
    for (int wi = 0; wi < 2 && !skin_only; wi++) {
        world_cell w;
        timing t;
        m3g_status st = world_build(world_sizes[wi], &w);
        if (st == M3G_OK)
            st = time_cell(world_run, &w, &o, &t);
        if (st != M3G_OK)
            report_error("animate", st, &failures);
        else
            printf("%-8s %8d %8d %12.0f %10.2f %10.2f %10.2f\n", "world", world_sizes[wi],
                   w.tracks, t.ns_call, t.ns_call / w.tracks, t.best_ns / w.tracks,
                   t.allocs_per_call);
        m3g_object_unref(M3G_OBJECT(w.world));
    }
    printf("\n");
    int leak = bench_report_allocator();
    if (bad)
        printf("%d sanity mismatch(es)\n", bad);
    return failures || bad || leak ? 1 : 0;
}
