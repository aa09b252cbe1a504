/*
 * appearance_test_util.h - helpers shared by the tests of the appearance
 * class group (test_appearance.cpp, test_compositing_mode.cpp, ...): track
 * builders, the animatable-property sweep, getReferences as a vector.
 * Include after m3g_test_util.h.
 */
#ifndef M3G_APPEARANCE_TEST_UTIL_H
#define M3G_APPEARANCE_TEST_UTIL_H

#include "m3g_test_util.h"

namespace m3gtest {
namespace appr {

const int32_t INF = M3G_VALIDITY_INFINITE;

/* A sequence length each property accepts (2 for CROP, 4 for ORIENTATION). */
inline int comps_for(int property) {
    switch (property) {
    case M3G_AMBIENT_COLOR:
    case M3G_COLOR:
    case M3G_DIFFUSE_COLOR:
    case M3G_EMISSIVE_COLOR:
    case M3G_SPECULAR_COLOR:
    case M3G_TRANSLATION:
    case M3G_SCALE:
        return 3;
    case M3G_CROP:
        return 2;
    case M3G_ORIENTATION:
        return 4;
    default:
        return 1;
    }
}

/* Tries a track of every property M3G_ALPHA..M3G_VISIBILITY on obj: exactly
 * those in `accepted` are taken (each removed again). */
inline void expect_animatable_exactly(m3g_object *obj, std::initializer_list<int> accepted) {
    for (int p = M3G_ALPHA; p <= M3G_VISIBILITY; ++p) {
        bool want = false;
        for (int a : accepted) want = want || a == p;
        Ref<m3g_keyframe_sequence> s = make_seq(1, comps_for(p), M3G_LINEAR);
        Ref<m3g_animation_track> t = make_track(s, p);
        EXPECT_EQ(m3g_object_add_animation_track(obj, t), want ? M3G_OK : M3G_INVALID_VALUE)
            << "property " << p;
        m3g_object_remove_animation_track(obj, t);
    }
    EXPECT_EQ(m3g_object_get_animation_track_count(obj), 0);
}

/* One-key STEP sequence: a constant value (validity infinite). */
inline Ref<m3g_keyframe_sequence> constant_seq(std::initializer_list<float> v) {
    Ref<m3g_keyframe_sequence> s = make_seq(1, (int)v.size(), M3G_STEP);
    key(s, 0, 0, v);
    return s;
}

/* Adds a track of `property` driven by (seq, ctrl) to obj. */
inline Ref<m3g_animation_track> attach(m3g_object *obj, m3g_keyframe_sequence *seq, int property,
                                       m3g_animation_controller *ctrl) {
    Ref<m3g_animation_track> t = make_track(seq, property, ctrl);
    EXPECT_EQ(m3g_object_add_animation_track(obj, t), M3G_OK) << "property " << property;
    return t;
}

inline int32_t animate_ok(m3g_object *o, int32_t t) {
    int32_t v = -12345;
    EXPECT_EQ(m3g_object_animate(o, t, &v), M3G_OK) << "animate(" << t << ")";
    return v;
}

inline std::vector<m3g_object *> references(m3g_object *o) {
    int n = -1;
    EXPECT_EQ(m3g_object_get_references(o, nullptr, 0, &n), M3G_OK);
    std::vector<m3g_object *> v((size_t)(n > 0 ? n : 0), nullptr);
    if (n > 0) {
        int filled = -1;
        EXPECT_EQ(m3g_object_get_references(o, v.data(), n, &filled), M3G_OK);
        EXPECT_EQ(filled, n);
    }
    return v;
}

} // namespace appr
} // namespace m3gtest

#endif
