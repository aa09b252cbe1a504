/*
 * MorphingMesh (include/m3g/morphing_mesh.h; spec semantics 6.1, 2.2
 * MORPH_WEIGHTS, 4 "MorphingMesh morph-target VertexBuffers are not
 * animated"). The morphing arithmetic is in test_deform.cpp.
 */
#include "m3g_geometry_test_util.h"

using namespace m3gtest;

namespace {

class MorphingMeshTest : public M3GTest {};

struct Parts {
    Ref<m3g_vertex_array> pos = shorts(3, {0, 0, 0, 1, 1, 1, 2, 2, 2});
    Ref<m3g_vertex_buffer> base = vb_with_positions(pos);
    Ref<m3g_vertex_buffer> t0 = vb_with_positions(pos);
    Ref<m3g_vertex_buffer> t1 = vb_with_positions(pos);
    Ref<m3g_vertex_buffer> t2 = vb_with_positions(pos);
    Ref<m3g_triangle_strip_array> ib = make_tsa(0, {3});
    Ref<m3g_morphing_mesh> make(int targets = 3) {
        m3g_vertex_buffer *ts[3] = {t0.get(), t1.get(), t2.get()};
        m3g_index_buffer *i = ibuf(ib);
        Ref<m3g_morphing_mesh> m;
        EXPECT_EQ(m3g_morphing_mesh_create(base, ts, targets, &i, 1, nullptr, 0, m.out()),
                  M3G_OK);
        return m;
    }
};

std::vector<float> weights_of(m3g_morphing_mesh *m) {
    int n = m3g_morphing_mesh_get_morph_target_count(m);
    std::vector<float> w((size_t)n, -99.0f);
    EXPECT_EQ(m3g_morphing_mesh_get_weights(m, w.data(), n), M3G_OK);
    return w;
}

TEST_F(MorphingMeshTest, CreateAndTargets) {
    Parts p;
    Ref<m3g_morphing_mesh> m = p.make();
    EXPECT_EQ(m3g_object_get_class(m.obj()), M3G_CLASS_MORPHING_MESH);
    EXPECT_EQ((void *)m3g_as_morphing_mesh(m.obj()), (void *)m.get());
    EXPECT_EQ((void *)m3g_as_mesh(m.obj()), (void *)m.get());
    EXPECT_EQ(m3g_as_skinned_mesh(m.obj()), nullptr);
    EXPECT_EQ(m3g_morphing_mesh_get_morph_target_count(m), 3);
    m3g_vertex_buffer *t = nullptr;
    ASSERT_EQ(m3g_morphing_mesh_get_morph_target(m, 1, &t), M3G_OK);
    EXPECT_EQ(t, p.t1.get());
    EXPECT_EQ(m3g_mesh_get_vertex_buffer(M3G_MESH(m.get())), p.base.get());
    EXPECT_EQ(m3g_morphing_mesh_get_morph_target(m, 3, &t), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_morphing_mesh_get_morph_target(m, -1, &t), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_morphing_mesh_get_morph_target(m, 0, nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_object_get_ref_count(p.t1.obj()), 2);
    EXPECT_VEC_NEAR(weights_of(m), 0.0f, 0, 0, 0); // default weights
}

TEST_F(MorphingMeshTest, CreateErrors) {
    Parts p;
    m3g_vertex_buffer *ts[2] = {p.t0.get(), nullptr};
    m3g_index_buffer *i = ibuf(p.ib);
    m3g_morphing_mesh *m = (m3g_morphing_mesh *)0x1;
    EXPECT_EQ(m3g_morphing_mesh_create(p.base, nullptr, 1, &i, 1, nullptr, 0, &m),
              M3G_NULL_POINTER);
    EXPECT_EQ(m, nullptr);
    EXPECT_EQ(m3g_morphing_mesh_create(p.base, ts, 2, &i, 1, nullptr, 0, &m), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_morphing_mesh_create(nullptr, ts, 1, &i, 1, nullptr, 0, &m), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_morphing_mesh_create(p.base, ts, 1, nullptr, 1, nullptr, 0, &m),
              M3G_NULL_POINTER);
    EXPECT_EQ(m3g_morphing_mesh_create(p.base, ts, 1, &i, 1, nullptr, 0, nullptr),
              M3G_NULL_POINTER);
    EXPECT_EQ(m3g_morphing_mesh_create(p.base, ts, 0, &i, 1, nullptr, 0, &m), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_morphing_mesh_create(p.base, ts, 1, &i, 0, nullptr, 0, &m), M3G_INVALID_VALUE);
    Ref<m3g_group> g = make_group();
    ts[1] = (m3g_vertex_buffer *)g.get();
    EXPECT_EQ(m3g_morphing_mesh_create(p.base, ts, 2, &i, 1, nullptr, 0, &m), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_object_get_ref_count(p.t0.obj()), 1);
    EXPECT_EQ(m3g_object_get_ref_count(p.base.obj()), 1);
}

TEST_F(MorphingMeshTest, CreateOutOfMemory) {
    Parts p;
    m3g_vertex_buffer *ts[1] = {p.t0.get()};
    m3g_index_buffer *i = ibuf(p.ib);
    int failures = 0;
    for (long n = 0; n < 16; n++) {
        fail_allocation_after(n);
        m3g_morphing_mesh *m = nullptr;
        m3g_status st = m3g_morphing_mesh_create(p.base, ts, 1, &i, 1, nullptr, 0, &m);
        stop_failing_allocations();
        if (st == M3G_OK) {
            m3g_object_unref(M3G_OBJECT(m));
            break;
        }
        failures++;
        EXPECT_EQ(st, M3G_NO_MEMORY);
        EXPECT_EQ(m3g_object_get_ref_count(p.t0.obj()), 1);
    }
    EXPECT_GE(failures, 4);
}

TEST_F(MorphingMeshTest, Weights) {
    Parts p;
    Ref<m3g_morphing_mesh> m = p.make();
    const float w[4] = {0.5f, -2.0f, 3.0f, 99.0f}; // the 4th is ignored
    ASSERT_EQ(m3g_morphing_mesh_set_weights(m, w, 4), M3G_OK);
    EXPECT_VEC_NEAR(weights_of(m), 0.0f, 0.5f, -2.0f, 3.0f);
    EXPECT_EQ(m3g_morphing_mesh_set_weights(m, w, 2), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_morphing_mesh_set_weights(m, nullptr, 3), M3G_NULL_POINTER);
    EXPECT_VEC_NEAR(weights_of(m), 0.0f, 0.5f, -2.0f, 3.0f); // unchanged
    float got[4] = {9, 9, 9, 9};
    EXPECT_EQ(m3g_morphing_mesh_get_weights(m, got, 2), M3G_INVALID_VALUE);
    EXPECT_EQ(got[0], 9.0f);
    EXPECT_EQ(m3g_morphing_mesh_get_weights(m, nullptr, 3), M3G_NULL_POINTER);
    ASSERT_EQ(m3g_morphing_mesh_get_weights(m, got, 4), M3G_OK);
    EXPECT_EQ(got[3], 9.0f); // past the target count: untouched
}

TEST_F(MorphingMeshTest, ReferencesEndWithTheTargets) {
    Parts p;
    Ref<m3g_morphing_mesh> m = p.make(2);
    std::vector<m3g_object *> r = refs_of(m.obj());
    ASSERT_EQ(r.size(), 4u); // base, index buffer, t0, t1
    EXPECT_EQ(r[0], p.base.obj());
    EXPECT_EQ(r[1], p.ib.obj());
    EXPECT_EQ(r[2], p.t0.obj());
    EXPECT_EQ(r[3], p.t1.obj());
    m3g_object_set_user_id(p.t1.obj(), 3);
    EXPECT_EQ(find_object(m.obj(), 3), p.t1.obj());
}

TEST_F(MorphingMeshTest, DuplicateSharesTargetsAndCopiesWeights) {
    Parts p;
    Ref<m3g_morphing_mesh> m = p.make();
    const float w[3] = {0.1f, 0.2f, 0.3f};
    ASSERT_EQ(m3g_morphing_mesh_set_weights(m, w, 3), M3G_OK);
    Ref<m3g_object> copy;
    ASSERT_EQ(m3g_object_duplicate(m.obj(), copy.out()), M3G_OK);
    m3g_morphing_mesh *c = m3g_as_morphing_mesh(copy);
    ASSERT_NE(c, nullptr);
    EXPECT_VEC_NEAR(weights_of(c), 0.0f, 0.1f, 0.2f, 0.3f);
    m3g_vertex_buffer *t = nullptr;
    ASSERT_EQ(m3g_morphing_mesh_get_morph_target(c, 2, &t), M3G_OK);
    EXPECT_EQ(t, p.t2.get());
    EXPECT_EQ(m3g_object_get_ref_count(p.t2.obj()), 3);
    const float z[3] = {0, 0, 0};
    ASSERT_EQ(m3g_morphing_mesh_set_weights(c, z, 3), M3G_OK);
    EXPECT_VEC_NEAR(weights_of(m), 0.0f, 0.1f, 0.2f, 0.3f); // independent
}

TEST_F(MorphingMeshTest, DuplicateOutOfMemory) {
    Parts p;
    Ref<m3g_morphing_mesh> m = p.make();
    for (long n = 0; n < 16; n++) {
        fail_allocation_after(n);
        Ref<m3g_object> copy;
        m3g_status st = m3g_object_duplicate(m.obj(), copy.out());
        stop_failing_allocations();
        if (st == M3G_OK) break;
        EXPECT_EQ(st, M3G_NO_MEMORY);
        EXPECT_EQ(m3g_object_get_ref_count(p.t0.obj()), 2);
    }
}

/* ---- animation ---------------------------------------------------------------- */

TEST_F(MorphingMeshTest, MorphWeightsAnimation) {
    Parts p;
    Ref<m3g_morphing_mesh> m = p.make();
    const float w[3] = {7, 7, 7};
    ASSERT_EQ(m3g_morphing_mesh_set_weights(m, w, 3), M3G_OK);
    Ref<m3g_animation_controller> c = make_controller();
    // A 2-component value on 3 targets: (0.25, 0.75) then the rest 0 (spec 2.2).
    hold(m.obj(), M3G_MORPH_WEIGHTS, {0.25f, 0.75f}, c);
    ASSERT_EQ(m3g_object_animate(m.obj(), 0, nullptr), M3G_OK);
    EXPECT_VEC_NEAR(weights_of(m), 0.0f, 0.25f, 0.75f, 0);
}

TEST_F(MorphingMeshTest, MorphWeightsLongerValueIgnoresTheRest) {
    Parts p;
    Ref<m3g_morphing_mesh> m = p.make(2);
    Ref<m3g_animation_controller> c = make_controller();
    hold(m.obj(), M3G_MORPH_WEIGHTS, {1, 2, 3, 4, 5}, c);
    ASSERT_EQ(m3g_object_animate(m.obj(), 0, nullptr), M3G_OK);
    EXPECT_VEC_NEAR(weights_of(m), 0.0f, 1, 2);
}

TEST_F(MorphingMeshTest, MorphWeightsBlendAndAreNotClamped) {
    // Two LINEAR tracks, weights 1 and 1 (controller weights): values at t = 50 of
    // 0 -> 2 and 0 -> -4 over [0, 100] are 1 and -2 on target 0: sum -1 (no clamp).
    // Target 1: 0 -> 0 and 0 -> 6 -> 0 + 3 = 3.
    Parts p;
    Ref<m3g_morphing_mesh> m = p.make(2);
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_keyframe_sequence> s1 = make_seq(2, 2, M3G_LINEAR), s2 = make_seq(2, 2, M3G_LINEAR);
    key(s1, 0, 0, {0, 0});
    key(s1, 1, 100, {2, 0});
    key(s2, 0, 0, {0, 0});
    key(s2, 1, 100, {-4, 6});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(s1, 100), M3G_OK);
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(s2, 100), M3G_OK);
    Ref<m3g_animation_track> a = make_track(s1, M3G_MORPH_WEIGHTS, c);
    Ref<m3g_animation_track> b = make_track(s2, M3G_MORPH_WEIGHTS, c);
    ASSERT_EQ(m3g_object_add_animation_track(m.obj(), a), M3G_OK);
    ASSERT_EQ(m3g_object_add_animation_track(m.obj(), b), M3G_OK);
    ASSERT_EQ(m3g_object_animate(m.obj(), 50, nullptr), M3G_OK);
    EXPECT_VEC_NEAR(weights_of(m), 1e-6f, -1, 3);
}

TEST_F(MorphingMeshTest, NodePropertiesToo) {
    Parts p;
    Ref<m3g_morphing_mesh> m = p.make();
    Ref<m3g_animation_controller> c = make_controller();
    hold(m.obj(), M3G_PICKABILITY, {0.5f}, c); // >= 0.5: enabled
    hold(m.obj(), M3G_TRANSLATION, {0, 0, -1}, c);
    m3g_node_set_picking_enable(M3G_NODE(m.get()), 0);
    ASSERT_EQ(m3g_object_animate(m.obj(), 0, nullptr), M3G_OK);
    EXPECT_TRUE(m3g_node_is_picking_enabled(M3G_NODE(m.get())));
    EXPECT_VEC_NEAR(translation(m.obj()), 0.0f, 0, 0, -1);
    // A property no Mesh has is refused.
    Ref<m3g_keyframe_sequence> s = make_seq(1, 3, M3G_STEP);
    Ref<m3g_animation_track> t = make_track(s, M3G_COLOR, c);
    EXPECT_EQ(m3g_object_add_animation_track(m.obj(), t), M3G_INVALID_VALUE);
}

TEST_F(MorphingMeshTest, AnimateReachesTheBaseButNotTheTargets) {
    Parts p;
    Ref<m3g_morphing_mesh> m = p.make(2);
    m3g_vertex_buffer_set_default_color(p.base, 0);
    m3g_vertex_buffer_set_default_color(p.t0, 0);
    Ref<m3g_animation_controller> c = make_controller();
    hold(p.base.obj(), M3G_ALPHA, {1.0f}, c);
    hold(p.t0.obj(), M3G_ALPHA, {1.0f}, c);
    ASSERT_EQ(m3g_object_animate(m.obj(), 0, nullptr), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_default_color(p.base), 0xFF000000u);
    EXPECT_EQ(m3g_vertex_buffer_get_default_color(p.t0), 0u); // targets are not animated
}

} // namespace
