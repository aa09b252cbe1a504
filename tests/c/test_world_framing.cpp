// World framing camera (m3g_world_add_framing_camera, world.h) and the
// reasons render(World) gives (m3g_graphics3d_render_world_ex). Expected
// camera figures are worked by hand from the header's rule: sphere centre
// the box's centre, radius half its diagonal, distance r / sin(half-angle).
#include "m3g_render_test_util.h"

#include <cmath>

using namespace m3gtest;

namespace {

/* A Mesh whose positions are `xyz` (shorts, scale 1, bias 0), one strip. */
Ref<m3g_mesh> mesh_at(std::initializer_list<int> xyz) {
    Ref<m3g_vertex_array> pos = shorts(3, xyz);
    Ref<m3g_vertex_buffer> vb = vb_with_positions(pos);
    Ref<m3g_triangle_strip_array> tsa = make_tsa(0, {(int32_t)(xyz.size() / 3)});
    return make_mesh(vb, ibuf(tsa));
}

struct Framed {
    std::vector<float> at;     // the camera's translation
    std::vector<float> params; // fovy, aspect, near, far
};

Framed frame(m3g_world *w, float aspect) {
    m3g_camera *cam = nullptr;
    Framed f;
    EXPECT_EQ(m3g_world_add_framing_camera(w, aspect, &cam), M3G_OK);
    if (!cam) return f;
    EXPECT_EQ(m3g_world_get_active_camera(w), cam);
    EXPECT_EQ(m3g_node_get_parent(M3G_NODE(cam)), M3G_NODE(w));
    f.at = translation(M3G_OBJECT(cam));
    f.params.assign(4, 0.0f);
    int type = 0;
    EXPECT_EQ(m3g_camera_get_projection_params(cam, f.params.data(), 4, &type), M3G_OK);
    EXPECT_EQ(type, M3G_PERSPECTIVE);
    return f;
}

void expect_near(const std::vector<float> &got, std::initializer_list<float> want) {
    ASSERT_EQ(got.size(), want.size());
    size_t i = 0;
    for (float v : want) {
        EXPECT_NEAR(got[i], v, 1e-4f) << "element " << i;
        i++;
    }
}

class WorldFramingTest : public M3GTest {};

TEST_F(WorldFramingTest, SquareAspectSitsTwoRadiiAwayFromTheBoxCentre) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_group> g = make_group();
    Ref<m3g_mesh> m = mesh_at({-1, -1, 0, 1, -1, 0, 1, 1, 0});
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(g.get()), 10, 0, 0);
    ASSERT_EQ(m3g_group_add_child(g, M3G_NODE(m.get())), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), M3G_NODE(g.get())), M3G_OK);
    // box [9,11] x [-1,1] x [0,0]: c = (10,0,0), r = sqrt(8)/2 = sqrt 2;
    // aspect 1: half-angle 30, d = r / sin 30 = 2 sqrt 2; near = max(0.01 r,
    // (d - r)/2) = sqrt2/2, far = d + 2r = 4 sqrt 2
    const float r = std::sqrt(2.0f);
    Framed f = frame(w, 1.0f);
    expect_near(f.at, {10, 0, 2 * r});
    expect_near(f.params, {60, 1, r / 2, 4 * r});
}

TEST_F(WorldFramingTest, ANarrowViewMovesBackToFitTheWidth) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_mesh> m = mesh_at({-1, -1, 0, 1, -1, 0, 1, 1, 0});
    ASSERT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), M3G_NODE(m.get())), M3G_OK);
    // aspect 1/2: tan a = tan 30 / 2 = 1 / (2 sqrt 3), so sin a = 1 / sqrt 13
    // and d = r sqrt 13 = sqrt 26; near (d - r)/2, far d + 2r
    const float r = std::sqrt(2.0f), d = std::sqrt(26.0f);
    Framed f = frame(w, 0.5f);
    expect_near(f.at, {0, 0, d});
    expect_near(f.params, {60, 0.5f, (d - r) / 2, d + 2 * r});
}

TEST_F(WorldFramingTest, HiddenSubtreesAndTheWorldsOwnTransformAreLeftOut) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_mesh> shown = mesh_at({0, 0, 0, 2, 0, 0, 0, 2, 0});
    Ref<m3g_mesh> hidden = mesh_at({100, 100, 100, 101, 100, 100, 100, 101, 100});
    m3g_node_set_rendering_enable(M3G_NODE(hidden.get()), 0);
    m3g_transformable_set_translation(M3G_TRANSFORMABLE(w.get()), 50, 50, 50);
    ASSERT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), M3G_NODE(shown.get())), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), M3G_NODE(hidden.get())), M3G_OK);
    // box [0,2] x [0,2] x [0,0]: c = (1,1,0), r = sqrt 2, d = 2 sqrt 2
    const float r = std::sqrt(2.0f);
    Framed f = frame(w, 1.0f);
    expect_near(f.at, {1, 1, 2 * r});
}

TEST_F(WorldFramingTest, AnEmptyWorldGetsTheUnitSphere) {
    Ref<m3g_world> w = make_world();
    // c = 0, r = 1: d = 2, near 0.5, far 4
    Framed f = frame(w, 1.0f);
    expect_near(f.at, {0, 0, 2});
    expect_near(f.params, {60, 1, 0.5f, 4});
    EXPECT_EQ(m3g_group_get_child_count(M3G_GROUP(w.get())), 1);
}

TEST_F(WorldFramingTest, BadArgumentsLeaveTheWorldAsItWas) {
    Ref<m3g_world> w = make_world();
    m3g_camera *cam = nullptr;
    EXPECT_EQ(m3g_world_add_framing_camera(nullptr, 1.0f, &cam), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_world_add_framing_camera(w, 0.0f, &cam), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_world_add_framing_camera(w, -1.0f, &cam), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_world_add_framing_camera(w, NAN, &cam), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_world_add_framing_camera(w, INFINITY, &cam), M3G_INVALID_VALUE);
    EXPECT_EQ(cam, nullptr);
    EXPECT_EQ(m3g_group_get_child_count(M3G_GROUP(w.get())), 0);
    EXPECT_EQ(m3g_world_get_active_camera(w), nullptr);
}

TEST_F(WorldFramingTest, OutOfMemoryLeaksNothing) {
    for (long n = 0; n < 64; n++) {
        Ref<m3g_world> w = make_world();
        Ref<m3g_mesh> m = mesh_at({-1, -1, 0, 1, -1, 0, 1, 1, 0});
        ASSERT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), M3G_NODE(m.get())), M3G_OK);
        fail_allocation_after(n);
        m3g_status st = m3g_world_add_framing_camera(w, 1.0f, nullptr);
        stop_failing_allocations();
        if (st == M3G_OK) return;
        EXPECT_EQ(st, M3G_NO_MEMORY);
        EXPECT_EQ(m3g_world_get_active_camera(w), nullptr);
    }
    FAIL() << "never succeeded";
}

/* ---- render(World)'s reasons ---------------------------------------------- */

class RenderWorldReasonTest : public M3GTest {
protected:
    m3g_graphics3d *g = nullptr;
    Ref<m3g_image2d> target; // RGBA: a background image must be RGBA too
    void SetUp() override {
        M3GTest::SetUp();
        open_backend_or_skip(M3G_BACKEND_OSMESA, &g);
    }
    void TearDown() override {
        if (g) m3g_graphics3d_destroy(g);
        target.reset(); // before the leak check
        M3GTest::TearDown();
    }
    void bind() {
        ASSERT_EQ(m3g_image2d_create(M3G_RGBA, 16, 16, target.out()), M3G_OK);
        ASSERT_EQ(m3g_graphics3d_bind_image(g, target, 1, 0), M3G_OK);
    }
    m3g_reason render(m3g_world *w, m3g_status want) {
        m3g_reason why = (m3g_reason)-7;
        EXPECT_EQ(m3g_graphics3d_render_world_ex(g, w, &why), want);
        EXPECT_EQ(m3g_reason_status(why), want);
        return why;
    }
};

TEST_F(RenderWorldReasonTest, EachStateErrorNamesItsCause) {
    Ref<m3g_world> w = make_world();
    EXPECT_EQ(render(w, M3G_INVALID_OPERATION), M3G_REASON_NO_TARGET);
    bind();
    EXPECT_EQ(render(w, M3G_INVALID_OPERATION), M3G_REASON_WORLD_NO_CAMERA);
    EXPECT_STREQ(m3g_reason_string(M3G_REASON_WORLD_NO_CAMERA), "the World has no active camera");

    Ref<m3g_camera> outside;
    ASSERT_EQ(m3g_camera_create(outside.out()), M3G_OK);
    ASSERT_EQ(m3g_world_set_active_camera(w, outside), M3G_OK);
    EXPECT_EQ(render(w, M3G_INVALID_OPERATION), M3G_REASON_WORLD_CAMERA_OUTSIDE);

    // an Image2D target takes a background image of its own format only
    Ref<m3g_background> bg;
    Ref<m3g_image2d> rgb;
    ASSERT_EQ(m3g_background_create(bg.out()), M3G_OK);
    ASSERT_EQ(m3g_image2d_create(M3G_RGB, 4, 4, rgb.out()), M3G_OK);
    ASSERT_EQ(m3g_background_set_image(bg, rgb), M3G_OK);
    ASSERT_EQ(m3g_world_set_background(w, bg), M3G_OK);
    EXPECT_EQ(render(w, M3G_INVALID_OPERATION), M3G_REASON_WORLD_BACKGROUND_FORMAT);
    ASSERT_EQ(m3g_world_set_background(w, nullptr), M3G_OK);

    ASSERT_EQ(m3g_world_add_framing_camera(w, 1.0f, nullptr), M3G_OK);
    EXPECT_EQ(render(w, M3G_OK), M3G_REASON_NONE);
    EXPECT_EQ(m3g_graphics3d_release_target(g), M3G_OK);
}

TEST_F(RenderWorldReasonTest, ArgumentErrorsGiveThePlainReasons) {
    Ref<m3g_group> grp = make_group();
    bind();
    EXPECT_EQ(render(nullptr, M3G_NULL_POINTER), M3G_REASON_NULL_POINTER);
    EXPECT_EQ(render((m3g_world *)grp.get(), M3G_INVALID_VALUE), M3G_REASON_INVALID_VALUE);
    // without _ex the same status
    EXPECT_EQ(m3g_graphics3d_render_world(g, nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_graphics3d_release_target(g), M3G_OK);
}

} // namespace
