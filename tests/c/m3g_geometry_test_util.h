/*
 * m3g_geometry_test_util.h - builders shared by the geometry tests
 * (VertexArray, VertexBuffer, TriangleStripArray, Mesh, SkinnedMesh,
 * MorphingMesh, deformation). Include instead of m3g_test_util.h.
 */
#ifndef M3G_GEOMETRY_TEST_UTIL_H
#define M3G_GEOMETRY_TEST_UTIL_H

#include "m3g_test_util.h"

namespace m3gtest {

inline Ref<m3g_vertex_array> make_va(int n, int comps, int size) {
    Ref<m3g_vertex_array> va;
    EXPECT_EQ(m3g_vertex_array_create(n, comps, size, va.out()), M3G_OK);
    EXPECT_NE(va.get(), nullptr);
    return va;
}

/* A 16-bit array holding `values` (vertex count = values / comps). */
inline Ref<m3g_vertex_array> shorts(int comps, std::initializer_list<int> values) {
    std::vector<int16_t> v;
    for (int x : values) v.push_back((int16_t)x);
    int n = (int)v.size() / comps;
    Ref<m3g_vertex_array> va = make_va(n, comps, 2);
    EXPECT_EQ(m3g_vertex_array_set_shorts(va, 0, n, v.data(), (int)v.size()), M3G_OK);
    return va;
}

/* An 8-bit array holding `values` (-128..255; 128..255 stored as unsigned bytes). */
inline Ref<m3g_vertex_array> bytes(int comps, std::initializer_list<int> values) {
    std::vector<int8_t> v;
    for (int x : values) v.push_back((int8_t)(uint8_t)x);
    int n = (int)v.size() / comps;
    Ref<m3g_vertex_array> va = make_va(n, comps, 1);
    EXPECT_EQ(m3g_vertex_array_set_bytes(va, 0, n, v.data(), (int)v.size()), M3G_OK);
    return va;
}

inline Ref<m3g_vertex_buffer> make_vb() {
    Ref<m3g_vertex_buffer> vb;
    EXPECT_EQ(m3g_vertex_buffer_create(vb.out()), M3G_OK);
    EXPECT_NE(vb.get(), nullptr);
    return vb;
}

/* A vertex buffer with `positions` (scale 1, bias 0). */
inline Ref<m3g_vertex_buffer> vb_with_positions(m3g_vertex_array *positions, float scale = 1.0f,
                                                std::initializer_list<float> bias = {0, 0, 0}) {
    Ref<m3g_vertex_buffer> vb = make_vb();
    std::vector<float> b(bias);
    EXPECT_EQ(m3g_vertex_buffer_set_positions(vb, positions, scale, b.data(), (int)b.size()),
              M3G_OK);
    return vb;
}

inline Ref<m3g_triangle_strip_array> make_tsa(int first, std::initializer_list<int32_t> lengths) {
    std::vector<int32_t> l(lengths);
    Ref<m3g_triangle_strip_array> t;
    EXPECT_EQ(m3g_triangle_strip_array_create_implicit(first, l.data(), (int)l.size(), t.out()),
              M3G_OK);
    EXPECT_NE(t.get(), nullptr);
    return t;
}

inline m3g_index_buffer *ibuf(m3g_triangle_strip_array *t) { return M3G_INDEX_BUFFER(t); }

/* A one-submesh Mesh (appearance may be NULL). */
inline Ref<m3g_mesh> make_mesh(m3g_vertex_buffer *vb, m3g_index_buffer *ib,
                               m3g_appearance *ap = nullptr) {
    Ref<m3g_mesh> m;
    EXPECT_EQ(m3g_mesh_create(vb, &ib, 1, &ap, 1, m.out()), M3G_OK);
    EXPECT_NE(m.get(), nullptr);
    return m;
}

/* All references of o, in order. */
inline std::vector<m3g_object *> refs_of(m3g_object *o) {
    int n = -1;
    EXPECT_EQ(m3g_object_get_references(o, nullptr, 0, &n), M3G_OK);
    std::vector<m3g_object *> r((size_t)(n > 0 ? n : 0));
    if (n > 0) {
        EXPECT_EQ(m3g_object_get_references(o, r.data(), n, &n), M3G_OK);
    }
    return r;
}

/* A track animating `property` of `target` with one STEP key `value` held
 * from time 0 (so animate() at any time >= 0 writes exactly `value`). */
inline void hold(m3g_object *target, int property, std::initializer_list<float> value,
                 m3g_animation_controller *c) {
    Ref<m3g_keyframe_sequence> s = make_seq(1, (int)value.size(), M3G_STEP);
    key(s, 0, 0, value);
    Ref<m3g_animation_track> t = make_track(s, property, c);
    ASSERT_EQ(m3g_object_add_animation_track(target, t), M3G_OK);
}

/* n floats from p as a vector. */
inline std::vector<float> vec(const float *p, int n) {
    return p ? std::vector<float>(p, p + n) : std::vector<float>();
}

} // namespace m3gtest

#endif
