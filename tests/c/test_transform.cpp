/*
 * Transform (spec semantics §5.2; include/m3g/transform.h).
 * Matrices are written row-major (as Transform.get returns them); every
 * expected matrix is computed by hand in the comment next to it.
 */
#include "m3g_test_util.h"

using namespace m3gtest;

namespace {

class TransformTest : public M3GTest {};

/* A = rows 1..16 (rank 2, so singular). */
m3g_transform matA() {
    return from_rows({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16});
}

TEST_F(TransformTest, SetIdentity) {
    m3g_transform t;
    for (int i = 0; i < 16; ++i) t.m[i] = 42.0f;
    m3g_transform_set_identity(&t);
    EXPECT_MAT_NEAR(t, 0.0f, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
}

TEST_F(TransformTest, RowMajorGetSetRoundTrip) {
    m3g_transform t = matA();
    EXPECT_MAT_NEAR(t, 0.0f, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
}

TEST_F(TransformTest, StructIsColumnMajor) {
    // Header: element (row r, column c) is m[4*c + r].
    m3g_transform t = matA();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            EXPECT_EQ(t.m[4 * c + r], (float)(4 * r + c + 1)) << "row " << r << " col " << c;
    // e.g. m[1] is row 1 col 0 = 5, m[4] is row 0 col 1 = 2
    EXPECT_EQ(t.m[1], 5.0f);
    EXPECT_EQ(t.m[4], 2.0f);
}

TEST_F(TransformTest, SetCopies) {
    m3g_transform a = matA();
    m3g_transform b;
    m3g_transform_set_identity(&b);
    m3g_transform_set(&b, &a);
    EXPECT_MAT_NEAR(b, 0.0f, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
}

TEST_F(TransformTest, SetMatrixErrors) {
    m3g_transform t = matA();
    EXPECT_EQ(m3g_transform_set_matrix(&t, nullptr, 16), M3G_NULL_POINTER);
    float short15[15];
    for (int i = 0; i < 15; ++i) short15[i] = 0.0f;
    EXPECT_EQ(m3g_transform_set_matrix(&t, short15, 15), M3G_INVALID_VALUE);
    // unchanged after the errors
    EXPECT_MAT_NEAR(t, 0.0f, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
    // extra elements are fine: only the first 16 are read
    float longer[20];
    for (int i = 0; i < 20; ++i) longer[i] = (float)(100 + i);
    EXPECT_EQ(m3g_transform_set_matrix(&t, longer, 20), M3G_OK);
    EXPECT_MAT_NEAR(t, 0.0f, 100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112,
                    113, 114, 115);
}

TEST_F(TransformTest, GetErrors) {
    m3g_transform t = matA();
    EXPECT_EQ(m3g_transform_get(&t, nullptr, 16), M3G_NULL_POINTER);
    float out[16];
    for (int i = 0; i < 16; ++i) out[i] = -1.0f;
    EXPECT_EQ(m3g_transform_get(&t, out, 15), M3G_INVALID_VALUE);
    for (int i = 0; i < 16; ++i) EXPECT_EQ(out[i], -1.0f) << "written on error at " << i;
}

TEST_F(TransformTest, InvertScaleTranslate) {
    // M = T(1,2,3) S(2,4,8): x' = 2x + 1 ... so x = (x' - 1) / 2, y = (y' - 2) / 4,
    // z = (z' - 3) / 8.
    m3g_transform t = from_rows({2, 0, 0, 1, 0, 4, 0, 2, 0, 0, 8, 3, 0, 0, 0, 1});
    ASSERT_EQ(m3g_transform_invert(&t), M3G_OK);
    EXPECT_MAT_NEAR(t, kEps, 0.5f, 0, 0, -0.5f, 0, 0.25f, 0, -0.5f, 0, 0, 0.125f, -0.375f, 0, 0,
                    0, 1);
}

TEST_F(TransformTest, InvertRotationTranslation) {
    // M = T(1,0,0) Rz(90): inverse = Rz(-90) T(-1,0,0) = [R^T | -R^T t],
    // R^T = [[0,1,0],[-1,0,0],[0,0,1]], -R^T (1,0,0) = (0,1,0).
    m3g_transform t = from_rows({0, -1, 0, 1, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    ASSERT_EQ(m3g_transform_invert(&t), M3G_OK);
    EXPECT_MAT_NEAR(t, kEps, 0, 1, 0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 1);
}

TEST_F(TransformTest, InvertGeneralProjective) {
    // Not affine: w' = z + w. Inverse: w = w' - z', x = x'/2.
    // Check M * Inv: row3(M) = (0,0,1,1); col2(Inv) = (0,0,1,-1) -> 0; col3(Inv) = (0,0,0,1) -> 1.
    m3g_transform t = from_rows({2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1});
    ASSERT_EQ(m3g_transform_invert(&t), M3G_OK);
    EXPECT_MAT_NEAR(t, kEps, 0.5f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -1, 1);
}

TEST_F(TransformTest, InvertTwiceGivesBack) {
    m3g_transform t = from_rows({1, 2, 0, 3, 0, 1, 4, 0, 5, 0, 1, 6, 0, 0, 0, 1});
    // det of the 3x3 part = 1*(1*1-4*0) - 2*(0*1-4*5) + 0 = 1 + 40 = 41 != 0
    ASSERT_EQ(m3g_transform_invert(&t), M3G_OK);
    ASSERT_EQ(m3g_transform_invert(&t), M3G_OK);
    EXPECT_MAT_NEAR(t, 1e-3f, 1, 2, 0, 3, 0, 1, 4, 0, 5, 0, 1, 6, 0, 0, 0, 1);
}

TEST_F(TransformTest, InvertSingularIsArithmeticAndLeavesUnchanged) {
    m3g_transform zero = from_rows({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
    EXPECT_EQ(m3g_transform_invert(&zero), M3G_ARITHMETIC);
    EXPECT_MAT_NEAR(zero, 0.0f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);

    // Row 1 = 2 * row 0: rank 3.
    m3g_transform rank3 = from_rows({1, 2, 3, 4, 2, 4, 6, 8, 0, 0, 1, 0, 0, 0, 0, 1});
    EXPECT_EQ(m3g_transform_invert(&rank3), M3G_ARITHMETIC);
    EXPECT_MAT_NEAR(rank3, 0.0f, 1, 2, 3, 4, 2, 4, 6, 8, 0, 0, 1, 0, 0, 0, 0, 1);

    // 1..16 has rank 2.
    m3g_transform a = matA();
    EXPECT_EQ(m3g_transform_invert(&a), M3G_ARITHMETIC);
    EXPECT_MAT_NEAR(a, 0.0f, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
}

TEST_F(TransformTest, Transpose) {
    m3g_transform t = matA();
    m3g_transform_transpose(&t);
    EXPECT_MAT_NEAR(t, 0.0f, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 4, 8, 12, 16);
}

TEST_F(TransformTest, PostMultiplyOrder) {
    // B permutes basis vectors: A*B has the columns of A swapped 0<->1 and 2<->3
    // (col j of A*B = A * col j of B; col0(B) = e1 -> col1(A) = (2,6,10,14), ...).
    // B*A would swap rows instead, so this pins the multiplication side.
    m3g_transform a = matA();
    m3g_transform b = from_rows({0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0});
    m3g_transform_post_multiply(&a, &b);
    EXPECT_MAT_NEAR(a, kEps, 2, 1, 4, 3, 6, 5, 8, 7, 10, 9, 12, 11, 14, 13, 16, 15);
}

TEST_F(TransformTest, PostMultiplyAliased) {
    // A*A, row 0: [1,2,3,4] . col0 (1,5,9,13) = 1+10+27+52 = 90, col1: 2+12+30+56 = 100,
    // col2: 3+14+33+60 = 110, col3: 4+16+36+64 = 120.
    // row 1: [5,6,7,8]: 5+30+63+104 = 202, 10+36+70+112 = 228, 15+42+77+120 = 254, 280.
    // row 2: [9,10,11,12]: 9+50+99+156 = 314, 356, 398, 440.
    // row 3: [13,14,15,16]: 13+70+135+208 = 426, 484, 542, 600.
    m3g_transform a = matA();
    m3g_transform_post_multiply(&a, &a);
    EXPECT_MAT_NEAR(a, 1e-3f, 90, 100, 110, 120, 202, 228, 254, 280, 314, 356, 398, 440, 426,
                    484, 542, 600);
}

TEST_F(TransformTest, PostScale) {
    // A * diag(2,3,4,1): column c scaled by s_c.
    m3g_transform a = matA();
    m3g_transform_post_scale(&a, 2, 3, 4);
    EXPECT_MAT_NEAR(a, kEps, 2, 6, 12, 4, 10, 18, 28, 8, 18, 30, 44, 12, 26, 42, 60, 16);
}

TEST_F(TransformTest, PostTranslate) {
    // A * T(1,2,3): columns 0..2 unchanged, col3 = A * (1,2,3,1):
    // 1+4+9+4 = 18, 5+12+21+8 = 46, 9+20+33+12 = 74, 13+28+45+16 = 102.
    m3g_transform a = matA();
    m3g_transform_post_translate(&a, 1, 2, 3);
    EXPECT_MAT_NEAR(a, kEps, 1, 2, 3, 18, 5, 6, 7, 46, 9, 10, 11, 74, 13, 14, 15, 102);
}

TEST_F(TransformTest, PostRotateAboutEachAxis) {
    m3g_transform t;
    // Rx(90): y -> z, z -> -y
    m3g_transform_set_identity(&t);
    ASSERT_EQ(m3g_transform_post_rotate(&t, 90, 1, 0, 0), M3G_OK);
    EXPECT_MAT_NEAR(t, kEps, 1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1);
    // Ry(90): z -> x, x -> -z
    m3g_transform_set_identity(&t);
    ASSERT_EQ(m3g_transform_post_rotate(&t, 90, 0, 1, 0), M3G_OK);
    EXPECT_MAT_NEAR(t, kEps, 0, 0, 1, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 0, 1);
    // Rz(90): x -> y, y -> -x
    m3g_transform_set_identity(&t);
    ASSERT_EQ(m3g_transform_post_rotate(&t, 90, 0, 0, 1), M3G_OK);
    EXPECT_MAT_NEAR(t, kEps, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
}

TEST_F(TransformTest, PostRotateNormalisesAxis) {
    // (0,0,5) is the z axis.
    m3g_transform t;
    m3g_transform_set_identity(&t);
    ASSERT_EQ(m3g_transform_post_rotate(&t, 90, 0, 0, 5), M3G_OK);
    EXPECT_MAT_NEAR(t, kEps, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
    // 120 degrees about (1,1,1) cycles the axes x -> y -> z -> x:
    // column 0 (image of x) = (0,1,0), column 1 = (0,0,1), column 2 = (1,0,0).
    m3g_transform_set_identity(&t);
    ASSERT_EQ(m3g_transform_post_rotate(&t, 120, 2, 2, 2), M3G_OK);
    EXPECT_MAT_NEAR(t, kEps, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1);
}

TEST_F(TransformTest, PostRotateMultipliesFromTheRight) {
    // M = T(1,0,0) * Rz(90); M (1,0,0,1): Rz -> (0,1,0), then T -> (1,1,0).
    // (Rz * T would give Rz (2,0,0) = (0,2,0).)
    m3g_transform t;
    m3g_transform_set_identity(&t);
    m3g_transform_post_translate(&t, 1, 0, 0);
    ASSERT_EQ(m3g_transform_post_rotate(&t, 90, 0, 0, 1), M3G_OK);
    EXPECT_VEC_NEAR(apply(t, 1, 0, 0, 1), kEps, 1, 1, 0, 1);
}

TEST_F(TransformTest, PostRotateZeroAxis) {
    m3g_transform t = matA();
    EXPECT_EQ(m3g_transform_post_rotate(&t, 30, 0, 0, 0), M3G_INVALID_VALUE);
    EXPECT_MAT_NEAR(t, 0.0f, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
    // angle 0 with a zero axis is a no-op, not an error
    EXPECT_EQ(m3g_transform_post_rotate(&t, 0, 0, 0, 0), M3G_OK);
    EXPECT_MAT_NEAR(t, kEps, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
}

TEST_F(TransformTest, PostRotateQuat) {
    m3g_transform t;
    // (0,0,sin45,cos45) = 90 degrees about z
    m3g_transform_set_identity(&t);
    const float h = (float)std::sqrt(0.5);
    ASSERT_EQ(m3g_transform_post_rotate_quat(&t, 0, 0, h, h), M3G_OK);
    EXPECT_MAT_NEAR(t, kEps, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
    // (0,0,2,2) normalises to the same; without normalisation the (0,0) entry
    // would be 1 - 2(y^2+z^2) = 1 - 8 = -7.
    m3g_transform_set_identity(&t);
    ASSERT_EQ(m3g_transform_post_rotate_quat(&t, 0, 0, 2, 2), M3G_OK);
    EXPECT_MAT_NEAR(t, kEps, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
    // (1,0,0,0) = 180 degrees about x: diag(1,-1,-1,1)
    m3g_transform_set_identity(&t);
    ASSERT_EQ(m3g_transform_post_rotate_quat(&t, 1, 0, 0, 0), M3G_OK);
    EXPECT_MAT_NEAR(t, kEps, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1);
}

TEST_F(TransformTest, PostRotateQuatFromTheRight) {
    // T(0,0,5) * Rx(90) (q = (sin45,0,0,cos45)) applied to (0,1,0,1): Rx -> (0,0,1), T -> (0,0,6).
    m3g_transform t;
    m3g_transform_set_identity(&t);
    m3g_transform_post_translate(&t, 0, 0, 5);
    const float h = (float)std::sqrt(0.5);
    ASSERT_EQ(m3g_transform_post_rotate_quat(&t, h, 0, 0, h), M3G_OK);
    EXPECT_VEC_NEAR(apply(t, 0, 1, 0, 1), kEps, 0, 0, 6, 1);
}

TEST_F(TransformTest, PostRotateQuatZeroIsError) {
    m3g_transform t = matA();
    EXPECT_EQ(m3g_transform_post_rotate_quat(&t, 0, 0, 0, 0), M3G_INVALID_VALUE);
    EXPECT_MAT_NEAR(t, 0.0f, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
}

TEST_F(TransformTest, TransformVectors) {
    // A (1,0,0,0) = column 0 = (1,5,9,13); A (1,1,1,1) = row sums (10,26,42,58).
    m3g_transform a = matA();
    float v[8] = {1, 0, 0, 0, 1, 1, 1, 1};
    ASSERT_EQ(m3g_transform_transform(&a, v, 8), M3G_OK);
    const float expect[8] = {1, 5, 9, 13, 10, 26, 42, 58};
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(v[i], expect[i], kEps) << i;
}

TEST_F(TransformTest, TransformUsesW) {
    // T(1,2,3): a point (w=1) moves, a direction (w=0) does not.
    m3g_transform t;
    m3g_transform_set_identity(&t);
    m3g_transform_post_translate(&t, 1, 2, 3);
    EXPECT_VEC_NEAR(apply(t, 1, 1, 1, 1), kEps, 2, 3, 4, 1);
    EXPECT_VEC_NEAR(apply(t, 1, 1, 1, 0), kEps, 1, 1, 1, 0);
    EXPECT_VEC_NEAR(apply(t, 1, 1, 1, 2), kEps, 3, 5, 7, 2);
}

TEST_F(TransformTest, TransformErrors) {
    m3g_transform a = matA();
    EXPECT_EQ(m3g_transform_transform(&a, nullptr, 4), M3G_NULL_POINTER);
    float v[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    EXPECT_EQ(m3g_transform_transform(&a, v, 3), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_transform_transform(&a, v, 5), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_transform_transform(&a, v, 6), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_transform_transform(&a, v, 7), M3G_INVALID_VALUE);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(v[i], (float)(i + 1)) << "changed on error at " << i;
    // count 0 is a multiple of 4: nothing to do
    EXPECT_EQ(m3g_transform_transform(&a, v, 0), M3G_OK);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(v[i], (float)(i + 1));
}

TEST_F(TransformTest, StatusStringsNeverNull) {
    const m3g_status all[] = {M3G_OK,         M3G_INVALID_VALUE, M3G_INVALID_INDEX,
                              M3G_INVALID_OPERATION, M3G_NULL_POINTER, M3G_ARITHMETIC,
                              M3G_IO,         M3G_NO_MEMORY};
    for (m3g_status s : all) {
        const char *str = m3g_status_string(s);
        ASSERT_NE(str, nullptr) << s;
        EXPECT_GT(std::strlen(str), 0u) << s;
    }
    // distinct codes have distinct descriptions
    EXPECT_STRNE(m3g_status_string(M3G_INVALID_VALUE), m3g_status_string(M3G_INVALID_INDEX));
    EXPECT_NE(m3g_status_string((m3g_status)99), nullptr);
}

} // namespace
