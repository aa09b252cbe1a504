/*
 * Rendering the real files of tests/data/m3g (tests/data/m3g/NOTICE.md):
 * each World renders without an error on both backends and draws over its
 * background, and the animated files (robot.m3g, test.m3g: the only ones with
 * AnimationTracks) give a different frame at another time. The pixels
 * themselves are checked by test_graphics3d.cpp on scenes worked by hand;
 * these files have no hand-computable frame.
 * Backends missing on the machine skip, unless M3G_REQUIRE_BACKENDS names
 * them (scripts/test.sh).
 */
#include "m3g_render_test_util.h"

#include <string>

using namespace m3gtest;

namespace {

const int S = 64;


struct Loaded {
    m3g_object **roots = nullptr;
    int count = 0;
    ~Loaded() { m3g_loader_free_roots(roots, count); }
    m3g_world *world() const {
        for (int i = 0; i < count; i++)
            if (m3g_world *w = m3g_as_world(roots[i])) return w;
        return nullptr;
    }
};

struct Case {
    const char *file;
    bool animated;
};

class RenderFilesTest : public M3GTest,
                        public ::testing::WithParamInterface<std::tuple<m3g_backend, Case>> {
protected:
    void SetUp() override {
        M3GTest::SetUp();
        open_backend_or_skip(std::get<0>(GetParam()), &g);
    }
    void TearDown() override {
        m3g_graphics3d_destroy(g);
        M3GTest::TearDown();
    }
    std::vector<uint32_t> frame(m3g_world *w, int time) {
        std::vector<uint32_t> px(S * S, 0);
        int validity;
        EXPECT_EQ(m3g_object_animate(M3G_OBJECT(w), time, &validity), M3G_OK);
        EXPECT_EQ(m3g_graphics3d_bind_pixels(g, px.data(), S, S, S, 0, 0, S, S, 1, 0), M3G_OK);
        EXPECT_EQ(m3g_graphics3d_render_world(g, w), M3G_OK);
        EXPECT_EQ(m3g_graphics3d_release_target(g), M3G_OK);
        return px;
    }
    m3g_graphics3d *g = nullptr;
};

TEST_P(RenderFilesTest, RendersOverItsBackground) {
    const Case &c = std::get<1>(GetParam());
    Loaded l;
    char err[256];
    ASSERT_EQ(m3g_loader_load_file((data_dir() + c.file).c_str(), nullptr, &l.roots, &l.count,
                                   err, sizeof err),
              M3G_OK)
        << err;
    m3g_world *w = l.world();
    ASSERT_NE(w, nullptr);
    std::vector<uint32_t> a = frame(w, 0);
    /* the clear colour: the World's Background, or 0x00000000 without one */
    m3g_background *bg = m3g_world_get_background(w);
    uint32_t clear = bg && m3g_background_is_color_clear_enabled(bg) ? m3g_background_get_color(bg)
                                                                    : 0u;
    int drawn = 0;
    for (uint32_t p : a) drawn += p != clear;
    EXPECT_GT(drawn, S * S / 100) << c.file << ": less than 1% of the frame is drawn";
    EXPECT_LT(drawn, S * S) << c.file << ": the background is nowhere";
    if (c.animated) {
        std::vector<uint32_t> b = frame(w, 1000);
        EXPECT_NE(a, b) << c.file << ": the frame at 1000 ms equals the one at 0 ms";
    }
}

const Case kCases[] = {
    {"cube.m3g", false},         {"helloworld.m3g", false}, {"kitune-miko.m3g", false},
    {"m3x_teapot.m3g", false},   {"memory.m3g", false},     {"monkey_step1.m3g", false},
    {"monkey_step3.m3g", false}, {"robot.m3g", true},       {"scene.m3g", false},
    {"simple.m3g", false},       {"test.m3g", true},        {"viewer_teapot.m3g", false},
};

INSTANTIATE_TEST_SUITE_P(
    Files, RenderFilesTest,
    ::testing::Combine(::testing::Values(M3G_BACKEND_OSMESA, M3G_BACKEND_EGL),
                       ::testing::ValuesIn(kCases)),
    [](const ::testing::TestParamInfo<std::tuple<m3g_backend, Case>> &i) {
        std::string n = std::string(backend_name(std::get<0>(i.param))) + "_" +
                        std::get<1>(i.param).file;
        for (char &ch : n)
            if (!isalnum((unsigned char)ch)) ch = '_';
        return n;
    });

} // namespace
