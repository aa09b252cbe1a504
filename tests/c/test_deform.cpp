/*
 * Skinning and morphing arithmetic (spec semantics 6.1, 6.2), through
 * m3g_mesh_get_vertices. Every expected value is worked by hand in the
 * comment next to it.
 *
 * Skinning: v' = sum_i w^_i M_i B_i v, v = scale * raw + bias, M_i bone ->
 * mesh now, B_i mesh -> bone at the first addTransform, w^_i = W_i / sum W;
 * normals with the inverse transpose of M_i B_i.
 * Morphing: R = B + sum_i w_i (T_i - B), then the base's scale and bias.
 */
#include "m3g_geometry_test_util.h"

using namespace m3gtest;

namespace {

class DeformTest : public M3GTest {};

m3g_node *nd(m3g_group *g) { return M3G_NODE(g); }
m3g_transformable *tf(m3g_group *g) { return M3G_TRANSFORMABLE(g); }

struct Skin {
    Ref<m3g_vertex_array> pos;
    Ref<m3g_vertex_buffer> vb;
    Ref<m3g_triangle_strip_array> ib = make_tsa(0, {3});
    Ref<m3g_group> skeleton = make_group();
    Ref<m3g_skinned_mesh> mesh;
    Skin(std::initializer_list<int> positions, float scale = 1.0f,
         std::initializer_list<float> bias = {0, 0, 0})
        : pos(shorts(3, positions)), vb(vb_with_positions(pos, scale, bias)) {
        m3g_index_buffer *i = ibuf(ib);
        EXPECT_EQ(m3g_skinned_mesh_create(vb, &i, 1, nullptr, 0, skeleton, mesh.out()), M3G_OK);
    }
    Ref<m3g_group> bone(m3g_group *parent = nullptr) {
        Ref<m3g_group> b = make_group();
        EXPECT_EQ(m3g_group_add_child(parent ? parent : skeleton.get(), nd(b)), M3G_OK);
        return b;
    }
    void add(m3g_group *b, int w, int first, int n) {
        EXPECT_EQ(m3g_skinned_mesh_add_transform(mesh, nd(b), w, first, n), M3G_OK);
    }
    m3g_mesh_vertices get(unsigned what = M3G_MESH_POSITIONS | M3G_MESH_NORMALS) {
        m3g_mesh_vertices v;
        EXPECT_EQ(m3g_mesh_get_vertices(M3G_MESH(mesh.get()), what, &v), M3G_OK);
        return v;
    }
    std::vector<float> positions() {
        m3g_mesh_vertices v = get(M3G_MESH_POSITIONS);
        return vec(v.positions, 3 * v.vertex_count);
    }
    std::vector<float> normals() {
        m3g_mesh_vertices v = get(M3G_MESH_NORMALS);
        return vec(v.normals, 3 * v.vertex_count);
    }
};

/* ---- skinning -------------------------------------------------------------- */

TEST_F(DeformTest, TranslatedBone) {
    // Rest: bone at (1, 0, 0) -> B = T(-1, 0, 0). Now at (3, 0, 0): M = T(3, 0, 0).
    // M B = T(2, 0, 0): (1, 2, 3) -> (3, 2, 3); (-5, 0, 1) -> (-3, 0, 1).
    Skin s({1, 2, 3, -5, 0, 1});
    Ref<m3g_group> b = s.bone();
    m3g_transformable_set_translation(tf(b), 1, 0, 0);
    s.add(b, 1, 0, 2);
    EXPECT_VEC_NEAR(s.positions(), 1e-5f, 1, 2, 3, -5, 0, 1); // at rest: unchanged
    m3g_transformable_set_translation(tf(b), 3, 0, 0);
    EXPECT_VEC_NEAR(s.positions(), 1e-5f, 3, 2, 3, -3, 0, 1);
}

TEST_F(DeformTest, RotatedBoneTurnsPositionsAndNormals) {
    // Rest identity; now Rz(90): (x, y, z) -> (-y, x, z).
    // Position (1, 0, 0) -> (0, 1, 0); (2, 3, 4) -> (-3, 2, 4).
    // A rotation is its own inverse transpose: normal (100, 0, 0) -> (0, 100, 0).
    Skin s({1, 0, 0, 2, 3, 4});
    Ref<m3g_vertex_array> n = bytes(3, {100, 0, 0, 0, 0, 50});
    ASSERT_EQ(m3g_vertex_buffer_set_normals(s.vb, n), M3G_OK);
    Ref<m3g_group> b = s.bone();
    s.add(b, 5, 0, 2);
    ASSERT_EQ(m3g_transformable_set_orientation(tf(b), 90, 0, 0, 1), M3G_OK);
    EXPECT_VEC_NEAR(s.positions(), 1e-4f, 0, 1, 0, -3, 2, 4);
    EXPECT_VEC_NEAR(s.normals(), 1e-4f, 0, 100, 0, 0, 0, 50);
}

TEST_F(DeformTest, TwoBonesBlendByNormalisedWeight) {
    // Weights 1 and 3 -> 0.25 and 0.75. Bone a moves by (4, 0, 0), bone b by (0, 8, 0).
    // Vertex (0, 0, 0): 0.25 (4, 0, 0) + 0.75 (0, 8, 0) = (1, 6, 0).
    // Vertex (2, 2, 2): 0.25 (6, 2, 2) + 0.75 (2, 10, 2) = (1.5+1.5, 0.5+7.5, 0.5+1.5)
    //                   = (3, 8, 2).
    Skin s({0, 0, 0, 2, 2, 2});
    Ref<m3g_group> a = s.bone(), b = s.bone();
    s.add(a, 1, 0, 2);
    s.add(b, 3, 0, 2);
    m3g_transformable_set_translation(tf(a), 4, 0, 0);
    m3g_transformable_set_translation(tf(b), 0, 8, 0);
    EXPECT_VEC_NEAR(s.positions(), 1e-5f, 1, 6, 0, 3, 8, 2);
}

TEST_F(DeformTest, FourInfluences) {
    // Weights 1, 2, 3, 4 (sum 10) on one vertex (0, 0, 0); bones move by
    // (10,0,0), (0,10,0), (0,0,10), (-10,-10,-10):
    // 0.1 (10,0,0) + 0.2 (0,10,0) + 0.3 (0,0,10) + 0.4 (-10,-10,-10)
    // = (1 - 4, 2 - 4, 3 - 4) = (-3, -2, -1).
    Skin s({0, 0, 0});
    Ref<m3g_group> b[4] = {s.bone(), s.bone(), s.bone(), s.bone()};
    for (int i = 0; i < 4; i++) s.add(b[i], i + 1, 0, 1);
    m3g_transformable_set_translation(tf(b[0]), 10, 0, 0);
    m3g_transformable_set_translation(tf(b[1]), 0, 10, 0);
    m3g_transformable_set_translation(tf(b[2]), 0, 0, 10);
    m3g_transformable_set_translation(tf(b[3]), -10, -10, -10);
    EXPECT_VEC_NEAR(s.positions(), 1e-5f, -3, -2, -1);
}

TEST_F(DeformTest, NonUniformScaleUsesTheInverseTransposeForNormals) {
    // Rest identity; now S(2, 1, 1). Position (1, 1, 0) -> (2, 1, 0).
    // (M B)^-T = S(0.5, 1, 1): normal (10, 10, 0) -> (5, 10, 0) (not renormalised).
    Skin s({1, 1, 0});
    Ref<m3g_vertex_array> n = shorts(3, {10, 10, 0});
    ASSERT_EQ(m3g_vertex_buffer_set_normals(s.vb, n), M3G_OK);
    Ref<m3g_group> b = s.bone();
    s.add(b, 1, 0, 1);
    m3g_transformable_set_scale(tf(b), 2, 1, 1);
    EXPECT_VEC_NEAR(s.positions(), 1e-5f, 2, 1, 0);
    EXPECT_VEC_NEAR(s.normals(), 1e-5f, 5, 10, 0);
}

TEST_F(DeformTest, MirroredBoneFlipsNormalsWithTheInverseTranspose) {
    // S(-1, 1, 1) is its own inverse transpose: normal (0, 0, 7) stays,
    // (7, 0, 0) -> (-7, 0, 0); the cofactor alone would give the opposite sign
    // (det = -1), so this pins the division by the determinant.
    Skin s({1, 0, 0, 0, 0, 1});
    Ref<m3g_vertex_array> n = shorts(3, {7, 0, 0, 0, 0, 7});
    ASSERT_EQ(m3g_vertex_buffer_set_normals(s.vb, n), M3G_OK);
    Ref<m3g_group> b = s.bone();
    s.add(b, 1, 0, 2);
    m3g_transformable_set_scale(tf(b), -1, 1, 1);
    EXPECT_VEC_NEAR(s.positions(), 1e-5f, -1, 0, 0, 0, 0, 1);
    EXPECT_VEC_NEAR(s.normals(), 1e-5f, -7, 0, 0, 0, 0, 7);
}

TEST_F(DeformTest, ScaleAndBiasApplyBeforeSkinning) {
    // v = 0.5 * raw + (1, 0, 0): raw (2, 4, 6) -> (2, 2, 3).
    // Rest: bone at (1, 0, 0), B = T(-1, 0, 0); now the bone turned Rz(90) in place:
    // M = T(1, 0, 0) Rz(90). M B v = T(1,0,0) Rz(90) (1, 2, 3) = T(1,0,0) (-2, 1, 3)
    // = (-1, 1, 3).
    Skin s({2, 4, 6}, 0.5f, {1, 0, 0});
    Ref<m3g_group> b = s.bone();
    m3g_transformable_set_translation(tf(b), 1, 0, 0);
    s.add(b, 1, 0, 1);
    ASSERT_EQ(m3g_transformable_set_orientation(tf(b), 90, 0, 0, 1), M3G_OK);
    EXPECT_VEC_NEAR(s.positions(), 1e-4f, -1, 1, 3);
}

TEST_F(DeformTest, BoneChain) {
    // arm at (1, 0, 0), hand below it at local (0, 1, 0): hand -> mesh at rest
    // T(1, 1, 0), B = T(-1, -1, 0). The arm turns Rz(90):
    // M = T(1,0,0) Rz(90) T(0,1,0).
    // Vertex (1, 1, 0): B -> (0,0,0); T(0,1,0) -> (0,1,0); Rz -> (-1,0,0); T -> (0,0,0).
    // Vertex (2, 1, 0): B -> (1,0,0); -> (1,1,0); -> (-1,1,0); -> (0,1,0).
    Skin s({1, 1, 0, 2, 1, 0});
    Ref<m3g_group> arm = s.bone();
    m3g_transformable_set_translation(tf(arm), 1, 0, 0);
    Ref<m3g_group> hand = s.bone(arm);
    m3g_transformable_set_translation(tf(hand), 0, 1, 0);
    s.add(hand, 1, 0, 2);
    ASSERT_EQ(m3g_transformable_set_orientation(tf(arm), 90, 0, 0, 1), M3G_OK);
    EXPECT_VEC_NEAR(s.positions(), 1e-4f, 0, 0, 0, 0, 1, 0);
}

TEST_F(DeformTest, SkeletonTransformCountsAndTheMeshTransformDoesNot) {
    // Skeleton at (0, 0, 5) at rest, bone identity below it: B = T(0, 0, -5).
    // The skeleton moves to (0, 0, 7): M = T(0, 0, 7), M B = T(0, 0, 2).
    // The mesh's own transform is the frame: changing it changes nothing here.
    Skin s({1, 1, 1});
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(s.skeleton.get()), 0, 0, 5);
    Ref<m3g_group> b = s.bone();
    s.add(b, 1, 0, 1);
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(s.skeleton.get()), 0, 0, 7);
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(s.mesh.get()), 50, 50, 50);
    EXPECT_VEC_NEAR(s.positions(), 1e-5f, 1, 1, 3);
}

TEST_F(DeformTest, VerticesWithoutBonesKeepTheirPosition) {
    // 4 vertices, scale 2, bias (0, 0, 1): v = (2x, 2y, 2z + 1).
    // Only vertex 1 has a bone (moved by (10, 0, 0)); vertex 0 (inside the weighted
    // range, no influence) and vertices 2, 3 (past it) keep their scaled position.
    Skin s({1, 0, 0, 2, 0, 0, 3, 0, 0, 4, 0, 0}, 2.0f, {0, 0, 1});
    Ref<m3g_vertex_array> n = bytes(3, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12});
    ASSERT_EQ(m3g_vertex_buffer_set_normals(s.vb, n), M3G_OK);
    Ref<m3g_group> b = s.bone();
    s.add(b, 1, 1, 1);
    m3g_transformable_set_translation(tf(b), 10, 0, 0);
    EXPECT_VEC_NEAR(s.positions(), 1e-5f, 2, 0, 1, 14, 0, 1, 6, 0, 1, 8, 0, 1);
    // A translation leaves normals alone; unweighted normals are the raw values.
    EXPECT_VEC_NEAR(s.normals(), 1e-5f, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12);
}

/* Raw component c of vertex k in the tail tests below, for component size 1
 * or 2: extremes and negative values, distinct per vertex. */
int tail_raw(int k, int c, int size) {
    const int big[3] = {-32768 + 8191 * k, 32767 - 4099 * k, (k % 2 ? -1 : 1) * (k + 1)};
    const int small[3] = {-128 + 31 * k, 127 - 29 * k, (k % 2 ? -1 : 1) * (k + 1)};
    return size == 2 ? big[c] : small[c];
}

Ref<m3g_vertex_array> tail_array(int n, int size) {
    Ref<m3g_vertex_array> a = make_va(n, 3, size);
    std::vector<int16_t> s16;
    std::vector<int8_t> s8;
    for (int k = 0; k < n; k++)
        for (int c = 0; c < 3; c++) {
            s16.push_back((int16_t)tail_raw(k, c, size));
            s8.push_back((int8_t)tail_raw(k, c, size));
        }
    if (size == 2)
        EXPECT_EQ(m3g_vertex_array_set_shorts(a, 0, n, s16.data(), 3 * n), M3G_OK);
    else
        EXPECT_EQ(m3g_vertex_array_set_bytes(a, 0, n, s8.data(), 3 * n), M3G_OK);
    return a;
}

TEST_F(DeformTest, EveryVertexCountAndTailIsSkinnedExactly) {
    // n = 1..9 vertices (the kernel treats the last one apart), the first m of
    // them with influences (m = n, n - 1, 1: the rest are past the weighted
    // range), 8- and 16-bit positions and normals, asked for together and
    // apart. Position scale 0.5, bias (1, 2, 3): v = 0.5 raw + (1, 2, 3).
    // Even vertices: bone a, now S(2, -1, 4) then T(10, 20, 30):
    //   (2 (0.5x + 1) + 10, -(0.5y + 2) + 20, 4 (0.5z + 3) + 30)
    //   = (x + 12, -0.5y + 18, 2z + 42);
    //   normals by S(2, -1, 4)^-T = S(0.5, -1, 0.25): (0.5x, -y, 0.25z).
    // Odd vertices: bone b, now T(-4, 8, 0): (0.5x - 3, 0.5y + 10, 0.5z + 3),
    //   normals unchanged.
    // Past the weighted range: (0.5x + 1, 0.5y + 2, 0.5z + 3), raw normals.
    // Every value is exact in float (halves of integers below 2^16).
    for (int n = 1; n <= 9; n++)
        for (int m : {n, n - 1, 1}) {
            if (m < 1)
                continue;
            for (int ps = 1; ps <= 2; ps++)
                for (int ns = 1; ns <= 2; ns++) {
                    SCOPED_TRACE(testing::Message() << "n " << n << " m " << m << " ps " << ps
                                                    << " ns " << ns);
                    Ref<m3g_vertex_array> pa = tail_array(n, ps), na = tail_array(n, ns);
                    Ref<m3g_vertex_buffer> vb = vb_with_positions(pa, 0.5f, {1, 2, 3});
                    ASSERT_EQ(m3g_vertex_buffer_set_normals(vb, na), M3G_OK);
                    Ref<m3g_triangle_strip_array> ib = make_tsa(0, {3});
                    Ref<m3g_group> skeleton = make_group(), a = make_group(), b = make_group();
                    ASSERT_EQ(m3g_group_add_child(skeleton, nd(a)), M3G_OK);
                    ASSERT_EQ(m3g_group_add_child(skeleton, nd(b)), M3G_OK);
                    m3g_index_buffer *i = ibuf(ib);
                    Ref<m3g_skinned_mesh> mesh;
                    ASSERT_EQ(m3g_skinned_mesh_create(vb, &i, 1, nullptr, 0, skeleton, mesh.out()),
                              M3G_OK);
                    for (int k = 0; k < m; k++)
                        ASSERT_EQ(m3g_skinned_mesh_add_transform(mesh, nd(k % 2 ? b : a), 1, k, 1),
                                  M3G_OK);
                    m3g_transformable_set_scale(tf(a), 2, -1, 4);
                    m3g_transformable_set_translation(tf(a), 10, 20, 30);
                    m3g_transformable_set_translation(tf(b), -4, 8, 0);
                    std::vector<float> want_p, want_n;
                    for (int k = 0; k < n; k++) {
                        const float x = (float)tail_raw(k, 0, ps), y = (float)tail_raw(k, 1, ps),
                                    z = (float)tail_raw(k, 2, ps);
                        const float nx = (float)tail_raw(k, 0, ns), ny = (float)tail_raw(k, 1, ns),
                                    nz = (float)tail_raw(k, 2, ns);
                        if (k >= m) {
                            want_p.insert(want_p.end(), {0.5f * x + 1, 0.5f * y + 2, 0.5f * z + 3});
                            want_n.insert(want_n.end(), {nx, ny, nz});
                        } else if (k % 2) {
                            want_p.insert(want_p.end(), {0.5f * x - 3, 0.5f * y + 10, 0.5f * z + 3});
                            want_n.insert(want_n.end(), {nx, ny, nz});
                        } else {
                            want_p.insert(want_p.end(), {x + 12, -0.5f * y + 18, 2 * z + 42});
                            want_n.insert(want_n.end(), {0.5f * nx, -ny, 0.25f * nz});
                        }
                    }
                    for (unsigned what : {M3G_MESH_POSITIONS | M3G_MESH_NORMALS,
                                          (unsigned)M3G_MESH_POSITIONS, (unsigned)M3G_MESH_NORMALS}) {
                        m3g_mesh_vertices v;
                        ASSERT_EQ(m3g_mesh_get_vertices(M3G_MESH(mesh.get()), what, &v), M3G_OK);
                        ASSERT_EQ(v.vertex_count, n);
                        if (what & M3G_MESH_POSITIONS) {
                            EXPECT_EQ(vec(v.positions, 3 * n), want_p) << "positions, what " << what;
                        }
                        if (what & M3G_MESH_NORMALS) {
                            EXPECT_EQ(vec(v.normals, 3 * n), want_n) << "normals, what " << what;
                        }
                    }
                }
        }
}

TEST_F(DeformTest, NoBonesAtAll) {
    Skin s({1, 2, 3}, 3.0f, {1, 1, 1});
    // (3 + 1, 6 + 1, 9 + 1)
    EXPECT_VEC_NEAR(s.positions(), 1e-6f, 4, 7, 10);
}

TEST_F(DeformTest, SkinningFollowsAnimation) {
    // A LINEAR TRANSLATION track on the bone, 0 -> (10, 0, 0) over [0, 100];
    // at t = 25 the bone is at (2.5, 0, 0), so vertex (1, 0, 0) -> (3.5, 0, 0).
    Skin s({1, 0, 0});
    Ref<m3g_group> b = s.bone();
    s.add(b, 1, 0, 1);
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_keyframe_sequence> seq = make_seq(2, 3, M3G_LINEAR);
    key(seq, 0, 0, {0, 0, 0});
    key(seq, 1, 100, {10, 0, 0});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(seq, 100), M3G_OK);
    Ref<m3g_animation_track> t = make_track(seq, M3G_TRANSLATION, c);
    ASSERT_EQ(m3g_object_add_animation_track(b.obj(), t), M3G_OK);
    ASSERT_EQ(m3g_object_animate(s.mesh.obj(), 25, nullptr), M3G_OK);
    EXPECT_VEC_NEAR(s.positions(), 1e-5f, 3.5f, 0, 0);
    ASSERT_EQ(m3g_object_animate(s.mesh.obj(), 100, nullptr), M3G_OK);
    EXPECT_VEC_NEAR(s.positions(), 1e-5f, 11, 0, 0);
}

TEST_F(DeformTest, BytePositionsAndNoAllocationOnceSized) {
    Ref<m3g_vertex_array> p = bytes(3, {-128, 127, 1});
    Ref<m3g_vertex_buffer> vb = vb_with_positions(p, 0.5f);
    Ref<m3g_triangle_strip_array> ib = make_tsa(0, {3});
    Ref<m3g_group> sk = make_group();
    m3g_index_buffer *i = ibuf(ib);
    Ref<m3g_skinned_mesh> m;
    ASSERT_EQ(m3g_skinned_mesh_create(vb, &i, 1, nullptr, 0, sk, m.out()), M3G_OK);
    ASSERT_EQ(m3g_skinned_mesh_add_transform(m, M3G_NODE(sk.get()), 1, 0, 1), M3G_OK);
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(sk.get()), 1, 1, 1);
    m3g_mesh_vertices v;
    ASSERT_EQ(m3g_mesh_get_vertices(M3G_MESH(m.get()), M3G_MESH_POSITIONS, &v), M3G_OK);
    // 0.5 * (-128, 127, 1) = (-64, 63.5, 0.5), then + (1, 1, 1)
    EXPECT_VEC_NEAR(vec(v.positions, 3), 1e-5f, -63, 64.5f, 1.5f);
    long blocks = live_blocks();
    for (int k = 0; k < 5; k++)
        ASSERT_EQ(m3g_mesh_get_vertices(M3G_MESH(m.get()), M3G_MESH_POSITIONS, &v), M3G_OK);
    EXPECT_EQ(live_blocks(), blocks);
    EXPECT_EQ(alloc_stats().fail_countdown, -1);
    fail_allocation_after(0); // any allocation now would fail the call
    EXPECT_EQ(m3g_mesh_get_vertices(M3G_MESH(m.get()), M3G_MESH_POSITIONS, &v), M3G_OK);
    stop_failing_allocations();
}

/* ---- morphing ---------------------------------------------------------------- */

struct Morph {
    Ref<m3g_vertex_buffer> base = make_vb();
    Ref<m3g_vertex_buffer> t1 = make_vb();
    Ref<m3g_vertex_buffer> t2 = make_vb();
    Ref<m3g_triangle_strip_array> ib = make_tsa(0, {3});
    Ref<m3g_morphing_mesh> mesh;
    void make() {
        m3g_vertex_buffer *ts[2] = {t1.get(), t2.get()};
        m3g_index_buffer *i = ibuf(ib);
        EXPECT_EQ(m3g_morphing_mesh_create(base, ts, 2, &i, 1, nullptr, 0, mesh.out()), M3G_OK);
    }
    void weights(float a, float b) {
        const float w[2] = {a, b};
        EXPECT_EQ(m3g_morphing_mesh_set_weights(mesh, w, 2), M3G_OK);
    }
    m3g_mesh_vertices get(unsigned what = M3G_MESH_ALL_VERTEX_DATA) {
        m3g_mesh_vertices v;
        EXPECT_EQ(m3g_mesh_get_vertices(M3G_MESH(mesh.get()), what, &v), M3G_OK);
        return v;
    }
};

TEST_F(DeformTest, MorphPositionsWithBaseScaleAndBias) {
    // Base (0, 0, 0), (10, 20, 30); T1 (10, 0, 0), (10, 20, 30); T2 (0, 4, 0), (0, 0, 0).
    // Base scale 2, bias (1, 1, 1); the targets' own scale 100 and bias are ignored.
    // Weights 0.5, 0.25: R = B + 0.5 (T1 - B) + 0.25 (T2 - B)
    //   v0: (0,0,0) + 0.5 (10,0,0) + 0.25 (0,4,0) = (5, 1, 0) -> 2R + 1 = (11, 3, 1)
    //   v1: (10,20,30) + 0 + 0.25 (-10,-20,-30) = (7.5, 15, 22.5) -> (16, 31, 46)
    Morph m;
    Ref<m3g_vertex_array> b = shorts(3, {0, 0, 0, 10, 20, 30});
    Ref<m3g_vertex_array> p1 = shorts(3, {10, 0, 0, 10, 20, 30});
    Ref<m3g_vertex_array> p2 = shorts(3, {0, 4, 0, 0, 0, 0});
    const float bias[3] = {1, 1, 1}, junk[3] = {-50, -50, -50};
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.base, b, 2.0f, bias, 3), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.t1, p1, 100.0f, junk, 3), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.t2, p2, 100.0f, junk, 3), M3G_OK);
    m.make();
    // Weights 0: R = B -> (1, 1, 1), (21, 41, 61).
    EXPECT_VEC_NEAR(vec(m.get().positions, 6), 1e-5f, 1, 1, 1, 21, 41, 61);
    m.weights(0.5f, 0.25f);
    EXPECT_VEC_NEAR(vec(m.get().positions, 6), 1e-4f, 11, 3, 1, 16, 31, 46);
}

TEST_F(DeformTest, MorphWeightsNeedNotSumToOne) {
    // Weights 2 and -1 on byte positions: B (1, 1, 1), T1 (2, 3, 4), T2 (0, 0, 0):
    // R = B + 2 (T1 - B) - (T2 - B) = (1,1,1) + (2,4,6) + (1,1,1) = (4, 6, 8).
    Morph m;
    Ref<m3g_vertex_array> b = bytes(3, {1, 1, 1});
    Ref<m3g_vertex_array> p1 = bytes(3, {2, 3, 4});
    Ref<m3g_vertex_array> p2 = bytes(3, {0, 0, 0});
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.base, b, 1, nullptr, 0), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.t1, p1, 1, nullptr, 0), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.t2, p2, 1, nullptr, 0), M3G_OK);
    m.make();
    m.weights(2.0f, -1.0f);
    EXPECT_VEC_NEAR(vec(m.get().positions, 3), 1e-5f, 4, 6, 8);
}

TEST_F(DeformTest, MorphNormalsColorsTexCoordsAndDefaultColor) {
    // One vertex. Weights 0.5 and 0.5 (R = 0.5 T1 + 0.5 T2 when they sum to 1).
    // normals: T1 (100, 0, 0), T2 (0, 100, 0) -> (50, 50, 0), raw units.
    // colors (RGBA bytes, unsigned): B (0,0,0,0), T1 (255, 0, 0, 255),
    //   T2 (255, 255, 0, 0) -> (255, 127.5, 0, 127.5) / 255 = (1, 0.5, 0, 0.5).
    // tex coords unit 0 (2 components, base scale 0.5, bias (1, 0)):
    //   T1 (4, 8), T2 (0, 0) -> R (2, 4) -> (0.5*2 + 1, 0.5*4) = (2, 2).
    // default colors: B 0xFF000000 (A 255, RGB 0), T1 0xFFFFFFFF, T2 0x00000000:
    //   each channel B + 0.5 (T1 - B) + 0.5 (T2 - B):
    //   RGB 0 + 0.5*255 + 0 = 127.5 -> 0.5; A 255 + 0 + 0.5*(-255) = 127.5 -> 0.5.
    Morph m;
    Ref<m3g_vertex_array> bp = shorts(3, {0, 0, 0});
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.base, bp, 1, nullptr, 0), M3G_OK);
    Ref<m3g_vertex_array> bn = bytes(3, {0, 0, 0}), n1 = bytes(3, {100, 0, 0}),
                          n2 = bytes(3, {0, 100, 0});
    Ref<m3g_vertex_array> bc = bytes(4, {0, 0, 0, 0}), c1 = bytes(4, {255, 0, 0, 255}),
                          c2 = bytes(4, {255, 255, 0, 0});
    Ref<m3g_vertex_array> bt = shorts(2, {0, 0}), tt1 = shorts(2, {4, 8}), tt2 = shorts(2, {0, 0});
    ASSERT_EQ(m3g_vertex_buffer_set_normals(m.base, bn), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_normals(m.t1, n1), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_normals(m.t2, n2), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_colors(m.base, bc), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_colors(m.t1, c1), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_colors(m.t2, c2), M3G_OK);
    const float tb[2] = {1, 0};
    ASSERT_EQ(m3g_vertex_buffer_set_tex_coords(m.base, 0, bt, 0.5f, tb, 2), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_tex_coords(m.t1, 0, tt1, 9, nullptr, 0), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_tex_coords(m.t2, 0, tt2, 9, nullptr, 0), M3G_OK);
    m3g_vertex_buffer_set_default_color(m.base, 0xFF000000u);
    m3g_vertex_buffer_set_default_color(m.t1, 0xFFFFFFFFu);
    m3g_vertex_buffer_set_default_color(m.t2, 0x00000000u);
    m.make();
    m.weights(0.5f, 0.5f);
    m3g_mesh_vertices v = m.get();
    EXPECT_VEC_NEAR(vec(v.positions, 3), 0.0f, 0, 0, 0); // targets have none: the base's
    EXPECT_VEC_NEAR(vec(v.normals, 3), 1e-5f, 50, 50, 0);
    EXPECT_VEC_NEAR(vec(v.colors, 4), 1e-5f, 1, 0.5f, 0, 0.5f);
    ASSERT_EQ(v.tex_coord_components[0], 2);
    EXPECT_VEC_NEAR(vec(v.tex_coords[0], 2), 1e-5f, 2, 2);
    EXPECT_EQ(v.tex_coords[1], nullptr);
    EXPECT_VEC_NEAR(std::vector<float>(v.default_color, v.default_color + 4), 1e-5f, 0.5f, 0.5f,
                    0.5f, 0.5f);
}

TEST_F(DeformTest, MorphedColorsClampAndRgbGetsAlphaOne) {
    // RGB colors: B (100, 200, 0), T1 (200, 0, 50), weight 2 on T1, 0 on T2:
    // R = B + 2 (T1 - B) = (300, -200, 100) -> /255 clamped: (1, 0, 100/255); alpha 1.
    // Default color: B 0xFF808080, T1 0xFFFFFFFF: 128 + 2 * 127 = 382 -> 1 (clamped).
    Morph m;
    Ref<m3g_vertex_array> bc = bytes(3, {100, 200, 0}), c1 = bytes(3, {200, 0, 50}),
                          c2 = bytes(3, {0, 0, 0});
    ASSERT_EQ(m3g_vertex_buffer_set_colors(m.base, bc), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_colors(m.t1, c1), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_colors(m.t2, c2), M3G_OK);
    m3g_vertex_buffer_set_default_color(m.base, 0xFF808080u);
    m3g_vertex_buffer_set_default_color(m.t1, 0xFFFFFFFFu);
    m.make();
    m.weights(2.0f, 0.0f);
    m3g_mesh_vertices v = m.get();
    EXPECT_VEC_NEAR(vec(v.colors, 4), 1e-5f, 1, 0, 100.0f / 255.0f, 1);
    EXPECT_VEC_NEAR(std::vector<float>(v.default_color, v.default_color + 4), 1e-5f, 1, 1, 1, 1);
}

TEST_F(DeformTest, MorphFollowsTheAnimatedWeights) {
    // MORPH_WEIGHTS (0.5) on two targets: the missing second weight is 0.
    // B (0, 0, 0), T1 (8, 0, 0), T2 (0, 8, 0) -> R = 0.5 (8, 0, 0) = (4, 0, 0).
    Morph m;
    Ref<m3g_vertex_array> b = shorts(3, {0, 0, 0}), p1 = shorts(3, {8, 0, 0}),
                          p2 = shorts(3, {0, 8, 0});
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.base, b, 1, nullptr, 0), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.t1, p1, 1, nullptr, 0), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.t2, p2, 1, nullptr, 0), M3G_OK);
    m.make();
    m.weights(1.0f, 1.0f);
    Ref<m3g_animation_controller> c = make_controller();
    hold(m.mesh.obj(), M3G_MORPH_WEIGHTS, {0.5f}, c);
    ASSERT_EQ(m3g_object_animate(m.mesh.obj(), 0, nullptr), M3G_OK);
    EXPECT_VEC_NEAR(vec(m.get().positions, 3), 1e-5f, 4, 0, 0);
}

TEST_F(DeformTest, MorphIncompatibleTargetsAreAnInvalidState) {
    Morph m;
    Ref<m3g_vertex_array> b = shorts(3, {0, 0, 0}), p1 = shorts(3, {1, 1, 1});
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.base, b, 1, nullptr, 0), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.t1, p1, 1, nullptr, 0), M3G_OK);
    m.make(); // t2 has no positions while t1 has: not all targets alike
    m3g_mesh_vertices v;
    EXPECT_EQ(m3g_mesh_get_vertices(M3G_MESH(m.mesh.get()), M3G_MESH_POSITIONS, &v),
              M3G_INVALID_OPERATION);
    EXPECT_EQ(v.positions, nullptr);
    // Even asking for something else: the state is checked as a whole.
    EXPECT_EQ(m3g_mesh_get_vertices(M3G_MESH(m.mesh.get()), M3G_MESH_COLORS, &v),
              M3G_INVALID_OPERATION);
    // A different component size.
    Ref<m3g_vertex_array> p2b = bytes(3, {1, 1, 1});
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.t2, p2b, 1, nullptr, 0), M3G_OK);
    EXPECT_EQ(m3g_mesh_get_vertices(M3G_MESH(m.mesh.get()), M3G_MESH_POSITIONS, &v),
              M3G_INVALID_OPERATION);
    // A different vertex count.
    Ref<m3g_vertex_array> p2n = shorts(3, {1, 1, 1, 2, 2, 2});
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.t2, p2n, 1, nullptr, 0), M3G_OK);
    EXPECT_EQ(m3g_mesh_get_vertices(M3G_MESH(m.mesh.get()), M3G_MESH_POSITIONS, &v),
              M3G_INVALID_OPERATION);
    // Compatible now.
    Ref<m3g_vertex_array> p2 = shorts(3, {2, 2, 2});
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.t2, p2, 1, nullptr, 0), M3G_OK);
    ASSERT_EQ(m3g_mesh_get_vertices(M3G_MESH(m.mesh.get()), M3G_MESH_POSITIONS, &v), M3G_OK);
    // A target array the base lacks.
    Ref<m3g_vertex_array> n = bytes(3, {1, 0, 0});
    ASSERT_EQ(m3g_vertex_buffer_set_normals(m.t1, n), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_normals(m.t2, n), M3G_OK);
    EXPECT_EQ(m3g_mesh_get_vertices(M3G_MESH(m.mesh.get()), M3G_MESH_POSITIONS, &v),
              M3G_INVALID_OPERATION);
}

TEST_F(DeformTest, MorphTargetsMissingAnArrayUseTheBase) {
    // Base has positions and normals; targets only positions: normals are the base's.
    Morph m;
    Ref<m3g_vertex_array> b = shorts(3, {0, 0, 0}), p = shorts(3, {2, 2, 2});
    Ref<m3g_vertex_array> n = bytes(3, {0, 0, 127});
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.base, b, 1, nullptr, 0), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_normals(m.base, n), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.t1, p, 1, nullptr, 0), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_positions(m.t2, p, 1, nullptr, 0), M3G_OK);
    m.make();
    m.weights(0.25f, 0.25f);
    m3g_mesh_vertices v = m.get();
    // 0.25 * 2 + 0.25 * 2 = 1 per component
    EXPECT_VEC_NEAR(vec(v.positions, 3), 1e-6f, 1, 1, 1);
    EXPECT_VEC_NEAR(vec(v.normals, 3), 0.0f, 0, 0, 127);
}

} // namespace
