/*
 * Imported glTF animations against an independent runtime: at every row of
 * tests/data/gltf/reference/<file>.csv (three.js r187 samples), the World is
 * animated at round(t * 1000) ms with only the row's animation active
 * (weight 1, the others 0), and the node's translation / orientation (up to
 * sign) / scale or its MorphingMesh's weights must match the row.
 *
 * Tolerance per row, and why:
 *  - time: keys are rounded to whole milliseconds (at most 0.5 ms off) and
 *    the sample is taken at round(t * 1000) (at most 0.5 ms off), so the
 *    value may be that of a time up to 1 ms away: slope * 1 ms, the slope
 *    being the steepest of the two CSV intervals around the row (three.js's
 *    own values, per component; a STEP jump between rows far apart gives a
 *    small allowance, between rows within a millisecond a large one);
 *  - CUBICSPLINE: the resampling bound stated in docs/GLTF.md, 1e-3 of the
 *    channel's value extent (at least 1 unit);
 *  - float arithmetic: 2e-5 + 1e-5 |v|.
 */
#include "gltf_test_util.h"

using namespace m3gtest;

namespace {

struct Case {
    const char *file;
    const char *csv;
    bool cubic;
};

const Case kCases[] = {
    {"khronos/AnimatedTriangle/AnimatedTriangle.gltf", "AnimatedTriangle", false},
    {"khronos/BoxAnimated/BoxAnimated.gltf", "BoxAnimated", false},
    {"khronos/RiggedSimple/RiggedSimple.gltf", "RiggedSimple", false},
    {"khronos/SimpleSkin/bevy-embedded/SimpleSkin.gltf", "SimpleSkin", false},
    {"khronos/SimpleMorph/glTF/SimpleMorph.gltf", "SimpleMorph", false},
    {"khronos/AnimatedMorphCube/glTF/AnimatedMorphCube.gltf", "AnimatedMorphCube", false},
    {"assimp-fixtures/animation_interpolation_step.gltf", "assimp_animation_interpolation_step", false},
    {"assimp-fixtures/animation_interpolation_linear.gltf", "assimp_animation_interpolation_linear", false},
    {"assimp-fixtures/animation_interpolation_cubic.gltf", "assimp_animation_interpolation_cubic", true},
};

void PrintTo(const Case &c, std::ostream *os) { *os << c.csv; }

class GltfAnimation : public M3GTest, public ::testing::WithParamInterface<Case> {};

/* The values M3G has for a row's node and path. */
std::vector<double> m3g_value(m3g_object *node, const std::string &path) {
    std::vector<double> out;
    if (path == "translation" || path == "scale") {
        float v[3];
        if (path == "translation")
            m3g_transformable_get_translation(m3g_as_transformable(node), v, 3);
        else
            m3g_transformable_get_scale(m3g_as_transformable(node), v, 3);
        out.assign(v, v + 3);
    } else if (path == "rotation") {
        float q[4];
        m3g_transformable_get_orientation_quat(m3g_as_transformable(node), q);
        out.assign(q, q + 4);
    } else { /* weights: the node's MorphingMesh, itself or its first child one */
        m3g_morphing_mesh *mm = m3g_as_morphing_mesh(node);
        if (!mm && m3g_as_group(node))
            for (int c = 0; c < m3g_group_get_child_count(m3g_as_group(node)) && !mm; c++) {
                m3g_node *ch;
                m3g_group_get_child(m3g_as_group(node), c, &ch);
                mm = m3g_as_morphing_mesh(M3G_OBJECT(ch));
            }
        EXPECT_NE(mm, nullptr);
        if (!mm) return out;
        int n = m3g_morphing_mesh_get_morph_target_count(mm);
        std::vector<float> w((size_t)n);
        m3g_morphing_mesh_get_weights(mm, w.data(), n);
        out.assign(w.begin(), w.end());
    }
    return out;
}

TEST_P(GltfAnimation, MatchesThreeJsAtEveryRow) {
    const Case &c = GetParam();
    Import im;
    import_file(gltf_dir() + c.file, &im);
    ASSERT_EQ(im.status, M3G_OK) << im.error;
    std::vector<Sample> rows = read_samples(c.csv);
    ASSERT_FALSE(rows.empty());
    /* the animations by name, in file order (three.js names an unnamed one
     * "animation_<k>") */
    std::vector<std::string> anims;
    for (const Sample &s : rows)
        if (std::find(anims.begin(), anims.end(), s.animation) == anims.end()) anims.push_back(s.animation);
    auto anim_index = [&](const std::string &name) -> int {
        if (name.rfind("animation_", 0) == 0) return std::stoi(name.substr(10));
        for (int k = 0;; k++) {
            m3g_object *ctl = im.find(-k - 1);
            if (!ctl) return -1;
            if (im.names.count(ctl) && im.names[ctl] == name) return k;
        }
    };
    /* channels: rows grouped by (animation, node, path), in time order */
    std::map<std::tuple<std::string, int, std::string>, std::vector<const Sample *>> channels;
    for (const Sample &s : rows) channels[std::make_tuple(s.animation, s.node, s.path)].push_back(&s);
    int checked = 0;
    for (auto &ch : channels) {
        std::vector<const Sample *> &rs = ch.second;
        std::sort(rs.begin(), rs.end(), [](const Sample *a, const Sample *b) { return a->t < b->t; });
        const std::string &path = std::get<2>(ch.first);
        int k = anim_index(std::get<0>(ch.first));
        ASSERT_GE(k, 0) << std::get<0>(ch.first);
        /* three.js's quaternions normalised (it hands back a file's slightly
         * non-unit keys as they are; an M3G orientation is a unit quaternion,
         * the same rotation) and onto one hemisphere, for the slopes */
        std::vector<std::vector<double>> ref;
        for (const Sample *s : rs) ref.push_back(s->v);
        if (path == "rotation") {
            for (auto &v : ref) {
                double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
                for (double &x : v) x /= l;
            }
        }
        if (path == "rotation")
            for (size_t i = 1; i < ref.size(); i++) {
                double d = 0;
                for (int q = 0; q < 4; q++) d += ref[i][q] * ref[i - 1][q];
                if (d < 0)
                    for (double &x : ref[i]) x = -x;
            }
        size_t comps = ref[0].size();
        double extent = 0;
        for (size_t q = 0; q < comps; q++) {
            double lo = 1e30, hi = -1e30;
            for (auto &v : ref) {
                lo = std::min(lo, v[q]);
                hi = std::max(hi, v[q]);
            }
            extent = std::max(extent, hi - lo);
        }
        for (size_t i = 0; i < rs.size(); i++) {
            const Sample &s = *rs[i];
            /* only this row's animation drives the scene */
            for (int a = 0;; a++) {
                m3g_object *ctl = im.find(-a - 1);
                if (!ctl) break;
                m3g_animation_controller_set_weight(m3g_as_animation_controller(ctl), a == k ? 1.0f : 0.0f);
            }
            int32_t ms = (int32_t)std::lround(s.t * 1000.0);
            ASSERT_EQ(m3g_object_animate(im.world(), ms, nullptr), M3G_OK);
            m3g_object *node = im.find(s.node + 1);
            ASSERT_NE(node, nullptr) << "node " << s.node;
            std::vector<double> got = m3g_value(node, path);
            ASSERT_EQ(got.size(), comps) << path;
            if (path == "rotation") {
                double d = 0;
                for (size_t q = 0; q < 4; q++) d += got[q] * ref[i][q];
                if (d < 0)
                    for (double &x : got) x = -x;
            }
            for (size_t q = 0; q < comps; q++) {
                double slope = 0; /* per ms */
                if (i > 0 && rs[i]->t > rs[i - 1]->t)
                    slope = std::max(slope, std::fabs(ref[i][q] - ref[i - 1][q]) / ((rs[i]->t - rs[i - 1]->t) * 1000));
                if (i + 1 < rs.size() && rs[i + 1]->t > rs[i]->t)
                    slope = std::max(slope, std::fabs(ref[i + 1][q] - ref[i][q]) / ((rs[i + 1]->t - rs[i]->t) * 1000));
                double tol = slope * 1.0 + 2e-5 + 1e-5 * std::fabs(ref[i][q]);
                if (c.cubic) tol += 1e-3 * std::max(1.0, extent);
                EXPECT_NEAR(got[q], ref[i][q], tol)
                    << c.csv << " " << s.animation << " node " << s.node << " " << path << " t=" << s.t
                    << " component " << q;
            }
            checked++;
        }
    }
    EXPECT_EQ(checked, (int)rows.size());
}

INSTANTIATE_TEST_SUITE_P(Files, GltfAnimation, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case> &i) { return std::string(i.param.csv); });

/* LOOP (the option): a clip repeats with its duration, its ends held as
 * glTF holds them. animation_interpolation_linear moves x from 0 to 1 over
 * 0..1 s (its CSV: 0.125 at 0.125 s); looping, 1.125 s is 0.125 s again. */
TEST_F(M3GTest, GltfLoopOptionRepeatsTheClip) {
    Import once, looped;
    m3g_gltf_options o;
    m3g_gltf_options_init(&o);
    o.loop = 1;
    std::string path = gltf_dir() + "assimp-fixtures/animation_interpolation_linear.gltf";
    import_file(path, &once);
    import_file(path, &looped, &o);
    ASSERT_EQ(once.status, M3G_OK) << once.error;
    ASSERT_EQ(looped.status, M3G_OK) << looped.error;
    std::vector<Sample> rows = read_samples("assimp_animation_interpolation_linear");
    double at_125 = -1, last_t = 0, last_v = 0;
    for (const Sample &s : rows) {
        if (std::fabs(s.t - 0.125) < 1e-9) at_125 = s.v[0];
        if (s.t > last_t) last_t = s.t, last_v = s.v[0];
    }
    ASSERT_GE(at_125, 0);
    int32_t dur = 0;
    ASSERT_EQ(m3g_object_animate(looped.world(), 125, nullptr), M3G_OK);
    EXPECT_NEAR(translation(looped.find(1))[0], at_125, 1e-3);
    /* the clip's duration is its last key: find it from the sequence */
    m3g_animation_track *tr;
    ASSERT_EQ(m3g_object_get_animation_track(looped.find(1), 0, &tr), M3G_OK);
    dur = m3g_keyframe_sequence_get_duration(m3g_animation_track_get_keyframe_sequence(tr));
    ASSERT_GT(dur, 0);
    ASSERT_EQ(m3g_object_animate(looped.world(), dur + 125, nullptr), M3G_OK);
    EXPECT_NEAR(translation(looped.find(1))[0], at_125, 1e-3);
    EXPECT_EQ(m3g_keyframe_sequence_get_repeat_mode(m3g_animation_track_get_keyframe_sequence(tr)), M3G_LOOP);
    /* CONSTANT (default) holds the last value past the end (three.js's last row) */
    ASSERT_EQ(m3g_object_animate(once.world(), dur + 125, nullptr), M3G_OK);
    EXPECT_NEAR(translation(once.find(1))[0], last_v, 1e-4);
}

} // namespace
