/*
 * Camera (include/m3g/camera.h; spec semantics 2.2 Camera clamping, 8.4
 * Camera fields). Expected matrices are gluPerspective / glOrtho worked by
 * hand in the comments.
 */
#include "m3g_test_util.h"

using namespace m3gtest;

namespace {

class CameraTest : public M3GTest {};

Ref<m3g_camera> make_camera() {
    Ref<m3g_camera> c;
    EXPECT_EQ(m3g_camera_create(c.out()), M3G_OK);
    EXPECT_NE(c.get(), nullptr);
    return c;
}

m3g_node *nd(m3g_camera *c) { return m3g_as_node(M3G_OBJECT(c)); }

/* Drives `property` of obj to `v` with a one-key STEP track, animates at 0,
 * and takes the track off again. Returns the validity. */
int32_t animate_to(m3g_object *obj, int property, std::initializer_list<float> v) {
    Ref<m3g_keyframe_sequence> s = make_seq(1, (int)v.size(), M3G_STEP);
    key(s, 0, 0, v);
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_animation_track> t = make_track(s, property, c);
    EXPECT_EQ(m3g_object_add_animation_track(obj, t), M3G_OK);
    int32_t validity = -1;
    EXPECT_EQ(m3g_object_animate(obj, 0, &validity), M3G_OK);
    m3g_object_remove_animation_track(obj, t);
    return validity;
}

std::vector<float> params(m3g_camera *c, int *type = nullptr) {
    std::vector<float> p(4, -7.0f);
    int ty = -1;
    EXPECT_EQ(m3g_camera_get_projection_params(c, p.data(), 4, &ty), M3G_OK);
    if (type) *type = ty;
    return p;
}

m3g_transform projection(m3g_camera *c) {
    m3g_transform t;
    m3g_transform_set_identity(&t);
    int type = -1;
    EXPECT_EQ(m3g_camera_get_projection(c, &t, &type), M3G_OK);
    return t;
}

int type_of(m3g_camera *c) {
    int type = -1;
    EXPECT_EQ(m3g_camera_get_projection(c, nullptr, &type), M3G_OK);
    return type;
}

TEST_F(CameraTest, CreateCastAndClass) {
    EXPECT_EQ(m3g_camera_create(nullptr), M3G_NULL_POINTER);
    Ref<m3g_camera> c = make_camera();
    EXPECT_EQ(m3g_object_get_class(c.obj()), M3G_CLASS_CAMERA);
    EXPECT_EQ((void *)m3g_as_camera(c.obj()), (void *)c.get());
    EXPECT_NE(m3g_as_node(c.obj()), nullptr);
    EXPECT_EQ(m3g_as_group(c.obj()), nullptr);
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_as_camera(g.obj()), nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(c.obj()), 1);
}

TEST_F(CameraTest, DefaultIsGenericIdentity) {
    Ref<m3g_camera> c = make_camera();
    EXPECT_EQ(type_of(c), M3G_GENERIC);
    EXPECT_MAT_NEAR(projection(c), 0.0f, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
    // GENERIC leaves params untouched
    std::vector<float> p = params(c);
    EXPECT_VEC_NEAR(p, 0.0f, -7, -7, -7, -7);
    // Node defaults
    EXPECT_EQ(m3g_node_get_scope(nd(c)), -1);
    EXPECT_TRUE(m3g_node_is_picking_enabled(nd(c)));
}

TEST_F(CameraTest, PerspectiveMatrix) {
    Ref<m3g_camera> c = make_camera();
    ASSERT_EQ(m3g_camera_set_perspective(c, 60.0f, 2.0f, 1.0f, 11.0f), M3G_OK);
    int type = 0;
    EXPECT_VEC_NEAR(params(c, &type), 0.0f, 60, 2, 1, 11);
    EXPECT_EQ(type, M3G_PERSPECTIVE);
    // f = cot(30 deg) = 1.7320508; f/aspect = 0.8660254
    // (far+near)/(near-far) = 12/-10 = -1.2; 2 far near/(near-far) = 22/-10 = -2.2
    EXPECT_MAT_NEAR(projection(c), 1e-5f,
                    0.8660254f, 0, 0, 0,
                    0, 1.7320508f, 0, 0,
                    0, 0, -1.2f, -2.2f,
                    0, 0, -1, 0);
}

TEST_F(CameraTest, PerspectiveMapsNearAndFarToClipPlanes) {
    Ref<m3g_camera> c = make_camera();
    ASSERT_EQ(m3g_camera_set_perspective(c, 90.0f, 1.0f, 2.0f, 8.0f), M3G_OK);
    m3g_transform p = projection(c);
    // A point on the near plane (z = -2): z_clip / w_clip = -1; far (z = -8): +1.
    std::vector<float> n = apply(p, 0, 0, -2, 1);
    std::vector<float> f = apply(p, 0, 0, -8, 1);
    EXPECT_NEAR(n[2] / n[3], -1.0f, 1e-5f);
    EXPECT_NEAR(f[2] / f[3], 1.0f, 1e-5f);
    // fovy 90: the top of the near plane (y = 2 at z = -2) is y_ndc = 1
    std::vector<float> top = apply(p, 0, 2, -2, 1);
    EXPECT_NEAR(top[1] / top[3], 1.0f, 1e-5f);
}

TEST_F(CameraTest, PerspectiveErrors) {
    Ref<m3g_camera> c = make_camera();
    ASSERT_EQ(m3g_camera_set_perspective(c, 45.0f, 1.5f, 0.5f, 100.0f), M3G_OK);
    const float nan = std::nanf("");
    EXPECT_EQ(m3g_camera_set_perspective(c, 0.0f, 1, 1, 2), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_perspective(c, -10.0f, 1, 1, 2), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_perspective(c, 180.0f, 1, 1, 2), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_perspective(c, 200.0f, 1, 1, 2), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_perspective(c, nan, 1, 1, 2), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_perspective(c, 60, 0, 1, 2), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_perspective(c, 60, -1, 1, 2), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_perspective(c, 60, 1, 0, 2), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_perspective(c, 60, 1, -1, 2), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_perspective(c, 60, 1, 1, 0), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_perspective(c, 60, 1, 1, -2), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_perspective(c, 60, 1, 1, INFINITY), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_perspective(c, 60, nan, 1, 2), M3G_INVALID_VALUE);
    // unchanged
    int type = 0;
    EXPECT_VEC_NEAR(params(c, &type), 0.0f, 45, 1.5f, 0.5f, 100);
    EXPECT_EQ(type, M3G_PERSPECTIVE);
    // just inside the open range
    EXPECT_EQ(m3g_camera_set_perspective(c, 179.9f, 0.01f, 1e-3f, 1e-3f * 2), M3G_OK);
}

TEST_F(CameraTest, NearEqualsFarIsAcceptedButHasNoMatrix) {
    Ref<m3g_camera> c = make_camera();
    ASSERT_EQ(m3g_camera_set_perspective(c, 60, 1, 5, 5), M3G_OK);
    m3g_transform t;
    m3g_transform_set_identity(&t);
    t.m[1] = 42.0f; // a marker: must stay
    int type = 0;
    EXPECT_EQ(m3g_camera_get_projection(c, &t, &type), M3G_ARITHMETIC);
    EXPECT_EQ(type, M3G_PERSPECTIVE);
    EXPECT_EQ(t.m[1], 42.0f);
    EXPECT_EQ(m3g_camera_get_projection(c, nullptr, &type), M3G_OK); // type only
    EXPECT_EQ(type, M3G_PERSPECTIVE);
    EXPECT_VEC_NEAR(params(c), 0.0f, 60, 1, 5, 5);
    ASSERT_EQ(m3g_camera_set_parallel(c, 2, 1, -3, -3), M3G_OK);
    EXPECT_EQ(m3g_camera_get_projection(c, &t, &type), M3G_ARITHMETIC);
    EXPECT_EQ(type, M3G_PARALLEL);
}

TEST_F(CameraTest, ParallelMatrix) {
    Ref<m3g_camera> c = make_camera();
    ASSERT_EQ(m3g_camera_set_parallel(c, 4.0f, 2.0f, -1.0f, 3.0f), M3G_OK);
    int type = 0;
    EXPECT_VEC_NEAR(params(c, &type), 0.0f, 4, 2, -1, 3);
    EXPECT_EQ(type, M3G_PARALLEL);
    // width = 2 * 4 = 8: 2/8 = 0.25; 2/h = 0.5; -2/(far-near) = -2/4 = -0.5;
    // -(far+near)/(far-near) = -2/4 = -0.5
    EXPECT_MAT_NEAR(projection(c), 1e-6f,
                    0.25f, 0, 0, 0,
                    0, 0.5f, 0, 0,
                    0, 0, -0.5f, -0.5f,
                    0, 0, 0, 1);
    // near > far is allowed: near 3, far -1 -> -2/(-4) = 0.5, -(2)/(-4) = 0.5
    ASSERT_EQ(m3g_camera_set_parallel(c, 4.0f, 2.0f, 3.0f, -1.0f), M3G_OK);
    m3g_transform p = projection(c);
    EXPECT_NEAR(row_major(p)[10], 0.5f, 1e-6f);
    EXPECT_NEAR(row_major(p)[11], 0.5f, 1e-6f);
}

TEST_F(CameraTest, ParallelErrors) {
    Ref<m3g_camera> c = make_camera();
    ASSERT_EQ(m3g_camera_set_parallel(c, 1, 1, 0, 1), M3G_OK);
    EXPECT_EQ(m3g_camera_set_parallel(c, 0, 1, 0, 1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_parallel(c, -2, 1, 0, 1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_parallel(c, 2, 0, 0, 1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_parallel(c, 2, -1, 0, 1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_parallel(c, std::nanf(""), 1, 0, 1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_camera_set_parallel(c, 2, 1, -INFINITY, 1), M3G_INVALID_VALUE);
    EXPECT_VEC_NEAR(params(c), 0.0f, 1, 1, 0, 1);
}

TEST_F(CameraTest, GenericMatrix) {
    Ref<m3g_camera> c = make_camera();
    EXPECT_EQ(m3g_camera_set_generic(c, nullptr), M3G_NULL_POINTER);
    ASSERT_EQ(m3g_camera_set_perspective(c, 60, 1, 1, 2), M3G_OK);
    // any matrix, bottom row included
    m3g_transform g = from_rows({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16});
    ASSERT_EQ(m3g_camera_set_generic(c, &g), M3G_OK);
    EXPECT_EQ(type_of(c), M3G_GENERIC);
    EXPECT_MAT_NEAR(projection(c), 0.0f, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
    // a copy was taken
    g.m[0] = 99.0f;
    EXPECT_EQ(row_major(projection(c))[0], 1.0f);
    EXPECT_VEC_NEAR(params(c), 0.0f, -7, -7, -7, -7);
    // a singular generic matrix is returned as it is
    m3g_transform zero;
    memset(&zero, 0, sizeof zero);
    ASSERT_EQ(m3g_camera_set_generic(c, &zero), M3G_OK);
    EXPECT_MAT_NEAR(projection(c), 0.0f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);
}

TEST_F(CameraTest, ParamsArrayChecks) {
    Ref<m3g_camera> c = make_camera();
    ASSERT_EQ(m3g_camera_set_parallel(c, 1, 1, 0, 1), M3G_OK);
    float p[4] = {-7, -7, -7, -7};
    int type = -1;
    EXPECT_EQ(m3g_camera_get_projection_params(c, p, 3, &type), M3G_INVALID_VALUE);
    EXPECT_EQ(p[0], -7.0f);
    EXPECT_EQ(m3g_camera_get_projection_params(c, nullptr, 0, &type), M3G_OK);
    EXPECT_EQ(type, M3G_PARALLEL);
    EXPECT_EQ(m3g_camera_get_projection_params(c, p, 4, nullptr), M3G_OK);
    EXPECT_EQ(p[0], 1.0f);
    // short array refused on a GENERIC camera too
    Ref<m3g_camera> g = make_camera();
    EXPECT_EQ(m3g_camera_get_projection_params(g, p, 2, &type), M3G_INVALID_VALUE);
}

TEST_F(CameraTest, AnimatablePropertiesAndTraversal) {
    Ref<m3g_camera> c = make_camera();
    Ref<m3g_keyframe_sequence> s1 = make_seq(1, 1, M3G_STEP);
    Ref<m3g_keyframe_sequence> s3 = make_seq(1, 3, M3G_STEP);
    for (int p : {M3G_FIELD_OF_VIEW, M3G_NEAR_DISTANCE, M3G_FAR_DISTANCE, M3G_ALPHA,
                  M3G_PICKABILITY, M3G_VISIBILITY}) {
        Ref<m3g_animation_track> t = make_track(s1, p);
        EXPECT_EQ(m3g_object_add_animation_track(c.obj(), t), M3G_OK) << p;
    }
    Ref<m3g_animation_track> tr = make_track(s3, M3G_TRANSLATION);
    EXPECT_EQ(m3g_object_add_animation_track(c.obj(), tr), M3G_OK);
    for (int p : {M3G_COLOR, M3G_INTENSITY, M3G_DENSITY, M3G_SPOT_ANGLE}) {
        Ref<m3g_animation_track> t = make_track(p == M3G_COLOR ? s3.get() : s1.get(), p);
        EXPECT_EQ(m3g_object_add_animation_track(c.obj(), t), M3G_INVALID_VALUE) << p;
    }
    // tracks are its only references
    int count = -1;
    EXPECT_EQ(m3g_object_get_references(c.obj(), nullptr, 0, &count), M3G_OK);
    EXPECT_EQ(count, 7);
}

TEST_F(CameraTest, AnimatedPerspectiveClamping) {
    Ref<m3g_camera> c = make_camera();
    ASSERT_EQ(m3g_camera_set_perspective(c, 60, 1, 1, 10), M3G_OK);
    EXPECT_EQ(animate_to(c.obj(), M3G_FIELD_OF_VIEW, {90}), M3G_VALIDITY_INFINITE);
    EXPECT_VEC_NEAR(params(c), 0.0f, 90, 1, 1, 10);
    // rebuilt: f = cot(45 deg) = 1
    EXPECT_NEAR(row_major(projection(c))[0], 1.0f, 1e-6f);
    EXPECT_NEAR(row_major(projection(c))[5], 1.0f, 1e-6f);
    animate_to(c.obj(), M3G_FIELD_OF_VIEW, {200}); // clamped to 180
    EXPECT_EQ(params(c)[0], 180.0f);
    // cot(90 deg) = 0: x and y collapse, the depth rows stay
    EXPECT_MAT_NEAR(projection(c), 1e-6f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -11.0f / 9, -20.0f / 9,
                    0, 0, -1, 0);
    animate_to(c.obj(), M3G_FIELD_OF_VIEW, {-5}); // clamped to 0: no matrix
    EXPECT_EQ(params(c)[0], 0.0f);
    m3g_transform t;
    EXPECT_EQ(m3g_camera_get_projection(c, &t, nullptr), M3G_ARITHMETIC);
    animate_to(c.obj(), M3G_FIELD_OF_VIEW, {60});
    animate_to(c.obj(), M3G_NEAR_DISTANCE, {-3}); // clamped to 0
    animate_to(c.obj(), M3G_FAR_DISTANCE, {4});
    EXPECT_VEC_NEAR(params(c), 0.0f, 60, 1, 0, 4);
    // near 0: (4+0)/(0-4) = -1, 2*4*0/(0-4) = 0
    EXPECT_NEAR(row_major(projection(c))[10], -1.0f, 1e-6f);
    EXPECT_NEAR(row_major(projection(c))[11], 0.0f, 1e-6f);
    animate_to(c.obj(), M3G_FAR_DISTANCE, {-2}); // clamped to 0: near == far
    EXPECT_VEC_NEAR(params(c), 0.0f, 60, 1, 0, 0);
    EXPECT_EQ(m3g_camera_get_projection(c, &t, nullptr), M3G_ARITHMETIC);
    EXPECT_EQ(type_of(c), M3G_PERSPECTIVE);
}

TEST_F(CameraTest, AnimatedParallelClamping) {
    Ref<m3g_camera> c = make_camera();
    ASSERT_EQ(m3g_camera_set_parallel(c, 2, 1, 1, 3), M3G_OK);
    animate_to(c.obj(), M3G_FIELD_OF_VIEW, {500}); // no upper clamp
    EXPECT_EQ(params(c)[0], 500.0f);
    EXPECT_NEAR(row_major(projection(c))[5], 2.0f / 500, 1e-7f);
    animate_to(c.obj(), M3G_NEAR_DISTANCE, {-3}); // not clamped
    animate_to(c.obj(), M3G_FAR_DISTANCE, {-7});  // not clamped
    EXPECT_VEC_NEAR(params(c), 0.0f, 500, 1, -3, -7);
    // -2/(far-near) = -2/(-4) = 0.5; -(far+near)/(far-near) = -(-10)/(-4) = -2.5
    EXPECT_NEAR(row_major(projection(c))[10], 0.5f, 1e-6f);
    EXPECT_NEAR(row_major(projection(c))[11], -2.5f, 1e-6f);
    animate_to(c.obj(), M3G_FIELD_OF_VIEW, {-1}); // clamped to 0: no matrix
    EXPECT_EQ(params(c)[0], 0.0f);
    m3g_transform t;
    EXPECT_EQ(m3g_camera_get_projection(c, &t, nullptr), M3G_ARITHMETIC);
}

TEST_F(CameraTest, AnimatedGenericKeepsItsMatrix) {
    Ref<m3g_camera> c = make_camera();
    m3g_transform g = from_rows({2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 0, 0, 0, 1});
    ASSERT_EQ(m3g_camera_set_generic(c, &g), M3G_OK);
    animate_to(c.obj(), M3G_FIELD_OF_VIEW, {30});
    animate_to(c.obj(), M3G_NEAR_DISTANCE, {5});
    EXPECT_EQ(type_of(c), M3G_GENERIC);
    EXPECT_MAT_NEAR(projection(c), 0.0f, 2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 0, 0, 0, 1);
    EXPECT_VEC_NEAR(params(c), 0.0f, -7, -7, -7, -7);
}

TEST_F(CameraTest, AnimatedNodePropertiesStillWork) {
    Ref<m3g_camera> c = make_camera();
    animate_to(c.obj(), M3G_TRANSLATION, {1, 2, 3});
    EXPECT_VEC_NEAR(translation(c.obj()), 0.0f, 1, 2, 3);
    animate_to(c.obj(), M3G_PICKABILITY, {0.25f});
    EXPECT_FALSE(m3g_node_is_picking_enabled(nd(c)));
    animate_to(c.obj(), M3G_ALPHA, {0.5f});
    EXPECT_NEAR(m3g_node_get_alpha_factor(nd(c)), 32768.0 / 65535.0, 1e-7);
}

TEST_F(CameraTest, AnimatedThroughItsParent) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_camera> c = make_camera();
    ASSERT_EQ(m3g_camera_set_perspective(c, 60, 1, 1, 10), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), nd(c)), M3G_OK);
    Ref<m3g_keyframe_sequence> s = make_seq(2, 1, M3G_LINEAR);
    key(s, 0, 0, {20});
    key(s, 1, 10, {40});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(s, 10), M3G_OK);
    Ref<m3g_animation_controller> ctl = make_controller();
    Ref<m3g_animation_track> t = make_track(s, M3G_FIELD_OF_VIEW, ctl);
    ASSERT_EQ(m3g_object_add_animation_track(c.obj(), t), M3G_OK);
    int32_t validity = 0;
    ASSERT_EQ(m3g_object_animate(w.obj(), 5, &validity), M3G_OK);
    // 20 + (40 - 20) * 5/10 = 30
    EXPECT_NEAR(params(c)[0], 30.0f, 1e-5f);
    EXPECT_LE(validity, 1);
}

TEST_F(CameraTest, DuplicateCopiesProjection) {
    Ref<m3g_camera> c = make_camera();
    ASSERT_EQ(m3g_camera_set_perspective(c, 50, 1.25f, 2, 20), M3G_OK);
    m3g_object_set_user_id(c.obj(), 77);
    m3g_node_set_scope(nd(c), 5);
    Ref<m3g_camera> d;
    ASSERT_EQ(m3g_object_duplicate(c.obj(), (m3g_object **)d.out()), M3G_OK);
    ASSERT_NE(d.get(), nullptr);
    EXPECT_NE(d.get(), c.get());
    EXPECT_EQ(m3g_object_get_class(d.obj()), M3G_CLASS_CAMERA);
    int type = 0;
    EXPECT_VEC_NEAR(params(d, &type), 0.0f, 50, 1.25f, 2, 20);
    EXPECT_EQ(type, M3G_PERSPECTIVE);
    EXPECT_EQ(m3g_object_get_user_id(d.obj()), 77);
    EXPECT_EQ(m3g_node_get_scope(nd(d)), 5);
    // independent
    ASSERT_EQ(m3g_camera_set_parallel(d, 1, 1, 0, 1), M3G_OK);
    EXPECT_EQ(type_of(c), M3G_PERSPECTIVE);
    // generic matrix copied too
    m3g_transform g = from_rows({1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    ASSERT_EQ(m3g_camera_set_generic(c, &g), M3G_OK);
    Ref<m3g_camera> e;
    ASSERT_EQ(m3g_object_duplicate(c.obj(), (m3g_object **)e.out()), M3G_OK);
    EXPECT_EQ(row_major(projection(e))[3], 5.0f);
}

TEST_F(CameraTest, FindAndReferences) {
    Ref<m3g_camera> c = make_camera();
    m3g_object_set_user_id(c.obj(), 3);
    EXPECT_EQ(find_object(c.obj(), 3), c.obj());
    EXPECT_EQ(find_object(c.obj(), 4), nullptr);
    int count = -1;
    EXPECT_EQ(m3g_object_get_references(c.obj(), nullptr, 0, &count), M3G_OK);
    EXPECT_EQ(count, 0);
}

TEST_F(CameraTest, OutOfMemoryOnCreate) {
    m3g_camera *c = reinterpret_cast<m3g_camera *>(1);
    fail_allocation_after(0);
    EXPECT_EQ(m3g_camera_create(&c), M3G_NO_MEMORY);
    EXPECT_EQ(c, nullptr);
}

} // namespace
