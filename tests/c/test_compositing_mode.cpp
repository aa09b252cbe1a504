/*
 * CompositingMode (include/m3g/compositing_mode.h; spec semantics 2.1: not
 * animatable; 8.4 for the fields and the blending constants 64..68).
 */
#include "appearance_test_util.h"

#include <cmath>

using namespace m3gtest;
using namespace m3gtest::appr;

namespace {

class CompositingModeTest : public M3GTest {};

Ref<m3g_compositing_mode> make_cm() {
    Ref<m3g_compositing_mode> cm;
    EXPECT_EQ(m3g_compositing_mode_create(cm.out()), M3G_OK);
    EXPECT_NE(cm.get(), nullptr);
    return cm;
}

TEST_F(CompositingModeTest, ConstantValues) {
    EXPECT_EQ(M3G_COMPOSITING_MODE_ALPHA, 64);
    EXPECT_EQ(M3G_ALPHA_ADD, 65);
    EXPECT_EQ(M3G_MODULATE, 66);
    EXPECT_EQ(M3G_MODULATE_X2, 67);
    EXPECT_EQ(M3G_REPLACE, 68);
}

TEST_F(CompositingModeTest, Defaults) {
    Ref<m3g_compositing_mode> cm = make_cm();
    EXPECT_EQ(m3g_object_get_ref_count(cm.obj()), 1);
    EXPECT_EQ(m3g_compositing_mode_get_blending(cm), M3G_REPLACE);
    EXPECT_EQ(m3g_compositing_mode_get_alpha_threshold(cm), 0.0f);
    EXPECT_EQ(m3g_compositing_mode_get_depth_offset_factor(cm), 0.0f);
    EXPECT_EQ(m3g_compositing_mode_get_depth_offset_units(cm), 0.0f);
    EXPECT_EQ(m3g_compositing_mode_is_depth_test_enabled(cm), 1);
    EXPECT_EQ(m3g_compositing_mode_is_depth_write_enabled(cm), 1);
    EXPECT_EQ(m3g_compositing_mode_is_color_write_enabled(cm), 1);
    EXPECT_EQ(m3g_compositing_mode_is_alpha_write_enabled(cm), 1);
    EXPECT_EQ(m3g_object_get_user_id(cm.obj()), 0);
    EXPECT_EQ(m3g_object_get_animation_track_count(cm.obj()), 0);
}

TEST_F(CompositingModeTest, ClassAndCasts) {
    Ref<m3g_compositing_mode> cm = make_cm();
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_object_get_class(cm.obj()), M3G_CLASS_COMPOSITING_MODE);
    EXPECT_TRUE(m3g_object_is_instance(cm.obj(), M3G_CLASS_OBJECT3D));
    EXPECT_FALSE(m3g_object_is_instance(cm.obj(), M3G_CLASS_TRANSFORMABLE));
    EXPECT_EQ(m3g_as_compositing_mode(cm.obj()), cm.get());
    EXPECT_EQ(m3g_as_compositing_mode(g.obj()), nullptr);
    EXPECT_EQ(m3g_as_compositing_mode(nullptr), nullptr);
    EXPECT_EQ(m3g_as_polygon_mode(cm.obj()), nullptr);
}

TEST_F(CompositingModeTest, CreateNullOut) {
    EXPECT_EQ(m3g_compositing_mode_create(nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(live_blocks(), 0);
}

TEST_F(CompositingModeTest, Blending) {
    Ref<m3g_compositing_mode> cm = make_cm();
    for (int mode : {M3G_COMPOSITING_MODE_ALPHA, M3G_ALPHA_ADD, M3G_MODULATE, M3G_MODULATE_X2,
                     M3G_REPLACE}) {
        EXPECT_EQ(m3g_compositing_mode_set_blending(cm, mode), M3G_OK) << mode;
        EXPECT_EQ(m3g_compositing_mode_get_blending(cm), mode);
    }
    ASSERT_EQ(m3g_compositing_mode_set_blending(cm, M3G_ALPHA_ADD), M3G_OK);
    for (int bad : {63, 69, 0, -1, M3G_ALPHA /* 256: AnimationTrack's ALPHA */, INT32_MIN}) {
        EXPECT_EQ(m3g_compositing_mode_set_blending(cm, bad), M3G_INVALID_VALUE) << bad;
        EXPECT_EQ(m3g_compositing_mode_get_blending(cm), M3G_ALPHA_ADD) << "unchanged";
    }
}

TEST_F(CompositingModeTest, AlphaThresholdRange) {
    Ref<m3g_compositing_mode> cm = make_cm();
    for (float t : {0.0f, 0.25f, 0.5f, 1.0f}) {
        EXPECT_EQ(m3g_compositing_mode_set_alpha_threshold(cm, t), M3G_OK) << t;
        EXPECT_EQ(m3g_compositing_mode_get_alpha_threshold(cm), t); // stored as given
    }
    ASSERT_EQ(m3g_compositing_mode_set_alpha_threshold(cm, 0.75f), M3G_OK);
    for (float bad : {-0.001f, 1.001f, -1.0f, 2.0f, std::nanf(""), INFINITY, -INFINITY}) {
        EXPECT_EQ(m3g_compositing_mode_set_alpha_threshold(cm, bad), M3G_INVALID_VALUE) << bad;
        EXPECT_EQ(m3g_compositing_mode_get_alpha_threshold(cm), 0.75f) << "unchanged";
    }
}

TEST_F(CompositingModeTest, DepthOffsetTakesAnyValues) {
    Ref<m3g_compositing_mode> cm = make_cm();
    m3g_compositing_mode_set_depth_offset(cm, -2.5f, 100.0f);
    EXPECT_EQ(m3g_compositing_mode_get_depth_offset_factor(cm), -2.5f);
    EXPECT_EQ(m3g_compositing_mode_get_depth_offset_units(cm), 100.0f);
    m3g_compositing_mode_set_depth_offset(cm, 1e6f, -3.0f);
    EXPECT_EQ(m3g_compositing_mode_get_depth_offset_factor(cm), 1e6f);
    EXPECT_EQ(m3g_compositing_mode_get_depth_offset_units(cm), -3.0f);
}

TEST_F(CompositingModeTest, EnablesAreIndependent) {
    Ref<m3g_compositing_mode> cm = make_cm();
    m3g_compositing_mode_set_depth_test_enable(cm, 0);
    EXPECT_EQ(m3g_compositing_mode_is_depth_test_enabled(cm), 0);
    EXPECT_EQ(m3g_compositing_mode_is_depth_write_enabled(cm), 1);
    EXPECT_EQ(m3g_compositing_mode_is_color_write_enabled(cm), 1);
    EXPECT_EQ(m3g_compositing_mode_is_alpha_write_enabled(cm), 1);
    m3g_compositing_mode_set_depth_write_enable(cm, 0);
    EXPECT_EQ(m3g_compositing_mode_is_depth_write_enabled(cm), 0);
    m3g_compositing_mode_set_color_write_enable(cm, 0);
    EXPECT_EQ(m3g_compositing_mode_is_color_write_enabled(cm), 0);
    EXPECT_EQ(m3g_compositing_mode_is_alpha_write_enabled(cm), 1);
    m3g_compositing_mode_set_alpha_write_enable(cm, 0);
    EXPECT_EQ(m3g_compositing_mode_is_alpha_write_enabled(cm), 0);
    // any non-zero value is true, read back as 1
    m3g_compositing_mode_set_depth_test_enable(cm, 42);
    m3g_compositing_mode_set_depth_write_enable(cm, -1);
    m3g_compositing_mode_set_color_write_enable(cm, 2);
    m3g_compositing_mode_set_alpha_write_enable(cm, 256);
    EXPECT_EQ(m3g_compositing_mode_is_depth_test_enabled(cm), 1);
    EXPECT_EQ(m3g_compositing_mode_is_depth_write_enabled(cm), 1);
    EXPECT_EQ(m3g_compositing_mode_is_color_write_enabled(cm), 1);
    EXPECT_EQ(m3g_compositing_mode_is_alpha_write_enabled(cm), 1);
}

TEST_F(CompositingModeTest, NothingIsAnimatable) {
    Ref<m3g_compositing_mode> cm = make_cm();
    expect_animatable_exactly(cm.obj(), {});
    EXPECT_EQ(animate_ok(cm.obj(), 0), INF);
}

TEST_F(CompositingModeTest, ReferencesAndFind) {
    Ref<m3g_compositing_mode> cm = make_cm();
    EXPECT_TRUE(references(cm.obj()).empty());
    m3g_object_set_user_id(cm.obj(), 77);
    EXPECT_EQ(find_object(cm.obj(), 77), cm.obj());
    EXPECT_EQ(find_object(cm.obj(), 78), nullptr);
}

TEST_F(CompositingModeTest, DuplicateCopiesEveryValue) {
    Ref<m3g_compositing_mode> cm = make_cm();
    ASSERT_EQ(m3g_compositing_mode_set_blending(cm, M3G_MODULATE_X2), M3G_OK);
    ASSERT_EQ(m3g_compositing_mode_set_alpha_threshold(cm, 0.5f), M3G_OK);
    m3g_compositing_mode_set_depth_offset(cm, 1.5f, -2.0f);
    m3g_compositing_mode_set_depth_test_enable(cm, 0);
    m3g_compositing_mode_set_alpha_write_enable(cm, 0);
    m3g_object_set_user_id(cm.obj(), 9);

    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(cm.obj(), d.out()), M3G_OK);
    m3g_compositing_mode *c = m3g_as_compositing_mode(d);
    ASSERT_NE(c, nullptr);
    EXPECT_NE(c, cm.get());
    EXPECT_EQ(m3g_object_get_ref_count(d), 1);
    EXPECT_EQ(m3g_object_get_user_id(d), 9);
    EXPECT_EQ(m3g_compositing_mode_get_blending(c), M3G_MODULATE_X2);
    EXPECT_EQ(m3g_compositing_mode_get_alpha_threshold(c), 0.5f);
    EXPECT_EQ(m3g_compositing_mode_get_depth_offset_factor(c), 1.5f);
    EXPECT_EQ(m3g_compositing_mode_get_depth_offset_units(c), -2.0f);
    EXPECT_EQ(m3g_compositing_mode_is_depth_test_enabled(c), 0);
    EXPECT_EQ(m3g_compositing_mode_is_depth_write_enabled(c), 1);
    EXPECT_EQ(m3g_compositing_mode_is_color_write_enabled(c), 1);
    EXPECT_EQ(m3g_compositing_mode_is_alpha_write_enabled(c), 0);
    // independent afterwards
    ASSERT_EQ(m3g_compositing_mode_set_blending(c, M3G_ALPHA_ADD), M3G_OK);
    EXPECT_EQ(m3g_compositing_mode_get_blending(cm), M3G_MODULATE_X2);
}

TEST_F(CompositingModeTest, OutOfMemory) {
    m3g_compositing_mode *cm = (m3g_compositing_mode *)0x1;
    fail_allocation_after(0);
    EXPECT_EQ(m3g_compositing_mode_create(&cm), M3G_NO_MEMORY);
    EXPECT_EQ(cm, nullptr);
    Ref<m3g_compositing_mode> ok = make_cm();
    m3g_object *d = (m3g_object *)0x1;
    fail_allocation_after(0);
    EXPECT_EQ(m3g_object_duplicate(ok.obj(), &d), M3G_NO_MEMORY);
    EXPECT_EQ(d, nullptr);
    stop_failing_allocations();
    EXPECT_EQ(live_blocks(), 1);
}

} // namespace
