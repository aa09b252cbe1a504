/*
 * PolygonMode (include/m3g/polygon_mode.h; spec semantics 2.1: not
 * animatable; 8.4 for the fields and constants).
 */
#include "appearance_test_util.h"

using namespace m3gtest;
using namespace m3gtest::appr;

namespace {

class PolygonModeTest : public M3GTest {};

Ref<m3g_polygon_mode> make_pm() {
    Ref<m3g_polygon_mode> pm;
    EXPECT_EQ(m3g_polygon_mode_create(pm.out()), M3G_OK);
    EXPECT_NE(pm.get(), nullptr);
    return pm;
}

TEST_F(PolygonModeTest, ConstantValues) {
    EXPECT_EQ(M3G_CULL_BACK, 160);
    EXPECT_EQ(M3G_CULL_FRONT, 161);
    EXPECT_EQ(M3G_CULL_NONE, 162);
    EXPECT_EQ(M3G_SHADE_FLAT, 164);
    EXPECT_EQ(M3G_SHADE_SMOOTH, 165);
    EXPECT_EQ(M3G_WINDING_CCW, 168);
    EXPECT_EQ(M3G_WINDING_CW, 169);
}

TEST_F(PolygonModeTest, Defaults) {
    Ref<m3g_polygon_mode> pm = make_pm();
    EXPECT_EQ(m3g_object_get_ref_count(pm.obj()), 1);
    EXPECT_EQ(m3g_polygon_mode_get_culling(pm), M3G_CULL_BACK);
    EXPECT_EQ(m3g_polygon_mode_get_shading(pm), M3G_SHADE_SMOOTH);
    EXPECT_EQ(m3g_polygon_mode_get_winding(pm), M3G_WINDING_CCW);
    EXPECT_EQ(m3g_polygon_mode_is_two_sided_lighting_enabled(pm), 0);
    EXPECT_EQ(m3g_polygon_mode_is_local_camera_lighting_enabled(pm), 0);
    EXPECT_EQ(m3g_polygon_mode_is_perspective_correction_enabled(pm), 0);
}

TEST_F(PolygonModeTest, ClassAndCasts) {
    Ref<m3g_polygon_mode> pm = make_pm();
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_object_get_class(pm.obj()), M3G_CLASS_POLYGON_MODE);
    EXPECT_TRUE(m3g_object_is_instance(pm.obj(), M3G_CLASS_OBJECT3D));
    EXPECT_EQ(m3g_as_polygon_mode(pm.obj()), pm.get());
    EXPECT_EQ(m3g_as_polygon_mode(g.obj()), nullptr);
    EXPECT_EQ(m3g_as_compositing_mode(pm.obj()), nullptr);
    EXPECT_EQ(m3g_polygon_mode_create(nullptr), M3G_NULL_POINTER);
}

TEST_F(PolygonModeTest, Culling) {
    Ref<m3g_polygon_mode> pm = make_pm();
    for (int m : {M3G_CULL_FRONT, M3G_CULL_NONE, M3G_CULL_BACK}) {
        EXPECT_EQ(m3g_polygon_mode_set_culling(pm, m), M3G_OK);
        EXPECT_EQ(m3g_polygon_mode_get_culling(pm), m);
    }
    ASSERT_EQ(m3g_polygon_mode_set_culling(pm, M3G_CULL_NONE), M3G_OK);
    for (int bad : {159, 163, M3G_SHADE_FLAT, 0, -1}) {
        EXPECT_EQ(m3g_polygon_mode_set_culling(pm, bad), M3G_INVALID_VALUE) << bad;
        EXPECT_EQ(m3g_polygon_mode_get_culling(pm), M3G_CULL_NONE);
    }
}

TEST_F(PolygonModeTest, Shading) {
    Ref<m3g_polygon_mode> pm = make_pm();
    EXPECT_EQ(m3g_polygon_mode_set_shading(pm, M3G_SHADE_FLAT), M3G_OK);
    EXPECT_EQ(m3g_polygon_mode_get_shading(pm), M3G_SHADE_FLAT);
    for (int bad : {163, 166, M3G_CULL_BACK, M3G_WINDING_CCW, 0}) {
        EXPECT_EQ(m3g_polygon_mode_set_shading(pm, bad), M3G_INVALID_VALUE) << bad;
        EXPECT_EQ(m3g_polygon_mode_get_shading(pm), M3G_SHADE_FLAT);
    }
    EXPECT_EQ(m3g_polygon_mode_set_shading(pm, M3G_SHADE_SMOOTH), M3G_OK);
    EXPECT_EQ(m3g_polygon_mode_get_shading(pm), M3G_SHADE_SMOOTH);
}

TEST_F(PolygonModeTest, Winding) {
    Ref<m3g_polygon_mode> pm = make_pm();
    EXPECT_EQ(m3g_polygon_mode_set_winding(pm, M3G_WINDING_CW), M3G_OK);
    EXPECT_EQ(m3g_polygon_mode_get_winding(pm), M3G_WINDING_CW);
    for (int bad : {167, 170, M3G_SHADE_SMOOTH, 0}) {
        EXPECT_EQ(m3g_polygon_mode_set_winding(pm, bad), M3G_INVALID_VALUE) << bad;
        EXPECT_EQ(m3g_polygon_mode_get_winding(pm), M3G_WINDING_CW);
    }
    EXPECT_EQ(m3g_polygon_mode_set_winding(pm, M3G_WINDING_CCW), M3G_OK);
    EXPECT_EQ(m3g_polygon_mode_get_winding(pm), M3G_WINDING_CCW);
}

TEST_F(PolygonModeTest, FlagsAreIndependent) {
    Ref<m3g_polygon_mode> pm = make_pm();
    m3g_polygon_mode_set_two_sided_lighting_enable(pm, 1);
    EXPECT_EQ(m3g_polygon_mode_is_two_sided_lighting_enabled(pm), 1);
    EXPECT_EQ(m3g_polygon_mode_is_local_camera_lighting_enabled(pm), 0);
    EXPECT_EQ(m3g_polygon_mode_is_perspective_correction_enabled(pm), 0);
    m3g_polygon_mode_set_local_camera_lighting_enable(pm, 5); // non-zero is true
    EXPECT_EQ(m3g_polygon_mode_is_local_camera_lighting_enabled(pm), 1);
    EXPECT_EQ(m3g_polygon_mode_is_perspective_correction_enabled(pm), 0);
    m3g_polygon_mode_set_perspective_correction_enable(pm, -3);
    EXPECT_EQ(m3g_polygon_mode_is_perspective_correction_enabled(pm), 1);
    m3g_polygon_mode_set_two_sided_lighting_enable(pm, 0);
    EXPECT_EQ(m3g_polygon_mode_is_two_sided_lighting_enabled(pm), 0);
    EXPECT_EQ(m3g_polygon_mode_is_local_camera_lighting_enabled(pm), 1);
    m3g_polygon_mode_set_local_camera_lighting_enable(pm, 0);
    m3g_polygon_mode_set_perspective_correction_enable(pm, 0);
    EXPECT_EQ(m3g_polygon_mode_is_local_camera_lighting_enabled(pm), 0);
    EXPECT_EQ(m3g_polygon_mode_is_perspective_correction_enabled(pm), 0);
}

TEST_F(PolygonModeTest, NothingIsAnimatable) {
    Ref<m3g_polygon_mode> pm = make_pm();
    expect_animatable_exactly(pm.obj(), {});
    EXPECT_EQ(animate_ok(pm.obj(), 100), INF);
}

TEST_F(PolygonModeTest, ReferencesAndFind) {
    Ref<m3g_polygon_mode> pm = make_pm();
    EXPECT_TRUE(references(pm.obj()).empty());
    m3g_object_set_user_id(pm.obj(), -4);
    EXPECT_EQ(find_object(pm.obj(), -4), pm.obj());
    EXPECT_EQ(find_object(pm.obj(), 0), nullptr);
}

TEST_F(PolygonModeTest, DuplicateCopiesEveryValue) {
    Ref<m3g_polygon_mode> pm = make_pm();
    ASSERT_EQ(m3g_polygon_mode_set_culling(pm, M3G_CULL_FRONT), M3G_OK);
    ASSERT_EQ(m3g_polygon_mode_set_shading(pm, M3G_SHADE_FLAT), M3G_OK);
    ASSERT_EQ(m3g_polygon_mode_set_winding(pm, M3G_WINDING_CW), M3G_OK);
    m3g_polygon_mode_set_local_camera_lighting_enable(pm, 1);
    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(pm.obj(), d.out()), M3G_OK);
    m3g_polygon_mode *p = m3g_as_polygon_mode(d);
    ASSERT_NE(p, nullptr);
    EXPECT_NE(p, pm.get());
    EXPECT_EQ(m3g_polygon_mode_get_culling(p), M3G_CULL_FRONT);
    EXPECT_EQ(m3g_polygon_mode_get_shading(p), M3G_SHADE_FLAT);
    EXPECT_EQ(m3g_polygon_mode_get_winding(p), M3G_WINDING_CW);
    EXPECT_EQ(m3g_polygon_mode_is_two_sided_lighting_enabled(p), 0);
    EXPECT_EQ(m3g_polygon_mode_is_local_camera_lighting_enabled(p), 1);
    EXPECT_EQ(m3g_polygon_mode_is_perspective_correction_enabled(p), 0);
    ASSERT_EQ(m3g_polygon_mode_set_culling(p, M3G_CULL_NONE), M3G_OK);
    EXPECT_EQ(m3g_polygon_mode_get_culling(pm), M3G_CULL_FRONT);
}

TEST_F(PolygonModeTest, OutOfMemory) {
    m3g_polygon_mode *pm = (m3g_polygon_mode *)0x1;
    fail_allocation_after(0);
    EXPECT_EQ(m3g_polygon_mode_create(&pm), M3G_NO_MEMORY);
    EXPECT_EQ(pm, nullptr);
    Ref<m3g_polygon_mode> ok = make_pm();
    m3g_object *d = (m3g_object *)0x1;
    fail_allocation_after(0);
    EXPECT_EQ(m3g_object_duplicate(ok.obj(), &d), M3G_NO_MEMORY);
    EXPECT_EQ(d, nullptr);
    stop_failing_allocations();
    EXPECT_EQ(live_blocks(), 1);
}

} // namespace
