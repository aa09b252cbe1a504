/*
 * Background (include/m3g/background.h; spec semantics 2.1/2.2: ALPHA and
 * COLOR clamped to [0, 1], x255, rounded half away from zero, each keeping the
 * other part of the color; CROP with 2 or 4 components, rounded, width and
 * height clamped to >= 0; section 4: World animates its Background).
 */
#include "appearance_test_util.h"

using namespace m3gtest;
using namespace m3gtest::appr;

namespace {

class BackgroundTest : public M3GTest {};

Ref<m3g_background> make_bg() {
    Ref<m3g_background> b;
    EXPECT_EQ(m3g_background_create(b.out()), M3G_OK);
    EXPECT_NE(b.get(), nullptr);
    return b;
}

Ref<m3g_image2d> image(int format, int w, int h) {
    Ref<m3g_image2d> img;
    EXPECT_EQ(m3g_image2d_create(format, w, h, img.out()), M3G_OK);
    return img;
}

std::vector<int32_t> crop(m3g_background *b) {
    return {m3g_background_get_crop_x(b), m3g_background_get_crop_y(b),
            m3g_background_get_crop_width(b), m3g_background_get_crop_height(b)};
}

TEST_F(BackgroundTest, ConstantValues) {
    EXPECT_EQ(M3G_BORDER, 32);
    EXPECT_EQ(M3G_REPEAT, 33);
}

TEST_F(BackgroundTest, Defaults) {
    Ref<m3g_background> b = make_bg();
    EXPECT_EQ(m3g_background_get_color(b), 0x00000000u);
    EXPECT_EQ(m3g_background_get_image(b), nullptr);
    EXPECT_EQ(m3g_background_get_image_mode_x(b), M3G_BORDER);
    EXPECT_EQ(m3g_background_get_image_mode_y(b), M3G_BORDER);
    EXPECT_EQ(crop(b), (std::vector<int32_t>{0, 0, 0, 0}));
    EXPECT_EQ(m3g_background_is_color_clear_enabled(b), 1);
    EXPECT_EQ(m3g_background_is_depth_clear_enabled(b), 1);
    EXPECT_EQ(m3g_object_get_class(b.obj()), M3G_CLASS_BACKGROUND);
    EXPECT_EQ(m3g_as_background(b.obj()), b.get());
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_as_background(g.obj()), nullptr);
    EXPECT_EQ(m3g_background_create(nullptr), M3G_NULL_POINTER);
}

TEST_F(BackgroundTest, ColorKeepsAlpha) {
    Ref<m3g_background> b = make_bg();
    m3g_background_set_color(b, 0x80123456u);
    EXPECT_EQ(m3g_background_get_color(b), 0x80123456u);
    m3g_background_set_color(b, 0xFFFFFFFFu);
    EXPECT_EQ(m3g_background_get_color(b), 0xFFFFFFFFu);
}

TEST_F(BackgroundTest, SetImageResetsTheCrop) {
    Ref<m3g_background> b = make_bg();
    ASSERT_EQ(m3g_background_set_crop(b, 5, 6, 7, 8), M3G_OK);
    Ref<m3g_image2d> rgb = image(M3G_RGB, 30, 20);
    ASSERT_EQ(m3g_background_set_image(b, rgb), M3G_OK);
    EXPECT_EQ(m3g_background_get_image(b), rgb.get());
    EXPECT_EQ(m3g_object_get_ref_count(rgb.obj()), 2);
    EXPECT_EQ(crop(b), (std::vector<int32_t>{0, 0, 30, 20}));
    // any size (no power-of-two rule); RGBA too
    Ref<m3g_image2d> rgba = image(M3G_RGBA, 7, 3);
    ASSERT_EQ(m3g_background_set_image(b, rgba), M3G_OK);
    EXPECT_EQ(m3g_object_get_ref_count(rgb.obj()), 1);
    EXPECT_EQ(crop(b), (std::vector<int32_t>{0, 0, 7, 3}));
    // NULL removes the image and leaves the crop alone
    ASSERT_EQ(m3g_background_set_crop(b, 1, 1, 2, 2), M3G_OK);
    ASSERT_EQ(m3g_background_set_image(b, nullptr), M3G_OK);
    EXPECT_EQ(m3g_background_get_image(b), nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(rgba.obj()), 1);
    EXPECT_EQ(crop(b), (std::vector<int32_t>{1, 1, 2, 2}));
}

TEST_F(BackgroundTest, SetImageRefusesOtherFormats) {
    Ref<m3g_background> b = make_bg();
    Ref<m3g_image2d> rgb = image(M3G_RGB, 4, 4);
    ASSERT_EQ(m3g_background_set_image(b, rgb), M3G_OK);
    ASSERT_EQ(m3g_background_set_crop(b, 1, 2, 3, 4), M3G_OK);
    for (int f : {M3G_IMAGE2D_ALPHA, M3G_LUMINANCE, M3G_LUMINANCE_ALPHA}) {
        Ref<m3g_image2d> bad = image(f, 2, 2);
        EXPECT_EQ(m3g_background_set_image(b, bad), M3G_INVALID_VALUE) << f;
        EXPECT_EQ(m3g_object_get_ref_count(bad.obj()), 1);
    }
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_background_set_image(b, (m3g_image2d *)g.get()), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_background_get_image(b), rgb.get()) << "kept";
    EXPECT_EQ(crop(b), (std::vector<int32_t>{1, 2, 3, 4})) << "kept";
}

TEST_F(BackgroundTest, ImageModes) {
    Ref<m3g_background> b = make_bg();
    ASSERT_EQ(m3g_background_set_image_mode(b, M3G_REPEAT, M3G_BORDER), M3G_OK);
    EXPECT_EQ(m3g_background_get_image_mode_x(b), M3G_REPEAT);
    EXPECT_EQ(m3g_background_get_image_mode_y(b), M3G_BORDER);
    ASSERT_EQ(m3g_background_set_image_mode(b, M3G_BORDER, M3G_REPEAT), M3G_OK);
    EXPECT_EQ(m3g_background_get_image_mode_x(b), M3G_BORDER);
    EXPECT_EQ(m3g_background_get_image_mode_y(b), M3G_REPEAT);
    EXPECT_EQ(m3g_background_set_image_mode(b, 31, M3G_BORDER), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_background_set_image_mode(b, M3G_REPEAT, 34), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_background_set_image_mode(b, M3G_WRAP_REPEAT, M3G_REPEAT), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_background_get_image_mode_x(b), M3G_BORDER);
    EXPECT_EQ(m3g_background_get_image_mode_y(b), M3G_REPEAT);
}

TEST_F(BackgroundTest, Crop) {
    Ref<m3g_background> b = make_bg();
    ASSERT_EQ(m3g_background_set_crop(b, -10, 20, 0, 0), M3G_OK); // anywhere, empty allowed
    EXPECT_EQ(crop(b), (std::vector<int32_t>{-10, 20, 0, 0}));
    ASSERT_EQ(m3g_background_set_crop(b, INT32_MAX, INT32_MIN, INT32_MAX, 5), M3G_OK);
    EXPECT_EQ(crop(b), (std::vector<int32_t>{INT32_MAX, INT32_MIN, INT32_MAX, 5}));
    ASSERT_EQ(m3g_background_set_crop(b, 1, 2, 3, 4), M3G_OK);
    EXPECT_EQ(m3g_background_set_crop(b, 0, 0, -1, 4), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_background_set_crop(b, 0, 0, 4, -1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_background_set_crop(b, 0, 0, INT32_MIN, INT32_MIN), M3G_INVALID_VALUE);
    EXPECT_EQ(crop(b), (std::vector<int32_t>{1, 2, 3, 4})) << "unchanged";
}

TEST_F(BackgroundTest, ClearEnables) {
    Ref<m3g_background> b = make_bg();
    m3g_background_set_color_clear_enable(b, 0);
    EXPECT_EQ(m3g_background_is_color_clear_enabled(b), 0);
    EXPECT_EQ(m3g_background_is_depth_clear_enabled(b), 1);
    m3g_background_set_depth_clear_enable(b, 0);
    EXPECT_EQ(m3g_background_is_depth_clear_enabled(b), 0);
    m3g_background_set_color_clear_enable(b, 3);
    EXPECT_EQ(m3g_background_is_color_clear_enabled(b), 1);
    EXPECT_EQ(m3g_background_is_depth_clear_enabled(b), 0);
    m3g_background_set_depth_clear_enable(b, -7);
    EXPECT_EQ(m3g_background_is_depth_clear_enabled(b), 1);
}

/* ---- animation -------------------------------------------------------------- */

TEST_F(BackgroundTest, AnimatableProperties) {
    Ref<m3g_background> b = make_bg();
    expect_animatable_exactly(b.obj(), {M3G_ALPHA, M3G_COLOR, M3G_CROP});
    // CROP takes 2 or 4 components; 3 is refused by the track itself
    Ref<m3g_keyframe_sequence> s4 = make_seq(1, 4, M3G_LINEAR);
    Ref<m3g_animation_track> t4 = make_track(s4, M3G_CROP);
    EXPECT_EQ(m3g_object_add_animation_track(b.obj(), t4), M3G_OK);
}

TEST_F(BackgroundTest, AnimateColorKeepsAlphaAndAlphaKeepsColor) {
    Ref<m3g_background> b = make_bg();
    m3g_background_set_color(b, 0x40AABBCCu);
    Ref<m3g_animation_controller> c = make_controller();
    {
        // (0.2, 0.5, 1) -> (51, 127.5 -> 128, 255) = 0x3380FF under alpha 0x40
        Ref<m3g_keyframe_sequence> s = constant_seq({0.2f, 0.5f, 1.0f});
        Ref<m3g_animation_track> t = attach(b.obj(), s, M3G_COLOR, c);
        EXPECT_EQ(animate_ok(b.obj(), 0), INF);
        EXPECT_EQ(m3g_background_get_color(b), 0x403380FFu);
        m3g_object_remove_animation_track(b.obj(), t);
    }
    {
        // 0.6 -> 153 = 0x99 over RGB 0x3380FF
        Ref<m3g_keyframe_sequence> s = constant_seq({0.6f});
        Ref<m3g_animation_track> t = attach(b.obj(), s, M3G_ALPHA, c);
        animate_ok(b.obj(), 0);
        EXPECT_EQ(m3g_background_get_color(b), 0x993380FFu);
        m3g_object_remove_animation_track(b.obj(), t);
    }
    {
        // clamped: alpha 1.7 -> 0xFF; color (-1, 2, 0.001) -> (0, 255, 0.255 -> 0)
        Ref<m3g_keyframe_sequence> a = constant_seq({1.7f});
        Ref<m3g_keyframe_sequence> rgb = constant_seq({-1.0f, 2.0f, 0.001f});
        Ref<m3g_animation_track> ta = attach(b.obj(), a, M3G_ALPHA, c);
        Ref<m3g_animation_track> tc = attach(b.obj(), rgb, M3G_COLOR, c);
        animate_ok(b.obj(), 0);
        EXPECT_EQ(m3g_background_get_color(b), 0xFF00FF00u);
    }
}

TEST_F(BackgroundTest, AnimateCropTwoComponentsMovesOnly) {
    // (1.5, -2.5) -> half away from zero: (2, -3); width and height stay
    Ref<m3g_background> b = make_bg();
    ASSERT_EQ(m3g_background_set_crop(b, 0, 0, 10, 20), M3G_OK);
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_keyframe_sequence> s = constant_seq({1.5f, -2.5f});
    Ref<m3g_animation_track> t = attach(b.obj(), s, M3G_CROP, c);
    animate_ok(b.obj(), 0);
    EXPECT_EQ(crop(b), (std::vector<int32_t>{2, -3, 10, 20}));
}

TEST_F(BackgroundTest, AnimateCropFourComponentsClampsTheSize) {
    // (0.4, -0.6, 10.5, -3) -> (0, -1, 11, clamp(-3) = 0)
    Ref<m3g_background> b = make_bg();
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_keyframe_sequence> s = constant_seq({0.4f, -0.6f, 10.5f, -3.0f});
    Ref<m3g_animation_track> t = attach(b.obj(), s, M3G_CROP, c);
    animate_ok(b.obj(), 0);
    EXPECT_EQ(crop(b), (std::vector<int32_t>{0, -1, 11, 0}));
    // (7, 8, -1.6, 2.4) -> (7, 8, clamp(-2) = 0, 2)
    m3g_object_remove_animation_track(b.obj(), t);
    Ref<m3g_keyframe_sequence> s2 = constant_seq({7.0f, 8.0f, -1.6f, 2.4f});
    Ref<m3g_animation_track> t2 = attach(b.obj(), s2, M3G_CROP, c);
    animate_ok(b.obj(), 0);
    EXPECT_EQ(crop(b), (std::vector<int32_t>{7, 8, 0, 2}));
}

TEST_F(BackgroundTest, AnimateCropInterpolates) {
    // LINEAR (0,0,0,0)@0 -> (10,20,30,40)@10: t = 3 -> (3, 6, 9, 12);
    // t = 5 -> (5, 10, 15, 20); t = 1 -> (1, 2, 3, 4)
    Ref<m3g_background> b = make_bg();
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_keyframe_sequence> s = make_seq(2, 4, M3G_LINEAR);
    key(s, 0, 0, {0, 0, 0, 0});
    key(s, 1, 10, {10, 20, 30, 40});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(s, 10), M3G_OK);
    Ref<m3g_animation_track> t = attach(b.obj(), s, M3G_CROP, c);
    EXPECT_EQ(animate_ok(b.obj(), 3), 1);
    EXPECT_EQ(crop(b), (std::vector<int32_t>{3, 6, 9, 12}));
    animate_ok(b.obj(), 5);
    EXPECT_EQ(crop(b), (std::vector<int32_t>{5, 10, 15, 20}));
    animate_ok(b.obj(), 1);
    EXPECT_EQ(crop(b), (std::vector<int32_t>{1, 2, 3, 4}));
}

TEST_F(BackgroundTest, WorldAnimatesItsBackground) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_background> b = make_bg();
    ASSERT_EQ(m3g_world_set_background(w, b), M3G_OK);
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_keyframe_sequence> s = make_seq(2, 1, M3G_LINEAR);
    key(s, 0, 0, {0.0f});
    key(s, 1, 10, {1.0f});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(s, 10), M3G_OK);
    Ref<m3g_animation_track> t = attach(b.obj(), s, M3G_ALPHA, c);
    // t = 5: alpha 0.5 -> 127.5 -> 128 = 0x80; still interpolating: validity 1
    EXPECT_EQ(animate_ok(w.obj(), 5), 1);
    EXPECT_EQ(m3g_background_get_color(b), 0x80000000u);
    // without the background the World has nothing to animate
    ASSERT_EQ(m3g_world_set_background(w, nullptr), M3G_OK);
    EXPECT_EQ(animate_ok(w.obj(), 10), INF);
    EXPECT_EQ(m3g_background_get_color(b), 0x80000000u);
}

/* ---- references, duplicate --------------------------------------------------- */

TEST_F(BackgroundTest, ReferencesAndFind) {
    Ref<m3g_background> b = make_bg();
    EXPECT_TRUE(references(b.obj()).empty());
    Ref<m3g_image2d> img = image(M3G_RGB, 2, 2);
    ASSERT_EQ(m3g_background_set_image(b, img), M3G_OK);
    Ref<m3g_keyframe_sequence> s = constant_seq({1.0f});
    Ref<m3g_animation_track> t = attach(b.obj(), s, M3G_ALPHA, nullptr);
    std::vector<m3g_object *> r = references(b.obj());
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[0], t.obj()); // tracks first
    EXPECT_EQ(r[1], img.obj());
    m3g_object_set_user_id(img.obj(), 3);
    EXPECT_EQ(find_object(b.obj(), 3), img.obj());
}

TEST_F(BackgroundTest, DuplicateSharesTheImage) {
    Ref<m3g_background> b = make_bg();
    Ref<m3g_image2d> img = image(M3G_RGBA, 8, 8);
    ASSERT_EQ(m3g_background_set_image(b, img), M3G_OK);
    m3g_background_set_color(b, 0x11223344u);
    ASSERT_EQ(m3g_background_set_image_mode(b, M3G_REPEAT, M3G_REPEAT), M3G_OK);
    ASSERT_EQ(m3g_background_set_crop(b, -1, 2, 3, 4), M3G_OK);
    m3g_background_set_depth_clear_enable(b, 0);
    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(b.obj(), d.out()), M3G_OK);
    m3g_background *c = m3g_as_background(d);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(m3g_background_get_image(c), img.get());
    EXPECT_EQ(m3g_object_get_ref_count(img.obj()), 3);
    EXPECT_EQ(m3g_background_get_color(c), 0x11223344u);
    EXPECT_EQ(m3g_background_get_image_mode_x(c), M3G_REPEAT);
    EXPECT_EQ(m3g_background_get_image_mode_y(c), M3G_REPEAT);
    EXPECT_EQ(crop(c), (std::vector<int32_t>{-1, 2, 3, 4}));
    EXPECT_EQ(m3g_background_is_depth_clear_enabled(c), 0);
    EXPECT_EQ(m3g_background_is_color_clear_enabled(c), 1);
    ASSERT_EQ(m3g_background_set_image(c, nullptr), M3G_OK);
    EXPECT_EQ(m3g_background_get_image(b), img.get());
    EXPECT_EQ(m3g_object_get_ref_count(img.obj()), 2);
}

TEST_F(BackgroundTest, DuplicateWithoutImage) {
    Ref<m3g_background> b = make_bg();
    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(b.obj(), d.out()), M3G_OK);
    EXPECT_EQ(m3g_background_get_image(m3g_as_background(d)), nullptr);
}

TEST_F(BackgroundTest, OutOfMemory) {
    m3g_background *b = (m3g_background *)0x1;
    fail_allocation_after(0);
    EXPECT_EQ(m3g_background_create(&b), M3G_NO_MEMORY);
    EXPECT_EQ(b, nullptr);
    Ref<m3g_background> ok = make_bg();
    Ref<m3g_image2d> img = image(M3G_RGB, 1, 1);
    ASSERT_EQ(m3g_background_set_image(ok, img), M3G_OK);
    m3g_object *d = (m3g_object *)0x1;
    fail_allocation_after(0);
    EXPECT_EQ(m3g_object_duplicate(ok.obj(), &d), M3G_NO_MEMORY);
    EXPECT_EQ(d, nullptr);
    stop_failing_allocations();
    EXPECT_EQ(m3g_object_get_ref_count(img.obj()), 2);
}

} // namespace
