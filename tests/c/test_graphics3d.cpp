/*
 * Graphics3D (include/m3g/graphics3d.h; spec semantics 7): targets,
 * viewport, depth range, camera and lights, the exceptions, and pixels drawn
 * by both backends. Every expected pixel is worked by hand in the comments.
 *
 * The test scene: a 16 x 16 target; a PARALLEL camera of height 2, aspect 1,
 * near 1, far 10, at z = +5 looking down -Z, so world x, y in [-1, 1] map
 * onto the 16 pixels (one pixel = 1/8 unit; pixel column c covers x in
 * [-1 + c/8, -1 + (c+1)/8], row r (top down) covers y in [1 - (r+1)/8,
 * 1 - r/8]). The quad has corners (+-h, +-h) at z = 0 (h = 0.5 unless
 * stated): it covers pixels 4..11 in both directions.
 *
 * A backend that is not available on the machine skips its tests, unless
 * the environment variable M3G_REQUIRE_BACKENDS names it ("osmesa,egl", set
 * by scripts/test.sh): then a missing backend fails.
 */
#include "m3g_render_test_util.h"

#include <string>
#include <thread>

using namespace m3gtest;

namespace {

const int W = 16, H = 16;

m3g_node *nd(m3g_object *o) { return m3g_as_node(o); }
m3g_transformable *tf(m3g_object *o) { return m3g_as_transformable(o); }


/* The quad (-h,-h) (h,-h) (-h,h) (h,h) at depth z, one strip, counter-
 * clockwise seen from +Z; texture coordinates (0,1) (1,1) (0,0) (1,0): t = 0
 * at the top. */
Ref<m3g_vertex_buffer> quad_vb(uint32_t color, float z = 0.0f, float h = 0.5f) {
    Ref<m3g_vertex_buffer> vb;
    EXPECT_EQ(m3g_vertex_buffer_create(vb.out()), M3G_OK);
    Ref<m3g_vertex_array> pos = shorts(3, {-1, -1, 0, 1, -1, 0, -1, 1, 0, 1, 1, 0});
    float bias[3] = {0, 0, z};
    EXPECT_EQ(m3g_vertex_buffer_set_positions(vb, pos, h, bias, 3), M3G_OK);
    Ref<m3g_vertex_array> nrm = shorts(3, {0, 0, 127, 0, 0, 127, 0, 0, 127, 0, 0, 127});
    EXPECT_EQ(m3g_vertex_buffer_set_normals(vb, nrm), M3G_OK);
    Ref<m3g_vertex_array> tc = shorts(2, {0, 1, 1, 1, 0, 0, 1, 0});
    EXPECT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 0, tc, 1.0f, nullptr, 0), M3G_OK);
    m3g_vertex_buffer_set_default_color(vb, color);
    return vb;
}

Ref<m3g_index_buffer> strip4() {
    Ref<m3g_triangle_strip_array> t;
    int32_t len[1] = {4};
    EXPECT_EQ(m3g_triangle_strip_array_create_implicit(0, len, 1, t.out()), M3G_OK);
    return Ref<m3g_index_buffer>(M3G_INDEX_BUFFER(t.release()));
}

Ref<m3g_appearance> plain_appearance() {
    Ref<m3g_appearance> a;
    EXPECT_EQ(m3g_appearance_create(a.out()), M3G_OK);
    return a;
}

Ref<m3g_mesh> quad_mesh(uint32_t color, m3g_appearance *ap, float z = 0.0f, float h = 0.5f) {
    Ref<m3g_vertex_buffer> vb = quad_vb(color, z, h);
    Ref<m3g_index_buffer> ib = strip4();
    m3g_index_buffer *ibs[1] = {ib};
    m3g_appearance *aps[1] = {ap};
    Ref<m3g_mesh> m;
    EXPECT_EQ(m3g_mesh_create(vb, ibs, 1, aps, 1, m.out()), M3G_OK);
    return m;
}

Ref<m3g_camera> test_camera() {
    Ref<m3g_camera> c;
    EXPECT_EQ(m3g_camera_create(c.out()), M3G_OK);
    EXPECT_EQ(m3g_camera_set_parallel(c, 2.0f, 1.0f, 1.0f, 10.0f), M3G_OK);
    return c;
}

m3g_transform translation(float x, float y, float z) {
    m3g_transform t;
    m3g_transform_set_identity(&t);
    m3g_transform_post_translate(&t, x, y, z);
    return t;
}

Ref<m3g_background> background(uint32_t argb) {
    Ref<m3g_background> b;
    EXPECT_EQ(m3g_background_create(b.out()), M3G_OK);
    m3g_background_set_color(b, argb);
    return b;
}

/* A World with the test camera at z = 5 and a background of `bg`. */
Ref<m3g_world> test_world(uint32_t bg, Ref<m3g_camera> *camera_out = nullptr) {
    Ref<m3g_world> w = make_world();
    Ref<m3g_camera> cam = test_camera();
    m3g_transformable_set_translation(tf(cam.obj()), 0, 0, 5);
    EXPECT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), nd(cam.obj())), M3G_OK);
    EXPECT_EQ(m3g_world_set_active_camera(w, cam), M3G_OK);
    Ref<m3g_background> b = background(bg);
    EXPECT_EQ(m3g_world_set_background(w, b), M3G_OK);
    if (camera_out) *camera_out = std::move(cam);
    return w;
}

void add(m3g_world *w, m3g_object *n) {
    EXPECT_EQ(m3g_group_add_child(M3G_GROUP(w), nd(n)), M3G_OK);
}

int channel(uint32_t c, int shift) { return (int)((c >> shift) & 0xFF); }

/* Every channel of `got` within `tol` of `want`. */
::testing::AssertionResult near_argb(uint32_t got, uint32_t want, int tol) {
    for (int s = 0; s < 32; s += 8)
        if (std::abs(channel(got, s) - channel(want, s)) > tol)
            return ::testing::AssertionFailure()
                   << std::hex << "got 0x" << got << ", want 0x" << want << " (+-" << std::dec
                   << tol << ")";
    return ::testing::AssertionSuccess();
}

class Graphics3DTest : public M3GTest, public ::testing::WithParamInterface<m3g_backend> {
protected:
    void SetUp() override {
        M3GTest::SetUp();
        open_backend_or_skip(GetParam(), &g);
        pixels.assign(W * H, 0x11223344u);
    }
    void TearDown() override {
        m3g_graphics3d_destroy(g);
        M3GTest::TearDown();
    }
    void bind(int hints = 0, int depth = 1) {
        ASSERT_EQ(m3g_graphics3d_bind_pixels(g, pixels.data(), W, H, W, 0, 0, W, H, depth, hints),
                  M3G_OK);
    }
    void release() { ASSERT_EQ(m3g_graphics3d_release_target(g), M3G_OK); }
    uint32_t px(int x, int y) const { return pixels[y * W + x]; }
    void render(m3g_world *w) {
        bind();
        ASSERT_EQ(m3g_graphics3d_render_world(g, w), M3G_OK);
        release();
    }

public:
    void render_public(m3g_world *w) { render(w); }
    uint32_t px_public(int x, int y) const { return px(x, y); }

protected:
    m3g_graphics3d *g = nullptr;
    std::vector<uint32_t> pixels;
};

/* --- state and errors ------------------------------------------------------------ */

TEST(Graphics3DProperties, ValuesAndBackends) {
    m3g_graphics3d_properties p;
    m3g_graphics3d_get_properties(&p);
    EXPECT_EQ(p.max_lights, 8);
    EXPECT_EQ(p.max_viewport_dimension, 4096);
    EXPECT_EQ(p.max_texture_dimension, 4096);
    EXPECT_EQ(p.max_sprite_crop_dimension, 4096);
    EXPECT_EQ(p.max_transforms_per_vertex, 4);
    EXPECT_EQ(p.num_texture_units, 2);
    EXPECT_EQ(p.support_local_camera_lighting, 0);
    m3g_graphics3d_get_properties(nullptr); /* ignored */
    EXPECT_EQ(m3g_backend_is_built(M3G_BACKEND_DEFAULT), 0);
    m3g_graphics3d *g = nullptr;
    EXPECT_EQ(m3g_graphics3d_create((m3g_backend)7, &g), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_graphics3d_create(M3G_BACKEND_OSMESA, nullptr), M3G_NULL_POINTER);
    m3g_graphics3d_destroy(nullptr);
}

TEST_P(Graphics3DTest, DefaultsAndViewport) {
    EXPECT_EQ(m3g_graphics3d_get_backend(g), GetParam());
    EXPECT_EQ(m3g_graphics3d_has_target(g), 0);
    EXPECT_EQ(m3g_graphics3d_get_depth_range_near(g), 0.0f);
    EXPECT_EQ(m3g_graphics3d_get_depth_range_far(g), 1.0f);
    EXPECT_EQ(m3g_graphics3d_get_light_count(g), 0);
    EXPECT_EQ(m3g_graphics3d_get_camera(g, nullptr), nullptr);
    EXPECT_EQ(m3g_graphics3d_release_target(g), M3G_OK); /* nothing bound: no-op */

    bind(M3G_DITHER | M3G_TRUE_COLOR, 0);
    EXPECT_EQ(m3g_graphics3d_has_target(g), 1);
    EXPECT_EQ(m3g_graphics3d_get_target_image(g), nullptr);
    EXPECT_EQ(m3g_graphics3d_get_hints(g), M3G_DITHER | M3G_TRUE_COLOR);
    EXPECT_EQ(m3g_graphics3d_is_depth_buffer_enabled(g), 0);
    /* the viewport becomes the target */
    EXPECT_EQ(m3g_graphics3d_get_viewport_x(g), 0);
    EXPECT_EQ(m3g_graphics3d_get_viewport_y(g), 0);
    EXPECT_EQ(m3g_graphics3d_get_viewport_width(g), W);
    EXPECT_EQ(m3g_graphics3d_get_viewport_height(g), H);
    EXPECT_EQ(m3g_graphics3d_set_viewport(g, -3, 5, 7, 9), M3G_OK);
    EXPECT_EQ(m3g_graphics3d_get_viewport_x(g), -3);
    EXPECT_EQ(m3g_graphics3d_get_viewport_y(g), 5);
    EXPECT_EQ(m3g_graphics3d_get_viewport_width(g), 7);
    EXPECT_EQ(m3g_graphics3d_get_viewport_height(g), 9);
    EXPECT_EQ(m3g_graphics3d_set_viewport(g, 0, 0, 0, 5), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_graphics3d_set_viewport(g, 0, 0, 5, -1), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_graphics3d_set_viewport(g, 0, 0, 4097, 5), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_graphics3d_set_viewport(g, 0, 0, 4096, 4096), M3G_OK);
    release();
    EXPECT_EQ(m3g_graphics3d_has_target(g), 0);

    EXPECT_EQ(m3g_graphics3d_set_depth_range(g, 0.75f, 0.25f), M3G_OK); /* near > far allowed */
    EXPECT_EQ(m3g_graphics3d_get_depth_range_near(g), 0.75f);
    EXPECT_EQ(m3g_graphics3d_get_depth_range_far(g), 0.25f);
    EXPECT_EQ(m3g_graphics3d_set_depth_range(g, -0.01f, 0.5f), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_graphics3d_set_depth_range(g, 0.5f, 1.01f), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_graphics3d_set_depth_range(g, NAN, 0.5f), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_graphics3d_get_depth_range_near(g), 0.75f);
}

TEST_P(Graphics3DTest, BindErrors) {
    EXPECT_EQ(m3g_graphics3d_bind_pixels(g, nullptr, W, H, W, 0, 0, W, H, 1, 0), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_graphics3d_bind_image(g, nullptr, 1, 0), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_graphics3d_bind_pixels(g, pixels.data(), W, H, W, 0, 0, W, H, 1, 1),
              M3G_INVALID_VALUE); /* hint bit 1 is not a hint */
    EXPECT_EQ(m3g_graphics3d_bind_pixels(g, pixels.data(), W, H, W, 0, 0, W, H, 1, 32),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_graphics3d_bind_pixels(g, pixels.data(), W, H, W - 1, 0, 0, W, H, 1, 0),
              M3G_INVALID_VALUE); /* stride < width */
    EXPECT_EQ(m3g_graphics3d_bind_pixels(g, pixels.data(), 0, H, W, 0, 0, W, H, 1, 0),
              M3G_INVALID_VALUE);
    /* (an empty clip is allowed and draws nothing: test_pixel_targets.cpp) */
    EXPECT_EQ(m3g_graphics3d_has_target(g), 0);

    /* immutable, and non-RGB/RGBA images are refused */
    uint8_t rgb[4 * 4 * 3] = {0};
    Ref<m3g_image2d> immutable, lum, ok;
    ASSERT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 4, 4, rgb, sizeof rgb, immutable.out()), M3G_OK);
    ASSERT_EQ(m3g_image2d_create(M3G_LUMINANCE, 4, 4, lum.out()), M3G_OK);
    ASSERT_EQ(m3g_image2d_create(M3G_RGB, 4, 4, ok.out()), M3G_OK);
    EXPECT_EQ(m3g_graphics3d_bind_image(g, immutable, 1, 0), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_graphics3d_bind_image(g, lum, 1, 0), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_graphics3d_bind_image(g, (m3g_image2d *)make_group().obj(), 1, 0),
              M3G_INVALID_VALUE);
    /* each refusal's reason (m3g_reasons.h), in the documented order */
    {
        Ref<m3g_image2d> big;
        Ref<m3g_group> not_image = make_group();
        ASSERT_EQ(m3g_image2d_create(M3G_RGB, M3G_MAX_VIEWPORT_DIMENSION + 1, 1, big.out()), M3G_OK);
        struct {
            m3g_image2d *image;
            int hints;
            m3g_status status;
            m3g_reason reason;
        } cases[] = {
            {nullptr, 0, M3G_NULL_POINTER, M3G_REASON_TARGET_NULL},
            {(m3g_image2d *)not_image.obj(), 0, M3G_INVALID_VALUE, M3G_REASON_TARGET_NOT_IMAGE},
            {immutable, 0x1000, M3G_INVALID_VALUE, M3G_REASON_TARGET_HINTS},
            {immutable, 0, M3G_INVALID_VALUE, M3G_REASON_TARGET_IMMUTABLE},
            {lum, 0, M3G_INVALID_VALUE, M3G_REASON_TARGET_FORMAT},
            {big, 0, M3G_INVALID_VALUE, M3G_REASON_TARGET_TOO_LARGE},
        };
        for (auto &c : cases) {
            m3g_reason why = M3G_REASON_NONE;
            EXPECT_EQ(m3g_graphics3d_bind_image_ex(g, c.image, 1, c.hints, &why), c.status);
            EXPECT_EQ(why, c.reason);
            EXPECT_EQ(m3g_reason_status(why), c.status);
        }
    }

    /* the pixel target's refusals, one fault each, in the documented order */
    {
        auto target = [&](void *p, m3g_pixel_format f, int a, int w, int h, int stride,
                          int cw) {
            m3g_pixel_target t = {};
            t.pixels = p;
            t.format = f;
            t.alpha = (m3g_pixel_alpha)a;
            t.width = w;
            t.height = h;
            t.stride = stride;
            t.clip_width = cw;
            t.clip_height = 1;
            return t;
        };
        const int big = M3G_MAX_VIEWPORT_DIMENSION + 1;
        std::vector<uint32_t> wide((size_t)big);
        uint32_t *px = pixels.data();
        struct {
            m3g_pixel_target t;
            int hints;
            m3g_status status;
            m3g_reason reason;
        } cases[] = {
            {target(nullptr, M3G_PIXELS_ARGB8888, 0, W, H, W, W), 0, M3G_NULL_POINTER,
             M3G_REASON_TARGET_PIXELS_NULL},
            {target(px, M3G_PIXELS_ARGB8888, 0, W, H, W, W), 1, M3G_INVALID_VALUE,
             M3G_REASON_TARGET_HINTS}, /* bit 0 is no hint */
            {target(px, M3G_PIXELS_ARGB8888, 0, 0, H, W, W), 0, M3G_INVALID_VALUE,
             M3G_REASON_TARGET_SIZE},
            {target(px, M3G_PIXELS_ARGB8888, 0, W, 0, W, W), 0, M3G_INVALID_VALUE,
             M3G_REASON_TARGET_SIZE},
            {target(px, M3G_PIXELS_ARGB8888, 0, W, H, W - 1, W), 0, M3G_INVALID_VALUE,
             M3G_REASON_TARGET_SIZE},
            {target(px, (m3g_pixel_format)2, 0, W, H, W, W), 0, M3G_INVALID_VALUE,
             M3G_REASON_TARGET_PIXEL_FORMAT},
            {target(px, M3G_PIXELS_ARGB8888, 3, W, H, W, W), 0, M3G_INVALID_VALUE,
             M3G_REASON_TARGET_ALPHA},
            {target(px, M3G_PIXELS_ARGB8888, -1, W, H, W, W), 0, M3G_INVALID_VALUE,
             M3G_REASON_TARGET_ALPHA},
            /* a clip one pixel wider than a viewport may be, on a target that wide */
            {target(wide.data(), M3G_PIXELS_ARGB8888, 0, big, 1, big, big), 0,
             M3G_INVALID_VALUE, M3G_REASON_TARGET_CLIP_TOO_LARGE},
        };
        for (auto &c : cases) {
            m3g_reason why = M3G_REASON_NONE;
            EXPECT_EQ(m3g_graphics3d_bind_pixel_target_ex(g, &c.t, 1, c.hints, &why), c.status);
            EXPECT_EQ(why, c.reason) << m3g_reason_string(why);
            EXPECT_EQ(m3g_reason_status(why), c.status);
            EXPECT_EQ(m3g_graphics3d_has_target(g), 0);
        }
        m3g_reason why = M3G_REASON_NONE;
        EXPECT_EQ(m3g_graphics3d_bind_pixel_target_ex(g, nullptr, 1, 0, &why), M3G_NULL_POINTER);
        EXPECT_EQ(why, M3G_REASON_TARGET_NULL);
        /* the same clip, cut to the target by its width: accepted */
        m3g_pixel_target fits = target(wide.data(), M3G_PIXELS_ARGB8888, 0,
                                       M3G_MAX_VIEWPORT_DIMENSION, 1, big, big);
        EXPECT_EQ(m3g_graphics3d_bind_pixel_target_ex(g, &fits, 1, M3G_OVERWRITE, &why), M3G_OK);
        EXPECT_EQ(why, M3G_REASON_NONE);
        EXPECT_EQ(m3g_graphics3d_bind_pixel_target_ex(g, &fits, 1, 0, &why),
                  M3G_INVALID_OPERATION);
        EXPECT_EQ(why, M3G_REASON_TARGET_BOUND);
        release();
    }

    ASSERT_EQ(m3g_graphics3d_bind_image(g, ok, 1, 0), M3G_OK);
    EXPECT_EQ(m3g_graphics3d_get_target_image(g), ok.get());
    EXPECT_EQ(m3g_graphics3d_bind_image(g, ok, 1, 0), M3G_INVALID_OPERATION); /* already bound */
    m3g_reason why = M3G_REASON_NONE;
    EXPECT_EQ(m3g_graphics3d_bind_image_ex(g, ok, 1, 0, &why), M3G_INVALID_OPERATION);
    EXPECT_EQ(why, M3G_REASON_TARGET_BOUND);
    EXPECT_EQ(m3g_graphics3d_bind_pixels(g, pixels.data(), W, H, W, 0, 0, W, H, 1, 0),
              M3G_INVALID_OPERATION);
    release();
}

TEST_P(Graphics3DTest, RenderAndClearNeedATargetAndACamera) {
    Ref<m3g_world> w = test_world(0xFF000000u);
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_mesh> m = quad_mesh(0xFFFFFFFFu, ap);
    Ref<m3g_vertex_buffer> vb = quad_vb(0xFFFFFFFFu);
    Ref<m3g_index_buffer> ib = strip4();
    EXPECT_EQ(m3g_graphics3d_render_world(g, w), M3G_INVALID_OPERATION);
    EXPECT_EQ(m3g_graphics3d_clear(g, nullptr), M3G_INVALID_OPERATION);
    EXPECT_EQ(m3g_graphics3d_render_world(g, nullptr), M3G_NULL_POINTER);
    bind();
    /* immediate mode without a camera */
    EXPECT_EQ(m3g_graphics3d_render_node(g, nd(m.obj()), nullptr), M3G_INVALID_OPERATION);
    EXPECT_EQ(m3g_graphics3d_render_vertices(g, vb, ib, ap, nullptr, -1), M3G_INVALID_OPERATION);
    Ref<m3g_camera> cam = test_camera();
    EXPECT_EQ(m3g_graphics3d_set_camera(g, cam, nullptr), M3G_OK);
    EXPECT_EQ(m3g_graphics3d_render_node(g, nullptr, nullptr), M3G_NULL_POINTER);
    Ref<m3g_light> light;
    ASSERT_EQ(m3g_light_create(light.out()), M3G_OK);
    EXPECT_EQ(m3g_graphics3d_render_node(g, nd(light.obj()), nullptr), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_graphics3d_render_node(g, nd(cam.obj()), nullptr), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_graphics3d_render_vertices(g, nullptr, ib, ap, nullptr, -1), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_graphics3d_render_vertices(g, vb, nullptr, ap, nullptr, -1), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_graphics3d_render_vertices(g, vb, ib, nullptr, nullptr, -1), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_graphics3d_render_vertices(g, vb, ib, (m3g_appearance *)vb.get(), nullptr, -1),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_graphics3d_clear(g, (m3g_background *)ap.get()), M3G_INVALID_VALUE);
    /* an index buffer past the vertex buffer */
    Ref<m3g_triangle_strip_array> far_strip;
    int32_t len[1] = {4};
    ASSERT_EQ(m3g_triangle_strip_array_create_implicit(2, len, 1, far_strip.out()), M3G_OK);
    EXPECT_EQ(m3g_graphics3d_render_vertices(g, vb, M3G_INDEX_BUFFER(far_strip.get()), ap,
                                             nullptr, -1),
              M3G_INVALID_OPERATION);
    release();
}

TEST_P(Graphics3DTest, WorldCameraAndBackgroundChecks) {
    Ref<m3g_world> w = make_world();
    bind();
    EXPECT_EQ(m3g_graphics3d_render_world(g, w), M3G_INVALID_OPERATION); /* no active camera */
    Ref<m3g_camera> outside = test_camera();
    ASSERT_EQ(m3g_world_set_active_camera(w, outside), M3G_OK);
    EXPECT_EQ(m3g_graphics3d_render_world(g, w), M3G_INVALID_OPERATION); /* not in the World */
    Ref<m3g_group> grp = make_group();
    add(w, grp.obj());
    ASSERT_EQ(m3g_group_add_child(grp, nd(outside.obj())), M3G_OK);
    EXPECT_EQ(m3g_graphics3d_render_world(g, w), M3G_OK); /* now inside, one level down */

    /* a pixel target takes RGB and RGBA background images (Background
     * itself refuses other formats) */
    Ref<m3g_background> b = background(0);
    Ref<m3g_image2d> rgb_img;
    ASSERT_EQ(m3g_image2d_create(M3G_RGB, 2, 2, rgb_img.out()), M3G_OK);
    ASSERT_EQ(m3g_background_set_image(b, rgb_img), M3G_OK);
    ASSERT_EQ(m3g_world_set_background(w, b), M3G_OK);
    EXPECT_EQ(m3g_graphics3d_render_world(g, w), M3G_OK);
    release();

    /* an RGB Image2D target takes an RGB background image, not RGBA */
    Ref<m3g_image2d> target, rgba;
    ASSERT_EQ(m3g_image2d_create(M3G_RGB, 4, 4, target.out()), M3G_OK);
    ASSERT_EQ(m3g_image2d_create(M3G_RGBA, 2, 2, rgba.out()), M3G_OK);
    ASSERT_EQ(m3g_background_set_image(b, rgba), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_bind_image(g, target, 1, 0), M3G_OK);
    // clear: a bad argument (IllegalArgumentException), not a state error
    EXPECT_EQ(m3g_graphics3d_clear(g, b), M3G_INVALID_VALUE);
    // render(World) with the same background stays a state error
    EXPECT_EQ(m3g_graphics3d_render_world(g, w), M3G_INVALID_OPERATION);
    release();
}

TEST_P(Graphics3DTest, CameraAndLights) {
    Ref<m3g_camera> cam = test_camera();
    m3g_transform t = translation(1, 2, 3), got;
    EXPECT_EQ(m3g_graphics3d_set_camera(g, cam, &t), M3G_OK);
    EXPECT_EQ(m3g_graphics3d_get_camera(g, &got), cam.get());
    EXPECT_EQ(got.m[12], 1.0f);
    EXPECT_EQ(got.m[13], 2.0f);
    EXPECT_EQ(got.m[14], 3.0f);
    m3g_transform singular;
    m3g_transform_set_identity(&singular);
    m3g_transform_post_scale(&singular, 1, 0, 1);
    EXPECT_EQ(m3g_graphics3d_set_camera(g, cam, &singular), M3G_ARITHMETIC);
    EXPECT_EQ(m3g_graphics3d_get_camera(g, &got), cam.get()); /* unchanged */
    EXPECT_EQ(got.m[12], 1.0f);
    EXPECT_EQ(m3g_graphics3d_set_camera(g, (m3g_camera *)make_group().obj(), nullptr),
              M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_graphics3d_set_camera(g, nullptr, nullptr), M3G_OK);
    EXPECT_EQ(m3g_graphics3d_get_camera(g, nullptr), nullptr);

    Ref<m3g_light> a, b;
    ASSERT_EQ(m3g_light_create(a.out()), M3G_OK);
    ASSERT_EQ(m3g_light_create(b.out()), M3G_OK);
    int index = -1;
    EXPECT_EQ(m3g_graphics3d_add_light(g, nullptr, nullptr, &index), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_graphics3d_add_light(g, (m3g_light *)cam.get(), nullptr, &index), M3G_INVALID_VALUE);
    EXPECT_EQ(m3g_graphics3d_add_light(g, a, &t, &index), M3G_OK);
    EXPECT_EQ(index, 0);
    EXPECT_EQ(m3g_graphics3d_add_light(g, a, nullptr, &index), M3G_OK); /* the same light twice */
    EXPECT_EQ(index, 1);
    EXPECT_EQ(m3g_graphics3d_get_light_count(g), 2);
    m3g_light *l = nullptr;
    EXPECT_EQ(m3g_graphics3d_get_light(g, 0, &l, &got), M3G_OK);
    EXPECT_EQ(l, a.get());
    EXPECT_EQ(got.m[13], 2.0f);
    EXPECT_EQ(m3g_graphics3d_set_light(g, 1, b, nullptr), M3G_OK);
    EXPECT_EQ(m3g_graphics3d_get_light(g, 1, &l, nullptr), M3G_OK);
    EXPECT_EQ(l, b.get());
    EXPECT_EQ(m3g_graphics3d_set_light(g, 0, nullptr, nullptr), M3G_OK); /* empty slot */
    EXPECT_EQ(m3g_graphics3d_get_light(g, 0, &l, nullptr), M3G_OK);
    EXPECT_EQ(l, nullptr);
    EXPECT_EQ(m3g_graphics3d_get_light_count(g), 2);
    EXPECT_EQ(m3g_graphics3d_set_light(g, 2, a, nullptr), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_graphics3d_set_light(g, -1, a, nullptr), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_graphics3d_get_light(g, 2, &l, nullptr), M3G_INVALID_INDEX);
    EXPECT_EQ(m3g_graphics3d_get_light(g, 0, nullptr, nullptr), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_graphics3d_set_light(g, 0, (m3g_light *)cam.get(), nullptr), M3G_INVALID_VALUE);
    /* the context holds its own references */
    EXPECT_EQ(m3g_object_get_ref_count(b.obj()), 2);
    m3g_graphics3d_reset_lights(g);
    EXPECT_EQ(m3g_graphics3d_get_light_count(g), 0);
    EXPECT_EQ(m3g_object_get_ref_count(b.obj()), 1);
}

/* --- pixels ------------------------------------------------------------------------ */

TEST_P(Graphics3DTest, BindKeepsTheTargetAndClearFillsTheViewport) {
    bind();
    release();
    for (uint32_t p : pixels) ASSERT_EQ(p, 0x11223344u); /* read in, written back unchanged */

    Ref<m3g_background> b = background(0x80FF4020u);
    bind();
    ASSERT_EQ(m3g_graphics3d_set_viewport(g, 2, 3, 4, 5), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
    release();
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            bool inside = x >= 2 && x < 6 && y >= 3 && y < 8;
            ASSERT_EQ(px(x, y), inside ? 0x80FF4020u : 0x11223344u) << x << "," << y;
        }

    /* NULL background: colour 0x00000000 */
    bind();
    ASSERT_EQ(m3g_graphics3d_clear(g, nullptr), M3G_OK);
    release();
    EXPECT_EQ(px(0, 0), 0x00000000u);
    EXPECT_EQ(px(15, 15), 0x00000000u);

    /* colour clear disabled: the colour is kept */
    pixels.assign(W * H, 0x11223344u);
    m3g_background_set_color_clear_enable(b, 0);
    bind();
    ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
    release();
    EXPECT_EQ(px(8, 8), 0x11223344u);
}

TEST_P(Graphics3DTest, ClipRectangleLimitsDrawingAndWriteBack) {
    Ref<m3g_background> b = background(0xFF00FF00u);
    ASSERT_EQ(m3g_graphics3d_bind_pixels(g, pixels.data(), W, H, W, 4, 6, 100, 3, 1, 0), M3G_OK);
    /* the viewport is the clip, clipped to the target: x 4..15, y 6..8 */
    EXPECT_EQ(m3g_graphics3d_get_viewport_x(g), 4);
    EXPECT_EQ(m3g_graphics3d_get_viewport_y(g), 6);
    EXPECT_EQ(m3g_graphics3d_get_viewport_width(g), 12);
    EXPECT_EQ(m3g_graphics3d_get_viewport_height(g), 3);
    ASSERT_EQ(m3g_graphics3d_set_viewport(g, 0, 0, W, H), M3G_OK); /* larger than the clip */
    ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
    release();
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            bool inside = x >= 4 && y >= 6 && y < 9;
            ASSERT_EQ(px(x, y), inside ? 0xFF00FF00u : 0x11223344u) << x << "," << y;
        }
}

TEST_P(Graphics3DTest, UnlitQuadInAWorld) {
    Ref<m3g_world> w = test_world(0xFF000080u);
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_mesh> m = quad_mesh(0xFF20C040u, ap);
    add(w, m.obj());
    render(w);
    /* the quad covers pixels 4..11 (h = 0.5 is 4 pixels each side of centre) */
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            bool inside = x >= 4 && x < 12 && y >= 4 && y < 12;
            ASSERT_EQ(px(x, y), inside ? 0xFF20C040u : 0xFF000080u) << x << "," << y;
        }
}

TEST_P(Graphics3DTest, NodeTransformsApplyAndTheWorldsDoesNot) {
    Ref<m3g_world> w = test_world(0xFF000000u);
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_mesh> m = quad_mesh(0xFFFFFFFFu, ap, 0.0f, 0.25f);
    Ref<m3g_group> grp = make_group();
    add(w, grp.obj());
    ASSERT_EQ(m3g_group_add_child(grp, nd(m.obj())), M3G_OK);
    /* group at x = +0.5 (4 pixels right), mesh at y = +0.5 (4 pixels up):
     * the quad (h = 0.25, 2 pixels) is centred on pixel corner (12, 4) */
    m3g_transformable_set_translation(tf(grp.obj()), 0.5f, 0, 0);
    m3g_transformable_set_translation(tf(m.obj()), 0, 0.5f, 0);
    /* the World's own transform is ignored (spec 5.5) */
    m3g_transformable_set_translation(tf(w.obj()), -0.75f, 0, 0);
    render(w);
    EXPECT_EQ(px(10, 2), 0xFFFFFFFFu);
    EXPECT_EQ(px(13, 5), 0xFFFFFFFFu);
    EXPECT_EQ(px(9, 2), 0xFF000000u);
    EXPECT_EQ(px(14, 4), 0xFF000000u);
    EXPECT_EQ(px(11, 6), 0xFF000000u);
    EXPECT_EQ(px(8, 8), 0xFF000000u);
}

TEST_P(Graphics3DTest, ViewportMapsTheCameraViewTopDown) {
    Ref<m3g_world> w = test_world(0xFF000000u);
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_mesh> m = quad_mesh(0xFFFFFFFFu, ap, 0.0f, 1.0f); /* fills the whole view */
    add(w, m.obj());
    Ref<m3g_background> clear_bg = background(0xFF0000FFu);
    bind();
    ASSERT_EQ(m3g_graphics3d_clear(g, clear_bg), M3G_OK);
    /* top-left quarter of the target */
    ASSERT_EQ(m3g_graphics3d_set_viewport(g, 0, 0, 8, 8), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_render_world(g, w), M3G_OK);
    release();
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            ASSERT_EQ(px(x, y), (x < 8 && y < 8) ? 0xFFFFFFFFu : 0xFF0000FFu) << x << "," << y;
}

TEST_P(Graphics3DTest, ViewportChangeAppliesWithoutAClear) {
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_mesh> m = quad_mesh(0xFFFFFFFFu, ap, 0.0f, 1.0f); /* fills the view */
    Ref<m3g_camera> cam = test_camera();
    m3g_transform cam_t = translation(0, 0, 5);
    ASSERT_EQ(m3g_graphics3d_set_camera(g, cam, &cam_t), M3G_OK);
    bind();
    ASSERT_EQ(m3g_graphics3d_set_viewport(g, 8, 8, 8, 8), M3G_OK); /* bottom-right quarter */
    ASSERT_EQ(m3g_graphics3d_render_node(g, nd(m.obj()), nullptr), M3G_OK);
    release();
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            ASSERT_EQ(px(x, y), (x >= 8 && y >= 8) ? 0xFFFFFFFFu : 0x11223344u) << x << "," << y;
}

TEST_P(Graphics3DTest, BindDrawAndReleaseOnDifferentThreads) {
    Ref<m3g_world> w = test_world(0xFF000080u);
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_mesh> m = quad_mesh(0xFF20C040u, ap);
    add(w, m.obj());
    m3g_status bound = M3G_IO, drawn = M3G_IO, released = M3G_IO;
    std::thread([&] {
        bound = m3g_graphics3d_bind_pixels(g, pixels.data(), W, H, W, 0, 0, W, H, 1, 0);
    }).join();
    std::thread([&] { drawn = m3g_graphics3d_render_world(g, w); }).join();
    std::thread([&] { released = m3g_graphics3d_release_target(g); }).join();
    ASSERT_EQ(bound, M3G_OK);
    ASSERT_EQ(drawn, M3G_OK);
    ASSERT_EQ(released, M3G_OK);
    EXPECT_EQ(px(8, 8), 0xFF20C040u);
    EXPECT_EQ(px(1, 1), 0xFF000080u);
}

TEST_P(Graphics3DTest, BindResetsTheDepthRange) {
    ASSERT_EQ(m3g_graphics3d_set_depth_range(g, 0.25f, 0.5f), M3G_OK);
    bind();
    EXPECT_EQ(m3g_graphics3d_get_depth_range_near(g), 0.0f);
    EXPECT_EQ(m3g_graphics3d_get_depth_range_far(g), 1.0f);
    release();
}

TEST_P(Graphics3DTest, DepthTestLayersAndNoDepthBuffer) {
    Ref<m3g_world> w = test_world(0xFF000000u);
    Ref<m3g_appearance> ap = plain_appearance();
    /* far quad (z = -1, red) added after the near one (z = +1, green) */
    Ref<m3g_mesh> near_m = quad_mesh(0xFF00FF00u, ap, 1.0f);
    Ref<m3g_mesh> far_m = quad_mesh(0xFFFF0000u, ap, -1.0f);
    add(w, near_m.obj());
    add(w, far_m.obj());
    render(w);
    EXPECT_EQ(px(8, 8), 0xFF00FF00u); /* the near one wins */

    /* no depth buffer: drawing order decides, the far one comes last */
    bind(0, 0);
    ASSERT_EQ(m3g_graphics3d_render_world(g, w), M3G_OK);
    release();
    EXPECT_EQ(px(8, 8), 0xFFFF0000u);

    /* layers sort before depth order: the near quad in layer 1 is drawn
     * last; with depth testing off in its CompositingMode... keep it on:
     * it is nearer anyway. Put the far quad in a higher layer with depth
     * testing off: it is drawn last and covers. */
    Ref<m3g_appearance> top = plain_appearance();
    ASSERT_EQ(m3g_appearance_set_layer(top, 1), M3G_OK);
    Ref<m3g_compositing_mode> cm;
    ASSERT_EQ(m3g_compositing_mode_create(cm.out()), M3G_OK);
    m3g_compositing_mode_set_depth_test_enable(cm, 0);
    ASSERT_EQ(m3g_appearance_set_compositing_mode(top, cm), M3G_OK);
    ASSERT_EQ(m3g_mesh_set_appearance(far_m, 0, top), M3G_OK);
    ASSERT_EQ(m3g_group_remove_child(M3G_GROUP(w.get()), nd(far_m.obj())), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), nd(far_m.obj())), M3G_OK);
    /* move it first in traversal order: the layer must still put it last */
    ASSERT_EQ(m3g_group_remove_child(M3G_GROUP(w.get()), nd(near_m.obj())), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), nd(near_m.obj())), M3G_OK);
    render(w);
    EXPECT_EQ(px(8, 8), 0xFFFF0000u);
}

TEST_P(Graphics3DTest, AlphaBlendingAndAlphaFactor) {
    Ref<m3g_world> w = test_world(0xFF0000FFu);
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_compositing_mode> cm;
    ASSERT_EQ(m3g_compositing_mode_create(cm.out()), M3G_OK);
    ASSERT_EQ(m3g_compositing_mode_set_blending(cm, M3G_COMPOSITING_MODE_ALPHA), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_compositing_mode(ap, cm), M3G_OK);
    Ref<m3g_mesh> m = quad_mesh(0x80FF0000u, ap);
    add(w, m.obj());
    render(w);
    /* a = 128/255: R = 255 a = 128, B = 255 (1 - a) = 127; alpha =
     * 128/255 * a + 1 * (1 - a) = 0.252 + 0.498 = 0.750 -> 191 */
    EXPECT_TRUE(near_argb(px(8, 8), 0xBF80007Fu, 1));
    EXPECT_EQ(px(1, 1), 0xFF0000FFu);

    /* alpha factor 0.5 on the mesh: a = 128/255 * 0.5 = 0.251 -> R 64, B 191 */
    ASSERT_EQ(m3g_node_set_alpha_factor(nd(m.obj()), 0.5f), M3G_OK);
    render(w);
    EXPECT_TRUE(near_argb(px(8, 8) | 0xFF000000u, 0xFF4000BFu, 1));
}

TEST_P(Graphics3DTest, ScopeAndRenderingEnable) {
    Ref<m3g_camera> cam;
    Ref<m3g_world> w = test_world(0xFF000000u, &cam);
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_mesh> m = quad_mesh(0xFFFFFFFFu, ap);
    Ref<m3g_group> grp = make_group();
    add(w, grp.obj());
    ASSERT_EQ(m3g_group_add_child(grp, nd(m.obj())), M3G_OK);
    m3g_node_set_scope(nd(cam.obj()), 1);
    m3g_node_set_scope(nd(m.obj()), 2);
    render(w);
    EXPECT_EQ(px(8, 8), 0xFF000000u); /* scopes do not meet */
    m3g_node_set_scope(nd(m.obj()), 3);
    render(w);
    EXPECT_EQ(px(8, 8), 0xFFFFFFFFu);
    m3g_node_set_rendering_enable(nd(grp.obj()), 0); /* inherited by the mesh */
    render(w);
    EXPECT_EQ(px(8, 8), 0xFF000000u);
}

/* One quad over a background, drawn with `ap`; returns the centre pixel. */
uint32_t centre_over(Graphics3DTest *t, uint32_t bg, uint32_t quad, m3g_appearance *ap) {
    Ref<m3g_world> w = test_world(bg);
    Ref<m3g_mesh> m = quad_mesh(quad, ap);
    add(w, m.obj());
    t->render_public(w);
    return t->px_public(8, 8);
}

Ref<m3g_appearance> blended(int mode, float threshold = 0.0f) {
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_compositing_mode> cm;
    EXPECT_EQ(m3g_compositing_mode_create(cm.out()), M3G_OK);
    EXPECT_EQ(m3g_compositing_mode_set_blending(cm, mode), M3G_OK);
    EXPECT_EQ(m3g_compositing_mode_set_alpha_threshold(cm, threshold), M3G_OK);
    EXPECT_EQ(m3g_appearance_set_compositing_mode(ap, cm), M3G_OK);
    return ap;
}

TEST_P(Graphics3DTest, BlendingModesAndAlphaThreshold) {
    /* ALPHA_ADD: src a + dst: red 255 * 128/255 = 128 over blue 255 */
    EXPECT_TRUE(near_argb(centre_over(this, 0xFF0000FFu, 0x80FF0000u,
                                      blended(M3G_ALPHA_ADD)) | 0xFF000000u,
                          0xFF8000FFu, 1));
    /* MODULATE: src * dst: 0x808080 * 0xFF8000 = 0x804000 */
    EXPECT_TRUE(near_argb(centre_over(this, 0xFFFF8000u, 0xFF808080u,
                                      blended(M3G_MODULATE)) | 0xFF000000u,
                          0xFF804000u, 1));
    /* MODULATE_X2: 2 src dst: 2 * 0x40 / 255 * 0xFF -> 0x80 per channel of 0xFFFFFF */
    EXPECT_TRUE(near_argb(centre_over(this, 0xFFFFFFFFu, 0xFF404040u,
                                      blended(M3G_MODULATE_X2)) | 0xFF000000u,
                          0xFF808080u, 1));
    /* REPLACE with an alpha threshold: alpha 0x40 = 0.25 < 0.5 is dropped,
     * 0xC0 = 0.75 passes */
    EXPECT_EQ(centre_over(this, 0xFF000000u, 0x40FFFFFFu, blended(M3G_REPLACE, 0.5f)),
              0xFF000000u);
    EXPECT_EQ(centre_over(this, 0xFF000000u, 0xC0FFFFFFu, blended(M3G_REPLACE, 0.5f)),
              0xC0FFFFFFu);
}

TEST_P(Graphics3DTest, ColorWriteOffStillWritesDepth) {
    Ref<m3g_world> w = test_world(0xFF000000u);
    Ref<m3g_appearance> invisible = plain_appearance();
    Ref<m3g_compositing_mode> cm;
    ASSERT_EQ(m3g_compositing_mode_create(cm.out()), M3G_OK);
    m3g_compositing_mode_set_color_write_enable(cm, 0);
    m3g_compositing_mode_set_alpha_write_enable(cm, 0);
    ASSERT_EQ(m3g_appearance_set_compositing_mode(invisible, cm), M3G_OK);
    Ref<m3g_appearance> plain = plain_appearance();
    /* the invisible quad is nearer (z = 1) and drawn first (layer order ties:
     * traversal order), the red one behind it fails the depth test */
    Ref<m3g_mesh> near_m = quad_mesh(0xFFFFFFFFu, invisible, 1.0f);
    Ref<m3g_mesh> far_m = quad_mesh(0xFFFF0000u, plain, -1.0f);
    add(w, near_m.obj());
    add(w, far_m.obj());
    render(w);
    EXPECT_EQ(px(8, 8), 0xFF000000u);
}

TEST_P(Graphics3DTest, CullingAndWinding) {
    auto with_mode = [](int culling, int winding) {
        Ref<m3g_appearance> ap = plain_appearance();
        Ref<m3g_polygon_mode> pm;
        EXPECT_EQ(m3g_polygon_mode_create(pm.out()), M3G_OK);
        EXPECT_EQ(m3g_polygon_mode_set_culling(pm, culling), M3G_OK);
        EXPECT_EQ(m3g_polygon_mode_set_winding(pm, winding), M3G_OK);
        EXPECT_EQ(m3g_appearance_set_polygon_mode(ap, pm), M3G_OK);
        return ap;
    };
    /* the quad is counter-clockwise seen from the camera (+Z) */
    EXPECT_EQ(centre_over(this, 0xFF000000u, 0xFFFFFFFFu, with_mode(M3G_CULL_BACK, M3G_WINDING_CCW)),
              0xFFFFFFFFu);
    EXPECT_EQ(centre_over(this, 0xFF000000u, 0xFFFFFFFFu, with_mode(M3G_CULL_FRONT, M3G_WINDING_CCW)),
              0xFF000000u);
    EXPECT_EQ(centre_over(this, 0xFF000000u, 0xFFFFFFFFu, with_mode(M3G_CULL_BACK, M3G_WINDING_CW)),
              0xFF000000u); /* now it is a back face */
    EXPECT_EQ(centre_over(this, 0xFF000000u, 0xFFFFFFFFu, with_mode(M3G_CULL_NONE, M3G_WINDING_CW)),
              0xFFFFFFFFu);
}

TEST_P(Graphics3DTest, LinearFogHalfway) {
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_fog> fog;
    ASSERT_EQ(m3g_fog_create(fog.out()), M3G_OK);
    ASSERT_EQ(m3g_fog_set_mode(fog, M3G_FOG_LINEAR), M3G_OK);
    /* the quad is 5 units in front of the camera: f = (6 - 5) / (6 - 4) = 0.5,
     * colour = 0.5 white + 0.5 fog (0x0000FF) = (128, 128, 255) */
    m3g_fog_set_linear(fog, 4.0f, 6.0f);
    m3g_fog_set_color(fog, 0x0000FFu);
    ASSERT_EQ(m3g_appearance_set_fog(ap, fog), M3G_OK);
    EXPECT_TRUE(near_argb(centre_over(this, 0xFF000000u, 0xFFFFFFFFu, ap), 0xFF8080FFu, 1));
}

TEST_P(Graphics3DTest, VertexColorsWithAlphaFactor) {
    Ref<m3g_world> w = test_world(0xFF000000u);
    Ref<m3g_appearance> ap = blended(M3G_COMPOSITING_MODE_ALPHA);
    Ref<m3g_mesh> m = quad_mesh(0xFF00FF00u, ap); /* the default colour is not used */
    Ref<m3g_vertex_array> colors;
    ASSERT_EQ(m3g_vertex_array_create(4, 4, 1, colors.out()), M3G_OK);
    /* RGBA bytes (unsigned): 0xFF 0x80 0x40 0xFF for every vertex */
    const int8_t c[16] = {-1, -128, 64, -1, -1, -128, 64, -1, -1, -128, 64, -1, -1, -128, 64, -1};
    ASSERT_EQ(m3g_vertex_array_set_bytes(colors, 0, 4, c, 16), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_colors(m3g_mesh_get_vertex_buffer(m), colors), M3G_OK);
    add(w, m.obj());
    render(w);
    EXPECT_TRUE(near_argb(px(8, 8), 0xFFFF8040u, 1));
    /* alpha factor 0.5 scales the vertex alpha: over black, half the colour */
    ASSERT_EQ(m3g_node_set_alpha_factor(nd(m.obj()), 0.5f), M3G_OK);
    render(w);
    EXPECT_TRUE(near_argb(px(8, 8) | 0xFF000000u, 0xFF804020u, 1));
}

/* A white-diffuse material quad lit by `light` placed 2 units above its
 * centre (z = 2, shining down its -Z). Lighting is per vertex (fixed
 * function, as M3G's): each corner (+-0.5, +-0.5, 0) is sqrt(4.5) = 2.1213
 * from the light, at cos = 2 / 2.1213 = 0.9428 to the normal and 19.47
 * degrees off the light's axis; the four corners agree, so the whole quad
 * has their colour. */
uint32_t lit_from_above(Graphics3DTest *t, m3g_light *light) {
    Ref<m3g_world> w = test_world(0xFF000000u);
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_material> mat;
    EXPECT_EQ(m3g_material_create(mat.out()), M3G_OK);
    EXPECT_EQ(m3g_material_set_color(mat, M3G_DIFFUSE, 0xFFFFFFFFu), M3G_OK);
    EXPECT_EQ(m3g_material_set_color(mat, M3G_MATERIAL_AMBIENT | M3G_SPECULAR, 0), M3G_OK);
    EXPECT_EQ(m3g_appearance_set_material(ap, mat), M3G_OK);
    Ref<m3g_mesh> m = quad_mesh(0xFFFFFFFFu, ap);
    add(w, m.obj());
    m3g_transformable_set_translation(tf(M3G_OBJECT(light)), 0, 0, 2);
    add(w, M3G_OBJECT(light));
    t->render_public(w);
    return t->px_public(8, 8);
}

TEST_P(Graphics3DTest, OmniLightAttenuation) {
    Ref<m3g_light> l;
    ASSERT_EQ(m3g_light_create(l.out()), M3G_OK);
    ASSERT_EQ(m3g_light_set_mode(l, M3G_OMNI), M3G_OK);
    /* no attenuation: 255 * 0.9428 = 240 */
    EXPECT_TRUE(near_argb(lit_from_above(this, l), 0xFFF0F0F0u, 1));
    /* quadratic only: 1 / d^2 = 1 / 4.5: 255 * 0.9428 / 4.5 = 53 */
    ASSERT_EQ(m3g_light_set_attenuation(l, 0, 0, 1), M3G_OK);
    EXPECT_TRUE(near_argb(lit_from_above(this, l), 0xFF353535u, 1));
}

TEST_P(Graphics3DTest, SpotLightCone) {
    Ref<m3g_light> l;
    ASSERT_EQ(m3g_light_create(l.out()), M3G_OK);
    ASSERT_EQ(m3g_light_set_mode(l, M3G_SPOT), M3G_OK);
    ASSERT_EQ(m3g_light_set_spot_exponent(l, 0), M3G_OK);
    /* the corners are 19.47 degrees off axis: inside a 30 degree cone
     * (exponent 0: full strength, 255 * 0.9428 = 240), outside a 15 degree one */
    ASSERT_EQ(m3g_light_set_spot_angle(l, 30), M3G_OK);
    EXPECT_TRUE(near_argb(lit_from_above(this, l), 0xFFF0F0F0u, 1));
    ASSERT_EQ(m3g_light_set_spot_angle(l, 15), M3G_OK);
    EXPECT_EQ(lit_from_above(this, l), 0xFF000000u);
}

TEST_P(Graphics3DTest, EmissiveMaterialWithoutLights) {
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_material> mat;
    ASSERT_EQ(m3g_material_create(mat.out()), M3G_OK);
    ASSERT_EQ(m3g_material_set_color(mat, M3G_EMISSIVE, 0x00336699u), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_material(ap, mat), M3G_OK);
    /* no light: only emission (M3G has no global ambient light; the default
     * diffuse alpha 1 is the fragment's alpha) */
    EXPECT_TRUE(near_argb(centre_over(this, 0xFF000000u, 0xFFFFFFFFu, ap), 0xFF336699u, 1));
}

TEST_P(Graphics3DTest, RenderWorldReportsItsCameraAndLightsInWorldSpace) {
    Ref<m3g_camera> cam;
    Ref<m3g_world> w = test_world(0xFF000000u, &cam); /* camera at z = 5 */
    Ref<m3g_group> grp = make_group();
    add(w, grp.obj());
    m3g_transformable_set_translation(tf(grp.obj()), 1, 2, 3);
    Ref<m3g_light> light, other;
    ASSERT_EQ(m3g_light_create(light.out()), M3G_OK);
    ASSERT_EQ(m3g_light_create(other.out()), M3G_OK);
    ASSERT_EQ(m3g_group_add_child(grp, nd(light.obj())), M3G_OK);
    m3g_transformable_set_translation(tf(light.obj()), 0, 0, 1);
    ASSERT_EQ(m3g_graphics3d_add_light(g, other, nullptr, nullptr), M3G_OK); /* replaced */
    render(w);
    m3g_transform t;
    EXPECT_EQ(m3g_graphics3d_get_camera(g, &t), cam.get());
    EXPECT_EQ(t.m[14], 5.0f);
    ASSERT_EQ(m3g_graphics3d_get_light_count(g), 1);
    m3g_light *l = nullptr;
    ASSERT_EQ(m3g_graphics3d_get_light(g, 0, &l, &t), M3G_OK);
    EXPECT_EQ(l, light.get());
    /* group (1, 2, 3) then light (0, 0, 1): world (1, 2, 4) */
    EXPECT_EQ(t.m[12], 1.0f);
    EXPECT_EQ(t.m[13], 2.0f);
    EXPECT_EQ(t.m[14], 4.0f);
}

TEST_P(Graphics3DTest, DirectionalLightOnAMaterial) {
    Ref<m3g_world> w = test_world(0xFF000000u);
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_material> mat;
    ASSERT_EQ(m3g_material_create(mat.out()), M3G_OK);
    ASSERT_EQ(m3g_material_set_color(mat, M3G_DIFFUSE, 0xFF808080u), M3G_OK);
    ASSERT_EQ(m3g_material_set_color(mat, M3G_MATERIAL_AMBIENT, 0x00000000u), M3G_OK);
    ASSERT_EQ(m3g_material_set_color(mat, M3G_SPECULAR, 0x00000000u), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_material(ap, mat), M3G_OK);
    Ref<m3g_mesh> m = quad_mesh(0xFFFFFFFFu, ap);
    add(w, m.obj());
    Ref<m3g_light> light;
    ASSERT_EQ(m3g_light_create(light.out()), M3G_OK);
    ASSERT_EQ(m3g_light_set_mode(light, M3G_DIRECTIONAL), M3G_OK);
    add(w, light.obj());
    /* the light shines down its -Z onto the +Z normal: N.L = 1, diffuse
     * 128/255 * 1 -> 128 */
    render(w);
    EXPECT_TRUE(near_argb(px(8, 8), 0xFF808080u, 1));

    /* tilted 60 degrees about X: N.L = cos 60 = 0.5 -> 128/255 * 0.5 * 255 = 64 */
    ASSERT_EQ(m3g_transformable_set_orientation(tf(light.obj()), 60.0f, 1, 0, 0), M3G_OK);
    render(w);
    EXPECT_TRUE(near_argb(px(8, 8), 0xFF404040u, 1));

    /* intensity 2 and colour 0x0000FF: blue only, 0.5 * 2 * 128/255 -> 128 */
    m3g_light_set_intensity(light, 2.0f);
    m3g_light_set_color(light, 0x0000FFu);
    render(w);
    EXPECT_TRUE(near_argb(px(8, 8), 0xFF000080u, 1));

    /* a light whose scope misses the mesh's does not light it */
    m3g_node_set_scope(nd(light.obj()), 0);
    render(w);
    EXPECT_EQ(px(8, 8), 0xFF000000u);
    /* neither does a disabled one */
    m3g_node_set_scope(nd(light.obj()), -1);
    m3g_node_set_rendering_enable(nd(light.obj()), 0);
    render(w);
    EXPECT_EQ(px(8, 8), 0xFF000000u);
}

TEST_P(Graphics3DTest, TextureReplaceShowsTheImageTopDown) {
    Ref<m3g_world> w = test_world(0xFF000000u);
    /* 2 x 2 RGB: red, green (top row); blue, white (bottom row) */
    const uint8_t rgb[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
    Ref<m3g_image2d> img;
    ASSERT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 2, 2, rgb, 12, img.out()), M3G_OK);
    Ref<m3g_texture2d> tex;
    ASSERT_EQ(m3g_texture2d_create(img, tex.out()), M3G_OK);
    ASSERT_EQ(m3g_texture2d_set_blending(tex, M3G_FUNC_REPLACE), M3G_OK);
    ASSERT_EQ(m3g_texture2d_set_filtering(tex, M3G_FILTER_BASE_LEVEL, M3G_FILTER_NEAREST), M3G_OK);
    ASSERT_EQ(m3g_texture2d_set_wrapping(tex, M3G_WRAP_CLAMP, M3G_WRAP_CLAMP), M3G_OK);
    Ref<m3g_appearance> ap = plain_appearance();
    ASSERT_EQ(m3g_appearance_set_texture(ap, 0, tex), M3G_OK);
    Ref<m3g_mesh> m = quad_mesh(0xFF808080u, ap);
    add(w, m.obj());
    render(w);
    /* quad pixels 4..11; texture (0,0) at the top left */
    EXPECT_EQ(px(5, 5), 0xFFFF0000u);
    EXPECT_EQ(px(10, 5), 0xFF00FF00u);
    EXPECT_EQ(px(5, 10), 0xFF0000FFu);
    EXPECT_EQ(px(10, 10), 0xFFFFFFFFu);

    /* the Texture2D's transform maps the coordinates: translate s by 0.5
     * and the left half of the quad shows the right column */
    m3g_transformable_set_translation(tf(tex.obj()), 0.5f, 0, 0);
    render(w);
    EXPECT_EQ(px(5, 5), 0xFF00FF00u);
    EXPECT_EQ(px(5, 10), 0xFFFFFFFFu);
}

/* The colour at pixel (8, 8) of a quad textured (REPLACE) with `img`,
 * level filter `level`, image filter NEAREST. */
uint32_t textured_centre(Graphics3DTest *t, m3g_image2d *img, int level) {
    Ref<m3g_world> w = test_world(0xFF000000u);
    Ref<m3g_texture2d> tex;
    EXPECT_EQ(m3g_texture2d_create(img, tex.out()), M3G_OK);
    EXPECT_EQ(m3g_texture2d_set_blending(tex, M3G_FUNC_REPLACE), M3G_OK);
    EXPECT_EQ(m3g_texture2d_set_filtering(tex, level, M3G_FILTER_NEAREST), M3G_OK);
    /* a quarter texel to the right: no pixel centre on a texel edge */
    m3g_transformable_set_translation(tf(tex.obj()), 0.25f / 16, 0, 0);
    Ref<m3g_appearance> ap = plain_appearance();
    EXPECT_EQ(m3g_appearance_set_texture(ap, 0, tex), M3G_OK);
    Ref<m3g_mesh> m = quad_mesh(0xFF808080u, ap);
    add(w, m.obj());
    t->render_public(w);
    return t->px_public(8, 8);
}

/*
 * A 16 x 16 texture of one-texel vertical stripes, white (even columns) and
 * black (odd), on the quad's 8 x 8 pixels: minified 2:1, so a mipmapped
 * level filter samples level 1 (lambda = log2 2 = 1), where each texel
 * averages a white and a black one: grey, 127.5. From the base level
 * (NEAREST), pixel column c samples s = (c - 3.5) / 8 + 1/64, texel
 * floor(16 s) = 2c - 7 + 0.25 -> 2c - 7, odd: black.
 * An RGB (or RGBA) image made from a palette is drawn from its base level
 * whatever the level filter (the spec lead's core keeps it paletted and
 * makes no mipmaps for it: what viewer_teapot.m3g's 16-colour texture,
 * level filter NEAREST, needs to look sharp); the same pixels without a
 * palette, and a LUMINANCE palette (which that core expands), are
 * mipmapped.
 */
TEST_P(Graphics3DTest, PalettedTextureIsDrawnFromItsBaseLevel) {
    const uint8_t rgb_palette[6] = {255, 255, 255, 0, 0, 0};
    const uint8_t l_palette[2] = {255, 0};
    std::vector<uint8_t> idx(16 * 16), rgb(16 * 16 * 3);
    for (int i = 0; i < 16 * 16; i++) {
        idx[i] = (uint8_t)(i % 16 % 2); /* odd column: entry 1, black */
        std::memset(&rgb[3 * i], idx[i] ? 0 : 255, 3);
    }
    Ref<m3g_image2d> paletted, plain, luminance;
    ASSERT_EQ(m3g_image2d_create_from_palette(M3G_RGB, 16, 16, rgb_palette, 6, idx.data(), 256,
                                              paletted.out()),
              M3G_OK);
    ASSERT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 16, 16, rgb.data(), 768, plain.out()),
              M3G_OK);
    ASSERT_EQ(m3g_image2d_create_from_palette(M3G_LUMINANCE, 16, 16, l_palette, 2, idx.data(),
                                              256, luminance.out()),
              M3G_OK);
    const uint32_t black = 0xFF000000u, grey = 0xFF808080u;
    for (int level : {M3G_FILTER_BASE_LEVEL, M3G_FILTER_NEAREST, M3G_FILTER_LINEAR}) {
        SCOPED_TRACE(level);
        EXPECT_EQ(textured_centre(this, paletted, level), black);
        if (level == M3G_FILTER_BASE_LEVEL) {
            EXPECT_EQ(textured_centre(this, plain, level), black);
            EXPECT_EQ(textured_centre(this, luminance, level), black);
        } else {
            EXPECT_TRUE(near_argb(textured_centre(this, plain, level), grey, 1));
            EXPECT_TRUE(near_argb(textured_centre(this, luminance, level), grey, 1));
        }
    }
    /* a copy is paletted as well; the filter getter reports what was set */
    Ref<m3g_object> copy;
    ASSERT_EQ(m3g_object_duplicate(paletted.obj(), copy.out()), M3G_OK);
    EXPECT_EQ(textured_centre(this, m3g_as_image2d(copy.get()), M3G_FILTER_LINEAR), black);
}

/*
 * Lit vertex colours are interpolated unclamped (GL ES 1.1 on Mesa; desktop
 * GL would clamp them first: the OSMesa backend turns that off). Vertex
 * colours white on the left edge (x = -0.5), black on the right; material
 * ambient and diffuse track them; one AMBIENT light of intensity 2: lit
 * colour 2 on the left, 0 on the right, 2 (1 - u) at u = x + 0.5 across the
 * quad, clamped only when written. Pixel column c: u = (c - 3.5) / 8.
 *   c = 7: u = 0.4375, 1.125 -> 255 (clamped first: 0.5625 -> 143)
 *   c = 9: u = 0.6875, 0.625 -> 159 (clamped first: 0.3125 -> 80)
 *   c = 11: u = 0.9375, 0.125 -> 32 (clamped first: 16)
 */
TEST_P(Graphics3DTest, OverlitVertexColorsInterpolateUnclamped) {
    Ref<m3g_world> w = test_world(0xFF000000u);
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_material> mat;
    ASSERT_EQ(m3g_material_create(mat.out()), M3G_OK);
    ASSERT_EQ(m3g_material_set_color(mat, M3G_SPECULAR | M3G_EMISSIVE, 0), M3G_OK);
    m3g_material_set_vertex_color_tracking_enable(mat, 1);
    ASSERT_EQ(m3g_appearance_set_material(ap, mat), M3G_OK);
    Ref<m3g_mesh> m = quad_mesh(0xFFFFFFFFu, ap);
    Ref<m3g_vertex_array> colors;
    ASSERT_EQ(m3g_vertex_array_create(4, 4, 1, colors.out()), M3G_OK);
    /* vertices (-,-) (+,-) (-,+) (+,+): white, black, white, black */
    const int8_t c[16] = {-1, -1, -1, -1, 0, 0, 0, -1, -1, -1, -1, -1, 0, 0, 0, -1};
    ASSERT_EQ(m3g_vertex_array_set_bytes(colors, 0, 4, c, 16), M3G_OK);
    ASSERT_EQ(m3g_vertex_buffer_set_colors(m3g_mesh_get_vertex_buffer(m), colors), M3G_OK);
    add(w, m.obj());
    Ref<m3g_light> light;
    ASSERT_EQ(m3g_light_create(light.out()), M3G_OK);
    ASSERT_EQ(m3g_light_set_mode(light, M3G_LIGHT_AMBIENT), M3G_OK);
    m3g_light_set_intensity(light, 2.0f);
    add(w, light.obj());
    render(w);
    EXPECT_EQ(px(7, 8), 0xFFFFFFFFu);
    EXPECT_TRUE(near_argb(px(9, 8), 0xFF9F9F9Fu, 2));
    EXPECT_TRUE(near_argb(px(11, 8), 0xFF202020u, 2));
}

TEST_P(Graphics3DTest, TwoTextureUnitsCombine) {
    Ref<m3g_world> w = test_world(0xFF000000u);
    /* two solid 2 x 2 images (Texture2D takes powers of two): red and grey */
    const uint8_t red[12] = {255, 0, 0, 255, 0, 0, 255, 0, 0, 255, 0, 0};
    const uint8_t grey[12] = {128, 128, 128, 128, 128, 128, 128, 128, 128, 128, 128, 128};
    Ref<m3g_image2d> i0, i1;
    ASSERT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 2, 2, red, 12, i0.out()), M3G_OK);
    ASSERT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 2, 2, grey, 12, i1.out()), M3G_OK);
    Ref<m3g_texture2d> t0, t1;
    ASSERT_EQ(m3g_texture2d_create(i0, t0.out()), M3G_OK);
    ASSERT_EQ(m3g_texture2d_create(i1, t1.out()), M3G_OK);
    ASSERT_EQ(m3g_texture2d_set_blending(t0, M3G_FUNC_REPLACE), M3G_OK);
    ASSERT_EQ(m3g_texture2d_set_blending(t1, M3G_FUNC_MODULATE), M3G_OK);
    Ref<m3g_appearance> ap = plain_appearance();
    ASSERT_EQ(m3g_appearance_set_texture(ap, 0, t0), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_texture(ap, 1, t1), M3G_OK);
    Ref<m3g_mesh> m = quad_mesh(0xFFFFFFFFu, ap);
    Ref<m3g_vertex_array> tc = shorts(2, {0, 1, 1, 1, 0, 0, 1, 0});
    ASSERT_EQ(m3g_vertex_buffer_set_tex_coords(m3g_mesh_get_vertex_buffer(m), 1, tc, 1.0f,
                                               nullptr, 0),
              M3G_OK);
    add(w, m.obj());
    render(w);
    /* unit 0 replaces with red, unit 1 modulates by 128/255: (128, 0, 0) */
    EXPECT_TRUE(near_argb(px(8, 8), 0xFF800000u, 1));
}

TEST_P(Graphics3DTest, MorphingMeshIsDrawnMorphed) {
    Ref<m3g_world> w = test_world(0xFF000000u);
    Ref<m3g_appearance> ap = plain_appearance();
    /* base: the h = 0.25 quad at the centre; target: the same quad moved
     * +0.5 in x (raw +2 with scale 0.25); weight 1 -> 4 pixels right */
    Ref<m3g_vertex_buffer> base = quad_vb(0xFFFFFFFFu, 0.0f, 0.25f);
    Ref<m3g_vertex_buffer> target;
    ASSERT_EQ(m3g_vertex_buffer_create(target.out()), M3G_OK);
    Ref<m3g_vertex_array> pos = shorts(3, {1, -1, 0, 3, -1, 0, 1, 1, 0, 3, 1, 0});
    float bias[3] = {0, 0, 0};
    ASSERT_EQ(m3g_vertex_buffer_set_positions(target, pos, 0.25f, bias, 3), M3G_OK);
    Ref<m3g_index_buffer> ib = strip4();
    m3g_vertex_buffer *targets[1] = {target};
    m3g_index_buffer *ibs[1] = {ib};
    m3g_appearance *aps[1] = {ap};
    Ref<m3g_morphing_mesh> mm;
    ASSERT_EQ(m3g_morphing_mesh_create(base, targets, 1, ibs, 1, aps, 1, mm.out()), M3G_OK);
    add(w, mm.obj());
    render(w);
    EXPECT_EQ(px(7, 7), 0xFFFFFFFFu); /* weight 0: the base */
    EXPECT_EQ(px(11, 7), 0xFF000000u);
    const float one[1] = {1.0f};
    ASSERT_EQ(m3g_morphing_mesh_set_weights(mm, one, 1), M3G_OK);
    render(w);
    EXPECT_EQ(px(7, 7), 0xFF000000u);
    EXPECT_EQ(px(11, 7), 0xFFFFFFFFu);
}

TEST_P(Graphics3DTest, ImmediateModeIgnoresTheNodesOwnTransform) {
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_mesh> m = quad_mesh(0xFFFFFFFFu, ap, 0.0f, 0.25f);
    m3g_transformable_set_translation(tf(m.obj()), 100, 0, 0); /* ignored */
    Ref<m3g_camera> cam = test_camera();
    m3g_transform cam_t = translation(0, 0, 5);
    ASSERT_EQ(m3g_graphics3d_set_camera(g, cam, &cam_t), M3G_OK);
    Ref<m3g_background> b = background(0xFF000000u);
    bind();
    ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
    m3g_transform t = translation(-0.5f, 0, 0); /* 4 pixels left */
    ASSERT_EQ(m3g_graphics3d_render_node(g, nd(m.obj()), &t), M3G_OK);
    release();
    /* quad h = 0.25 (2 pixels) centred on pixel corner (4, 8) */
    EXPECT_EQ(px(3, 7), 0xFFFFFFFFu);
    EXPECT_EQ(px(4, 8), 0xFFFFFFFFu);
    EXPECT_EQ(px(8, 8), 0xFF000000u);
    EXPECT_EQ(px(6, 8), 0xFF000000u);
}

TEST_P(Graphics3DTest, ImmediateVerticesWithScope) {
    Ref<m3g_camera> cam = test_camera();
    m3g_transform cam_t = translation(0, 0, 5);
    m3g_node_set_scope(nd(cam.obj()), 4);
    ASSERT_EQ(m3g_graphics3d_set_camera(g, cam, &cam_t), M3G_OK);
    Ref<m3g_vertex_buffer> vb = quad_vb(0xFFFF00FFu);
    Ref<m3g_index_buffer> ib = strip4();
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_background> b = background(0xFF000000u);
    bind();
    ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_render_vertices(g, vb, ib, ap, nullptr, 3), M3G_OK); /* 3 & 4 = 0 */
    release();
    EXPECT_EQ(px(8, 8), 0xFF000000u);
    bind();
    ASSERT_EQ(m3g_graphics3d_render_vertices(g, vb, ib, ap, nullptr, 5), M3G_OK);
    release();
    EXPECT_EQ(px(8, 8), 0xFFFF00FFu);
    EXPECT_EQ(px(2, 2), 0xFF000000u);
}

TEST_P(Graphics3DTest, RenderIntoAnImage2D) {
    Ref<m3g_image2d> target;
    ASSERT_EQ(m3g_image2d_create(M3G_RGBA, 8, 4, target.out()), M3G_OK);
    std::vector<uint8_t> init(8 * 4 * 4);
    for (size_t i = 0; i < init.size(); i++) init[i] = (uint8_t)(i * 7);
    ASSERT_EQ(m3g_image2d_set(target, 0, 0, 8, 4, init.data(), (int)init.size()), M3G_OK);
    Ref<m3g_background> b = background(0x40102030u);
    ASSERT_EQ(m3g_graphics3d_bind_image(g, target, 1, 0), M3G_OK);
    EXPECT_EQ(m3g_graphics3d_get_viewport_width(g), 8);
    EXPECT_EQ(m3g_graphics3d_get_viewport_height(g), 4);
    ASSERT_EQ(m3g_graphics3d_set_viewport(g, 0, 2, 8, 2), M3G_OK); /* the bottom two rows */
    ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
    release();
    const uint8_t *p = m3g_image2d_get_pixels(target);
    /* rows 0 and 1 keep what the image held, rows 2 and 3 are the colour */
    for (size_t i = 0; i < 2 * 8 * 4; i++) ASSERT_EQ(p[i], init[i]) << i;
    for (int i = 2 * 8; i < 4 * 8; i++) {
        ASSERT_EQ(p[4 * i + 0], 0x10);
        ASSERT_EQ(p[4 * i + 1], 0x20);
        ASSERT_EQ(p[4 * i + 2], 0x30);
        ASSERT_EQ(p[4 * i + 3], 0x40);
    }

    /* an RGB target: the alpha of the clear colour has nowhere to go */
    Ref<m3g_image2d> rgb;
    ASSERT_EQ(m3g_image2d_create(M3G_RGB, 2, 2, rgb.out()), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_bind_image(g, rgb, 0, M3G_OVERWRITE), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
    release();
    const uint8_t *q = m3g_image2d_get_pixels(rgb);
    EXPECT_EQ(q[9], 0x10);
    EXPECT_EQ(q[10], 0x20);
    EXPECT_EQ(q[11], 0x30);
}

TEST_P(Graphics3DTest, BackgroundImageBorderAndRepeat) {
    /* 2 x 2 RGB image over the 16 x 16 viewport: each texel 8 x 8 pixels */
    const uint8_t rgb[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
    Ref<m3g_image2d> img;
    ASSERT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 2, 2, rgb, 12, img.out()), M3G_OK);
    Ref<m3g_background> b = background(0xFF123456u);
    ASSERT_EQ(m3g_background_set_image(b, img), M3G_OK);
    bind();
    ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
    release();
    EXPECT_EQ(px(0, 0), 0xFFFF0000u);
    EXPECT_EQ(px(15, 0), 0xFF00FF00u);
    EXPECT_EQ(px(0, 15), 0xFF0000FFu);
    EXPECT_EQ(px(15, 15), 0xFFFFFFFFu);
    EXPECT_EQ(px(7, 7), 0xFFFF0000u);
    EXPECT_EQ(px(8, 8), 0xFFFFFFFFu);

    /* crop (1, 0, 2, 2): the left half shows column 1, the right half is
     * past the image: BORDER gives the background colour, REPEAT column 0 */
    ASSERT_EQ(m3g_background_set_crop(b, 1, 0, 2, 2), M3G_OK);
    bind();
    ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
    release();
    EXPECT_EQ(px(3, 3), 0xFF00FF00u);
    EXPECT_EQ(px(12, 3), 0xFF123456u);
    EXPECT_EQ(px(12, 12), 0xFF123456u);
    ASSERT_EQ(m3g_background_set_image_mode(b, M3G_REPEAT, M3G_BORDER), M3G_OK);
    bind();
    ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
    release();
    EXPECT_EQ(px(12, 3), 0xFFFF0000u);
    EXPECT_EQ(px(12, 12), 0xFF0000FFu);
}

TEST_P(Graphics3DTest, BackgroundImageFillsAViewportSmallerThanTheTarget) {
    /* the 2 x 2 image over the viewport (4, 8, 8, 8): each texel 4 x 4
     * pixels of that rectangle; the rest of the target is untouched */
    const uint8_t rgb[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
    Ref<m3g_image2d> img;
    ASSERT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 2, 2, rgb, 12, img.out()), M3G_OK);
    Ref<m3g_background> b = background(0xFF123456u);
    ASSERT_EQ(m3g_background_set_image(b, img), M3G_OK);
    bind();
    ASSERT_EQ(m3g_graphics3d_set_viewport(g, 4, 8, 8, 8), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
    release();
    const uint32_t texel[4] = {0xFFFF0000u, 0xFF00FF00u, 0xFF0000FFu, 0xFFFFFFFFu};
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            bool inside = x >= 4 && x < 12 && y >= 8;
            uint32_t want = inside ? texel[((y - 8) / 4) * 2 + (x - 4) / 4] : 0x11223344u;
            ASSERT_EQ(px(x, y), want) << x << "," << y;
        }
}

TEST_P(Graphics3DTest, UnscaledSpriteIsItsCropInPixels) {
    Ref<m3g_world> w = test_world(0xFF000000u);
    /* 2 x 2 RGBA image: red, green / blue, white; unscaled: 2 x 2 pixels
     * centred on the projected origin, pixel corner (8, 8) */
    const uint8_t rgba[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    Ref<m3g_image2d> img;
    ASSERT_EQ(m3g_image2d_create_from_pixels(M3G_RGBA, 2, 2, rgba, 16, img.out()), M3G_OK);
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_sprite3d> sp;
    ASSERT_EQ(m3g_sprite3d_create(0, img, ap, sp.out()), M3G_OK);
    add(w, sp.obj());
    render(w);
    EXPECT_EQ(px(7, 7), 0xFFFF0000u);
    EXPECT_EQ(px(8, 7), 0xFF00FF00u);
    EXPECT_EQ(px(7, 8), 0xFF0000FFu);
    EXPECT_EQ(px(8, 8), 0xFFFFFFFFu);
    EXPECT_EQ(px(6, 7), 0xFF000000u);
    EXPECT_EQ(px(9, 8), 0xFF000000u);

    /* a negative crop width mirrors the same rectangle (x 0..2, as picking
     * reads it): green, red on top */
    ASSERT_EQ(m3g_sprite3d_set_crop(sp, 0, 0, -2, 2), M3G_OK);
    render(w);
    EXPECT_EQ(px(7, 7), 0xFF00FF00u);
    EXPECT_EQ(px(8, 7), 0xFFFF0000u);

    /* a crop that misses the image draws nothing */
    ASSERT_EQ(m3g_sprite3d_set_crop(sp, 5, 5, 2, 2), M3G_OK);
    render(w);
    EXPECT_EQ(px(7, 7), 0xFF000000u);
    EXPECT_EQ(px(8, 8), 0xFF000000u);
}

TEST_P(Graphics3DTest, ScaledSpriteIsOneUnitSquare) {
    Ref<m3g_world> w = test_world(0xFF000000u);
    const uint8_t rgba[4] = {255, 255, 0, 255};
    Ref<m3g_image2d> img;
    ASSERT_EQ(m3g_image2d_create_from_pixels(M3G_RGBA, 1, 1, rgba, 4, img.out()), M3G_OK);
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_sprite3d> sp;
    ASSERT_EQ(m3g_sprite3d_create(1, img, ap, sp.out()), M3G_OK);
    /* scaled by 0.5: 0.5 units = 4 pixels, centred on pixel corner (8, 8) */
    m3g_transformable_set_scale(tf(sp.obj()), 0.5f, 0.5f, 0.5f);
    add(w, sp.obj());
    render(w);
    EXPECT_EQ(px(6, 6), 0xFFFFFF00u);
    EXPECT_EQ(px(9, 9), 0xFFFFFF00u);
    EXPECT_EQ(px(5, 8), 0xFF000000u);
    EXPECT_EQ(px(10, 8), 0xFF000000u);
}

/* --- several strips in one submesh ------------------------------------------------ */

/* Vertices on the pixel grid of the 16 x 16 target seen by the test camera:
 * grid point (gx, gy), gx from the left edge, gy down from the top edge, is
 * world (gx - 8, 8 - gy) / 8 (the camera's view is 2 units high). */
Ref<m3g_vertex_buffer> grid_vb(std::initializer_list<int> grid_xy, uint32_t color) {
    std::vector<int> xyz;
    for (auto it = grid_xy.begin(); it != grid_xy.end(); it += 2) {
        xyz.push_back(it[0] - 8);
        xyz.push_back(8 - it[1]);
        xyz.push_back(0);
    }
    Ref<m3g_vertex_array> pos;
    EXPECT_EQ(m3g_vertex_array_create((int)xyz.size() / 3, 3, 2, pos.out()), M3G_OK);
    std::vector<int16_t> v(xyz.begin(), xyz.end());
    EXPECT_EQ(m3g_vertex_array_set_shorts(pos, 0, (int)xyz.size() / 3, v.data(), (int)v.size()),
              M3G_OK);
    Ref<m3g_vertex_buffer> vb;
    EXPECT_EQ(m3g_vertex_buffer_create(vb.out()), M3G_OK);
    EXPECT_EQ(m3g_vertex_buffer_set_positions(vb, pos, 0.125f, nullptr, 3), M3G_OK);
    m3g_vertex_buffer_set_default_color(vb, color);
    return vb;
}

Ref<m3g_index_buffer> explicit_strips(std::vector<int32_t> indices, std::vector<int32_t> lengths) {
    Ref<m3g_triangle_strip_array> t;
    EXPECT_EQ(m3g_triangle_strip_array_create_explicit(indices.data(), (int)indices.size(),
                                                       lengths.data(), (int)lengths.size(),
                                                       t.out()),
              M3G_OK);
    return Ref<m3g_index_buffer>(M3G_INDEX_BUFFER(t.release()));
}

/* Edge function of (a, b) at p, grid coordinates (y down): > 0 when p is on
 * the inner side of a triangle listed clockwise on screen, which is
 * counter-clockwise in the camera's y-up view. */
double edge(const double a[2], const double b[2], double px, double py) {
    return (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]);
}

/* 1: the centre of pixel (x, y) is strictly inside triangle t (3 grid points,
 * counter-clockwise in the view); 0: strictly outside; -1: on an edge. */
int classify(const double t[3][2], int x, int y) {
    double cx = x + 0.5, cy = y + 0.5;
    double e[3] = {edge(t[0], t[1], cx, cy), edge(t[1], t[2], cx, cy), edge(t[2], t[0], cx, cy)};
    /* counter-clockwise in y-up is clockwise in y-down: inside means all <= 0 */
    if (e[0] < 0 && e[1] < 0 && e[2] < 0) return 1;
    if (e[0] > 0 || e[1] > 0 || e[2] > 0) return 0;
    return -1;
}

/*
 * One submesh of three strips, each with a triangle whose pixels are known:
 *   strip A (4 vertices, 2 triangles): the square (1..5, 1..5), pixels
 *     1..4 x 1..4, its second (odd) triangle wound the other way in the list;
 *   strip B (3 vertices): the triangle (8,5) (12,5) (8,2);
 *   strip C (5 vertices, 3 triangles): the square (1..5, 10..14) and the
 *     triangle (5,10) (5,14) (8,10), again with an odd triangle between;
 *   strip D (3 vertices): a triangle wound clockwise, culled (back face).
 * With back-face culling on (the default), a wrong winding of the odd
 * triangles would leave half of each square at the background colour; the
 * strips run together would join A, B, C by extra triangles.
 */
TEST_P(Graphics3DTest, SubmeshOfManyStripsDrawsEachStripsPixels) {
    Ref<m3g_camera> cam = test_camera();
    m3g_transform cam_t = translation(0, 0, 5);
    ASSERT_EQ(m3g_graphics3d_set_camera(g, cam, &cam_t), M3G_OK);
    /* A: 0..3   B: 4..6   C: 7..11   D: 12..14 */
    Ref<m3g_vertex_buffer> vb = grid_vb({1, 5, 5, 5, 1, 1, 5, 1,
                                         8, 5, 12, 5, 8, 2,
                                         1, 10, 1, 14, 5, 10, 5, 14, 8, 10,
                                         10, 10, 14, 14, 10, 14},
                                        0xFFFFFFFFu);
    Ref<m3g_index_buffer> ib = explicit_strips({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14},
                                               {4, 3, 5, 3});
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_background> b = background(0xFF000000u);
    bind();
    ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_render_vertices(g, vb, ib, ap, nullptr, -1), M3G_OK);
    release();
    /* the front-facing triangles in grid coordinates, counter-clockwise in the view */
    const double tris[][3][2] = {
        {{1, 5}, {5, 5}, {1, 1}},    {{5, 5}, {5, 1}, {1, 1}},    /* A */
        {{8, 5}, {12, 5}, {8, 2}},                                /* B */
        {{1, 10}, {1, 14}, {5, 10}}, {{1, 14}, {5, 14}, {5, 10}}, /* C */
        {{5, 10}, {5, 14}, {8, 10}}};
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int in = 0, on_edge = 0;
            for (const auto &t : tris) {
                int c = classify(t, x, y);
                in |= c == 1;
                on_edge |= c == -1;
            }
            /* a centre on the edge two triangles share is drawn by one of
             * them; the outer edges above pass through no pixel centre */
            uint32_t want = in || on_edge ? 0xFFFFFFFFu : 0xFF000000u;
            ASSERT_EQ(px(x, y), want) << x << "," << y;
        }
}

/* Flat shading takes each triangle's colour from its last vertex, which in a
 * strip is vertex j + 2 for triangle j (odd ones too): strip C above with
 * the colours red, green, blue on its vertices 2, 3, 4. */
TEST_P(Graphics3DTest, FlatShadedStripsTakeTheColourOfVertexJPlus2) {
    Ref<m3g_camera> cam = test_camera();
    m3g_transform cam_t = translation(0, 0, 5);
    ASSERT_EQ(m3g_graphics3d_set_camera(g, cam, &cam_t), M3G_OK);
    /* two strips so that the submesh is drawn as one list: a lone triangle
     * at (10..14, 1..5), then strip C */
    Ref<m3g_vertex_buffer> vb =
        grid_vb({10, 5, 14, 5, 10, 1, 1, 10, 1, 14, 5, 10, 5, 14, 8, 10}, 0xFFFFFFFFu);
    Ref<m3g_vertex_array> col = bytes(3, {255, 255, 255, 255, 255, 255, 255, 0, 255,
                                          255, 255, 255, 255, 255, 255, 255, 0, 0,
                                          0, 255, 0, 0, 0, 255});
    ASSERT_EQ(m3g_vertex_buffer_set_colors(vb, col), M3G_OK);
    Ref<m3g_index_buffer> ib = explicit_strips({0, 1, 2, 3, 4, 5, 6, 7}, {3, 5});
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_polygon_mode> pm;
    ASSERT_EQ(m3g_polygon_mode_create(pm.out()), M3G_OK);
    ASSERT_EQ(m3g_polygon_mode_set_shading(pm, M3G_SHADE_FLAT), M3G_OK);
    ASSERT_EQ(m3g_appearance_set_polygon_mode(ap, pm), M3G_OK);
    Ref<m3g_background> b = background(0xFF000000u);
    bind();
    ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_render_vertices(g, vb, ib, ap, nullptr, -1), M3G_OK);
    release();
    const double tris[][3][2] = {{{10, 5}, {14, 5}, {10, 1}},
                                 {{1, 10}, {1, 14}, {5, 10}},
                                 {{1, 14}, {5, 14}, {5, 10}},
                                 {{5, 10}, {5, 14}, {8, 10}}};
    const uint32_t want[] = {0xFFFF00FFu, 0xFFFF0000u, 0xFF00FF00u, 0xFF0000FFu};
    int checked[4] = {0, 0, 0, 0};
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            for (int t = 0; t < 4; t++)
                if (classify(tris[t], x, y) == 1) {
                    ASSERT_EQ(px(x, y), want[t]) << "triangle " << t << " at " << x << "," << y;
                    checked[t]++;
                }
    for (int t = 0; t < 4; t++)
        EXPECT_GT(checked[t], 0) << "triangle " << t << " covers a pixel centre";
}

/* Each index buffer draws its own triangles, however the renderer keeps
 * them: two buffers over one VertexBuffer drawn in turn, and a duplicate
 * drawn after its original is gone. */
TEST_P(Graphics3DTest, EachIndexBufferDrawsItsOwnStrips) {
    Ref<m3g_camera> cam = test_camera();
    m3g_transform cam_t = translation(0, 0, 5);
    ASSERT_EQ(m3g_graphics3d_set_camera(g, cam, &cam_t), M3G_OK);
    /* two squares as two one-quad strips each: left (0..4, 0..4), right (8..12, 0..4) */
    Ref<m3g_vertex_buffer> vb = grid_vb({0, 4, 4, 4, 0, 0, 4, 0, 8, 4, 12, 4, 8, 0, 12, 0},
                                        0xFFFFFFFFu);
    Ref<m3g_index_buffer> left = explicit_strips({0, 1, 2, 1, 3, 2}, {3, 3});
    Ref<m3g_index_buffer> right = explicit_strips({4, 5, 6, 5, 7, 6}, {3, 3});
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_background> b = background(0xFF000000u);
    auto draw = [&](m3g_index_buffer *ib) {
        bind();
        ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
        ASSERT_EQ(m3g_graphics3d_render_vertices(g, vb, ib, ap, nullptr, -1), M3G_OK);
        release();
    };
    for (int round = 0; round < 2; round++) {
        draw(left);
        EXPECT_EQ(px(1, 1), 0xFFFFFFFFu) << round;
        EXPECT_EQ(px(3, 2), 0xFFFFFFFFu) << round;
        EXPECT_EQ(px(9, 1), 0xFF000000u) << round;
        draw(right);
        EXPECT_EQ(px(1, 1), 0xFF000000u) << round;
        EXPECT_EQ(px(9, 1), 0xFFFFFFFFu) << round;
        EXPECT_EQ(px(11, 2), 0xFFFFFFFFu) << round;
    }
    Ref<m3g_object> copy;
    ASSERT_EQ(m3g_object_duplicate(left.obj(), copy.out()), M3G_OK);
    left.reset();
    draw(M3G_INDEX_BUFFER(copy.get()));
    EXPECT_EQ(px(1, 1), 0xFFFFFFFFu);
    EXPECT_EQ(px(3, 2), 0xFFFFFFFFu);
    EXPECT_EQ(px(9, 1), 0xFF000000u);
}

/* Without memory for the joined list a submesh is still drawn (strip by
 * strip): the same pixels and M3G_OK. */
TEST_P(Graphics3DTest, ManyStripsAreDrawnWithoutMemoryForTheirList) {
    Ref<m3g_camera> cam = test_camera();
    m3g_transform cam_t = translation(0, 0, 5);
    ASSERT_EQ(m3g_graphics3d_set_camera(g, cam, &cam_t), M3G_OK);
    Ref<m3g_vertex_buffer> vb = grid_vb({0, 4, 4, 4, 0, 0, 4, 0}, 0xFFFFFFFFu);
    Ref<m3g_index_buffer> one = explicit_strips({0, 1, 2, 3}, {4});
    Ref<m3g_index_buffer> two = explicit_strips({0, 1, 2, 1, 3, 2}, {3, 3});
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_background> b = background(0xFF000000u);
    bind();
    ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
    /* the one-strip buffer sizes the vertex caches; it needs no list */
    ASSERT_EQ(m3g_graphics3d_render_vertices(g, vb, one, ap, nullptr, -1), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
    fail_allocation_after(0);
    m3g_status st = m3g_graphics3d_render_vertices(g, vb, two, ap, nullptr, -1);
    stop_failing_allocations();
    EXPECT_EQ(st, M3G_OK);
    release();
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            ASSERT_EQ(px(x, y), x < 4 && y < 4 ? 0xFFFFFFFFu : 0xFF000000u) << x << "," << y;
}

/* The background's texture is reused between frames, and a change to its
 * image's pixels, the crop or the colour shows in the next frame. */
TEST_P(Graphics3DTest, BackgroundImageChangesShowInTheNextFrame) {
    const uint8_t rgb[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
    Ref<m3g_image2d> img;
    ASSERT_EQ(m3g_image2d_create(M3G_RGB, 2, 2, img.out()), M3G_OK); /* mutable */
    ASSERT_EQ(m3g_image2d_set(img, 0, 0, 2, 2, rgb, 12), M3G_OK);
    Ref<m3g_background> b = background(0xFF123456u);
    ASSERT_EQ(m3g_background_set_image(b, img), M3G_OK);
    auto frame = [&]() {
        bind();
        ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
        release();
    };
    frame();
    frame(); /* unchanged: the same pixels */
    EXPECT_EQ(px(0, 0), 0xFFFF0000u);
    EXPECT_EQ(px(15, 15), 0xFFFFFFFFu);
    const uint8_t yellow[3] = {255, 255, 0};
    ASSERT_EQ(m3g_image2d_set(img, 0, 0, 1, 1, yellow, 3), M3G_OK);
    frame();
    EXPECT_EQ(px(0, 0), 0xFFFFFF00u);
    EXPECT_EQ(px(7, 7), 0xFFFFFF00u);
    EXPECT_EQ(px(15, 0), 0xFF00FF00u);
    /* crop one texel right: BORDER shows the colour over the right half */
    ASSERT_EQ(m3g_background_set_crop(b, 1, 0, 2, 2), M3G_OK);
    frame();
    EXPECT_EQ(px(3, 3), 0xFF00FF00u);
    EXPECT_EQ(px(12, 3), 0xFF123456u);
    m3g_background_set_color(b, 0xFF654321u);
    frame();
    EXPECT_EQ(px(12, 3), 0xFF654321u);
    /* another image of the same size */
    Ref<m3g_image2d> other;
    const uint8_t grey[12] = {9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9};
    ASSERT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 2, 2, grey, 12, other.out()), M3G_OK);
    ASSERT_EQ(m3g_background_set_image(b, other), M3G_OK); /* crop reset to 0, 0, 2, 2 */
    frame();
    EXPECT_EQ(px(0, 0), 0xFF090909u);
    EXPECT_EQ(px(15, 15), 0xFF090909u);
    /* a smaller viewport: the image is scaled to it */
    ASSERT_EQ(m3g_background_set_image(b, img), M3G_OK);
    bind();
    ASSERT_EQ(m3g_graphics3d_set_viewport(g, 0, 0, 8, 8), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
    release();
    EXPECT_EQ(px(0, 0), 0xFFFFFF00u);
    EXPECT_EQ(px(4, 0), 0xFF00FF00u);
    EXPECT_EQ(px(7, 7), 0xFFFFFFFFu);
}

TEST_P(Graphics3DTest, OutOfMemoryLeavesNoLeak) {
    Ref<m3g_world> w = test_world(0xFF000000u);
    Ref<m3g_appearance> ap = plain_appearance();
    Ref<m3g_mesh> m = quad_mesh(0xFFFFFFFFu, ap);
    add(w, m.obj());
    int failures = 0;
    for (long n = 0; n < 64; n++) {
        m3g_graphics3d *ctx = nullptr;
        fail_allocation_after(n);
        m3g_status st = m3g_graphics3d_create(GetParam(), &ctx);
        if (st == M3G_OK)
            st = m3g_graphics3d_bind_pixels(ctx, pixels.data(), W, H, W, 0, 0, W, H, 1, 0);
        if (st == M3G_OK) {
            st = m3g_graphics3d_render_world(ctx, w);
            m3g_status rs = m3g_graphics3d_release_target(ctx);
            if (st == M3G_OK) st = rs;
        }
        stop_failing_allocations();
        m3g_graphics3d_destroy(ctx);
        if (st == M3G_OK) break;
        EXPECT_EQ(st, M3G_NO_MEMORY) << "allocation " << n;
        failures++;
    }
    EXPECT_GT(failures, 3); /* the sweep went through several allocations */
}

INSTANTIATE_TEST_SUITE_P(Backends, Graphics3DTest,
                         ::testing::Values(M3G_BACKEND_OSMESA, M3G_BACKEND_EGL),
                         [](const ::testing::TestParamInfo<m3g_backend> &i) {
                             return std::string(backend_name(i.param));
                         });

} // namespace
