/*
 * Texture2D (include/m3g/texture2d.h; spec semantics 2.1/2.2: ORIENTATION,
 * SCALE, TRANSLATION as any Transformable, COLOR = blend color clamped to
 * [0, 1], x255, rounded half away from zero; 5.1: any matrix in setTransform;
 * 7.5: maxTextureDimension 4096).
 */
#include "appearance_test_util.h"

using namespace m3gtest;
using namespace m3gtest::appr;

namespace {

class Texture2DTest : public M3GTest {};

Ref<m3g_image2d> image(int w, int h, int format = M3G_RGB) {
    Ref<m3g_image2d> img;
    EXPECT_EQ(m3g_image2d_create(format, w, h, img.out()), M3G_OK);
    return img;
}

Ref<m3g_texture2d> texture(m3g_image2d *img) {
    Ref<m3g_texture2d> t;
    EXPECT_EQ(m3g_texture2d_create(img, t.out()), M3G_OK);
    EXPECT_NE(t.get(), nullptr);
    return t;
}

m3g_transformable *tf(m3g_texture2d *t) { return m3g_as_transformable(M3G_OBJECT(t)); }

TEST_F(Texture2DTest, ConstantValues) {
    EXPECT_EQ(M3G_FILTER_BASE_LEVEL, 208);
    EXPECT_EQ(M3G_FILTER_LINEAR, 209);
    EXPECT_EQ(M3G_FILTER_NEAREST, 210);
    EXPECT_EQ(M3G_FUNC_ADD, 224);
    EXPECT_EQ(M3G_FUNC_BLEND, 225);
    EXPECT_EQ(M3G_FUNC_DECAL, 226);
    EXPECT_EQ(M3G_FUNC_MODULATE, 227);
    EXPECT_EQ(M3G_FUNC_REPLACE, 228);
    EXPECT_EQ(M3G_WRAP_CLAMP, 240);
    EXPECT_EQ(M3G_WRAP_REPEAT, 241);
    EXPECT_EQ(M3G_MAX_TEXTURE_DIMENSION, 4096);
}

TEST_F(Texture2DTest, Defaults) {
    Ref<m3g_image2d> img = image(8, 4);
    Ref<m3g_texture2d> t = texture(img);
    EXPECT_EQ(m3g_texture2d_get_image(t), img.get());
    EXPECT_EQ(m3g_object_get_ref_count(img.obj()), 2); // ours + the texture's
    EXPECT_EQ(m3g_object_get_ref_count(t.obj()), 1);
    EXPECT_EQ(m3g_texture2d_get_blending(t), M3G_FUNC_MODULATE);
    EXPECT_EQ(m3g_texture2d_get_wrapping_s(t), M3G_WRAP_REPEAT);
    EXPECT_EQ(m3g_texture2d_get_wrapping_t(t), M3G_WRAP_REPEAT);
    EXPECT_EQ(m3g_texture2d_get_level_filter(t), M3G_FILTER_BASE_LEVEL);
    EXPECT_EQ(m3g_texture2d_get_image_filter(t), M3G_FILTER_NEAREST);
    EXPECT_EQ(m3g_texture2d_get_blend_color(t), 0x00000000u);
    // identity Transformable
    EXPECT_VEC_NEAR(translation(t.obj()), 0.0f, 0, 0, 0);
    EXPECT_VEC_NEAR(scale_of(t.obj()), 0.0f, 1, 1, 1);
    EXPECT_VEC_NEAR(orientation(t.obj()), 0.0f, 0, 0, 0, 1);
    m3g_transform m;
    ASSERT_EQ(m3g_transformable_get_composite_transform(tf(t), &m), M3G_OK);
    EXPECT_MAT_NEAR(m, 0.0f, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
}

TEST_F(Texture2DTest, ClassAndCasts) {
    Ref<m3g_image2d> img = image(1, 1);
    Ref<m3g_texture2d> t = texture(img);
    EXPECT_EQ(m3g_object_get_class(t.obj()), M3G_CLASS_TEXTURE2D);
    EXPECT_TRUE(m3g_object_is_instance(t.obj(), M3G_CLASS_TRANSFORMABLE));
    EXPECT_TRUE(m3g_object_is_instance(t.obj(), M3G_CLASS_OBJECT3D));
    EXPECT_FALSE(m3g_object_is_instance(t.obj(), M3G_CLASS_NODE));
    EXPECT_EQ((void *)m3g_as_transformable(t.obj()), (void *)t.get());
    EXPECT_EQ(m3g_as_texture2d(t.obj()), t.get());
    EXPECT_EQ(m3g_as_texture2d(img.obj()), nullptr);
    EXPECT_EQ(m3g_as_node(t.obj()), nullptr);
}

TEST_F(Texture2DTest, CreateErrors) {
    m3g_texture2d *t = (m3g_texture2d *)0x1;
    Ref<m3g_image2d> ok = image(2, 2);
    EXPECT_EQ(m3g_texture2d_create(ok, nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_texture2d_create(nullptr, &t), M3G_NULL_POINTER);
    EXPECT_EQ(t, nullptr);
    // not an Image2D (the handle types are opaque, so a binding could pass one)
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_texture2d_create((m3g_image2d *)g.get(), &t), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_object_get_ref_count(g.obj()), 1);
    EXPECT_EQ(m3g_object_get_ref_count(ok.obj()), 1);
}

TEST_F(Texture2DTest, DimensionsMustBePowersOfTwoUpTo4096) {
    struct Size {
        int w, h;
        bool ok;
    };
    for (Size s : {Size{1, 1, true}, Size{2, 8, true}, Size{256, 16, true}, Size{4096, 1, true},
                   Size{1, 4096, true}, Size{3, 4, false}, Size{4, 3, false}, Size{6, 8, false},
                   Size{8192, 1, false}, Size{1, 8192, false}, Size{4095, 1, false},
                   Size{4097, 4, false}}) {
        Ref<m3g_image2d> img = image(s.w, s.h, M3G_IMAGE2D_ALPHA);
        m3g_texture2d *t = (m3g_texture2d *)0x1;
        EXPECT_EQ(m3g_texture2d_create(img, &t), s.ok ? M3G_OK : M3G_INVALID_VALUE)
            << s.w << "x" << s.h;
        EXPECT_EQ(t == nullptr, !s.ok);
        m3g_object_unref(M3G_OBJECT(t == (m3g_texture2d *)0x1 ? nullptr : t));
    }
}

TEST_F(Texture2DTest, AnyFormatAndMutability) {
    for (int f : {M3G_IMAGE2D_ALPHA, M3G_LUMINANCE, M3G_LUMINANCE_ALPHA, M3G_RGB, M3G_RGBA}) {
        Ref<m3g_image2d> img = image(4, 4, f);
        Ref<m3g_texture2d> t = texture(img);
    }
    const uint8_t px[4] = {1, 2, 3, 4};
    Ref<m3g_image2d> immutable;
    ASSERT_EQ(m3g_image2d_create_from_pixels(M3G_LUMINANCE, 2, 2, px, 4, immutable.out()),
              M3G_OK);
    Ref<m3g_texture2d> t = texture(immutable);
}

TEST_F(Texture2DTest, SetImage) {
    Ref<m3g_image2d> a = image(2, 2);
    Ref<m3g_image2d> b = image(16, 1);
    Ref<m3g_texture2d> t = texture(a);
    ASSERT_EQ(m3g_texture2d_set_image(t, b), M3G_OK);
    EXPECT_EQ(m3g_texture2d_get_image(t), b.get());
    EXPECT_EQ(m3g_object_get_ref_count(a.obj()), 1); // released
    EXPECT_EQ(m3g_object_get_ref_count(b.obj()), 2);
    ASSERT_EQ(m3g_texture2d_set_image(t, b), M3G_OK); // the same again
    EXPECT_EQ(m3g_object_get_ref_count(b.obj()), 2);
    // refused images keep the old one
    Ref<m3g_image2d> odd = image(3, 2);
    Ref<m3g_image2d> huge = image(8192, 1, M3G_IMAGE2D_ALPHA);
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_texture2d_set_image(t, nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_texture2d_set_image(t, odd), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_texture2d_set_image(t, huge), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_texture2d_set_image(t, (m3g_image2d *)g.get()), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_texture2d_get_image(t), b.get());
    EXPECT_EQ(m3g_object_get_ref_count(odd.obj()), 1);
    EXPECT_EQ(m3g_object_get_ref_count(g.obj()), 1);
}

TEST_F(Texture2DTest, TextureKeepsItsImageAlive) {
    m3g_image2d *img = nullptr;
    ASSERT_EQ(m3g_image2d_create(M3G_RGB, 4, 4, &img), M3G_OK);
    Ref<m3g_texture2d> t = texture(img);
    m3g_object_unref(M3G_OBJECT(img)); // the texture's reference remains
    EXPECT_EQ(m3g_object_get_ref_count(M3G_OBJECT(m3g_texture2d_get_image(t))), 1);
    EXPECT_EQ(m3g_image2d_get_width(m3g_texture2d_get_image(t)), 4);
    t.reset(); // releases the image too (leak check in TearDown)
    EXPECT_EQ(live_blocks(), 0);
}

TEST_F(Texture2DTest, Blending) {
    Ref<m3g_image2d> img = image(1, 1);
    Ref<m3g_texture2d> t = texture(img);
    for (int f : {M3G_FUNC_ADD, M3G_FUNC_BLEND, M3G_FUNC_DECAL, M3G_FUNC_MODULATE,
                  M3G_FUNC_REPLACE}) {
        EXPECT_EQ(m3g_texture2d_set_blending(t, f), M3G_OK);
        EXPECT_EQ(m3g_texture2d_get_blending(t), f);
    }
    for (int bad : {223, 229, M3G_REPLACE /* 68 */, 0}) {
        EXPECT_EQ(m3g_texture2d_set_blending(t, bad), M3G_INVALID_VALUE) << bad;
        EXPECT_EQ(m3g_texture2d_get_blending(t), M3G_FUNC_REPLACE);
    }
}

TEST_F(Texture2DTest, Wrapping) {
    Ref<m3g_image2d> img = image(1, 1);
    Ref<m3g_texture2d> t = texture(img);
    ASSERT_EQ(m3g_texture2d_set_wrapping(t, M3G_WRAP_CLAMP, M3G_WRAP_REPEAT), M3G_OK);
    EXPECT_EQ(m3g_texture2d_get_wrapping_s(t), M3G_WRAP_CLAMP);
    EXPECT_EQ(m3g_texture2d_get_wrapping_t(t), M3G_WRAP_REPEAT);
    ASSERT_EQ(m3g_texture2d_set_wrapping(t, M3G_WRAP_REPEAT, M3G_WRAP_CLAMP), M3G_OK);
    EXPECT_EQ(m3g_texture2d_get_wrapping_s(t), M3G_WRAP_REPEAT);
    EXPECT_EQ(m3g_texture2d_get_wrapping_t(t), M3G_WRAP_CLAMP);
    // one bad value refuses the whole call
    EXPECT_EQ(m3g_texture2d_set_wrapping(t, M3G_WRAP_CLAMP, 242), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_texture2d_set_wrapping(t, 239, M3G_WRAP_REPEAT), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_texture2d_set_wrapping(t, M3G_REPEAT /* Background's 33 */, M3G_WRAP_CLAMP),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_texture2d_get_wrapping_s(t), M3G_WRAP_REPEAT);
    EXPECT_EQ(m3g_texture2d_get_wrapping_t(t), M3G_WRAP_CLAMP);
}

TEST_F(Texture2DTest, Filtering) {
    Ref<m3g_image2d> img = image(1, 1);
    Ref<m3g_texture2d> t = texture(img);
    for (int level : {M3G_FILTER_BASE_LEVEL, M3G_FILTER_LINEAR, M3G_FILTER_NEAREST}) {
        for (int im : {M3G_FILTER_LINEAR, M3G_FILTER_NEAREST}) {
            EXPECT_EQ(m3g_texture2d_set_filtering(t, level, im), M3G_OK) << level << " " << im;
            EXPECT_EQ(m3g_texture2d_get_level_filter(t), level);
            EXPECT_EQ(m3g_texture2d_get_image_filter(t), im);
        }
    }
    ASSERT_EQ(m3g_texture2d_set_filtering(t, M3G_FILTER_LINEAR, M3G_FILTER_LINEAR), M3G_OK);
    // the image filter cannot be BASE_LEVEL; out-of-range values anywhere
    EXPECT_EQ(m3g_texture2d_set_filtering(t, M3G_FILTER_NEAREST, M3G_FILTER_BASE_LEVEL),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_texture2d_set_filtering(t, 207, M3G_FILTER_NEAREST), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_texture2d_set_filtering(t, 211, M3G_FILTER_NEAREST), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_texture2d_set_filtering(t, M3G_FILTER_NEAREST, 211), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_texture2d_get_level_filter(t), M3G_FILTER_LINEAR);
    EXPECT_EQ(m3g_texture2d_get_image_filter(t), M3G_FILTER_LINEAR);
}

TEST_F(Texture2DTest, BlendColorIgnoresAlpha) {
    Ref<m3g_image2d> img = image(1, 1);
    Ref<m3g_texture2d> t = texture(img);
    m3g_texture2d_set_blend_color(t, 0xFF102030u);
    EXPECT_EQ(m3g_texture2d_get_blend_color(t), 0x00102030u);
    m3g_texture2d_set_blend_color(t, 0x00FFFFFFu);
    EXPECT_EQ(m3g_texture2d_get_blend_color(t), 0x00FFFFFFu);
}

TEST_F(Texture2DTest, AcceptsAnyMatrix) {
    // A projective M (bottom row 1 2 3 4), refused by a Node, is fine on a texture.
    Ref<m3g_image2d> img = image(1, 1);
    Ref<m3g_texture2d> t = texture(img);
    m3g_transform m = from_rows({1, 0, 0, 5, 0, 2, 0, 0, 0, 0, 3, 0, 1, 2, 3, 4});
    ASSERT_EQ(m3g_transformable_set_transform(tf(t), &m), M3G_OK);
    m3g_transform got;
    ASSERT_EQ(m3g_transformable_get_transform(tf(t), &got), M3G_OK);
    EXPECT_MAT_NEAR(got, 0.0f, 1, 0, 0, 5, 0, 2, 0, 0, 0, 0, 3, 0, 1, 2, 3, 4);
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_transformable_set_transform(m3g_as_transformable(g.obj()), &m),
              M3G_INVALID_VALUE);
    // composite T R S M with T = (1, 0, 0): only the first row gains the bottom row of M:
    // row 0 = (1,0,0,5) + 1 * (1,2,3,4) = (2, 2, 3, 9)
    m3g_transformable_set_translation(tf(t), 1, 0, 0);
    ASSERT_EQ(m3g_transformable_get_composite_transform(tf(t), &got), M3G_OK);
    EXPECT_MAT_NEAR(got, kEps, 2, 2, 3, 9, 0, 2, 0, 0, 0, 0, 3, 0, 1, 2, 3, 4);
}

/* ---- animation -------------------------------------------------------------- */

TEST_F(Texture2DTest, AnimatableProperties) {
    Ref<m3g_image2d> img = image(1, 1);
    Ref<m3g_texture2d> t = texture(img);
    expect_animatable_exactly(t.obj(), {M3G_COLOR, M3G_ORIENTATION, M3G_SCALE, M3G_TRANSLATION});
}

TEST_F(Texture2DTest, AnimateBlendColor) {
    // (0.5, 1, 0) -> (127.5 -> 128, 255, 0) = 0x0080FF00
    // (1.5, -0.5, 0.6) -> clamp (1, 0, 0.6) -> (255, 0, 153.0000061 -> 153) = 0x00FF0099
    Ref<m3g_image2d> img = image(1, 1);
    Ref<m3g_texture2d> t = texture(img);
    Ref<m3g_animation_controller> c = make_controller();
    {
        Ref<m3g_keyframe_sequence> s = constant_seq({0.5f, 1.0f, 0.0f});
        Ref<m3g_animation_track> tr = attach(t.obj(), s, M3G_COLOR, c);
        EXPECT_EQ(animate_ok(t.obj(), 0), INF);
        EXPECT_EQ(m3g_texture2d_get_blend_color(t), 0x0080FF00u);
        m3g_object_remove_animation_track(t.obj(), tr);
    }
    {
        Ref<m3g_keyframe_sequence> s = constant_seq({1.5f, -0.5f, 0.6f});
        Ref<m3g_animation_track> tr = attach(t.obj(), s, M3G_COLOR, c);
        animate_ok(t.obj(), 0);
        EXPECT_EQ(m3g_texture2d_get_blend_color(t), 0x00FF0099u);
    }
}

TEST_F(Texture2DTest, AnimateTransformableProperties) {
    Ref<m3g_image2d> img = image(1, 1);
    Ref<m3g_texture2d> t = texture(img);
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_keyframe_sequence> tr = constant_seq({1, 2, 3});
    Ref<m3g_keyframe_sequence> sc = constant_seq({2}); // uniform
    // 90 degrees about z: (0, 0, sin 45, cos 45)
    Ref<m3g_keyframe_sequence> orr = make_seq(1, 4, M3G_SLERP);
    key(orr, 0, 0, {0, 0, 0.70710678f, 0.70710678f});
    Ref<m3g_animation_track> t1 = attach(t.obj(), tr, M3G_TRANSLATION, c);
    Ref<m3g_animation_track> t2 = attach(t.obj(), sc, M3G_SCALE, c);
    Ref<m3g_animation_track> t3 = attach(t.obj(), orr, M3G_ORIENTATION, c);
    EXPECT_EQ(animate_ok(t.obj(), 0), INF);
    EXPECT_VEC_NEAR(translation(t.obj()), kEps, 1, 2, 3);
    EXPECT_VEC_NEAR(scale_of(t.obj()), kEps, 2, 2, 2);
    EXPECT_VEC_NEAR(orientation(t.obj()), kEps, 90, 0, 0, 1);
    EXPECT_EQ(m3g_texture2d_get_blend_color(t), 0u);
}

TEST_F(Texture2DTest, AnimateTranslationInterpolatesTextureCoordinates) {
    // LINEAR (0,0,0)@0 -> (1,0,0)@100: t = 25 -> (0.25, 0, 0)
    Ref<m3g_image2d> img = image(1, 1);
    Ref<m3g_texture2d> t = texture(img);
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_keyframe_sequence> s = make_seq(2, 3, M3G_LINEAR);
    key(s, 0, 0, {0, 0, 0});
    key(s, 1, 100, {1, 0, 0});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(s, 100), M3G_OK);
    Ref<m3g_animation_track> tr = attach(t.obj(), s, M3G_TRANSLATION, c);
    EXPECT_EQ(animate_ok(t.obj(), 25), 1);
    EXPECT_VEC_NEAR(translation(t.obj()), kEps, 0.25f, 0, 0);
}

/* ---- references, duplicate --------------------------------------------------- */

TEST_F(Texture2DTest, ReferencesAreTracksThenImage) {
    Ref<m3g_image2d> img = image(2, 2);
    Ref<m3g_texture2d> t = texture(img);
    std::vector<m3g_object *> r = references(t.obj());
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0], img.obj());
    Ref<m3g_keyframe_sequence> s = constant_seq({0, 0, 0});
    Ref<m3g_animation_track> tr = attach(t.obj(), s, M3G_COLOR, nullptr);
    r = references(t.obj());
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[0], tr.obj());
    EXPECT_EQ(r[1], img.obj());
}

TEST_F(Texture2DTest, FindReachesTheImage) {
    Ref<m3g_image2d> img = image(2, 2);
    Ref<m3g_texture2d> t = texture(img);
    m3g_object_set_user_id(img.obj(), 12);
    m3g_object_set_user_id(t.obj(), 11);
    EXPECT_EQ(find_object(t.obj(), 11), t.obj());
    EXPECT_EQ(find_object(t.obj(), 12), img.obj());
    EXPECT_EQ(find_object(t.obj(), 13), nullptr);
}

TEST_F(Texture2DTest, DuplicateSharesTheImageAndCopiesTheRest) {
    Ref<m3g_image2d> img = image(4, 2);
    Ref<m3g_texture2d> t = texture(img);
    ASSERT_EQ(m3g_texture2d_set_blending(t, M3G_FUNC_DECAL), M3G_OK);
    ASSERT_EQ(m3g_texture2d_set_wrapping(t, M3G_WRAP_CLAMP, M3G_WRAP_CLAMP), M3G_OK);
    ASSERT_EQ(m3g_texture2d_set_filtering(t, M3G_FILTER_NEAREST, M3G_FILTER_LINEAR), M3G_OK);
    m3g_texture2d_set_blend_color(t, 0x00ABCDEFu);
    m3g_transformable_set_translation(tf(t), 0.5f, 0.25f, 0);
    m3g_transformable_set_scale(tf(t), 2, 3, 1);

    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(t.obj(), d.out()), M3G_OK);
    m3g_texture2d *c = m3g_as_texture2d(d);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(m3g_texture2d_get_image(c), img.get()); // shared
    EXPECT_EQ(m3g_object_get_ref_count(img.obj()), 3);
    EXPECT_EQ(m3g_texture2d_get_blending(c), M3G_FUNC_DECAL);
    EXPECT_EQ(m3g_texture2d_get_wrapping_s(c), M3G_WRAP_CLAMP);
    EXPECT_EQ(m3g_texture2d_get_wrapping_t(c), M3G_WRAP_CLAMP);
    EXPECT_EQ(m3g_texture2d_get_level_filter(c), M3G_FILTER_NEAREST);
    EXPECT_EQ(m3g_texture2d_get_image_filter(c), M3G_FILTER_LINEAR);
    EXPECT_EQ(m3g_texture2d_get_blend_color(c), 0x00ABCDEFu);
    EXPECT_VEC_NEAR(translation(d), 0.0f, 0.5f, 0.25f, 0);
    EXPECT_VEC_NEAR(scale_of(d), 0.0f, 2, 3, 1);
    // independent afterwards; the copy can take another image
    Ref<m3g_image2d> other = image(1, 1);
    ASSERT_EQ(m3g_texture2d_set_image(c, other), M3G_OK);
    EXPECT_EQ(m3g_texture2d_get_image(t), img.get());
    EXPECT_EQ(m3g_object_get_ref_count(img.obj()), 2);
    d.reset();
    EXPECT_EQ(m3g_object_get_ref_count(other.obj()), 1);
}

TEST_F(Texture2DTest, OutOfMemoryAtEveryAllocation) {
    bool completed = false;
    long n = 0;
    for (; n < 50 && !completed; ++n) {
        SCOPED_TRACE(::testing::Message() << "failing allocation #" << n);
        const long failed_before = failed_allocations();
        fail_allocation_after(n);
        m3g_image2d *img = nullptr;
        m3g_texture2d *t = nullptr;
        m3g_object *d = nullptr;
        auto ok = [](m3g_status st) {
            EXPECT_TRUE(st == M3G_OK || st == M3G_NO_MEMORY) << st;
            return st == M3G_OK;
        };
        bool good = ok(m3g_image2d_create(M3G_RGB, 2, 2, &img));
        if (good) {
            good = ok(m3g_texture2d_create(img, &t));
            if (!good) {
                EXPECT_EQ(m3g_object_get_ref_count(M3G_OBJECT(img)), 1);
            }
        }
        if (good) {
            good = ok(m3g_object_duplicate(M3G_OBJECT(t), &d));
            EXPECT_EQ(m3g_object_get_ref_count(M3G_OBJECT(img)), good ? 3 : 2);
        }
        m3g_object_unref(d);
        m3g_object_unref(M3G_OBJECT(t));
        m3g_object_unref(M3G_OBJECT(img));
        stop_failing_allocations();
        completed = failed_allocations() == failed_before;
        EXPECT_EQ(live_blocks(), 0);
    }
    EXPECT_TRUE(completed);
    EXPECT_GE(n, 4);
}

} // namespace
