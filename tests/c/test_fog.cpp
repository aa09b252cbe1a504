/*
 * Fog (include/m3g/fog.h; spec semantics 2.1/2.2: COLOR clamped to [0, 1],
 * x255, rounded half away from zero; DENSITY negative -> 0; NEAR_DISTANCE and
 * FAR_DISTANCE not clamped).
 */
#include "appearance_test_util.h"

#include <cmath>

using namespace m3gtest;
using namespace m3gtest::appr;

namespace {

class FogTest : public M3GTest {};

Ref<m3g_fog> make_fog() {
    Ref<m3g_fog> f;
    EXPECT_EQ(m3g_fog_create(f.out()), M3G_OK);
    EXPECT_NE(f.get(), nullptr);
    return f;
}

TEST_F(FogTest, ConstantValues) {
    EXPECT_EQ(M3G_EXPONENTIAL, 80);
    EXPECT_EQ(M3G_FOG_LINEAR, 81);
}

TEST_F(FogTest, Defaults) {
    Ref<m3g_fog> f = make_fog();
    EXPECT_EQ(m3g_fog_get_mode(f), M3G_FOG_LINEAR);
    EXPECT_EQ(m3g_fog_get_density(f), 1.0f);
    EXPECT_EQ(m3g_fog_get_near_distance(f), 0.0f);
    EXPECT_EQ(m3g_fog_get_far_distance(f), 1.0f);
    EXPECT_EQ(m3g_fog_get_color(f), 0x00000000u);
    EXPECT_EQ(m3g_object_get_class(f.obj()), M3G_CLASS_FOG);
    EXPECT_EQ(m3g_as_fog(f.obj()), f.get());
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_as_fog(g.obj()), nullptr);
    EXPECT_EQ(m3g_fog_create(nullptr), M3G_NULL_POINTER);
}

TEST_F(FogTest, Mode) {
    Ref<m3g_fog> f = make_fog();
    EXPECT_EQ(m3g_fog_set_mode(f, M3G_EXPONENTIAL), M3G_OK);
    EXPECT_EQ(m3g_fog_get_mode(f), M3G_EXPONENTIAL);
    for (int bad : {79, 82, 0, M3G_LINEAR /* 176, KeyframeSequence's */, -1}) {
        EXPECT_EQ(m3g_fog_set_mode(f, bad), M3G_INVALID_VALUE) << bad;
        EXPECT_EQ(m3g_fog_get_mode(f), M3G_EXPONENTIAL);
    }
    EXPECT_EQ(m3g_fog_set_mode(f, M3G_FOG_LINEAR), M3G_OK);
    EXPECT_EQ(m3g_fog_get_mode(f), M3G_FOG_LINEAR);
}

TEST_F(FogTest, Density) {
    Ref<m3g_fog> f = make_fog();
    for (float d : {0.0f, 0.125f, 2.5f, 1e6f, INFINITY}) {
        EXPECT_EQ(m3g_fog_set_density(f, d), M3G_OK) << d;
        EXPECT_EQ(m3g_fog_get_density(f), d);
    }
    ASSERT_EQ(m3g_fog_set_density(f, 0.5f), M3G_OK);
    for (float bad : {-0.001f, -1.0f, -INFINITY, std::nanf("")}) {
        EXPECT_EQ(m3g_fog_set_density(f, bad), M3G_INVALID_VALUE) << bad;
        EXPECT_EQ(m3g_fog_get_density(f), 0.5f);
    }
}

TEST_F(FogTest, LinearAcceptsAnyDistances) {
    Ref<m3g_fog> f = make_fog();
    struct Case {
        float n, f;
    };
    for (Case c : {Case{10, 5}, Case{-1, -2}, Case{3, 3}, Case{0, 1000}}) {
        m3g_fog_set_linear(f, c.n, c.f);
        EXPECT_EQ(m3g_fog_get_near_distance(f), c.n);
        EXPECT_EQ(m3g_fog_get_far_distance(f), c.f);
    }
    EXPECT_EQ(m3g_fog_get_mode(f), M3G_FOG_LINEAR); // setLinear does not change the mode
    ASSERT_EQ(m3g_fog_set_mode(f, M3G_EXPONENTIAL), M3G_OK);
    m3g_fog_set_linear(f, 1, 2);
    EXPECT_EQ(m3g_fog_get_mode(f), M3G_EXPONENTIAL);
}

TEST_F(FogTest, ColorIgnoresAlpha) {
    Ref<m3g_fog> f = make_fog();
    m3g_fog_set_color(f, 0xFF123456u);
    EXPECT_EQ(m3g_fog_get_color(f), 0x00123456u);
    m3g_fog_set_color(f, 0x00ABCDEFu);
    EXPECT_EQ(m3g_fog_get_color(f), 0x00ABCDEFu);
}

/* ---- animation -------------------------------------------------------------- */

TEST_F(FogTest, AnimatableProperties) {
    Ref<m3g_fog> f = make_fog();
    expect_animatable_exactly(f.obj(),
                              {M3G_COLOR, M3G_DENSITY, M3G_FAR_DISTANCE, M3G_NEAR_DISTANCE});
}

TEST_F(FogTest, AnimateColor) {
    // (1, 0.5, 0) -> (255, 127.5 -> 128, 0) = 0x00FF8000
    // (2, -1, 0.2) -> clamp (1, 0, 0.2) -> (255, 0, 51.0000008 -> 51) = 0x00FF0033
    Ref<m3g_fog> f = make_fog();
    m3g_fog_set_color(f, 0x00777777u);
    Ref<m3g_animation_controller> c = make_controller();
    {
        Ref<m3g_keyframe_sequence> s = constant_seq({1.0f, 0.5f, 0.0f});
        Ref<m3g_animation_track> t = attach(f.obj(), s, M3G_COLOR, c);
        EXPECT_EQ(animate_ok(f.obj(), 0), INF);
        EXPECT_EQ(m3g_fog_get_color(f), 0x00FF8000u);
        m3g_object_remove_animation_track(f.obj(), t);
    }
    {
        Ref<m3g_keyframe_sequence> s = constant_seq({2.0f, -1.0f, 0.2f});
        Ref<m3g_animation_track> t = attach(f.obj(), s, M3G_COLOR, c);
        animate_ok(f.obj(), 0);
        EXPECT_EQ(m3g_fog_get_color(f), 0x00FF0033u);
    }
}

TEST_F(FogTest, AnimateDensityNegativeBecomesZero) {
    Ref<m3g_fog> f = make_fog();
    Ref<m3g_animation_controller> c = make_controller();
    struct Case {
        float value, expected;
    };
    for (Case k : {Case{0.25f, 0.25f}, Case{-3.0f, 0.0f}, Case{7.0f, 7.0f}, Case{-0.0001f, 0.0f}}) {
        Ref<m3g_keyframe_sequence> s = constant_seq({k.value});
        Ref<m3g_animation_track> t = attach(f.obj(), s, M3G_DENSITY, c);
        animate_ok(f.obj(), 0);
        EXPECT_EQ(m3g_fog_get_density(f), k.expected) << k.value;
        m3g_object_remove_animation_track(f.obj(), t);
    }
}

TEST_F(FogTest, AnimateDistancesAreNotClamped) {
    Ref<m3g_fog> f = make_fog();
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_keyframe_sequence> n = constant_seq({-5.0f});
    Ref<m3g_keyframe_sequence> fa = constant_seq({1e6f});
    Ref<m3g_animation_track> tn = attach(f.obj(), n, M3G_NEAR_DISTANCE, c);
    Ref<m3g_animation_track> tf = attach(f.obj(), fa, M3G_FAR_DISTANCE, c);
    animate_ok(f.obj(), 0);
    EXPECT_EQ(m3g_fog_get_near_distance(f), -5.0f);
    EXPECT_EQ(m3g_fog_get_far_distance(f), 1e6f);
    EXPECT_EQ(m3g_fog_get_density(f), 1.0f); // untouched
    EXPECT_EQ(m3g_fog_get_color(f), 0u);
}

TEST_F(FogTest, AnimateFarDistanceInterpolates) {
    // LINEAR 10@0 -> 20@10, x = 10 + 10 t / 10: t = 5 -> 15, t = 8 -> 18
    Ref<m3g_fog> f = make_fog();
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_keyframe_sequence> s = make_seq(2, 1, M3G_LINEAR);
    key(s, 0, 0, {10.0f});
    key(s, 1, 10, {20.0f});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(s, 10), M3G_OK);
    Ref<m3g_animation_track> t = attach(f.obj(), s, M3G_FAR_DISTANCE, c);
    EXPECT_EQ(animate_ok(f.obj(), 5), 1);
    EXPECT_NEAR(m3g_fog_get_far_distance(f), 15.0f, kEps);
    animate_ok(f.obj(), 8);
    EXPECT_NEAR(m3g_fog_get_far_distance(f), 18.0f, kEps);
}

TEST_F(FogTest, WeightedDensity) {
    // weights 0.25 and 0.5: 0.25 * 4 + 0.5 * 2 = 2 (no division by the weight sum)
    Ref<m3g_fog> f = make_fog();
    Ref<m3g_animation_controller> c1 = make_controller();
    Ref<m3g_animation_controller> c2 = make_controller();
    ASSERT_EQ(m3g_animation_controller_set_weight(c1, 0.25f), M3G_OK);
    ASSERT_EQ(m3g_animation_controller_set_weight(c2, 0.5f), M3G_OK);
    Ref<m3g_keyframe_sequence> s1 = constant_seq({4.0f});
    Ref<m3g_keyframe_sequence> s2 = constant_seq({2.0f});
    Ref<m3g_animation_track> t1 = attach(f.obj(), s1, M3G_DENSITY, c1);
    Ref<m3g_animation_track> t2 = attach(f.obj(), s2, M3G_DENSITY, c2);
    animate_ok(f.obj(), 0);
    EXPECT_NEAR(m3g_fog_get_density(f), 2.0f, kEps);
}

/* ---- references, duplicate --------------------------------------------------- */

TEST_F(FogTest, ReferencesAndFind) {
    Ref<m3g_fog> f = make_fog();
    EXPECT_TRUE(references(f.obj()).empty());
    m3g_object_set_user_id(f.obj(), 31);
    EXPECT_EQ(find_object(f.obj(), 31), f.obj());
}

TEST_F(FogTest, DuplicateCopiesValues) {
    Ref<m3g_fog> f = make_fog();
    ASSERT_EQ(m3g_fog_set_mode(f, M3G_EXPONENTIAL), M3G_OK);
    ASSERT_EQ(m3g_fog_set_density(f, 0.75f), M3G_OK);
    m3g_fog_set_linear(f, 2, 9);
    m3g_fog_set_color(f, 0x00102030u);
    Ref<m3g_object> d;
    ASSERT_EQ(m3g_object_duplicate(f.obj(), d.out()), M3G_OK);
    m3g_fog *df = m3g_as_fog(d);
    ASSERT_NE(df, nullptr);
    EXPECT_EQ(m3g_fog_get_mode(df), M3G_EXPONENTIAL);
    EXPECT_EQ(m3g_fog_get_density(df), 0.75f);
    EXPECT_EQ(m3g_fog_get_near_distance(df), 2.0f);
    EXPECT_EQ(m3g_fog_get_far_distance(df), 9.0f);
    EXPECT_EQ(m3g_fog_get_color(df), 0x00102030u);
    m3g_fog_set_color(df, 0);
    EXPECT_EQ(m3g_fog_get_color(f), 0x00102030u);
}

TEST_F(FogTest, OutOfMemory) {
    m3g_fog *f = (m3g_fog *)0x1;
    fail_allocation_after(0);
    EXPECT_EQ(m3g_fog_create(&f), M3G_NO_MEMORY);
    EXPECT_EQ(f, nullptr);
    Ref<m3g_fog> ok = make_fog();
    m3g_object *d = (m3g_object *)0x1;
    fail_allocation_after(0);
    EXPECT_EQ(m3g_object_duplicate(ok.obj(), &d), M3G_NO_MEMORY);
    EXPECT_EQ(d, nullptr);
    stop_failing_allocations();
    EXPECT_EQ(live_blocks(), 1);
}

} // namespace
