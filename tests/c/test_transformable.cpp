/*
 * Transformable (spec semantics §5.1; include/m3g/transformable.h), tested on
 * Group and World, the Transformables this C API can create.
 */
#include "m3g_test_util.h"

using namespace m3gtest;

namespace {

class TransformableTest : public M3GTest {};

const float kS = 0.70710678f; /* sin 45 = cos 45 */
const float kInv3 = 0.57735027f; /* 1/sqrt(3) */

m3g_transformable *tf(m3g_group *g) { return m3g_as_transformable(M3G_OBJECT(g)); }

TEST_F(TransformableTest, CastHelper) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_world> w = make_world();
    Ref<m3g_keyframe_sequence> ks = make_seq(1, 3, M3G_LINEAR);
    Ref<m3g_animation_controller> c = make_controller();
    EXPECT_EQ((void *)m3g_as_transformable(g.obj()), (void *)g.get());
    EXPECT_EQ((void *)m3g_as_transformable(w.obj()), (void *)w.get());
    EXPECT_EQ(m3g_as_transformable(ks.obj()), nullptr);
    EXPECT_EQ(m3g_as_transformable(c.obj()), nullptr);
}

TEST_F(TransformableTest, Defaults) {
    Ref<m3g_group> g = make_group();
    EXPECT_VEC_NEAR(translation(g.obj()), 0.0f, 0, 0, 0);
    EXPECT_VEC_NEAR(scale_of(g.obj()), 0.0f, 1, 1, 1);
    EXPECT_VEC_NEAR(orientation(g.obj()), kEps, 0, 0, 0, 1);
    float q[4] = {-1, -1, -1, -1};
    m3g_transformable_get_orientation_quat(tf(g), q);
    EXPECT_VEC_NEAR(std::vector<float>(q, q + 4), kEps, 0, 0, 0, 1);
    m3g_transform m;
    ASSERT_EQ(m3g_transformable_get_transform(tf(g), &m), M3G_OK);
    EXPECT_MAT_NEAR(m, 0.0f, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
    ASSERT_EQ(m3g_transformable_get_composite_transform(tf(g), &m), M3G_OK);
    EXPECT_MAT_NEAR(m, kEps, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
}

TEST_F(TransformableTest, TranslationSetAndAdd) {
    Ref<m3g_group> g = make_group();
    m3g_transformable_set_translation(tf(g), 1, 2, 3);
    EXPECT_VEC_NEAR(translation(g.obj()), 0.0f, 1, 2, 3);
    // translate adds: (1,2,3) + (1,-1,0.5) = (2,1,3.5)
    m3g_transformable_translate(tf(g), 1, -1, 0.5f);
    EXPECT_VEC_NEAR(translation(g.obj()), kEps, 2, 1, 3.5f);
}

TEST_F(TransformableTest, ScaleSetAndMultiply) {
    Ref<m3g_group> g = make_group();
    m3g_transformable_set_scale(tf(g), 2, 3, 4);
    EXPECT_VEC_NEAR(scale_of(g.obj()), 0.0f, 2, 3, 4);
    // scale multiplies: (2,3,4) * (2,0.5,-1) = (4,1.5,-4)
    m3g_transformable_scale(tf(g), 2, 0.5f, -1);
    EXPECT_VEC_NEAR(scale_of(g.obj()), kEps, 4, 1.5f, -4);
}

TEST_F(TransformableTest, GetterErrors) {
    Ref<m3g_group> g = make_group();
    float out[4] = {-1, -1, -1, -1};
    EXPECT_EQ(m3g_transformable_get_translation(tf(g), nullptr, 3), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_transformable_get_translation(tf(g), out, 2), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_transformable_get_scale(tf(g), nullptr, 3), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_transformable_get_scale(tf(g), out, 2), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_transformable_get_orientation(tf(g), nullptr, 4), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_transformable_get_orientation(tf(g), out, 3), M3G_INVALID_VALUE);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(out[i], -1.0f) << "written on error at " << i;
    EXPECT_EQ(m3g_transformable_get_transform(tf(g), nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_transformable_get_composite_transform(tf(g), nullptr), M3G_NULL_POINTER);
    // a longer array is fine
    float big[6] = {-1, -1, -1, -1, -1, -1};
    EXPECT_EQ(m3g_transformable_get_translation(tf(g), big, 6), M3G_OK);
    EXPECT_EQ(big[0], 0.0f);
}

TEST_F(TransformableTest, SetOrientationAndReadBack) {
    Ref<m3g_group> g = make_group();
    ASSERT_EQ(m3g_transformable_set_orientation(tf(g), 90, 0, 0, 1), M3G_OK);
    // q = (axis * sin(45), cos(45))
    float q[4];
    m3g_transformable_get_orientation_quat(tf(g), q);
    EXPECT_VEC_NEAR(std::vector<float>(q, q + 4), kEps, 0, 0, kS, kS);
    EXPECT_VEC_NEAR(orientation(g.obj()), kEps, 90, 0, 0, 1);
}

TEST_F(TransformableTest, SetOrientationNormalisesAxis) {
    Ref<m3g_group> g = make_group();
    ASSERT_EQ(m3g_transformable_set_orientation(tf(g), 90, 3, 0, 0), M3G_OK);
    EXPECT_VEC_NEAR(orientation(g.obj()), kEps, 90, 1, 0, 0);
    // 60 degrees about (1,1,1): q = (sin30/sqrt3 * (1,1,1), cos30)
    ASSERT_EQ(m3g_transformable_set_orientation(tf(g), 60, 2, 2, 2), M3G_OK);
    float q[4];
    m3g_transformable_get_orientation_quat(tf(g), q);
    EXPECT_VEC_NEAR(std::vector<float>(q, q + 4), kEps, 0.5f * kInv3, 0.5f * kInv3,
                    0.5f * kInv3, 0.8660254f);
    EXPECT_VEC_NEAR(orientation(g.obj()), kEps, 60, kInv3, kInv3, kInv3);
}

TEST_F(TransformableTest, GetOrientationIsTwoAcosW) {
    Ref<m3g_group> g = make_group();
    // 270 about +z: q = (0,0,sin135,cos135) = (0,0,0.7071,-0.7071);
    // angle = 2 acos(-0.7071) = 270, axis = v / sin(135) = (0,0,1).
    ASSERT_EQ(m3g_transformable_set_orientation(tf(g), 270, 0, 0, 1), M3G_OK);
    EXPECT_VEC_NEAR(orientation(g.obj()), 1e-3f, 270, 0, 0, 1);
    // -90 about +z: q = (0,0,-0.7071,0.7071); angle = 2 acos(0.7071) = 90, axis (0,0,-1).
    ASSERT_EQ(m3g_transformable_set_orientation(tf(g), -90, 0, 0, 1), M3G_OK);
    EXPECT_VEC_NEAR(orientation(g.obj()), 1e-3f, 90, 0, 0, -1);
}

TEST_F(TransformableTest, AngleZeroReportsZAxis) {
    Ref<m3g_group> g = make_group();
    ASSERT_EQ(m3g_transformable_set_orientation(tf(g), 30, 1, 0, 0), M3G_OK);
    ASSERT_EQ(m3g_transformable_set_orientation(tf(g), 0, 1, 0, 0), M3G_OK);
    EXPECT_VEC_NEAR(orientation(g.obj()), kEps, 0, 0, 0, 1);
    // angle 0 with a zero axis is allowed (identity)
    ASSERT_EQ(m3g_transformable_set_orientation(tf(g), 30, 1, 0, 0), M3G_OK);
    ASSERT_EQ(m3g_transformable_set_orientation(tf(g), 0, 0, 0, 0), M3G_OK);
    EXPECT_VEC_NEAR(orientation(g.obj()), kEps, 0, 0, 0, 1);
}

TEST_F(TransformableTest, ZeroAxisIsAnError) {
    Ref<m3g_group> g = make_group();
    ASSERT_EQ(m3g_transformable_set_orientation(tf(g), 90, 0, 0, 1), M3G_OK);
    EXPECT_EQ(m3g_transformable_set_orientation(tf(g), 45, 0, 0, 0), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_transformable_post_rotate(tf(g), 45, 0, 0, 0), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_transformable_pre_rotate(tf(g), -45, 0, 0, 0), M3G_INVALID_VALUE);
    // unchanged by the failed calls
    EXPECT_VEC_NEAR(orientation(g.obj()), kEps, 90, 0, 0, 1);
    // angle 0: no error, no change
    EXPECT_EQ(m3g_transformable_post_rotate(tf(g), 0, 0, 0, 0), M3G_OK);
    EXPECT_EQ(m3g_transformable_pre_rotate(tf(g), 0, 0, 0, 0), M3G_OK);
    EXPECT_VEC_NEAR(orientation(g.obj()), kEps, 90, 0, 0, 1);
}

TEST_F(TransformableTest, PostRotateIsRTimesRnew) {
    // R = Rx(90), then postRotate(Rz(90)): R <- Rx Rz.
    // (Rx Rz) x = Rx (Rz x) = Rx y = z.
    // Quaternion: qx (x) qz with qx = (s,0,0,s), qz = (0,0,s,s):
    // w = s*s = 0.5; v = s(0,0,s) + s(s,0,0) + (s,0,0)x(0,0,s) = (0.5,0,0.5) + (0,-0.5,0)
    // -> (0.5,-0.5,0.5,0.5): 120 degrees about (1,-1,1)/sqrt3.
    Ref<m3g_group> g = make_group();
    ASSERT_EQ(m3g_transformable_set_orientation(tf(g), 90, 1, 0, 0), M3G_OK);
    ASSERT_EQ(m3g_transformable_post_rotate(tf(g), 90, 0, 0, 1), M3G_OK);
    m3g_transform c;
    ASSERT_EQ(m3g_transformable_get_composite_transform(tf(g), &c), M3G_OK);
    EXPECT_VEC_NEAR(apply(c, 1, 0, 0, 0), kEps, 0, 0, 1, 0);
    float q[4];
    m3g_transformable_get_orientation_quat(tf(g), q);
    EXPECT_VEC_NEAR(std::vector<float>(q, q + 4), kEps, 0.5f, -0.5f, 0.5f, 0.5f);
    EXPECT_VEC_NEAR(orientation(g.obj()), 1e-3f, 120, kInv3, -kInv3, kInv3);
}

TEST_F(TransformableTest, PreRotateIsRnewTimesR) {
    // R = Rx(90), then preRotate(Rz(90)): R <- Rz Rx.
    // (Rz Rx) x = Rz x = y.
    // qz (x) qx: w = 0.5; v = s(s,0,0) + s(0,0,s) + (0,0,s)x(s,0,0) = (0.5,0,0.5) + (0,0.5,0)
    // -> (0.5,0.5,0.5,0.5): 120 degrees about (1,1,1)/sqrt3.
    Ref<m3g_group> g = make_group();
    ASSERT_EQ(m3g_transformable_set_orientation(tf(g), 90, 1, 0, 0), M3G_OK);
    ASSERT_EQ(m3g_transformable_pre_rotate(tf(g), 90, 0, 0, 1), M3G_OK);
    m3g_transform c;
    ASSERT_EQ(m3g_transformable_get_composite_transform(tf(g), &c), M3G_OK);
    EXPECT_VEC_NEAR(apply(c, 1, 0, 0, 0), kEps, 0, 1, 0, 0);
    float q[4];
    m3g_transformable_get_orientation_quat(tf(g), q);
    EXPECT_VEC_NEAR(std::vector<float>(q, q + 4), kEps, 0.5f, 0.5f, 0.5f, 0.5f);
    EXPECT_VEC_NEAR(orientation(g.obj()), 1e-3f, 120, kInv3, kInv3, kInv3);
}

TEST_F(TransformableTest, RotationsAccumulate) {
    // Three post-rotations of 30 degrees about y = 90 about y; a non-unit axis is normalised.
    Ref<m3g_group> g = make_group();
    for (int i = 0; i < 3; ++i) ASSERT_EQ(m3g_transformable_post_rotate(tf(g), 30, 0, 7, 0), M3G_OK);
    EXPECT_VEC_NEAR(orientation(g.obj()), 1e-3f, 90, 0, 1, 0);
}

TEST_F(TransformableTest, CompositeIsTRSM) {
    // T = (1,2,3), R = Rz(90), S = (2,3,4), M = translation (1,0,0).
    // R S = [[0,-1,0],[1,0,0],[0,0,1]] diag(2,3,4) = [[0,-3,0],[2,0,0],[0,0,4]];
    // (R S) M: translation column = R S (1,0,0) = (0,2,0); plus T -> (1,4,3).
    // Composite rows: [0,-3,0,1], [2,0,0,4], [0,0,4,3], [0,0,0,1].
    // Point (1,1,1): M -> (2,1,1), S -> (4,3,4), R -> (-3,4,4), T -> (-2,6,7).
    // (Any other order gives a different matrix: S and R do not commute with a
    // non-uniform S, and M/T do not commute with R or S.)
    Ref<m3g_group> g = make_group();
    m3g_transformable_set_translation(tf(g), 1, 2, 3);
    ASSERT_EQ(m3g_transformable_set_orientation(tf(g), 90, 0, 0, 1), M3G_OK);
    m3g_transformable_set_scale(tf(g), 2, 3, 4);
    m3g_transform m = from_rows({1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    ASSERT_EQ(m3g_transformable_set_transform(tf(g), &m), M3G_OK);
    m3g_transform c;
    ASSERT_EQ(m3g_transformable_get_composite_transform(tf(g), &c), M3G_OK);
    EXPECT_MAT_NEAR(c, kEps, 0, -3, 0, 1, 2, 0, 0, 4, 0, 0, 4, 3, 0, 0, 0, 1);
    EXPECT_VEC_NEAR(apply(c, 1, 1, 1, 1), kEps, -2, 6, 7, 1);
}

TEST_F(TransformableTest, CompositeWithRotatingM) {
    // S = (2,1,1), M = Rz(90): S M maps x -> S (0,1,0) = (0,1,0) and y -> S (-1,0,0) = (-2,0,0).
    // (M S would map x -> M (2,0,0) = (0,2,0).)
    Ref<m3g_group> g = make_group();
    m3g_transformable_set_scale(tf(g), 2, 1, 1);
    m3g_transform m = from_rows({0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    ASSERT_EQ(m3g_transformable_set_transform(tf(g), &m), M3G_OK);
    m3g_transform c;
    ASSERT_EQ(m3g_transformable_get_composite_transform(tf(g), &c), M3G_OK);
    EXPECT_VEC_NEAR(apply(c, 1, 0, 0, 0), kEps, 0, 1, 0, 0);
    EXPECT_VEC_NEAR(apply(c, 0, 1, 0, 0), kEps, -2, 0, 0, 0);
}

TEST_F(TransformableTest, GetTransformReturnsMOnly) {
    Ref<m3g_group> g = make_group();
    m3g_transformable_set_translation(tf(g), 5, 5, 5);
    m3g_transform m = from_rows({1, 2, 0, 4, 0, 1, 0, 5, 0, 3, 1, 6, 0, 0, 0, 1});
    ASSERT_EQ(m3g_transformable_set_transform(tf(g), &m), M3G_OK);
    m3g_transform out;
    ASSERT_EQ(m3g_transformable_get_transform(tf(g), &out), M3G_OK);
    EXPECT_MAT_NEAR(out, 0.0f, 1, 2, 0, 4, 0, 1, 0, 5, 0, 3, 1, 6, 0, 0, 0, 1);
    // the stored matrix is a copy: changing ours later changes nothing
    m3g_transform_set_identity(&m);
    ASSERT_EQ(m3g_transformable_get_transform(tf(g), &out), M3G_OK);
    EXPECT_MAT_NEAR(out, 0.0f, 1, 2, 0, 4, 0, 1, 0, 5, 0, 3, 1, 6, 0, 0, 0, 1);
}

TEST_F(TransformableTest, SetTransformNullResets) {
    Ref<m3g_group> g = make_group();
    m3g_transform m = from_rows({2, 0, 0, 1, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1});
    ASSERT_EQ(m3g_transformable_set_transform(tf(g), &m), M3G_OK);
    ASSERT_EQ(m3g_transformable_set_transform(tf(g), nullptr), M3G_OK);
    m3g_transform out;
    ASSERT_EQ(m3g_transformable_get_transform(tf(g), &out), M3G_OK);
    EXPECT_MAT_NEAR(out, 0.0f, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
}

TEST_F(TransformableTest, NodeBottomRowRule) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_world> w = make_world();
    m3g_transform good = from_rows({1, 2, 3, 4, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    ASSERT_EQ(m3g_transformable_set_transform(tf(g), &good), M3G_OK);

    const float bad_rows[][4] = {{0, 0, 0, 2}, {0, 0, 1, 1}, {1, 0, 0, 1}, {0, 0, 0, 0}};
    for (const auto &row : bad_rows) {
        m3g_transform bad = from_rows({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, row[0], row[1],
                                       row[2], row[3]});
        EXPECT_EQ(m3g_transformable_set_transform(tf(g), &bad), M3G_INVALID_VALUE)
            << row[0] << " " << row[1] << " " << row[2] << " " << row[3];
        EXPECT_EQ(m3g_transformable_set_transform(m3g_as_transformable(w.obj()), &bad),
                  M3G_INVALID_VALUE);
    }
    // M is unchanged by the refused calls
    m3g_transform out;
    ASSERT_EQ(m3g_transformable_get_transform(tf(g), &out), M3G_OK);
    EXPECT_MAT_NEAR(out, 0.0f, 1, 2, 3, 4, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
}

TEST_F(TransformableTest, ComponentsAreIndependent) {
    Ref<m3g_group> g = make_group();
    m3g_transformable_set_translation(tf(g), 1, 2, 3);
    m3g_transformable_set_scale(tf(g), 4, 5, 6);
    ASSERT_EQ(m3g_transformable_set_orientation(tf(g), 90, 0, 1, 0), M3G_OK);
    m3g_transformable_translate(tf(g), 1, 1, 1);
    // translate does not rotate or scale the offset
    EXPECT_VEC_NEAR(translation(g.obj()), kEps, 2, 3, 4);
    EXPECT_VEC_NEAR(scale_of(g.obj()), kEps, 4, 5, 6);
    EXPECT_VEC_NEAR(orientation(g.obj()), 1e-3f, 90, 0, 1, 0);
}

} // namespace
