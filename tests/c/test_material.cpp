/*
 * Material (include/m3g/material.h; spec semantics 2.1/2.2: ALPHA,
 * AMBIENT_COLOR, DIFFUSE_COLOR, EMISSIVE_COLOR, SPECULAR_COLOR, SHININESS;
 * colors clamped to [0, 1], x255, rounded half away from zero; shininess
 * clamped to [0, 128]).
 */
#include "appearance_test_util.h"

#include <cmath>

using namespace m3gtest;
using namespace m3gtest::appr;

namespace {

class MaterialTest : public M3GTest {};

Ref<m3g_material> make_material() {
    Ref<m3g_material> m;
    EXPECT_EQ(m3g_material_create(m.out()), M3G_OK);
    EXPECT_NE(m.get(), nullptr);
    return m;
}

uint32_t color(m3g_material *m, int target) {
    uint32_t c = 0xDEADBEEFu;
    EXPECT_EQ(m3g_material_get_color(m, target, &c), M3G_OK) << "target " << target;
    return c;
}

const int kTargets[] = {M3G_MATERIAL_AMBIENT, M3G_DIFFUSE, M3G_EMISSIVE, M3G_SPECULAR};

TEST_F(MaterialTest, ConstantValues) {
    EXPECT_EQ(M3G_MATERIAL_AMBIENT, 1024);
    EXPECT_EQ(M3G_DIFFUSE, 2048);
    EXPECT_EQ(M3G_EMISSIVE, 4096);
    EXPECT_EQ(M3G_SPECULAR, 8192);
}

TEST_F(MaterialTest, Defaults) {
    Ref<m3g_material> m = make_material();
    EXPECT_EQ(color(m, M3G_MATERIAL_AMBIENT), 0x00333333u);
    EXPECT_EQ(color(m, M3G_DIFFUSE), 0xFFCCCCCCu);
    EXPECT_EQ(color(m, M3G_EMISSIVE), 0x00000000u);
    EXPECT_EQ(color(m, M3G_SPECULAR), 0x00000000u);
    EXPECT_EQ(m3g_material_get_shininess(m), 0.0f);
    EXPECT_EQ(m3g_material_is_vertex_color_tracking_enabled(m), 0);
    EXPECT_EQ(m3g_object_get_class(m.obj()), M3G_CLASS_MATERIAL);
    EXPECT_EQ(m3g_as_material(m.obj()), m.get());
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_as_material(g.obj()), nullptr);
    EXPECT_EQ(m3g_material_create(nullptr), M3G_NULL_POINTER);
}

TEST_F(MaterialTest, SetColorEachTarget) {
    Ref<m3g_material> m = make_material();
    ASSERT_EQ(m3g_material_set_color(m, M3G_EMISSIVE, 0x00102030u), M3G_OK);
    EXPECT_EQ(color(m, M3G_EMISSIVE), 0x00102030u);
    EXPECT_EQ(color(m, M3G_MATERIAL_AMBIENT), 0x00333333u); // others untouched
    EXPECT_EQ(color(m, M3G_DIFFUSE), 0xFFCCCCCCu);
    EXPECT_EQ(color(m, M3G_SPECULAR), 0x00000000u);
    ASSERT_EQ(m3g_material_set_color(m, M3G_SPECULAR, 0x00FFEEDDu), M3G_OK);
    EXPECT_EQ(color(m, M3G_SPECULAR), 0x00FFEEDDu);
    ASSERT_EQ(m3g_material_set_color(m, M3G_MATERIAL_AMBIENT, 0x00010203u), M3G_OK);
    EXPECT_EQ(color(m, M3G_MATERIAL_AMBIENT), 0x00010203u);
    ASSERT_EQ(m3g_material_set_color(m, M3G_DIFFUSE, 0x11223344u), M3G_OK);
    EXPECT_EQ(color(m, M3G_DIFFUSE), 0x11223344u);
}

TEST_F(MaterialTest, OnlyDiffuseKeepsAlpha) {
    Ref<m3g_material> m = make_material();
    ASSERT_EQ(m3g_material_set_color(m, M3G_MATERIAL_AMBIENT | M3G_DIFFUSE | M3G_EMISSIVE |
                                            M3G_SPECULAR,
                                     0x80123456u),
              M3G_OK);
    EXPECT_EQ(color(m, M3G_MATERIAL_AMBIENT), 0x00123456u);
    EXPECT_EQ(color(m, M3G_DIFFUSE), 0x80123456u);
    EXPECT_EQ(color(m, M3G_EMISSIVE), 0x00123456u);
    EXPECT_EQ(color(m, M3G_SPECULAR), 0x00123456u);
}

TEST_F(MaterialTest, SetColorCombinedTargets) {
    Ref<m3g_material> m = make_material();
    ASSERT_EQ(m3g_material_set_color(m, M3G_MATERIAL_AMBIENT | M3G_SPECULAR, 0xFFABCDEFu),
              M3G_OK);
    EXPECT_EQ(color(m, M3G_MATERIAL_AMBIENT), 0x00ABCDEFu);
    EXPECT_EQ(color(m, M3G_SPECULAR), 0x00ABCDEFu);
    EXPECT_EQ(color(m, M3G_DIFFUSE), 0xFFCCCCCCu);
    EXPECT_EQ(color(m, M3G_EMISSIVE), 0x00000000u);
}

TEST_F(MaterialTest, SetColorBadTargets) {
    Ref<m3g_material> m = make_material();
    for (int bad : {0, 1, 1023, 512, 16384, M3G_DIFFUSE | 1, M3G_SPECULAR | 16384, -1,
                    M3G_AMBIENT_COLOR /* 257, the animation property */}) {
        EXPECT_EQ(m3g_material_set_color(m, bad, 0x00FF00FFu), M3G_INVALID_VALUE) << bad;
    }
    // nothing changed, not even the valid bits of a refused mask
    EXPECT_EQ(color(m, M3G_MATERIAL_AMBIENT), 0x00333333u);
    EXPECT_EQ(color(m, M3G_DIFFUSE), 0xFFCCCCCCu);
    EXPECT_EQ(color(m, M3G_EMISSIVE), 0x00000000u);
    EXPECT_EQ(color(m, M3G_SPECULAR), 0x00000000u);
}

TEST_F(MaterialTest, GetColorNeedsExactlyOneTarget) {
    Ref<m3g_material> m = make_material();
    uint32_t c = 0x12345678u;
    for (int bad : {0, M3G_MATERIAL_AMBIENT | M3G_DIFFUSE, M3G_EMISSIVE | M3G_SPECULAR, 1, -1,
                    M3G_DIFFUSE_COLOR}) {
        EXPECT_EQ(m3g_material_get_color(m, bad, &c), M3G_INVALID_VALUE) << bad;
        EXPECT_EQ(c, 0x12345678u) << "untouched";
    }
    EXPECT_EQ(m3g_material_get_color(m, M3G_DIFFUSE, nullptr), M3G_NULL_POINTER);
    for (int t : kTargets) EXPECT_EQ(m3g_material_get_color(m, t, &c), M3G_OK);
}

TEST_F(MaterialTest, ShininessRange) {
    Ref<m3g_material> m = make_material();
    for (float s : {0.0f, 0.5f, 64.25f, 128.0f}) {
        EXPECT_EQ(m3g_material_set_shininess(m, s), M3G_OK) << s;
        EXPECT_EQ(m3g_material_get_shininess(m), s);
    }
    ASSERT_EQ(m3g_material_set_shininess(m, 10.0f), M3G_OK);
    for (float bad : {-0.001f, 128.001f, -1.0f, 1000.0f, std::nanf(""), INFINITY}) {
        EXPECT_EQ(m3g_material_set_shininess(m, bad), M3G_INVALID_VALUE) << bad;
        EXPECT_EQ(m3g_material_get_shininess(m), 10.0f);
    }
}

TEST_F(MaterialTest, VertexColorTracking) {
    Ref<m3g_material> m = make_material();
    m3g_material_set_vertex_color_tracking_enable(m, 1);
    EXPECT_EQ(m3g_material_is_vertex_color_tracking_enabled(m), 1);
    m3g_material_set_vertex_color_tracking_enable(m, 0);
    EXPECT_EQ(m3g_material_is_vertex_color_tracking_enabled(m), 0);
    m3g_material_set_vertex_color_tracking_enable(m, 99);
    EXPECT_EQ(m3g_material_is_vertex_color_tracking_enabled(m), 1);
}

/* ---- animation -------------------------------------------------------------- */

TEST_F(MaterialTest, AnimatableProperties) {
    Ref<m3g_material> m = make_material();
    expect_animatable_exactly(m.obj(), {M3G_ALPHA, M3G_AMBIENT_COLOR, M3G_DIFFUSE_COLOR,
                                        M3G_EMISSIVE_COLOR, M3G_SHININESS, M3G_SPECULAR_COLOR});
}

TEST_F(MaterialTest, AnimateAmbientColor) {
    // (0.2, 0.5, 1.0) x 255 = (51.0000008, 127.5, 255) -> (51, 128, 255) = 0x3380FF:
    // 127.5 rounds half away from zero to 128 (truncation would give 127).
    Ref<m3g_material> m = make_material();
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_keyframe_sequence> s = constant_seq({0.2f, 0.5f, 1.0f});
    Ref<m3g_animation_track> t = attach(m.obj(), s, M3G_AMBIENT_COLOR, c);
    EXPECT_EQ(animate_ok(m.obj(), 0), INF);
    EXPECT_EQ(color(m, M3G_MATERIAL_AMBIENT), 0x003380FFu);
    EXPECT_EQ(color(m, M3G_DIFFUSE), 0xFFCCCCCCu); // others untouched
    EXPECT_EQ(color(m, M3G_EMISSIVE), 0x00000000u);
    EXPECT_EQ(color(m, M3G_SPECULAR), 0x00000000u);
}

TEST_F(MaterialTest, AnimatedColorsAreClampedAndRounded) {
    // (-0.5, 1.5, 0.21): clamp -> (0, 1, 0.21); x255 -> (0, 255, 53.55) -> (0, 255, 54) = 0x00FF36
    // (0.01, 0.001, 0.999): x255 -> (2.55, 0.255, 254.745) -> (3, 0, 255) = 0x0300FF
    Ref<m3g_material> m = make_material();
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_keyframe_sequence> s1 = constant_seq({-0.5f, 1.5f, 0.21f});
    Ref<m3g_keyframe_sequence> s2 = constant_seq({0.01f, 0.001f, 0.999f});
    Ref<m3g_animation_track> t1 = attach(m.obj(), s1, M3G_EMISSIVE_COLOR, c);
    Ref<m3g_animation_track> t2 = attach(m.obj(), s2, M3G_SPECULAR_COLOR, c);
    animate_ok(m.obj(), 0);
    EXPECT_EQ(color(m, M3G_EMISSIVE), 0x0000FF36u);
    EXPECT_EQ(color(m, M3G_SPECULAR), 0x000300FFu);
}

TEST_F(MaterialTest, DiffuseColorKeepsAlphaAndAlphaKeepsRgb) {
    Ref<m3g_material> m = make_material();
    ASSERT_EQ(m3g_material_set_color(m, M3G_DIFFUSE, 0x40AABBCCu), M3G_OK);
    Ref<m3g_animation_controller> c = make_controller();
    {
        // (0, 0.2, 1) -> (0, 51, 255): RGB 0x0033FF under the old alpha 0x40
        Ref<m3g_keyframe_sequence> s = constant_seq({0.0f, 0.2f, 1.0f});
        Ref<m3g_animation_track> t = attach(m.obj(), s, M3G_DIFFUSE_COLOR, c);
        animate_ok(m.obj(), 0);
        EXPECT_EQ(color(m, M3G_DIFFUSE), 0x400033FFu);
        m3g_object_remove_animation_track(m.obj(), t);
    }
    {
        // 0.6 x 255 = 153.0000061 -> 153 = 0x99 over the RGB 0x0033FF
        Ref<m3g_keyframe_sequence> s = constant_seq({0.6f});
        Ref<m3g_animation_track> t = attach(m.obj(), s, M3G_ALPHA, c);
        animate_ok(m.obj(), 0);
        EXPECT_EQ(color(m, M3G_DIFFUSE), 0x990033FFu);
        m3g_object_remove_animation_track(m.obj(), t);
    }
    {
        Ref<m3g_keyframe_sequence> s = constant_seq({2.0f}); // clamped to 1 -> 0xFF
        Ref<m3g_animation_track> t = attach(m.obj(), s, M3G_ALPHA, c);
        animate_ok(m.obj(), 0);
        EXPECT_EQ(color(m, M3G_DIFFUSE), 0xFF0033FFu);
        m3g_object_remove_animation_track(m.obj(), t);
    }
    {
        Ref<m3g_keyframe_sequence> s = constant_seq({-1.0f}); // clamped to 0
        Ref<m3g_animation_track> t = attach(m.obj(), s, M3G_ALPHA, c);
        animate_ok(m.obj(), 0);
        EXPECT_EQ(color(m, M3G_DIFFUSE), 0x000033FFu);
    }
    // the other colors were never touched
    EXPECT_EQ(color(m, M3G_MATERIAL_AMBIENT), 0x00333333u);
}

TEST_F(MaterialTest, AnimateShininessIsClamped) {
    Ref<m3g_material> m = make_material();
    Ref<m3g_animation_controller> c = make_controller();
    struct Case {
        float value, expected;
    };
    for (Case k : {Case{64.0f, 64.0f}, Case{200.0f, 128.0f}, Case{-5.0f, 0.0f},
                   Case{127.5f, 127.5f}}) {
        Ref<m3g_keyframe_sequence> s = constant_seq({k.value});
        Ref<m3g_animation_track> t = attach(m.obj(), s, M3G_SHININESS, c);
        animate_ok(m.obj(), 0);
        EXPECT_EQ(m3g_material_get_shininess(m), k.expected) << k.value;
        m3g_object_remove_animation_track(m.obj(), t);
    }
}

TEST_F(MaterialTest, AnimateShininessInterpolates) {
    // LINEAR 0@0 -> 100@10: t = 3 -> 30, validity 1 while interpolating; t = 10 -> 100 (INF)
    Ref<m3g_material> m = make_material();
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_keyframe_sequence> s = make_seq(2, 1, M3G_LINEAR);
    key(s, 0, 0, {0.0f});
    key(s, 1, 10, {100.0f});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(s, 10), M3G_OK);
    Ref<m3g_animation_track> t = attach(m.obj(), s, M3G_SHININESS, c);
    EXPECT_EQ(animate_ok(m.obj(), 3), 1);
    EXPECT_NEAR(m3g_material_get_shininess(m), 30.0f, kEps);
    EXPECT_EQ(animate_ok(m.obj(), 10), INF);
    EXPECT_NEAR(m3g_material_get_shininess(m), 100.0f, kEps);
}

TEST_F(MaterialTest, BlendedColorIsTheWeightedSum) {
    // 0.5 (0.4, 0.4, 0.4) + 0.5 (0.8, 0, 0.4) = (0.6, 0.2, 0.4) -> (153, 51, 102) = 0x993366
    Ref<m3g_material> m = make_material();
    Ref<m3g_animation_controller> c1 = make_controller();
    Ref<m3g_animation_controller> c2 = make_controller();
    ASSERT_EQ(m3g_animation_controller_set_weight(c1, 0.5f), M3G_OK);
    ASSERT_EQ(m3g_animation_controller_set_weight(c2, 0.5f), M3G_OK);
    Ref<m3g_keyframe_sequence> s1 = constant_seq({0.4f, 0.4f, 0.4f});
    Ref<m3g_keyframe_sequence> s2 = constant_seq({0.8f, 0.0f, 0.4f});
    Ref<m3g_animation_track> t1 = attach(m.obj(), s1, M3G_AMBIENT_COLOR, c1);
    Ref<m3g_animation_track> t2 = attach(m.obj(), s2, M3G_AMBIENT_COLOR, c2);
    animate_ok(m.obj(), 0);
    EXPECT_EQ(color(m, M3G_MATERIAL_AMBIENT), 0x00993366u);
}

TEST_F(MaterialTest, InactiveTrackLeavesColorUnchanged) {
    Ref<m3g_material> m = make_material();
    Ref<m3g_animation_controller> c = make_controller();
    ASSERT_EQ(m3g_animation_controller_set_active_interval(c, 100, 200), M3G_OK);
    Ref<m3g_keyframe_sequence> s = constant_seq({1.0f, 1.0f, 1.0f});
    Ref<m3g_animation_track> t = attach(m.obj(), s, M3G_SPECULAR_COLOR, c);
    EXPECT_EQ(animate_ok(m.obj(), 40), 60); // becomes active in 100 - 40
    EXPECT_EQ(color(m, M3G_SPECULAR), 0x00000000u);
    animate_ok(m.obj(), 150);
    EXPECT_EQ(color(m, M3G_SPECULAR), 0x00FFFFFFu);
}

/* ---- references, duplicate --------------------------------------------------- */

TEST_F(MaterialTest, ReferencesAreTheTracks) {
    Ref<m3g_material> m = make_material();
    EXPECT_TRUE(references(m.obj()).empty());
    Ref<m3g_keyframe_sequence> s = constant_seq({1.0f});
    Ref<m3g_animation_track> t = attach(m.obj(), s, M3G_SHININESS, nullptr);
    std::vector<m3g_object *> r = references(m.obj());
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0], t.obj());
    m3g_object_set_user_id(t.obj(), 5);
    EXPECT_EQ(find_object(m.obj(), 5), t.obj());
}

TEST_F(MaterialTest, DuplicateCopiesValuesAndSharesTracks) {
    Ref<m3g_material> m = make_material();
    ASSERT_EQ(m3g_material_set_color(m, M3G_DIFFUSE, 0x12345678u), M3G_OK);
    ASSERT_EQ(m3g_material_set_color(m, M3G_EMISSIVE, 0x00ABCDEFu), M3G_OK);
    ASSERT_EQ(m3g_material_set_shininess(m, 12.5f), M3G_OK);
    m3g_material_set_vertex_color_tracking_enable(m, 1);
    Ref<m3g_keyframe_sequence> s = constant_seq({0.0f, 0.0f, 1.0f});
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_animation_track> t = attach(m.obj(), s, M3G_AMBIENT_COLOR, c);

    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(m.obj(), d.out()), M3G_OK);
    m3g_material *dm = m3g_as_material(d);
    ASSERT_NE(dm, nullptr);
    EXPECT_EQ(color(dm, M3G_DIFFUSE), 0x12345678u);
    EXPECT_EQ(color(dm, M3G_EMISSIVE), 0x00ABCDEFu);
    EXPECT_EQ(color(dm, M3G_MATERIAL_AMBIENT), 0x00333333u);
    EXPECT_EQ(m3g_material_get_shininess(dm), 12.5f);
    EXPECT_EQ(m3g_material_is_vertex_color_tracking_enabled(dm), 1);
    ASSERT_EQ(m3g_object_get_animation_track_count(d), 1);
    EXPECT_EQ(m3g_object_get_ref_count(t.obj()), 3); // ours, m's, the copy's
    // animating the copy changes only the copy
    animate_ok(d, 0);
    EXPECT_EQ(color(dm, M3G_MATERIAL_AMBIENT), 0x000000FFu);
    EXPECT_EQ(color(m, M3G_MATERIAL_AMBIENT), 0x00333333u);
}

TEST_F(MaterialTest, OutOfMemory) {
    m3g_material *m = (m3g_material *)0x1;
    fail_allocation_after(0);
    EXPECT_EQ(m3g_material_create(&m), M3G_NO_MEMORY);
    EXPECT_EQ(m, nullptr);
    Ref<m3g_material> ok = make_material();
    m3g_object *d = (m3g_object *)0x1;
    fail_allocation_after(0);
    EXPECT_EQ(m3g_object_duplicate(ok.obj(), &d), M3G_NO_MEMORY);
    EXPECT_EQ(d, nullptr);
    stop_failing_allocations();
    EXPECT_EQ(live_blocks(), 1);
}

} // namespace
