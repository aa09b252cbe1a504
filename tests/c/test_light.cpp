/*
 * Light (include/m3g/light.h; spec semantics 2.2 color/spot clamping, 8.4
 * Light fields).
 */
#include "m3g_test_util.h"

using namespace m3gtest;

namespace {

class LightTest : public M3GTest {};

Ref<m3g_light> make_light() {
    Ref<m3g_light> l;
    EXPECT_EQ(m3g_light_create(l.out()), M3G_OK);
    EXPECT_NE(l.get(), nullptr);
    return l;
}

m3g_node *nd(m3g_light *l) { return m3g_as_node(M3G_OBJECT(l)); }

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

TEST_F(LightTest, CreateCastAndClass) {
    EXPECT_EQ(m3g_light_create(nullptr), M3G_NULL_POINTER);
    Ref<m3g_light> l = make_light();
    EXPECT_EQ(m3g_object_get_class(l.obj()), M3G_CLASS_LIGHT);
    EXPECT_EQ((void *)m3g_as_light(l.obj()), (void *)l.get());
    EXPECT_NE(m3g_as_node(l.obj()), nullptr);
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_as_light(g.obj()), nullptr);
}

TEST_F(LightTest, Defaults) {
    Ref<m3g_light> l = make_light();
    EXPECT_EQ(m3g_light_get_mode(l), M3G_DIRECTIONAL);
    EXPECT_EQ(m3g_light_get_color(l), 0x00FFFFFFu);
    EXPECT_EQ(m3g_light_get_intensity(l), 1.0f);
    EXPECT_EQ(m3g_light_get_constant_attenuation(l), 1.0f);
    EXPECT_EQ(m3g_light_get_linear_attenuation(l), 0.0f);
    EXPECT_EQ(m3g_light_get_quadratic_attenuation(l), 0.0f);
    EXPECT_EQ(m3g_light_get_spot_angle(l), 45.0f);
    EXPECT_EQ(m3g_light_get_spot_exponent(l), 0.0f);
    EXPECT_EQ(m3g_node_get_scope(nd(l)), -1);
}

TEST_F(LightTest, Modes) {
    Ref<m3g_light> l = make_light();
    EXPECT_EQ(M3G_LIGHT_AMBIENT, 128);
    EXPECT_EQ(M3G_DIRECTIONAL, 129);
    EXPECT_EQ(M3G_OMNI, 130);
    EXPECT_EQ(M3G_SPOT, 131);
    for (int m : {M3G_LIGHT_AMBIENT, M3G_OMNI, M3G_SPOT, M3G_DIRECTIONAL}) {
        EXPECT_EQ(m3g_light_set_mode(l, m), M3G_OK);
        EXPECT_EQ(m3g_light_get_mode(l), m);
    }
    EXPECT_EQ(m3g_light_set_mode(l, M3G_OMNI), M3G_OK);
    for (int m : {0, 127, 132, -1, 144}) {
        EXPECT_EQ(m3g_light_set_mode(l, m), M3G_INVALID_VALUE) << m;
        EXPECT_EQ(m3g_light_get_mode(l), M3G_OMNI);
    }
}

TEST_F(LightTest, ColorDropsAlpha) {
    Ref<m3g_light> l = make_light();
    m3g_light_set_color(l, 0xFF123456u);
    EXPECT_EQ(m3g_light_get_color(l), 0x00123456u);
    m3g_light_set_color(l, 0);
    EXPECT_EQ(m3g_light_get_color(l), 0u);
}

TEST_F(LightTest, IntensityTakesAnything) {
    Ref<m3g_light> l = make_light();
    for (float v : {0.0f, -2.5f, 1e6f, 0.125f}) {
        m3g_light_set_intensity(l, v);
        EXPECT_EQ(m3g_light_get_intensity(l), v);
    }
}

TEST_F(LightTest, Attenuation) {
    Ref<m3g_light> l = make_light();
    EXPECT_EQ(m3g_light_set_attenuation(l, 0.5f, 0.25f, 2.0f), M3G_OK);
    EXPECT_EQ(m3g_light_get_constant_attenuation(l), 0.5f);
    EXPECT_EQ(m3g_light_get_linear_attenuation(l), 0.25f);
    EXPECT_EQ(m3g_light_get_quadratic_attenuation(l), 2.0f);
    // one non-zero term is enough
    EXPECT_EQ(m3g_light_set_attenuation(l, 0, 0, 3), M3G_OK);
    EXPECT_EQ(m3g_light_set_attenuation(l, 0, 1, 0), M3G_OK);
    EXPECT_EQ(m3g_light_set_attenuation(l, 4, 0, 0), M3G_OK);
    const float nan = std::nanf("");
    EXPECT_EQ(m3g_light_set_attenuation(l, 0, 0, 0), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_light_set_attenuation(l, -1, 1, 1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_light_set_attenuation(l, 1, -1, 1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_light_set_attenuation(l, 1, 1, -0.001f), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_light_set_attenuation(l, nan, 1, 1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_light_set_attenuation(l, 1, INFINITY, 1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_light_get_constant_attenuation(l), 4.0f); // unchanged
    EXPECT_EQ(m3g_light_get_linear_attenuation(l), 0.0f);
    EXPECT_EQ(m3g_light_get_quadratic_attenuation(l), 0.0f);
}

TEST_F(LightTest, SpotAngleRange) {
    Ref<m3g_light> l = make_light();
    for (float v : {0.0f, 90.0f, 12.5f}) {
        EXPECT_EQ(m3g_light_set_spot_angle(l, v), M3G_OK);
        EXPECT_EQ(m3g_light_get_spot_angle(l), v);
    }
    for (float v : {-0.01f, 90.01f, 180.0f, std::nanf("")})
        EXPECT_EQ(m3g_light_set_spot_angle(l, v), M3G_INVALID_VALUE) << v;
    EXPECT_EQ(m3g_light_get_spot_angle(l), 12.5f);
}

TEST_F(LightTest, SpotExponentRange) {
    Ref<m3g_light> l = make_light();
    for (float v : {0.0f, 128.0f, 7.0f}) {
        EXPECT_EQ(m3g_light_set_spot_exponent(l, v), M3G_OK);
        EXPECT_EQ(m3g_light_get_spot_exponent(l), v);
    }
    for (float v : {-1.0f, 128.5f, std::nanf("")})
        EXPECT_EQ(m3g_light_set_spot_exponent(l, v), M3G_INVALID_VALUE) << v;
    EXPECT_EQ(m3g_light_get_spot_exponent(l), 7.0f);
}

TEST_F(LightTest, CompatibleProperties) {
    Ref<m3g_light> l = make_light();
    Ref<m3g_keyframe_sequence> s1 = make_seq(1, 1, M3G_STEP);
    Ref<m3g_keyframe_sequence> s3 = make_seq(1, 3, M3G_STEP);
    for (int p : {M3G_INTENSITY, M3G_SPOT_ANGLE, M3G_SPOT_EXPONENT, M3G_ALPHA, M3G_VISIBILITY}) {
        Ref<m3g_animation_track> t = make_track(s1, p);
        EXPECT_EQ(m3g_object_add_animation_track(l.obj(), t), M3G_OK) << p;
    }
    Ref<m3g_animation_track> color = make_track(s3, M3G_COLOR);
    EXPECT_EQ(m3g_object_add_animation_track(l.obj(), color), M3G_OK);
    for (int p : {M3G_FIELD_OF_VIEW, M3G_DENSITY, M3G_SHININESS, M3G_CROP}) {
        Ref<m3g_keyframe_sequence> s = make_seq(1, p == M3G_CROP ? 2 : 1, M3G_STEP);
        Ref<m3g_animation_track> t = make_track(s, p);
        EXPECT_EQ(m3g_object_add_animation_track(l.obj(), t), M3G_INVALID_VALUE) << p;
    }
    int count = -1;
    EXPECT_EQ(m3g_object_get_references(l.obj(), nullptr, 0, &count), M3G_OK);
    EXPECT_EQ(count, 6); // the tracks only
}

TEST_F(LightTest, AnimatedColorClampsAndRounds) {
    Ref<m3g_light> l = make_light();
    // r: 0.5 * 255 = 127.5 -> 128 (half away from zero); g: -1 -> 0; b: 2 -> 1 -> 255
    EXPECT_EQ(animate_to(l.obj(), M3G_COLOR, {0.5f, -1.0f, 2.0f}), M3G_VALIDITY_INFINITE);
    EXPECT_EQ(m3g_light_get_color(l), 0x008000FFu);
    // 0.2 * 255 = 51; 0.498 * 255 = 126.99 -> 127; 0.001 * 255 = 0.255 -> 0
    animate_to(l.obj(), M3G_COLOR, {0.2f, 0.498f, 0.001f});
    EXPECT_EQ(m3g_light_get_color(l), 0x00337F00u);
}

TEST_F(LightTest, AnimatedIntensityIsNotClamped) {
    Ref<m3g_light> l = make_light();
    animate_to(l.obj(), M3G_INTENSITY, {-3.5f});
    EXPECT_EQ(m3g_light_get_intensity(l), -3.5f);
    animate_to(l.obj(), M3G_INTENSITY, {250.0f});
    EXPECT_EQ(m3g_light_get_intensity(l), 250.0f);
}

TEST_F(LightTest, AnimatedSpotClamping) {
    Ref<m3g_light> l = make_light();
    animate_to(l.obj(), M3G_SPOT_ANGLE, {120});
    EXPECT_EQ(m3g_light_get_spot_angle(l), 90.0f);
    animate_to(l.obj(), M3G_SPOT_ANGLE, {-10});
    EXPECT_EQ(m3g_light_get_spot_angle(l), 0.0f);
    animate_to(l.obj(), M3G_SPOT_ANGLE, {33});
    EXPECT_EQ(m3g_light_get_spot_angle(l), 33.0f);
    animate_to(l.obj(), M3G_SPOT_EXPONENT, {300});
    EXPECT_EQ(m3g_light_get_spot_exponent(l), 128.0f);
    animate_to(l.obj(), M3G_SPOT_EXPONENT, {-1});
    EXPECT_EQ(m3g_light_get_spot_exponent(l), 0.0f);
    animate_to(l.obj(), M3G_SPOT_EXPONENT, {64});
    EXPECT_EQ(m3g_light_get_spot_exponent(l), 64.0f);
}

TEST_F(LightTest, AnimatedBlendOfTwoTracks) {
    // 0.5 * 10 + 0.25 * 40 = 15 (weights are not normalised)
    Ref<m3g_light> l = make_light();
    Ref<m3g_keyframe_sequence> a = make_seq(1, 1, M3G_STEP), b = make_seq(1, 1, M3G_STEP);
    key(a, 0, 0, {10});
    key(b, 0, 0, {40});
    Ref<m3g_animation_controller> ca = make_controller(), cb = make_controller();
    ASSERT_EQ(m3g_animation_controller_set_weight(ca, 0.5f), M3G_OK);
    ASSERT_EQ(m3g_animation_controller_set_weight(cb, 0.25f), M3G_OK);
    Ref<m3g_animation_track> ta = make_track(a, M3G_INTENSITY, ca);
    Ref<m3g_animation_track> tb = make_track(b, M3G_INTENSITY, cb);
    ASSERT_EQ(m3g_object_add_animation_track(l.obj(), ta), M3G_OK);
    ASSERT_EQ(m3g_object_add_animation_track(l.obj(), tb), M3G_OK);
    ASSERT_EQ(m3g_object_animate(l.obj(), 0, nullptr), M3G_OK);
    EXPECT_NEAR(m3g_light_get_intensity(l), 15.0f, 1e-5f);
}

TEST_F(LightTest, AnimatedThroughAGroup) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_light> l = make_light();
    ASSERT_EQ(m3g_group_add_child(g, nd(l)), M3G_OK);
    Ref<m3g_keyframe_sequence> s = make_seq(1, 1, M3G_STEP);
    key(s, 0, 0, {60});
    Ref<m3g_animation_controller> c = make_controller();
    Ref<m3g_animation_track> t = make_track(s, M3G_SPOT_ANGLE, c);
    ASSERT_EQ(m3g_object_add_animation_track(l.obj(), t), M3G_OK);
    ASSERT_EQ(m3g_object_animate(g.obj(), 0, nullptr), M3G_OK);
    EXPECT_EQ(m3g_light_get_spot_angle(l), 60.0f);
}

TEST_F(LightTest, Duplicate) {
    Ref<m3g_light> l = make_light();
    ASSERT_EQ(m3g_light_set_mode(l, M3G_SPOT), M3G_OK);
    m3g_light_set_color(l, 0x102030);
    m3g_light_set_intensity(l, 2.0f);
    ASSERT_EQ(m3g_light_set_attenuation(l, 1, 2, 3), M3G_OK);
    ASSERT_EQ(m3g_light_set_spot_angle(l, 30), M3G_OK);
    ASSERT_EQ(m3g_light_set_spot_exponent(l, 5), M3G_OK);
    Ref<m3g_group> parent = make_group();
    ASSERT_EQ(m3g_group_add_child(parent, nd(l)), M3G_OK);
    Ref<m3g_light> d;
    ASSERT_EQ(m3g_object_duplicate(l.obj(), (m3g_object **)d.out()), M3G_OK);
    EXPECT_EQ(m3g_object_get_class(d.obj()), M3G_CLASS_LIGHT);
    EXPECT_EQ(m3g_light_get_mode(d), M3G_SPOT);
    EXPECT_EQ(m3g_light_get_color(d), 0x102030u);
    EXPECT_EQ(m3g_light_get_intensity(d), 2.0f);
    EXPECT_EQ(m3g_light_get_constant_attenuation(d), 1.0f);
    EXPECT_EQ(m3g_light_get_linear_attenuation(d), 2.0f);
    EXPECT_EQ(m3g_light_get_quadratic_attenuation(d), 3.0f);
    EXPECT_EQ(m3g_light_get_spot_angle(d), 30.0f);
    EXPECT_EQ(m3g_light_get_spot_exponent(d), 5.0f);
    EXPECT_EQ(m3g_node_get_parent(nd(d)), nullptr);
    m3g_light_set_color(d, 0);
    EXPECT_EQ(m3g_light_get_color(l), 0x102030u);
}

TEST_F(LightTest, Find) {
    Ref<m3g_group> g = make_group();
    Ref<m3g_light> l = make_light();
    ASSERT_EQ(m3g_group_add_child(g, nd(l)), M3G_OK);
    m3g_object_set_user_id(l.obj(), 12);
    EXPECT_EQ(find_object(g.obj(), 12), l.obj());
}

TEST_F(LightTest, OutOfMemoryOnCreate) {
    m3g_light *l = reinterpret_cast<m3g_light *>(1);
    fail_allocation_after(0);
    EXPECT_EQ(m3g_light_create(&l), M3G_NO_MEMORY);
    EXPECT_EQ(l, nullptr);
}

} // namespace
