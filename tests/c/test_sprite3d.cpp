/*
 * Sprite3D (include/m3g/sprite3d.h; spec semantics 2.2 CROP, 4 traversal,
 * 6.3).
 */
#include "m3g_test_util.h"

using namespace m3gtest;

namespace {

class Sprite3DTest : public M3GTest {};

Ref<m3g_image2d> make_image(int w, int h, int format = M3G_RGBA) {
    Ref<m3g_image2d> img;
    EXPECT_EQ(m3g_image2d_create(format, w, h, img.out()), M3G_OK);
    return img;
}

Ref<m3g_appearance> make_appearance() {
    Ref<m3g_appearance> a;
    EXPECT_EQ(m3g_appearance_create(a.out()), M3G_OK);
    return a;
}

Ref<m3g_sprite3d> make_sprite(int scaled, m3g_image2d *img, m3g_appearance *app) {
    Ref<m3g_sprite3d> s;
    EXPECT_EQ(m3g_sprite3d_create(scaled, img, app, s.out()), M3G_OK);
    EXPECT_NE(s.get(), nullptr);
    return s;
}

std::vector<int32_t> crop(m3g_sprite3d *s) {
    return {m3g_sprite3d_get_crop_x(s), m3g_sprite3d_get_crop_y(s),
            m3g_sprite3d_get_crop_width(s), m3g_sprite3d_get_crop_height(s)};
}

std::vector<m3g_object *> references(m3g_object *o) {
    int n = -1;
    EXPECT_EQ(m3g_object_get_references(o, nullptr, 0, &n), M3G_OK);
    std::vector<m3g_object *> v((size_t)(n > 0 ? n : 0), nullptr);
    if (n > 0) {
        EXPECT_EQ(m3g_object_get_references(o, v.data(), n, &n), M3G_OK);
    }
    return v;
}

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

typedef std::vector<int32_t> Crop;

TEST_F(Sprite3DTest, CreateErrors) {
    Ref<m3g_image2d> img = make_image(8, 4);
    Ref<m3g_appearance> app = make_appearance();
    Ref<m3g_group> g = make_group();
    m3g_sprite3d *s = reinterpret_cast<m3g_sprite3d *>(1);
    EXPECT_EQ(m3g_sprite3d_create(1, img, app, nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_sprite3d_create(1, nullptr, app, &s), M3G_NULL_POINTER);
    EXPECT_EQ(s, nullptr);
    EXPECT_EQ(m3g_sprite3d_create(1, (m3g_image2d *)g.get(), app, &s), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_sprite3d_create(1, img, (m3g_appearance *)g.get(), &s), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_object_get_ref_count(img.obj()), 1);
    EXPECT_EQ(m3g_object_get_ref_count(app.obj()), 1);
    fail_allocation_after(0);
    EXPECT_EQ(m3g_sprite3d_create(1, img, app, &s), M3G_NO_MEMORY);
    EXPECT_EQ(s, nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(img.obj()), 1);
}

TEST_F(Sprite3DTest, Defaults) {
    Ref<m3g_image2d> img = make_image(8, 4);
    Ref<m3g_appearance> app = make_appearance();
    Ref<m3g_sprite3d> s = make_sprite(1, img, app);
    EXPECT_EQ(m3g_object_get_class(s.obj()), M3G_CLASS_SPRITE3D);
    EXPECT_EQ((void *)m3g_as_sprite3d(s.obj()), (void *)s.get());
    EXPECT_NE(m3g_as_node(s.obj()), nullptr);
    EXPECT_EQ(m3g_as_sprite3d(img.obj()), nullptr);
    EXPECT_EQ(m3g_sprite3d_is_scaled(s), 1);
    EXPECT_EQ(m3g_sprite3d_get_image(s), img.get());
    EXPECT_EQ(m3g_sprite3d_get_appearance(s), app.get());
    EXPECT_EQ(crop(s), Crop({0, 0, 8, 4}));
    EXPECT_EQ(m3g_object_get_ref_count(img.obj()), 2);
    EXPECT_EQ(m3g_object_get_ref_count(app.obj()), 2);
    Ref<m3g_sprite3d> u = make_sprite(0, img, nullptr);
    EXPECT_EQ(m3g_sprite3d_is_scaled(u), 0);
    EXPECT_EQ(m3g_sprite3d_get_appearance(u), nullptr);
    Ref<m3g_sprite3d> seven = make_sprite(7, img, nullptr);
    EXPECT_EQ(m3g_sprite3d_is_scaled(seven), 1);
}

TEST_F(Sprite3DTest, InitialCropIsClampedToTheMaximum) {
    Ref<m3g_image2d> img = make_image(5000, 3, M3G_LUMINANCE);
    Ref<m3g_sprite3d> s = make_sprite(1, img, nullptr);
    EXPECT_EQ(crop(s), Crop({0, 0, M3G_MAX_SPRITE_CROP_DIMENSION, 3}));
    EXPECT_EQ(M3G_MAX_SPRITE_CROP_DIMENSION, 4096);
}

TEST_F(Sprite3DTest, SetImageResetsCrop) {
    Ref<m3g_image2d> a = make_image(8, 4), b = make_image(16, 32, M3G_RGB);
    Ref<m3g_group> g = make_group();
    Ref<m3g_sprite3d> s = make_sprite(0, a, nullptr);
    ASSERT_EQ(m3g_sprite3d_set_crop(s, 1, 2, -3, 4), M3G_OK);
    EXPECT_EQ(m3g_sprite3d_set_image(s, nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_sprite3d_set_image(s, (m3g_image2d *)g.get()), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_sprite3d_get_image(s), a.get()); // unchanged
    EXPECT_EQ(crop(s), Crop({1, 2, -3, 4}));
    ASSERT_EQ(m3g_sprite3d_set_image(s, b), M3G_OK);
    EXPECT_EQ(m3g_sprite3d_get_image(s), b.get());
    EXPECT_EQ(crop(s), Crop({0, 0, 16, 32}));
    EXPECT_EQ(m3g_object_get_ref_count(a.obj()), 1); // released
    EXPECT_EQ(m3g_object_get_ref_count(b.obj()), 2);
    ASSERT_EQ(m3g_sprite3d_set_crop(s, 5, 5, 5, 5), M3G_OK);
    ASSERT_EQ(m3g_sprite3d_set_image(s, b), M3G_OK); // the same image again also resets
    EXPECT_EQ(crop(s), Crop({0, 0, 16, 32}));
    EXPECT_EQ(m3g_object_get_ref_count(b.obj()), 2);
}

TEST_F(Sprite3DTest, SetAppearance) {
    Ref<m3g_image2d> img = make_image(2, 2);
    Ref<m3g_appearance> a = make_appearance(), b = make_appearance();
    Ref<m3g_group> g = make_group();
    Ref<m3g_sprite3d> s = make_sprite(1, img, a);
    EXPECT_EQ(m3g_sprite3d_set_appearance(s, (m3g_appearance *)g.get()), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_sprite3d_get_appearance(s), a.get());
    ASSERT_EQ(m3g_sprite3d_set_appearance(s, b), M3G_OK);
    EXPECT_EQ(m3g_sprite3d_get_appearance(s), b.get());
    EXPECT_EQ(m3g_object_get_ref_count(a.obj()), 1);
    ASSERT_EQ(m3g_sprite3d_set_appearance(s, nullptr), M3G_OK);
    EXPECT_EQ(m3g_sprite3d_get_appearance(s), nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(b.obj()), 1);
}

TEST_F(Sprite3DTest, SetCropLimitsAndMirroring) {
    Ref<m3g_image2d> img = make_image(8, 8);
    Ref<m3g_sprite3d> s = make_sprite(1, img, nullptr);
    ASSERT_EQ(m3g_sprite3d_set_crop(s, -100, 200000, -8, -2), M3G_OK);
    EXPECT_EQ(crop(s), Crop({-100, 200000, -8, -2}));
    EXPECT_EQ(m3g_sprite3d_set_crop(s, 0, 0, 4096, -4096), M3G_OK);
    EXPECT_EQ(crop(s), Crop({0, 0, 4096, -4096}));
    EXPECT_EQ(m3g_sprite3d_set_crop(s, 1, 1, 4097, 1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_sprite3d_set_crop(s, 1, 1, -4097, 1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_sprite3d_set_crop(s, 1, 1, 1, 4097), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_sprite3d_set_crop(s, 1, 1, 1, INT32_MIN), M3G_INVALID_VALUE);
    EXPECT_EQ(crop(s), Crop({0, 0, 4096, -4096}));
    EXPECT_EQ(m3g_sprite3d_set_crop(s, 3, 4, 0, 0), M3G_OK); // empty is allowed
    EXPECT_EQ(crop(s), Crop({3, 4, 0, 0}));
}

TEST_F(Sprite3DTest, ReferencesInOrder) {
    Ref<m3g_image2d> img = make_image(2, 2);
    Ref<m3g_appearance> app = make_appearance();
    Ref<m3g_sprite3d> s = make_sprite(1, img, app);
    EXPECT_EQ(references(s.obj()), std::vector<m3g_object *>({img.obj(), app.obj()}));
    Ref<m3g_keyframe_sequence> seq = make_seq(1, 2, M3G_STEP);
    Ref<m3g_animation_track> t = make_track(seq, M3G_CROP);
    ASSERT_EQ(m3g_object_add_animation_track(s.obj(), t), M3G_OK);
    EXPECT_EQ(references(s.obj()),
              std::vector<m3g_object *>({t.obj(), img.obj(), app.obj()})); // tracks first
    ASSERT_EQ(m3g_sprite3d_set_appearance(s, nullptr), M3G_OK);
    EXPECT_EQ(references(s.obj()), std::vector<m3g_object *>({t.obj(), img.obj()}));
}

TEST_F(Sprite3DTest, FindReachesImageAndAppearance) {
    Ref<m3g_image2d> img = make_image(2, 2);
    Ref<m3g_appearance> app = make_appearance();
    Ref<m3g_group> g = make_group();
    Ref<m3g_sprite3d> s = make_sprite(1, img, app);
    ASSERT_EQ(m3g_group_add_child(g, m3g_as_node(s.obj())), M3G_OK);
    m3g_object_set_user_id(img.obj(), 10);
    m3g_object_set_user_id(app.obj(), 11);
    m3g_object_set_user_id(s.obj(), 12);
    EXPECT_EQ(find_object(g.obj(), 10), img.obj());
    EXPECT_EQ(find_object(g.obj(), 11), app.obj());
    EXPECT_EQ(find_object(g.obj(), 12), s.obj());
}

TEST_F(Sprite3DTest, DuplicateSharesImageAndAppearance) {
    Ref<m3g_image2d> img = make_image(8, 4);
    Ref<m3g_appearance> app = make_appearance();
    Ref<m3g_sprite3d> s = make_sprite(0, img, app);
    ASSERT_EQ(m3g_sprite3d_set_crop(s, 1, 2, -3, 4), M3G_OK);
    Ref<m3g_sprite3d> d;
    ASSERT_EQ(m3g_object_duplicate(s.obj(), (m3g_object **)d.out()), M3G_OK);
    EXPECT_EQ(m3g_object_get_class(d.obj()), M3G_CLASS_SPRITE3D);
    EXPECT_EQ(m3g_sprite3d_is_scaled(d), 0);
    EXPECT_EQ(m3g_sprite3d_get_image(d), img.get());
    EXPECT_EQ(m3g_sprite3d_get_appearance(d), app.get());
    EXPECT_EQ(crop(d), Crop({1, 2, -3, 4}));
    EXPECT_EQ(m3g_object_get_ref_count(img.obj()), 3);
    EXPECT_EQ(m3g_object_get_ref_count(app.obj()), 3);
    ASSERT_EQ(m3g_sprite3d_set_crop(d, 0, 0, 1, 1), M3G_OK);
    EXPECT_EQ(crop(s), Crop({1, 2, -3, 4}));
    d.reset();
    EXPECT_EQ(m3g_object_get_ref_count(img.obj()), 2);
}

TEST_F(Sprite3DTest, DuplicateOutOfMemory) {
    Ref<m3g_image2d> img = make_image(8, 4);
    Ref<m3g_appearance> app = make_appearance();
    Ref<m3g_sprite3d> s = make_sprite(1, img, app);
    m3g_object *copy = nullptr;
    fail_allocation_after(0);
    EXPECT_EQ(m3g_object_duplicate(s.obj(), &copy), M3G_NO_MEMORY);
    EXPECT_EQ(copy, nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(img.obj()), 2);
}

TEST_F(Sprite3DTest, AnimatableProperties) {
    Ref<m3g_image2d> img = make_image(2, 2);
    Ref<m3g_sprite3d> s = make_sprite(1, img, nullptr);
    Ref<m3g_keyframe_sequence> s2 = make_seq(1, 2, M3G_STEP), s4 = make_seq(1, 4, M3G_STEP);
    Ref<m3g_keyframe_sequence> s1 = make_seq(1, 1, M3G_STEP), s3 = make_seq(1, 3, M3G_STEP);
    Ref<m3g_animation_track> c2 = make_track(s2, M3G_CROP);
    EXPECT_EQ(m3g_object_add_animation_track(s.obj(), c2), M3G_OK);
    Ref<m3g_animation_track> c4 = make_track(s4, M3G_CROP);
    // another component count on the same property is refused (spec 2.3)
    EXPECT_EQ(m3g_object_add_animation_track(s.obj(), c4), M3G_INVALID_VALUE);
    m3g_object_remove_animation_track(s.obj(), c2);
    EXPECT_EQ(m3g_object_add_animation_track(s.obj(), c4), M3G_OK);
    for (int p : {M3G_ALPHA, M3G_VISIBILITY, M3G_PICKABILITY}) {
        Ref<m3g_animation_track> t = make_track(s1, p);
        EXPECT_EQ(m3g_object_add_animation_track(s.obj(), t), M3G_OK) << p;
    }
    for (int p : {M3G_COLOR, M3G_FIELD_OF_VIEW, M3G_INTENSITY}) {
        Ref<m3g_animation_track> t = make_track(p == M3G_COLOR ? s3.get() : s1.get(), p);
        EXPECT_EQ(m3g_object_add_animation_track(s.obj(), t), M3G_INVALID_VALUE) << p;
    }
}

TEST_F(Sprite3DTest, AnimatedCropTwoComponents) {
    Ref<m3g_image2d> img = make_image(8, 4);
    Ref<m3g_sprite3d> s = make_sprite(1, img, nullptr);
    ASSERT_EQ(m3g_sprite3d_set_crop(s, 0, 0, -5, 6), M3G_OK);
    // 1.5 -> 2, -2.5 -> -3 (half away from zero); sizes untouched
    EXPECT_EQ(animate_to(s.obj(), M3G_CROP, {1.5f, -2.5f}), M3G_VALIDITY_INFINITE);
    EXPECT_EQ(crop(s), Crop({2, -3, -5, 6}));
    animate_to(s.obj(), M3G_CROP, {0.49f, 1e12f}); // saturates to INT32_MAX
    EXPECT_EQ(crop(s), Crop({0, INT32_MAX, -5, 6}));
}

TEST_F(Sprite3DTest, AnimatedCropFourComponents) {
    Ref<m3g_image2d> img = make_image(8, 4);
    Ref<m3g_sprite3d> s = make_sprite(1, img, nullptr);
    // 10.5 -> 11, 3.49 -> 3, -7.5 -> -8, 7.5 -> 8
    animate_to(s.obj(), M3G_CROP, {10.5f, 3.49f, -7.5f, 7.5f});
    EXPECT_EQ(crop(s), Crop({11, 3, -8, 8}));
    // sizes clamped to +-M3G_MAX_TEXTURE_DIMENSION (4096)
    animate_to(s.obj(), M3G_CROP, {0, 0, 5000.2f, -4999.7f});
    EXPECT_EQ(crop(s), Crop({0, 0, 4096, -4096}));
    animate_to(s.obj(), M3G_CROP, {0, 0, 4095.6f, -4095.4f}); // 4096, -4095
    EXPECT_EQ(crop(s), Crop({0, 0, 4096, -4095}));
}

TEST_F(Sprite3DTest, AnimateFollowsTheAppearance) {
    Ref<m3g_image2d> img = make_image(2, 2);
    Ref<m3g_appearance> app = make_appearance();
    Ref<m3g_fog> fog;
    ASSERT_EQ(m3g_fog_create(fog.out()), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_fog(app, fog), M3G_OK);
    Ref<m3g_sprite3d> s = make_sprite(1, img, app);
    Ref<m3g_world> w = make_world();
    ASSERT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), m3g_as_node(s.obj())), M3G_OK);
    Ref<m3g_keyframe_sequence> seq = make_seq(1, 3, M3G_STEP);
    key(seq, 0, 0, {1, 0, 0});
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_animation_track> t = make_track(seq, M3G_COLOR, c);
    ASSERT_EQ(m3g_object_add_animation_track(M3G_OBJECT(fog.get()), t), M3G_OK);
    ASSERT_EQ(m3g_object_animate(w.obj(), 0, nullptr), M3G_OK);
    EXPECT_EQ(m3g_fog_get_color(fog), 0x00FF0000u);
    // without the appearance the fog is not reached any more
    m3g_fog_set_color(fog, 0);
    ASSERT_EQ(m3g_sprite3d_set_appearance(s, nullptr), M3G_OK);
    ASSERT_EQ(m3g_object_animate(w.obj(), 0, nullptr), M3G_OK);
    EXPECT_EQ(m3g_fog_get_color(fog), 0u);
    // and a new appearance is
    ASSERT_EQ(m3g_sprite3d_set_appearance(s, app), M3G_OK);
    ASSERT_EQ(m3g_object_animate(s.obj(), 0, nullptr), M3G_OK);
    EXPECT_EQ(m3g_fog_get_color(fog), 0x00FF0000u);
}

} // namespace
