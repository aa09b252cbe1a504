/*
 * VertexArray (include/m3g/vertex_array.h) and
 * Transform.transform(VertexArray, float[], boolean) (spec semantics 5.2).
 */
#include "m3g_geometry_test_util.h"

using namespace m3gtest;

namespace {

class VertexArrayTest : public M3GTest {};

TEST_F(VertexArrayTest, CreateDefaults) {
    Ref<m3g_vertex_array> va = make_va(3, 2, 1);
    EXPECT_EQ(m3g_object_get_class(va.obj()), M3G_CLASS_VERTEX_ARRAY);
    EXPECT_EQ((void *)m3g_as_vertex_array(va.obj()), (void *)va.get());
    EXPECT_EQ(m3g_vertex_array_get_vertex_count(va), 3);
    EXPECT_EQ(m3g_vertex_array_get_component_count(va), 2);
    EXPECT_EQ(m3g_vertex_array_get_component_type(va), 1);
    EXPECT_EQ(m3g_object_get_user_id(va.obj()), 0);
    int8_t got[6] = {9, 9, 9, 9, 9, 9};
    ASSERT_EQ(m3g_vertex_array_get_bytes(va, 0, 3, got, 6), M3G_OK);
    for (int8_t g : got) EXPECT_EQ(g, 0); // all components start at 0

    Ref<m3g_vertex_array> vs = make_va(65535, 4, 2);
    EXPECT_EQ(m3g_vertex_array_get_vertex_count(vs), 65535);
    EXPECT_EQ(m3g_vertex_array_get_component_count(vs), 4);
    EXPECT_EQ(m3g_vertex_array_get_component_type(vs), 2);
    int16_t last[4] = {9, 9, 9, 9};
    ASSERT_EQ(m3g_vertex_array_get_shorts(vs, 65534, 1, last, 4), M3G_OK);
    for (int16_t g : last) EXPECT_EQ(g, 0);
}

TEST_F(VertexArrayTest, CreateRejectsBadDimensions) {
    m3g_vertex_array *va = (m3g_vertex_array *)0x1;
    EXPECT_EQ(m3g_vertex_array_create(0, 3, 1, &va), M3G_INVALID_VALUE);
    EXPECT_EQ(va, nullptr); // *out cleared on error
    EXPECT_EQ(m3g_vertex_array_create(-1, 3, 1, &va), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_array_create(65536, 3, 1, &va), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_array_create(1, 1, 1, &va), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_array_create(1, 5, 1, &va), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_array_create(1, 3, 0, &va), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_array_create(1, 3, 3, &va), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_array_create(1, 3, 4, &va), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_array_create(1, 3, 1, nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(live_blocks(), 0);
}

TEST_F(VertexArrayTest, SetGetBytesRoundTripAndRange) {
    Ref<m3g_vertex_array> va = make_va(4, 3, 1);
    const int8_t v[6] = {1, -2, 3, 127, -128, 0};
    ASSERT_EQ(m3g_vertex_array_set_bytes(va, 1, 2, v, 6), M3G_OK); // vertices 1 and 2
    int8_t got[12];
    memset(got, 55, sizeof got);
    ASSERT_EQ(m3g_vertex_array_get_bytes(va, 0, 4, got, 12), M3G_OK);
    const int8_t expect[12] = {0, 0, 0, 1, -2, 3, 127, -128, 0, 0, 0, 0};
    for (int i = 0; i < 12; i++) EXPECT_EQ(got[i], expect[i]) << i;
    // A sub-range read, with extra room left untouched.
    int8_t part[5] = {9, 9, 9, 9, 9};
    ASSERT_EQ(m3g_vertex_array_get_bytes(va, 2, 1, part, 5), M3G_OK);
    EXPECT_EQ(part[0], 127);
    EXPECT_EQ(part[1], -128);
    EXPECT_EQ(part[2], 0);
    EXPECT_EQ(part[3], 9);
    EXPECT_EQ(part[4], 9);
}

TEST_F(VertexArrayTest, SetGetShortsExtremes) {
    Ref<m3g_vertex_array> va = make_va(2, 2, 2);
    const int16_t v[5] = {-32768, 32767, -1, 1, 999}; // 5th value is extra: ignored
    ASSERT_EQ(m3g_vertex_array_set_shorts(va, 0, 2, v, 5), M3G_OK);
    int16_t got[4] = {0, 0, 0, 0};
    ASSERT_EQ(m3g_vertex_array_get_shorts(va, 0, 2, got, 4), M3G_OK);
    EXPECT_EQ(got[0], -32768);
    EXPECT_EQ(got[1], 32767);
    EXPECT_EQ(got[2], -1);
    EXPECT_EQ(got[3], 1);
}

TEST_F(VertexArrayTest, WrongComponentSizeIsInvalidOperation) {
    Ref<m3g_vertex_array> b = make_va(2, 2, 1);
    Ref<m3g_vertex_array> s = make_va(2, 2, 2);
    int16_t sv[4] = {1, 2, 3, 4};
    int8_t bv[4] = {1, 2, 3, 4};
    EXPECT_EQ(m3g_vertex_array_set_shorts(b, 0, 2, sv, 4), M3G_INVALID_OPERATION);
    EXPECT_EQ(m3g_vertex_array_get_shorts(b, 0, 2, sv, 4), M3G_INVALID_OPERATION);
    EXPECT_EQ(m3g_vertex_array_set_bytes(s, 0, 2, bv, 4), M3G_INVALID_OPERATION);
    EXPECT_EQ(m3g_vertex_array_get_bytes(s, 0, 2, bv, 4), M3G_INVALID_OPERATION);
    // nothing was written by the refused sets
    int8_t gb[4] = {9, 9, 9, 9};
    ASSERT_EQ(m3g_vertex_array_get_bytes(b, 0, 2, gb, 4), M3G_OK);
    for (int8_t g : gb) EXPECT_EQ(g, 0);
}

TEST_F(VertexArrayTest, ErrorsInOrder) {
    Ref<m3g_vertex_array> va = make_va(3, 2, 2);
    int16_t v[6] = {1, 2, 3, 4, 5, 6};
    // NULL first, even with every other argument wrong too.
    EXPECT_EQ(m3g_vertex_array_set_shorts(va, -1, -1, nullptr, 0), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_vertex_array_get_shorts(va, 0, 1, nullptr, 6), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_vertex_array_set_bytes(va, 0, 1, nullptr, 6), M3G_NULL_POINTER);
    // vertex count < 0 is a bad value (before the range).
    EXPECT_EQ(m3g_vertex_array_set_shorts(va, -1, -1, v, 6), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_array_get_shorts(va, 0, -1, v, 6), M3G_INVALID_VALUE);
    // bad range (before the length check)
    EXPECT_EQ(m3g_vertex_array_set_shorts(va, -1, 1, v, 0), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_vertex_array_set_shorts(va, 2, 2, v, 6), M3G_INVALID_INDEX); // 2 + 2 > 3
    EXPECT_EQ(m3g_vertex_array_get_shorts(va, 3, 1, v, 6), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_vertex_array_set_shorts(va, INT32_MAX, 1, v, 6), M3G_INVALID_INDEX);
    // too short: 2 vertices * 2 components = 4 > 3
    EXPECT_EQ(m3g_vertex_array_set_shorts(va, 0, 2, v, 3), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_array_get_shorts(va, 1, 2, v, 3), M3G_INVALID_VALUE);
    // exact fit and empty ranges are fine
    EXPECT_EQ(m3g_vertex_array_set_shorts(va, 1, 2, v, 4), M3G_OK);
    EXPECT_EQ(m3g_vertex_array_set_shorts(va, 3, 0, v, 0), M3G_OK);
    EXPECT_EQ(m3g_vertex_array_get_shorts(va, 0, 0, v, 0), M3G_OK);
    int16_t got[6];
    ASSERT_EQ(m3g_vertex_array_get_shorts(va, 0, 3, got, 6), M3G_OK);
    const int16_t expect[6] = {0, 0, 1, 2, 3, 4};
    for (int i = 0; i < 6; i++) EXPECT_EQ(got[i], expect[i]) << i;
}

TEST_F(VertexArrayTest, NotAnimatable) {
    Ref<m3g_vertex_array> va = make_va(1, 3, 1);
    Ref<m3g_animation_controller> c = make_controller();
    for (int p = M3G_ALPHA; p <= M3G_VISIBILITY; p++) {
        int comps = p == M3G_ORIENTATION ? 4 : (p == M3G_COLOR || p == M3G_TRANSLATION ||
                                                p == M3G_AMBIENT_COLOR || p == M3G_DIFFUSE_COLOR ||
                                                p == M3G_EMISSIVE_COLOR || p == M3G_SPECULAR_COLOR)
                                                   ? 3
                                                   : (p == M3G_CROP ? 2 : 1);
        Ref<m3g_keyframe_sequence> s = make_seq(1, comps, M3G_STEP);
        Ref<m3g_animation_track> t = make_track(s, p, c);
        EXPECT_EQ(m3g_object_add_animation_track(va.obj(), t), M3G_INVALID_VALUE) << p;
    }
    EXPECT_EQ(m3g_object_get_animation_track_count(va.obj()), 0);
}

TEST_F(VertexArrayTest, DuplicateIsADeepCopy) {
    Ref<m3g_vertex_array> va = shorts(3, {1, 2, 3, -4, -5, -6});
    m3g_object_set_user_id(va.obj(), 77);
    Ref<m3g_object> copy;
    ASSERT_EQ(m3g_object_duplicate(va.obj(), copy.out()), M3G_OK);
    m3g_vertex_array *c = m3g_as_vertex_array(copy);
    ASSERT_NE(c, nullptr);
    EXPECT_NE((void *)c, (void *)va.get());
    EXPECT_EQ(m3g_object_get_user_id(copy), 77);
    EXPECT_EQ(m3g_vertex_array_get_vertex_count(c), 2);
    EXPECT_EQ(m3g_vertex_array_get_component_count(c), 3);
    EXPECT_EQ(m3g_vertex_array_get_component_type(c), 2);
    // Changing the original leaves the copy alone.
    const int16_t z[3] = {0, 0, 0};
    ASSERT_EQ(m3g_vertex_array_set_shorts(va, 0, 1, z, 3), M3G_OK);
    int16_t got[6];
    ASSERT_EQ(m3g_vertex_array_get_shorts(c, 0, 2, got, 6), M3G_OK);
    const int16_t expect[6] = {1, 2, 3, -4, -5, -6};
    for (int i = 0; i < 6; i++) EXPECT_EQ(got[i], expect[i]) << i;
}

TEST_F(VertexArrayTest, DuplicateOutOfMemoryLeavesNothing) {
    Ref<m3g_vertex_array> va = shorts(3, {1, 2, 3});
    for (long n = 0; n < 4; n++) {
        fail_allocation_after(n);
        Ref<m3g_object> copy;
        m3g_status st = m3g_object_duplicate(va.obj(), copy.out());
        stop_failing_allocations();
        if (st == M3G_OK) {
            EXPECT_NE(copy.get(), nullptr);
            break;
        }
        EXPECT_EQ(st, M3G_NO_MEMORY);
        EXPECT_EQ(copy.get(), nullptr);
    }
}

TEST_F(VertexArrayTest, NoReferencesAndFind) {
    Ref<m3g_vertex_array> va = make_va(1, 2, 1);
    EXPECT_TRUE(refs_of(va.obj()).empty());
    m3g_object_set_user_id(va.obj(), 5);
    EXPECT_EQ(find_object(va.obj(), 5), va.obj());
    EXPECT_EQ(find_object(va.obj(), 6), nullptr);
}

/* ---- Transform.transform(VertexArray, float[], boolean) --------------------- */

TEST_F(VertexArrayTest, TransformThreeComponentsWithW) {
    // M = translate(10, 20, 30) * scale(2, 3, 4), row-major:
    //   [2 0 0 10; 0 3 0 20; 0 0 4 30; 0 0 0 1]
    m3g_transform t = from_rows({2, 0, 0, 10, 0, 3, 0, 20, 0, 0, 4, 30, 0, 0, 0, 1});
    Ref<m3g_vertex_array> va = shorts(3, {1, 2, 3, -1, 0, 5});
    float out[9];
    for (float &f : out) f = -7.0f;
    ASSERT_EQ(m3g_transform_transform_vertex_array(&t, va, out, 9, 1), M3G_OK);
    // (1,2,3,1) -> (2+10, 6+20, 12+30, 1) = (12, 26, 42, 1)
    // (-1,0,5,1) -> (-2+10, 0+20, 20+30, 1) = (8, 20, 50, 1)
    EXPECT_VEC_NEAR(vec(out, 9), 1e-6f, 12, 26, 42, 1, 8, 20, 50, 1, -7);
    // W = false: (x, y, z, 0) -> no translation: (2, 6, 12, 0), (-2, 0, 20, 0)
    ASSERT_EQ(m3g_transform_transform_vertex_array(&t, va, out, 8, 0), M3G_OK);
    EXPECT_VEC_NEAR(vec(out, 8), 1e-6f, 2, 6, 12, 0, -2, 0, 20, 0);
}

TEST_F(VertexArrayTest, TransformTwoComponentsUsesZeroZ) {
    // A general matrix (row-major) with a z column and a non-trivial last row:
    //   [1 2 3 4; 5 6 7 8; 9 10 11 12; 13 14 15 16]
    m3g_transform t = from_rows({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16});
    Ref<m3g_vertex_array> va = bytes(2, {1, -1});
    float out[4];
    ASSERT_EQ(m3g_transform_transform_vertex_array(&t, va, out, 4, 1), M3G_OK);
    // (1, -1, 0, 1): row r = m[r][0] - m[r][1] + m[r][3]
    //   r0: 1 - 2 + 4 = 3; r1: 5 - 6 + 8 = 7; r2: 9 - 10 + 12 = 11; r3: 13 - 14 + 16 = 15
    EXPECT_VEC_NEAR(vec(out, 4), 1e-6f, 3, 7, 11, 15);
    ASSERT_EQ(m3g_transform_transform_vertex_array(&t, va, out, 4, 0), M3G_OK);
    // (1, -1, 0, 0): -1 each row: r0: 1-2 = -1; r1: -1; r2: -1; r3: -1
    EXPECT_VEC_NEAR(vec(out, 4), 1e-6f, -1, -1, -1, -1);
}

TEST_F(VertexArrayTest, TransformRawValuesAndErrors) {
    m3g_transform id;
    m3g_transform_set_identity(&id);
    Ref<m3g_vertex_array> va = bytes(3, {-128, 127, 5});
    float out[4] = {0, 0, 0, 0};
    ASSERT_EQ(m3g_transform_transform_vertex_array(&id, va, out, 4, 1), M3G_OK);
    EXPECT_VEC_NEAR(vec(out, 4), 0.0f, -128, 127, 5, 1); // raw, signed
    Ref<m3g_vertex_array> four = make_va(1, 4, 2);
    float big[8] = {9, 9, 9, 9, 9, 9, 9, 9};
    EXPECT_EQ(m3g_transform_transform_vertex_array(&id, four, big, 8, 1), M3G_INVALID_VALUE);
    EXPECT_EQ(big[0], 9.0f);
    EXPECT_EQ(m3g_transform_transform_vertex_array(&id, va, big, 3, 1), M3G_INVALID_VALUE);
    EXPECT_EQ(big[0], 9.0f); // untouched on error
    EXPECT_EQ(m3g_transform_transform_vertex_array(&id, nullptr, big, 8, 1), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_transform_transform_vertex_array(&id, va, nullptr, 8, 1), M3G_NULL_POINTER);
#ifndef NDEBUG
    // The receiver rule (m3g_types.h): caught by M3G_ASSERT in debug builds.
    EXPECT_DEATH(m3g_transform_transform_vertex_array(nullptr, va, big, 8, 1), "");
#endif
}

} // namespace
