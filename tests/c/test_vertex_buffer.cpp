/*
 * VertexBuffer (include/m3g/vertex_buffer.h; spec semantics 2.1, 2.2, 4).
 */
#include "m3g_geometry_test_util.h"

using namespace m3gtest;

namespace {

class VertexBufferTest : public M3GTest {};

std::vector<float> scale_bias(m3g_vertex_buffer *vb, int n = 4) {
    std::vector<float> sb((size_t)n, -99.0f);
    m3g_vertex_array *a = nullptr;
    EXPECT_EQ(m3g_vertex_buffer_get_positions(vb, sb.data(), n, &a), M3G_OK);
    return sb;
}

TEST_F(VertexBufferTest, Defaults) {
    Ref<m3g_vertex_buffer> vb = make_vb();
    EXPECT_EQ(m3g_object_get_class(vb.obj()), M3G_CLASS_VERTEX_BUFFER);
    EXPECT_EQ((void *)m3g_as_vertex_buffer(vb.obj()), (void *)vb.get());
    EXPECT_EQ(m3g_as_vertex_buffer(make_va(1, 2, 1).obj()), nullptr);
    EXPECT_EQ(m3g_vertex_buffer_get_vertex_count(vb), 0);
    EXPECT_EQ(m3g_vertex_buffer_get_default_color(vb), 0xFFFFFFFFu);
    m3g_vertex_array *a = (m3g_vertex_array *)0x1;
    float sb[4] = {-9, -9, -9, -9};
    ASSERT_EQ(m3g_vertex_buffer_get_positions(vb, sb, 4, &a), M3G_OK);
    EXPECT_EQ(a, nullptr);
    EXPECT_EQ(sb[0], -9.0f); // no positions: scale/bias untouched
    EXPECT_EQ(m3g_vertex_buffer_get_normals(vb), nullptr);
    EXPECT_EQ(m3g_vertex_buffer_get_colors(vb), nullptr);
    for (int u = 0; u < M3G_NUM_TEXTURE_UNITS; u++) {
        a = (m3g_vertex_array *)0x1;
        ASSERT_EQ(m3g_vertex_buffer_get_tex_coords(vb, u, sb, 4, &a), M3G_OK);
        EXPECT_EQ(a, nullptr);
    }
    EXPECT_TRUE(refs_of(vb.obj()).empty());
    EXPECT_EQ(m3g_vertex_buffer_create(nullptr), M3G_NULL_POINTER);
}

TEST_F(VertexBufferTest, PositionsScaleBias) {
    Ref<m3g_vertex_buffer> vb = make_vb();
    Ref<m3g_vertex_array> p = make_va(5, 3, 2);
    const float bias[3] = {1.5f, -2.0f, 3.25f};
    ASSERT_EQ(m3g_vertex_buffer_set_positions(vb, p, 0.5f, bias, 3), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_vertex_count(vb), 5);
    EXPECT_EQ(m3g_object_get_ref_count(p.obj()), 2); // the buffer holds one
    m3g_vertex_array *got = nullptr;
    float sb[5] = {0, 0, 0, 0, 42};
    ASSERT_EQ(m3g_vertex_buffer_get_positions(vb, sb, 5, &got), M3G_OK);
    EXPECT_EQ(got, p.get());
    EXPECT_VEC_NEAR(vec(sb, 5), 0.0f, 0.5f, 1.5f, -2.0f, 3.25f, 42);
    EXPECT_EQ(m3g_object_get_ref_count(p.obj()), 2); // getters are borrowed
    // NULL scale_bias is fine; a short one is not.
    ASSERT_EQ(m3g_vertex_buffer_get_positions(vb, nullptr, 0, &got), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_positions(vb, sb, 3, &got), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_buffer_get_positions(vb, sb, 4, nullptr), M3G_NULL_POINTER);
    // bias NULL means 0
    ASSERT_EQ(m3g_vertex_buffer_set_positions(vb, p, 2.0f, nullptr, 0), M3G_OK);
    EXPECT_VEC_NEAR(scale_bias(vb), 0.0f, 2.0f, 0, 0, 0);
    // extra bias values are ignored
    const float b4[4] = {1, 2, 3, 4};
    ASSERT_EQ(m3g_vertex_buffer_set_positions(vb, p, 1.0f, b4, 4), M3G_OK);
    EXPECT_VEC_NEAR(scale_bias(vb), 0.0f, 1.0f, 1, 2, 3);
}

TEST_F(VertexBufferTest, PositionsErrors) {
    Ref<m3g_vertex_buffer> vb = make_vb();
    Ref<m3g_vertex_array> two = make_va(5, 2, 2);
    Ref<m3g_vertex_array> four = make_va(5, 4, 1);
    Ref<m3g_vertex_array> ok = make_va(5, 3, 1);
    const float bias[3] = {1, 2, 3};
    EXPECT_EQ(m3g_vertex_buffer_set_positions(vb, two, 1, bias, 3), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_buffer_set_positions(vb, four, 1, bias, 3), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_buffer_set_positions(vb, ok, 1, bias, 2), M3G_INVALID_VALUE);
    // Not a VertexArray (a binding could pass any object).
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_vertex_buffer_set_positions(vb, (m3g_vertex_array *)g.get(), 1, bias, 3),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_buffer_get_vertex_count(vb), 0);
    EXPECT_EQ(m3g_object_get_ref_count(ok.obj()), 1); // nothing kept
    // NULL removes, and then the bias is not checked.
    ASSERT_EQ(m3g_vertex_buffer_set_positions(vb, ok, 1, bias, 3), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_positions(vb, nullptr, 7, bias, 1), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_vertex_count(vb), 0);
    EXPECT_EQ(m3g_object_get_ref_count(ok.obj()), 1);
}

TEST_F(VertexBufferTest, NormalsAndColorsComponentRules) {
    Ref<m3g_vertex_buffer> vb = make_vb();
    EXPECT_EQ(m3g_vertex_buffer_set_normals(vb, make_va(2, 2, 1)), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_buffer_set_normals(vb, make_va(2, 4, 2)), M3G_INVALID_VALUE);
    Ref<m3g_vertex_array> n16 = make_va(2, 3, 2);
    ASSERT_EQ(m3g_vertex_buffer_set_normals(vb, n16), M3G_OK); // 8 or 16 bit
    EXPECT_EQ(m3g_vertex_buffer_get_normals(vb), n16.get());
    // Colors: 3 or 4 components of 8 bits only.
    EXPECT_EQ(m3g_vertex_buffer_set_colors(vb, make_va(2, 3, 2)), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_buffer_set_colors(vb, make_va(2, 2, 1)), M3G_INVALID_VALUE);
    Ref<m3g_vertex_array> rgb = make_va(2, 3, 1);
    Ref<m3g_vertex_array> rgba = make_va(2, 4, 1);
    ASSERT_EQ(m3g_vertex_buffer_set_colors(vb, rgb), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_colors(vb), rgb.get());
    ASSERT_EQ(m3g_vertex_buffer_set_colors(vb, rgba), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_colors(vb), rgba.get());
    EXPECT_EQ(m3g_object_get_ref_count(rgb.obj()), 1); // replaced array released
    ASSERT_EQ(m3g_vertex_buffer_set_colors(vb, nullptr), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_colors(vb), nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(rgba.obj()), 1);
    Ref<m3g_group> g = make_group();
    EXPECT_EQ(m3g_vertex_buffer_set_normals(vb, (m3g_vertex_array *)g.get()), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_buffer_set_colors(vb, (m3g_vertex_array *)g.get()), M3G_INVALID_VALUE);
}

TEST_F(VertexBufferTest, TexCoords) {
    Ref<m3g_vertex_buffer> vb = make_vb();
    Ref<m3g_vertex_array> t2 = make_va(3, 2, 2);
    Ref<m3g_vertex_array> t3 = make_va(3, 3, 1);
    const float b[3] = {0.25f, 0.5f, 0.75f};
    ASSERT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 0, t2, 2.0f, b, 2), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 1, t3, 4.0f, b, 3), M3G_OK);
    m3g_vertex_array *got = nullptr;
    float sb[4] = {-9, -9, -9, -9};
    ASSERT_EQ(m3g_vertex_buffer_get_tex_coords(vb, 0, sb, 3, &got), M3G_OK);
    EXPECT_EQ(got, t2.get());
    EXPECT_VEC_NEAR(vec(sb, 4), 0.0f, 2.0f, 0.25f, 0.5f, -9); // 2 components: s, bx, by
    ASSERT_EQ(m3g_vertex_buffer_get_tex_coords(vb, 1, sb, 4, &got), M3G_OK);
    EXPECT_EQ(got, t3.get());
    EXPECT_VEC_NEAR(vec(sb, 4), 0.0f, 4.0f, 0.25f, 0.5f, 0.75f);
    EXPECT_EQ(m3g_vertex_buffer_get_tex_coords(vb, 1, sb, 3, &got), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_buffer_get_tex_coords(vb, 0, sb, 2, &got), M3G_INVALID_VALUE);
    ASSERT_EQ(m3g_vertex_buffer_get_tex_coords(vb, 0, nullptr, 0, &got), M3G_OK);
    // bias NULL means 0
    ASSERT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 1, t3, 1.0f, nullptr, 0), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_get_tex_coords(vb, 1, sb, 4, &got), M3G_OK);
    EXPECT_VEC_NEAR(vec(sb, 4), 0.0f, 1.0f, 0, 0, 0);
    // Errors: bad unit first, then the array checks.
    EXPECT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 2, make_va(3, 4, 1), 1, b, 3),
              M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_vertex_buffer_set_tex_coords(vb, -1, t2, 1, b, 3), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_vertex_buffer_get_tex_coords(vb, 2, sb, 4, &got), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_vertex_buffer_get_tex_coords(vb, -1, sb, 4, &got), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_vertex_buffer_get_tex_coords(vb, 0, sb, 4, nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 0, make_va(3, 4, 1), 1, b, 3),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 1, t3, 1, b, 2), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 0, make_va(4, 2, 1), 1, b, 3),
              M3G_INVALID_VALUE); // vertex count
    ASSERT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 0, nullptr, 1, nullptr, 0), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_get_tex_coords(vb, 0, sb, 4, &got), M3G_OK);
    EXPECT_EQ(got, nullptr);
}

TEST_F(VertexBufferTest, VertexCountRule) {
    Ref<m3g_vertex_buffer> vb = make_vb();
    Ref<m3g_vertex_array> p4 = make_va(4, 3, 2);
    Ref<m3g_vertex_array> p5 = make_va(5, 3, 2);
    Ref<m3g_vertex_array> n4 = make_va(4, 3, 1);
    Ref<m3g_vertex_array> c5 = make_va(5, 4, 1);
    ASSERT_EQ(m3g_vertex_buffer_set_positions(vb, p4, 1, nullptr, 0), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_vertex_count(vb), 4);
    // The only array may be replaced by one of another length.
    ASSERT_EQ(m3g_vertex_buffer_set_positions(vb, p5, 1, nullptr, 0), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_vertex_count(vb), 5);
    // A second array must match.
    EXPECT_EQ(m3g_vertex_buffer_set_normals(vb, n4), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_vertex_buffer_get_normals(vb), nullptr);
    ASSERT_EQ(m3g_vertex_buffer_set_colors(vb, c5), M3G_OK);
    // Now two arrays: replacing one with another length is refused.
    EXPECT_EQ(m3g_vertex_buffer_set_positions(vb, p4, 1, nullptr, 0), M3G_INVALID_VALUE);
    m3g_vertex_array *got = nullptr;
    ASSERT_EQ(m3g_vertex_buffer_get_positions(vb, nullptr, 0, &got), M3G_OK);
    EXPECT_EQ(got, p5.get());
    EXPECT_EQ(m3g_vertex_buffer_get_vertex_count(vb), 5);
    // Remove the positions: the colors alone decide, then nothing.
    ASSERT_EQ(m3g_vertex_buffer_set_positions(vb, nullptr, 1, nullptr, 0), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_vertex_count(vb), 5);
    ASSERT_EQ(m3g_vertex_buffer_set_colors(vb, nullptr), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_vertex_count(vb), 0);
    ASSERT_EQ(m3g_vertex_buffer_set_normals(vb, n4), M3G_OK); // free again
    EXPECT_EQ(m3g_vertex_buffer_get_vertex_count(vb), 4);
}

TEST_F(VertexBufferTest, OneArrayInSeveralRoles) {
    // The same array as positions, normals and texture coordinates.
    Ref<m3g_vertex_buffer> vb = make_vb();
    Ref<m3g_vertex_array> a = make_va(3, 3, 1);
    ASSERT_EQ(m3g_vertex_buffer_set_positions(vb, a, 1, nullptr, 0), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_normals(vb, a), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 1, a, 1, nullptr, 0), M3G_OK);
    EXPECT_EQ(m3g_object_get_ref_count(a.obj()), 4);
    std::vector<m3g_object *> r = refs_of(vb.obj());
    ASSERT_EQ(r.size(), 3u);
    for (m3g_object *o : r) EXPECT_EQ(o, a.obj());
}

TEST_F(VertexBufferTest, DefaultColorArgb) {
    Ref<m3g_vertex_buffer> vb = make_vb();
    m3g_vertex_buffer_set_default_color(vb, 0x80FF4001u);
    EXPECT_EQ(m3g_vertex_buffer_get_default_color(vb), 0x80FF4001u);
    m3g_vertex_buffer_set_default_color(vb, 0);
    EXPECT_EQ(m3g_vertex_buffer_get_default_color(vb), 0u);
}

TEST_F(VertexBufferTest, ReferencesInSpecOrder) {
    Ref<m3g_vertex_buffer> vb = make_vb();
    Ref<m3g_vertex_array> p = make_va(2, 3, 2), n = make_va(2, 3, 1), c = make_va(2, 3, 1),
                          t0 = make_va(2, 2, 1), t1 = make_va(2, 2, 2);
    // Set in a scrambled order; references come positions, normals, colors, t0, t1.
    ASSERT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 1, t1, 1, nullptr, 0), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_colors(vb, c), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 0, t0, 1, nullptr, 0), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_normals(vb, n), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_positions(vb, p, 1, nullptr, 0), M3G_OK);
    std::vector<m3g_object *> r = refs_of(vb.obj());
    ASSERT_EQ(r.size(), 5u);
    EXPECT_EQ(r[0], p.obj());
    EXPECT_EQ(r[1], n.obj());
    EXPECT_EQ(r[2], c.obj());
    EXPECT_EQ(r[3], t0.obj());
    EXPECT_EQ(r[4], t1.obj());
    m3g_object_set_user_id(t1.obj(), 31);
    EXPECT_EQ(find_object(vb.obj(), 31), t1.obj());
    // Tracks come first.
    Ref<m3g_animation_controller> ctl = make_controller();
    hold(vb.obj(), M3G_ALPHA, {0.5f}, ctl);
    r = refs_of(vb.obj());
    ASSERT_EQ(r.size(), 6u);
    EXPECT_TRUE(m3g_object_is_instance(r[0], M3G_CLASS_ANIMATION_TRACK));
    EXPECT_EQ(r[1], p.obj());
}

TEST_F(VertexBufferTest, DuplicateSharesArrays) {
    Ref<m3g_vertex_buffer> vb = make_vb();
    Ref<m3g_vertex_array> p = make_va(2, 3, 2), t = make_va(2, 2, 1);
    const float bias[3] = {1, 2, 3}, tb[2] = {0.5f, 0.25f};
    ASSERT_EQ(m3g_vertex_buffer_set_positions(vb, p, 3.0f, bias, 3), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 0, t, 2.0f, tb, 2), M3G_OK);
    m3g_vertex_buffer_set_default_color(vb, 0x11223344u);
    Ref<m3g_object> copy;
    ASSERT_EQ(m3g_object_duplicate(vb.obj(), copy.out()), M3G_OK);
    m3g_vertex_buffer *c = m3g_as_vertex_buffer(copy);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(m3g_object_get_ref_count(p.obj()), 3); // ours, the original's, the copy's
    EXPECT_EQ(m3g_vertex_buffer_get_vertex_count(c), 2);
    EXPECT_EQ(m3g_vertex_buffer_get_default_color(c), 0x11223344u);
    EXPECT_VEC_NEAR(scale_bias(c), 0.0f, 3.0f, 1, 2, 3);
    m3g_vertex_array *got = nullptr;
    float sb[3];
    ASSERT_EQ(m3g_vertex_buffer_get_tex_coords(c, 0, sb, 3, &got), M3G_OK);
    EXPECT_EQ(got, t.get());
    EXPECT_VEC_NEAR(vec(sb, 3), 0.0f, 2.0f, 0.5f, 0.25f);
    // Independent afterwards.
    ASSERT_EQ(m3g_vertex_buffer_set_positions(vb, nullptr, 1, nullptr, 0), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_get_positions(c, nullptr, 0, &got), M3G_OK);
    EXPECT_EQ(got, p.get());
    copy.reset();
    EXPECT_EQ(m3g_object_get_ref_count(p.obj()), 1);
}

/* ---- animation (spec 2.2: (byte)(255 * clamp(x) + 0.5)) ------------------------ */

TEST_F(VertexBufferTest, AnimatesDefaultColorAndAlpha) {
    Ref<m3g_vertex_buffer> vb = make_vb();
    m3g_vertex_buffer_set_default_color(vb, 0x00000000u);
    Ref<m3g_animation_controller> c = make_controller();
    // COLOR (0.5, 0.2, 1.0): 255*0.5+0.5 = 128 -> 0x80; 255*0.2+0.5 = 51.5 -> 51 = 0x33;
    // 255*1+0.5 = 255.5 -> 255 = 0xFF. ALPHA 0.25: 63.75+0.5 = 64.25 -> 64 = 0x40.
    hold(vb.obj(), M3G_COLOR, {0.5f, 0.2f, 1.0f}, c);
    hold(vb.obj(), M3G_ALPHA, {0.25f}, c);
    int32_t validity = 0;
    ASSERT_EQ(m3g_object_animate(vb.obj(), 0, &validity), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_default_color(vb), 0x408033FFu);
    EXPECT_EQ(validity, M3G_VALIDITY_INFINITE);
}

TEST_F(VertexBufferTest, AnimationClampsAndRounds) {
    Ref<m3g_vertex_buffer> vb = make_vb();
    Ref<m3g_animation_controller> c = make_controller();
    // COLOR (-0.5, 1.5, 0.998): clamp -> 0 -> 0.5 -> 0; 1 -> 255.5 -> 255;
    // 0.998*255 = 254.49 + 0.5 = 254.99 -> 254 = 0xFE (truncation after +0.5).
    // ALPHA 0.002: 0.51 + 0.5 = 1.01 -> 1.
    hold(vb.obj(), M3G_COLOR, {-0.5f, 1.5f, 0.998f}, c);
    hold(vb.obj(), M3G_ALPHA, {0.002f}, c);
    ASSERT_EQ(m3g_object_animate(vb.obj(), 10, nullptr), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_default_color(vb), 0x0100FFFEu);
}

TEST_F(VertexBufferTest, AlphaLeavesColorAndColorLeavesAlpha) {
    Ref<m3g_vertex_buffer> vb = make_vb();
    m3g_vertex_buffer_set_default_color(vb, 0x12345678u);
    Ref<m3g_animation_controller> c = make_controller();
    hold(vb.obj(), M3G_ALPHA, {0.0f}, c);
    ASSERT_EQ(m3g_object_animate(vb.obj(), 0, nullptr), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_default_color(vb), 0x00345678u);
    Ref<m3g_vertex_buffer> vb2 = make_vb();
    m3g_vertex_buffer_set_default_color(vb2, 0x12345678u);
    hold(vb2.obj(), M3G_COLOR, {0.0f, 0.0f, 0.0f}, c);
    ASSERT_EQ(m3g_object_animate(vb2.obj(), 0, nullptr), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_default_color(vb2), 0x12000000u);
}

TEST_F(VertexBufferTest, BlendedColorTracks) {
    // Two LINEAR tracks on COLOR with weights 0.5 each: the sum of the weighted
    // samples. Track 1 goes 0 -> 1 over [0, 100], track 2 holds 0.6.
    // At t = 50: 0.5 * 0.5 + 0.5 * 0.6 = 0.55 -> 255*0.55 + 0.5 = 140.75 -> 140 = 0x8C.
    Ref<m3g_vertex_buffer> vb = make_vb();
    Ref<m3g_animation_controller> c1 = make_controller(), c2 = make_controller();
    ASSERT_EQ(m3g_animation_controller_set_weight(c1, 0.5f), M3G_OK);
    ASSERT_EQ(m3g_animation_controller_set_weight(c2, 0.5f), M3G_OK);
    Ref<m3g_keyframe_sequence> s = make_seq(2, 3, M3G_LINEAR);
    key(s, 0, 0, {0, 0, 0});
    key(s, 1, 100, {1, 1, 1});
    ASSERT_EQ(m3g_keyframe_sequence_set_duration(s, 100), M3G_OK);
    Ref<m3g_animation_track> t = make_track(s, M3G_COLOR, c1);
    ASSERT_EQ(m3g_object_add_animation_track(vb.obj(), t), M3G_OK);
    hold(vb.obj(), M3G_COLOR, {0.6f, 0.6f, 0.6f}, c2);
    int32_t validity = 0;
    ASSERT_EQ(m3g_object_animate(vb.obj(), 50, &validity), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_get_default_color(vb), 0xFF8C8C8Cu);
    EXPECT_LE(validity, 1); // still interpolating
}

TEST_F(VertexBufferTest, OtherPropertiesRefused) {
    Ref<m3g_vertex_buffer> vb = make_vb();
    Ref<m3g_animation_controller> c = make_controller();
    const int props[] = {M3G_TRANSLATION, M3G_SCALE, M3G_ORIENTATION, M3G_DIFFUSE_COLOR,
                         M3G_VISIBILITY, M3G_PICKABILITY, M3G_MORPH_WEIGHTS, M3G_INTENSITY};
    for (int p : props) {
        int n = p == M3G_ORIENTATION ? 4 : (p == M3G_TRANSLATION || p == M3G_DIFFUSE_COLOR) ? 3 : 1;
        Ref<m3g_keyframe_sequence> s = make_seq(1, n, M3G_STEP);
        Ref<m3g_animation_track> t = make_track(s, p, c);
        EXPECT_EQ(m3g_object_add_animation_track(vb.obj(), t), M3G_INVALID_VALUE) << p;
    }
}

} // namespace
