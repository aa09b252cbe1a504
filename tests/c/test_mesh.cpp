/*
 * Mesh (include/m3g/mesh.h; spec semantics 2.1 "Mesh accepts only the Node
 * and Transformable properties", 4 traversal "VertexBuffer, then each
 * submesh's Appearance").
 */
#include "m3g_geometry_test_util.h"

using namespace m3gtest;

namespace {

class MeshTest : public M3GTest {};

Ref<m3g_appearance> make_appearance() {
    Ref<m3g_appearance> a;
    EXPECT_EQ(m3g_appearance_create(a.out()), M3G_OK);
    return a;
}

Ref<m3g_material> make_material() {
    Ref<m3g_material> m;
    EXPECT_EQ(m3g_material_create(m.out()), M3G_OK);
    return m;
}

struct Parts {
    Ref<m3g_vertex_array> pos = shorts(3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0});
    Ref<m3g_vertex_buffer> vb = vb_with_positions(pos);
    Ref<m3g_triangle_strip_array> ib0 = make_tsa(0, {3});
    Ref<m3g_triangle_strip_array> ib1 = make_tsa(1, {3});
};

TEST_F(MeshTest, CreateOneSubmesh) {
    Parts p;
    Ref<m3g_appearance> ap = make_appearance();
    Ref<m3g_mesh> m = make_mesh(p.vb, ibuf(p.ib0), ap);
    EXPECT_EQ(m3g_object_get_class(m.obj()), M3G_CLASS_MESH);
    EXPECT_EQ((void *)m3g_as_mesh(m.obj()), (void *)m.get());
    EXPECT_NE(m3g_as_node(m.obj()), nullptr);
    EXPECT_EQ(m3g_as_group(m.obj()), nullptr);
    EXPECT_EQ(m3g_mesh_get_submesh_count(m), 1);
    EXPECT_EQ(m3g_mesh_get_vertex_buffer(m), p.vb.get());
    m3g_index_buffer *ib = nullptr;
    m3g_appearance *got = nullptr;
    ASSERT_EQ(m3g_mesh_get_index_buffer(m, 0, &ib), M3G_OK);
    EXPECT_EQ(ib, ibuf(p.ib0));
    ASSERT_EQ(m3g_mesh_get_appearance(m, 0, &got), M3G_OK);
    EXPECT_EQ(got, ap.get());
    // Counted references, borrowed getters.
    EXPECT_EQ(m3g_object_get_ref_count(p.vb.obj()), 2);
    EXPECT_EQ(m3g_object_get_ref_count(p.ib0.obj()), 2);
    EXPECT_EQ(m3g_object_get_ref_count(ap.obj()), 2);
    // Node defaults.
    EXPECT_EQ(m3g_node_get_parent(M3G_NODE(m.get())), nullptr);
    EXPECT_EQ(m3g_node_get_scope(M3G_NODE(m.get())), -1);
    EXPECT_TRUE(m3g_node_is_rendering_enabled(M3G_NODE(m.get())));
    m.reset();
    EXPECT_EQ(m3g_object_get_ref_count(p.vb.obj()), 1);
    EXPECT_EQ(m3g_object_get_ref_count(ap.obj()), 1);
}

TEST_F(MeshTest, CreateSeveralSubmeshesNullAppearances) {
    Parts p;
    m3g_index_buffer *ibs[2] = {ibuf(p.ib0), ibuf(p.ib1)};
    Ref<m3g_mesh> m;
    ASSERT_EQ(m3g_mesh_create(p.vb, ibs, 2, nullptr, 0, m.out()), M3G_OK);
    EXPECT_EQ(m3g_mesh_get_submesh_count(m), 2);
    for (int i = 0; i < 2; i++) {
        m3g_appearance *ap = (m3g_appearance *)0x1;
        m3g_index_buffer *ib = nullptr;
        ASSERT_EQ(m3g_mesh_get_appearance(m, i, &ap), M3G_OK);
        EXPECT_EQ(ap, nullptr);
        ASSERT_EQ(m3g_mesh_get_index_buffer(m, i, &ib), M3G_OK);
        EXPECT_EQ(ib, ibs[i]);
    }
    // A longer appearance array: extra elements ignored, NULL elements fine.
    Ref<m3g_appearance> a = make_appearance();
    m3g_appearance *aps[3] = {nullptr, a.get(), a.get()};
    Ref<m3g_mesh> m2;
    ASSERT_EQ(m3g_mesh_create(p.vb, ibs, 2, aps, 3, m2.out()), M3G_OK);
    m3g_appearance *got = nullptr;
    ASSERT_EQ(m3g_mesh_get_appearance(m2, 1, &got), M3G_OK);
    EXPECT_EQ(got, a.get());
    EXPECT_EQ(m3g_object_get_ref_count(a.obj()), 2); // the ignored third not taken
}

TEST_F(MeshTest, CreateErrors) {
    Parts p;
    Ref<m3g_appearance> a = make_appearance();
    m3g_index_buffer *ibs[2] = {ibuf(p.ib0), nullptr};
    m3g_appearance *aps[2] = {a.get(), a.get()};
    m3g_mesh *m = (m3g_mesh *)0x1;
    EXPECT_EQ(m3g_mesh_create(nullptr, ibs, 1, aps, 1, &m), M3G_NULL_POINTER);
    EXPECT_EQ(m, nullptr);
    EXPECT_EQ(m3g_mesh_create(p.vb, nullptr, 1, aps, 1, &m), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_mesh_create(p.vb, ibs, 2, aps, 2, &m), M3G_NULL_POINTER); // ibs[1] NULL
    EXPECT_EQ(m3g_mesh_create(p.vb, ibs, 1, aps, 1, nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_mesh_create(p.vb, ibs, 0, aps, 0, &m), M3G_INVALID_VALUE); // empty
    ibs[1] = ibuf(p.ib1);
    EXPECT_EQ(m3g_mesh_create(p.vb, ibs, 2, aps, 1, &m), M3G_INVALID_VALUE); // too few aps
    // NULL before a bad value: a NULL submesh with an empty appearance array.
    ibs[1] = nullptr;
    EXPECT_EQ(m3g_mesh_create(p.vb, ibs, 2, aps, 0, &m), M3G_NULL_POINTER);
    // Objects of the wrong class.
    Ref<m3g_group> g = make_group();
    ibs[1] = ibuf(p.ib1);
    EXPECT_EQ(m3g_mesh_create((m3g_vertex_buffer *)g.get(), ibs, 1, aps, 1, &m),
              M3G_INVALID_VALUE);
    ibs[0] = (m3g_index_buffer *)g.get();
    EXPECT_EQ(m3g_mesh_create(p.vb, ibs, 1, aps, 1, &m), M3G_INVALID_VALUE);
    ibs[0] = ibuf(p.ib0);
    aps[0] = (m3g_appearance *)g.get();
    EXPECT_EQ(m3g_mesh_create(p.vb, ibs, 1, aps, 1, &m), M3G_INVALID_VALUE);
    // Nothing kept by any refused call.
    EXPECT_EQ(m3g_object_get_ref_count(p.vb.obj()), 1);
    EXPECT_EQ(m3g_object_get_ref_count(p.ib0.obj()), 1);
    EXPECT_EQ(m3g_object_get_ref_count(a.obj()), 1);
    EXPECT_EQ(m3g_object_get_ref_count(g.obj()), 1);
}

TEST_F(MeshTest, CreateOutOfMemory) {
    Parts p;
    m3g_index_buffer *ib = ibuf(p.ib0);
    long failures = 0;
    for (long n = 0; n < 16; n++) {
        fail_allocation_after(n);
        m3g_mesh *m = nullptr;
        m3g_status st = m3g_mesh_create(p.vb, &ib, 1, nullptr, 0, &m);
        stop_failing_allocations();
        if (st == M3G_OK) {
            m3g_object_unref(M3G_OBJECT(m));
            break;
        }
        failures++;
        EXPECT_EQ(st, M3G_NO_MEMORY);
        EXPECT_EQ(m, nullptr);
        EXPECT_EQ(m3g_object_get_ref_count(p.vb.obj()), 1);
    }
    EXPECT_GE(failures, 2); // the object and its arrays
}

TEST_F(MeshTest, IndexErrors) {
    Parts p;
    Ref<m3g_mesh> m = make_mesh(p.vb, ibuf(p.ib0));
    m3g_index_buffer *ib = nullptr;
    m3g_appearance *ap = nullptr;
    EXPECT_EQ(m3g_mesh_get_index_buffer(m, 1, &ib), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_mesh_get_index_buffer(m, -1, &ib), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_mesh_get_appearance(m, 1, &ap), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_mesh_get_appearance(m, -1, &ap), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_mesh_set_appearance(m, 1, nullptr), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_mesh_set_appearance(m, -1, nullptr), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_mesh_get_index_buffer(m, 0, nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_mesh_get_appearance(m, 0, nullptr), M3G_NULL_POINTER);
}

TEST_F(MeshTest, SetAppearance) {
    Parts p;
    m3g_index_buffer *ibs[2] = {ibuf(p.ib0), ibuf(p.ib1)};
    Ref<m3g_mesh> m;
    ASSERT_EQ(m3g_mesh_create(p.vb, ibs, 2, nullptr, 0, m.out()), M3G_OK);
    Ref<m3g_appearance> a = make_appearance(), b = make_appearance();
    ASSERT_EQ(m3g_mesh_set_appearance(m, 1, a), M3G_OK);
    EXPECT_EQ(m3g_object_get_ref_count(a.obj()), 2);
    m3g_appearance *got = nullptr;
    ASSERT_EQ(m3g_mesh_get_appearance(m, 1, &got), M3G_OK);
    EXPECT_EQ(got, a.get());
    ASSERT_EQ(m3g_mesh_get_appearance(m, 0, &got), M3G_OK);
    EXPECT_EQ(got, nullptr);
    ASSERT_EQ(m3g_mesh_set_appearance(m, 1, b), M3G_OK);
    EXPECT_EQ(m3g_object_get_ref_count(a.obj()), 1); // released
    ASSERT_EQ(m3g_mesh_set_appearance(m, 1, b), M3G_OK); // same again
    EXPECT_EQ(m3g_object_get_ref_count(b.obj()), 2);
    ASSERT_EQ(m3g_mesh_set_appearance(m, 1, nullptr), M3G_OK);
    EXPECT_EQ(m3g_object_get_ref_count(b.obj()), 1);
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_mesh_set_appearance(m, 0, (m3g_appearance *)g.get()), M3G_INVALID_VALUE);
    ASSERT_EQ(m3g_mesh_get_appearance(m, 0, &got), M3G_OK);
    EXPECT_EQ(got, nullptr);
}

TEST_F(MeshTest, ReferencesAndFind) {
    Parts p;
    Ref<m3g_appearance> a = make_appearance();
    m3g_index_buffer *ibs[2] = {ibuf(p.ib0), ibuf(p.ib1)};
    m3g_appearance *aps[2] = {nullptr, a.get()};
    Ref<m3g_mesh> m;
    ASSERT_EQ(m3g_mesh_create(p.vb, ibs, 2, aps, 2, m.out()), M3G_OK);
    // vertex buffer, then per submesh its index buffer and (non-NULL) appearance
    std::vector<m3g_object *> r = refs_of(m.obj());
    ASSERT_EQ(r.size(), 4u);
    EXPECT_EQ(r[0], p.vb.obj());
    EXPECT_EQ(r[1], p.ib0.obj());
    EXPECT_EQ(r[2], p.ib1.obj());
    EXPECT_EQ(r[3], a.obj());
    // find goes through them, down to the vertex arrays.
    m3g_object_set_user_id(p.pos.obj(), 11);
    m3g_object_set_user_id(a.obj(), 12);
    m3g_object_set_user_id(p.ib1.obj(), 13);
    m3g_object_set_user_id(m.obj(), 14);
    EXPECT_EQ(find_object(m.obj(), 11), p.pos.obj());
    EXPECT_EQ(find_object(m.obj(), 12), a.obj());
    EXPECT_EQ(find_object(m.obj(), 13), p.ib1.obj());
    EXPECT_EQ(find_object(m.obj(), 14), m.obj());
    EXPECT_EQ(find_object(m.obj(), 15), nullptr);
}

TEST_F(MeshTest, DuplicateSharesParts) {
    Parts p;
    Ref<m3g_appearance> a = make_appearance();
    Ref<m3g_group> parent = make_group();
    Ref<m3g_mesh> m = make_mesh(p.vb, ibuf(p.ib0), a);
    ASSERT_EQ(m3g_group_add_child(parent, M3G_NODE(m.get())), M3G_OK);
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(m.get()), 1, 2, 3);
    m3g_node_set_scope(M3G_NODE(m.get()), 5);
    m3g_object_set_user_id(m.obj(), 99);
    Ref<m3g_object> copy;
    ASSERT_EQ(m3g_object_duplicate(m.obj(), copy.out()), M3G_OK);
    m3g_mesh *c = m3g_as_mesh(copy);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(m3g_object_get_class(copy), M3G_CLASS_MESH);
    EXPECT_EQ(m3g_node_get_parent(M3G_NODE(c)), nullptr); // a copy has no parent
    EXPECT_EQ(m3g_node_get_scope(M3G_NODE(c)), 5);
    EXPECT_EQ(m3g_object_get_user_id(copy), 99);
    EXPECT_VEC_NEAR(translation(copy), 0.0f, 1, 2, 3);
    EXPECT_EQ(m3g_mesh_get_vertex_buffer(c), p.vb.get()); // shared
    m3g_appearance *got = nullptr;
    ASSERT_EQ(m3g_mesh_get_appearance(c, 0, &got), M3G_OK);
    EXPECT_EQ(got, a.get());
    EXPECT_EQ(m3g_object_get_ref_count(p.vb.obj()), 3);
    EXPECT_EQ(m3g_object_get_ref_count(a.obj()), 3);
    // Independent: changing the copy's appearance leaves the original's.
    ASSERT_EQ(m3g_mesh_set_appearance(c, 0, nullptr), M3G_OK);
    ASSERT_EQ(m3g_mesh_get_appearance(m, 0, &got), M3G_OK);
    EXPECT_EQ(got, a.get());
}

TEST_F(MeshTest, DuplicateOutOfMemory) {
    Parts p;
    Ref<m3g_appearance> a = make_appearance();
    Ref<m3g_mesh> m = make_mesh(p.vb, ibuf(p.ib0), a);
    for (long n = 0; n < 16; n++) {
        fail_allocation_after(n);
        Ref<m3g_object> copy;
        m3g_status st = m3g_object_duplicate(m.obj(), copy.out());
        stop_failing_allocations();
        if (st == M3G_OK) break;
        EXPECT_EQ(st, M3G_NO_MEMORY);
        EXPECT_EQ(m3g_object_get_ref_count(p.vb.obj()), 2);
        EXPECT_EQ(m3g_object_get_ref_count(a.obj()), 2);
    }
}

TEST_F(MeshTest, ChildOfAGroup) {
    Parts p;
    Ref<m3g_group> g = make_group();
    Ref<m3g_mesh> m = make_mesh(p.vb, ibuf(p.ib0));
    ASSERT_EQ(m3g_group_add_child(g, M3G_NODE(m.get())), M3G_OK);
    EXPECT_EQ((void *)m3g_node_get_parent(M3G_NODE(m.get())), (void *)g.get());
    ASSERT_EQ(m3g_group_remove_child(g, M3G_NODE(m.get())), M3G_OK);
    EXPECT_EQ(m3g_node_get_parent(M3G_NODE(m.get())), nullptr);
}

/* ---- animation ------------------------------------------------------------ */

TEST_F(MeshTest, AcceptsNodePropertiesOnly) {
    Parts p;
    Ref<m3g_mesh> m = make_mesh(p.vb, ibuf(p.ib0));
    Ref<m3g_animation_controller> c = make_controller();
    struct { int prop, comps, ok; } cases[] = {
        {M3G_TRANSLATION, 3, 1}, {M3G_ORIENTATION, 4, 1}, {M3G_SCALE, 3, 1},
        {M3G_ALPHA, 1, 1},       {M3G_PICKABILITY, 1, 1}, {M3G_VISIBILITY, 1, 1},
        {M3G_COLOR, 3, 0},       {M3G_MORPH_WEIGHTS, 1, 0}, {M3G_DIFFUSE_COLOR, 3, 0},
        {M3G_CROP, 2, 0},
    };
    for (auto &k : cases) {
        Ref<m3g_keyframe_sequence> s = make_seq(1, k.comps, M3G_STEP);
        Ref<m3g_animation_track> t = make_track(s, k.prop, c);
        EXPECT_EQ(m3g_object_add_animation_track(m.obj(), t), k.ok ? M3G_OK : M3G_INVALID_VALUE)
            << k.prop;
    }
}

TEST_F(MeshTest, AnimatesItsNodeProperties) {
    Parts p;
    Ref<m3g_mesh> m = make_mesh(p.vb, ibuf(p.ib0));
    Ref<m3g_animation_controller> c = make_controller();
    hold(m.obj(), M3G_TRANSLATION, {1, 2, 3}, c);
    hold(m.obj(), M3G_ALPHA, {0.25f}, c);
    hold(m.obj(), M3G_VISIBILITY, {0.4f}, c); // < 0.5: disabled
    ASSERT_EQ(m3g_object_animate(m.obj(), 0, nullptr), M3G_OK);
    EXPECT_VEC_NEAR(translation(m.obj()), 0.0f, 1, 2, 3);
    // 0.25 * 65535 = 16383.75 -> 16384 -> 16384 / 65535
    EXPECT_NEAR(m3g_node_get_alpha_factor(M3G_NODE(m.get())), 16384.0 / 65535.0, 1e-7);
    EXPECT_FALSE(m3g_node_is_rendering_enabled(M3G_NODE(m.get())));
}

TEST_F(MeshTest, AnimateFollowsVertexBufferThenAppearances) {
    // Spec 4: Mesh -> VertexBuffer, then each submesh's Appearance (-> Material).
    Parts p;
    Ref<m3g_appearance> a0 = make_appearance(), a1 = make_appearance();
    Ref<m3g_material> mat0 = make_material(), mat1 = make_material();
    ASSERT_EQ(m3g_appearance_set_material(a0, mat0), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_material(a1, mat1), M3G_OK);
    m3g_index_buffer *ibs[2] = {ibuf(p.ib0), ibuf(p.ib1)};
    m3g_appearance *aps[2] = {a0.get(), a1.get()};
    Ref<m3g_mesh> m;
    ASSERT_EQ(m3g_mesh_create(p.vb, ibs, 2, aps, 2, m.out()), M3G_OK);
    Ref<m3g_group> world = make_group();
    ASSERT_EQ(m3g_group_add_child(world, M3G_NODE(m.get())), M3G_OK);
    Ref<m3g_animation_controller> c = make_controller();
    // VertexBuffer COLOR (1, 0, 0): 0xFF, 0x00, 0x00, alpha stays 0xFF.
    hold(p.vb.obj(), M3G_COLOR, {1, 0, 0}, c);
    // Material DIFFUSE_COLOR (0, 1, 0) on submesh 1's appearance only:
    // round(255 * 1) = 255 -> RGB 0x00FF00; diffuse alpha untouched (default 1.0 = 0xFF).
    hold(mat1.obj(), M3G_DIFFUSE_COLOR, {0, 1, 0}, c);
    // Material SHININESS 200 on submesh 0's: clamped to 128.
    hold(mat0.obj(), M3G_SHININESS, {200}, c);
    ASSERT_EQ(m3g_object_animate(world.obj(), 0, nullptr), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_default_color(p.vb), 0xFFFF0000u);
    uint32_t diffuse = 0;
    ASSERT_EQ(m3g_material_get_color(mat1, M3G_DIFFUSE, &diffuse), M3G_OK);
    EXPECT_EQ(diffuse, 0xFF00FF00u); // alpha untouched: the default 0xFF
    EXPECT_EQ(m3g_material_get_shininess(mat0), 128.0f);
}

TEST_F(MeshTest, SetAppearanceChangesWhatAnimateReaches) {
    Parts p;
    Ref<m3g_mesh> m = make_mesh(p.vb, ibuf(p.ib0));
    Ref<m3g_appearance> a = make_appearance();
    Ref<m3g_material> mat = make_material();
    ASSERT_EQ(m3g_appearance_set_material(a, mat), M3G_OK);
    Ref<m3g_animation_controller> c = make_controller();
    hold(mat.obj(), M3G_SHININESS, {7}, c);
    ASSERT_EQ(m3g_object_animate(m.obj(), 0, nullptr), M3G_OK);
    EXPECT_EQ(m3g_material_get_shininess(mat), 0.0f); // not reached yet (default 0)
    ASSERT_EQ(m3g_mesh_set_appearance(m, 0, a), M3G_OK);
    ASSERT_EQ(m3g_object_animate(m.obj(), 0, nullptr), M3G_OK);
    EXPECT_EQ(m3g_material_get_shininess(mat), 7.0f);
}

TEST_F(MeshTest, AnimateValidityIsTheMinimumOverTheParts) {
    Parts p;
    Ref<m3g_mesh> m = make_mesh(p.vb, ibuf(p.ib0));
    Ref<m3g_animation_controller> c = make_controller();
    // A STEP sequence on the vertex buffer: keys at 0 and 40, duration 100, at t=10
    // the value holds for 40 - 10 = 30 more.
    Ref<m3g_keyframe_sequence> s = make_seq(2, 1, M3G_STEP);
    key(s, 0, 0, {0.0f});
    key(s, 1, 40, {1.0f});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(s, 100), M3G_OK);
    Ref<m3g_animation_track> t = make_track(s, M3G_ALPHA, c);
    ASSERT_EQ(m3g_object_add_animation_track(p.vb.obj(), t), M3G_OK);
    int32_t validity = 0;
    ASSERT_EQ(m3g_object_animate(m.obj(), 10, &validity), M3G_OK);
    EXPECT_EQ(validity, 30);
    EXPECT_EQ(m3g_vertex_buffer_get_default_color(p.vb) >> 24, 0u);
}

/* ---- float vertex data ------------------------------------------------------ */

TEST_F(MeshTest, VerticesOfAPlainMesh) {
    Ref<m3g_vertex_array> pos = shorts(3, {1, 2, 3, -4, 0, 8});
    Ref<m3g_vertex_array> nrm = bytes(3, {0, 127, 0, -128, 0, 0});
    Ref<m3g_vertex_array> col = bytes(3, {255, 0, 51, 0, 255, 102});
    Ref<m3g_vertex_array> tex = bytes(2, {1, 2, 3, 4});
    Ref<m3g_vertex_buffer> vb = vb_with_positions(pos, 0.5f, {10, 20, 30});
    ASSERT_EQ(m3g_vertex_buffer_set_normals(vb, nrm), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_colors(vb, col), M3G_OK);
    const float tb[2] = {0.5f, -1.0f};
    ASSERT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 1, tex, 0.25f, tb, 2), M3G_OK);
    m3g_vertex_buffer_set_default_color(vb, 0x80FF0000u);
    Ref<m3g_triangle_strip_array> ib = make_tsa(0, {3});
    Ref<m3g_mesh> m = make_mesh(vb, ibuf(ib));
    m3g_mesh_vertices v;
    ASSERT_EQ(m3g_mesh_get_vertices(m, M3G_MESH_ALL_VERTEX_DATA, &v), M3G_OK);
    EXPECT_EQ(v.vertex_count, 2);
    // positions 0.5 * p + (10, 20, 30): (10.5, 21, 31.5), (8, 20, 34)
    EXPECT_VEC_NEAR(vec(v.positions, 6), 1e-6f, 10.5f, 21, 31.5f, 8, 20, 34);
    EXPECT_VEC_NEAR(vec(v.normals, 6), 0.0f, 0, 127, 0, -128, 0, 0); // raw units
    // colors as unsigned bytes / 255; RGB gets alpha 1. 51/255 = 0.2, 102/255 = 0.4
    EXPECT_VEC_NEAR(vec(v.colors, 8), 1e-6f, 1, 0, 0.2f, 1, 0, 1, 0.4f, 1);
    // default color 0x80FF0000: R 1, G 0, B 0, A 128/255
    EXPECT_VEC_NEAR(std::vector<float>(v.default_color, v.default_color + 4), 1e-6f, 1, 0, 0,
                    128.0f / 255.0f);
    EXPECT_EQ(v.tex_coords[0], nullptr);
    EXPECT_EQ(v.tex_coord_components[0], 0);
    ASSERT_EQ(v.tex_coord_components[1], 2);
    // 0.25 * t + (0.5, -1): (0.75, -0.5), (1.25, 0)
    EXPECT_VEC_NEAR(vec(v.tex_coords[1], 4), 1e-6f, 0.75f, -0.5f, 1.25f, 0);
}

TEST_F(MeshTest, VerticesOnlyWhatWasAskedAndAbsentArraysNull) {
    Parts p;
    Ref<m3g_mesh> m = make_mesh(p.vb, ibuf(p.ib0));
    m3g_mesh_vertices v;
    ASSERT_EQ(m3g_mesh_get_vertices(m, M3G_MESH_NORMALS | M3G_MESH_COLORS, &v), M3G_OK);
    EXPECT_EQ(v.positions, nullptr); // not asked
    EXPECT_EQ(v.normals, nullptr);   // absent
    EXPECT_EQ(v.colors, nullptr);
    EXPECT_VEC_NEAR(std::vector<float>(v.default_color, v.default_color + 4), 0.0f, 1, 1, 1, 1);
    long before = live_blocks();
    ASSERT_EQ(m3g_mesh_get_vertices(m, M3G_MESH_POSITIONS, &v), M3G_OK);
    ASSERT_NE(v.positions, nullptr);
    EXPECT_VEC_NEAR(vec(v.positions, 12), 0.0f, 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0);
    // Sized once: no allocation on the next calls.
    long sized = live_blocks();
    EXPECT_EQ(sized, before + 1);
    const float *first = v.positions;
    for (int i = 0; i < 3; i++) ASSERT_EQ(m3g_mesh_get_vertices(m, M3G_MESH_POSITIONS, &v), M3G_OK);
    EXPECT_EQ(live_blocks(), sized);
    EXPECT_EQ(v.positions, first);
    EXPECT_EQ(m3g_mesh_get_vertices(m, M3G_MESH_POSITIONS, nullptr), M3G_NULL_POINTER);
#ifndef NDEBUG
    // The receiver rule (m3g_types.h): a NULL receiver is a caller's bug,
    // caught by M3G_ASSERT in debug builds, not a status.
    EXPECT_DEATH(m3g_mesh_get_vertices(nullptr, M3G_MESH_POSITIONS, &v), "");
#endif
}

TEST_F(MeshTest, VerticesFollowArrayChanges) {
    Ref<m3g_vertex_array> pos = shorts(3, {1, 1, 1});
    Ref<m3g_vertex_buffer> vb = vb_with_positions(pos);
    Ref<m3g_triangle_strip_array> ib = make_tsa(0, {3});
    Ref<m3g_mesh> m = make_mesh(vb, ibuf(ib));
    m3g_mesh_vertices v;
    ASSERT_EQ(m3g_mesh_get_vertices(m, M3G_MESH_POSITIONS, &v), M3G_OK);
    EXPECT_VEC_NEAR(vec(v.positions, 3), 0.0f, 1, 1, 1);
    const int16_t nv[3] = {-7, 8, 9};
    ASSERT_EQ(m3g_vertex_array_set_shorts(pos, 0, 1, nv, 3), M3G_OK);
    ASSERT_EQ(m3g_mesh_get_vertices(m, M3G_MESH_POSITIONS, &v), M3G_OK);
    EXPECT_VEC_NEAR(vec(v.positions, 3), 0.0f, -7, 8, 9);
    // A longer array replacing it: the buffer grows.
    Ref<m3g_vertex_array> longer = shorts(3, {1, 2, 3, 4, 5, 6, 7, 8, 9});
    ASSERT_EQ(m3g_vertex_buffer_set_positions(vb, longer, 2.0f, nullptr, 0), M3G_OK);
    ASSERT_EQ(m3g_mesh_get_vertices(m, M3G_MESH_POSITIONS, &v), M3G_OK);
    EXPECT_EQ(v.vertex_count, 3);
    EXPECT_VEC_NEAR(vec(v.positions, 9), 0.0f, 2, 4, 6, 8, 10, 12, 14, 16, 18);
}

TEST_F(MeshTest, VerticesOutOfMemory) {
    Parts p;
    Ref<m3g_mesh> m = make_mesh(p.vb, ibuf(p.ib0));
    m3g_mesh_vertices v;
    fail_allocation_after(0);
    EXPECT_EQ(m3g_mesh_get_vertices(m, M3G_MESH_POSITIONS, &v), M3G_NO_MEMORY);
    stop_failing_allocations();
    EXPECT_EQ(v.positions, nullptr);
    EXPECT_EQ(v.vertex_count, 4);
    ASSERT_EQ(m3g_mesh_get_vertices(m, M3G_MESH_POSITIONS, &v), M3G_OK);
    EXPECT_NE(v.positions, nullptr);
}

} // namespace
