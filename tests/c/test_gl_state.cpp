/*
 * The emitter's GL state shadow (native/render/gl_state.h): GL state is set
 * only when it changes, and that must never change a pixel. The oracle is a
 * fresh Graphics3D: it starts from a shadow that knows nothing, so it sets
 * every state a draw needs. A draw that follows other draws (in the same
 * frame, after other frames, after another context drew, after a rebind to
 * another target, after a failed frame) must give exactly the pixels of the
 * same draw on a fresh context. The GL call counters (gl_counters.h) show
 * the calls are really saved.
 *
 * The scene: a 30 x 30 target, a PARALLEL camera of height 2 at z = 5 (one
 * pixel = 1/15 unit), nine items on a 3 x 3 grid of 10 x 10 pixel cells
 * (cell (c, r) centred on x = (c - 1) * 2/3, y = (1 - r) * 2/3), each 6
 * pixels wide, so that an item's pixels stay inside its cell. The items
 * differ in every state the emitter sets: blending, alpha test, depth test,
 * depth write and offset, culling, winding, shading, two-sided lighting,
 * lights (and which lights a scope leaves), materials with and without
 * colour tracking, vertex colours, alpha factor, fog, one or two texture
 * units, texture functions, filters, wrapping and transforms, sprites.
 */
#include "m3g_render_test_util.h"

#include "gl_counters.h"

#include <string>

using namespace m3gtest;

namespace {

const int W = 30, H = 30, CELL = 10;

m3g_node *nd(m3g_object *o) { return m3g_as_node(o); }
m3g_transformable *tf(m3g_object *o) { return m3g_as_transformable(o); }

/* world x, y of cell k's centre */
float cell_x(int k) { return (float)(k % 3 - 1) * 2.0f / 3.0f; }
float cell_y(int k) { return (float)(1 - k / 3) * 2.0f / 3.0f; }

/* What the items are made of; shared by every World built from it. */
struct Scene {
    Ref<m3g_image2d> rgba4, rgb2;
    Ref<m3g_texture2d> linear_repeat, nearest_clamp, blend_unit, add_unit;
    Ref<m3g_appearance> ap[9];
    Ref<m3g_vertex_buffer> plain_vb, colored_vb, translucent_vb;
    Ref<m3g_index_buffer> strip;

    void build() {
        /* 4 x 4 RGBA: every texel another colour and alpha */
        std::vector<uint8_t> px(4 * 4 * 4);
        for (int i = 0; i < 16; i++) {
            px[4 * i] = (uint8_t)(i * 16);
            px[4 * i + 1] = (uint8_t)(255 - i * 16);
            px[4 * i + 2] = (uint8_t)((i * 64) & 255);
            px[4 * i + 3] = (uint8_t)(i < 8 ? 255 : 96);
        }
        ASSERT_EQ(m3g_image2d_create_from_pixels(M3G_RGBA, 4, 4, px.data(), (int)px.size(),
                                                 rgba4.out()),
                  M3G_OK);
        const uint8_t rgb[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
        ASSERT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 2, 2, rgb, 12, rgb2.out()), M3G_OK);

        /* the same image as the sprite's, sampled otherwise: its parameters
         * belong to the one GL texture both use */
        ASSERT_EQ(m3g_texture2d_create(rgba4, linear_repeat.out()), M3G_OK);
        ASSERT_EQ(m3g_texture2d_set_filtering(linear_repeat, M3G_FILTER_BASE_LEVEL,
                                              M3G_FILTER_LINEAR),
                  M3G_OK);
        ASSERT_EQ(m3g_texture2d_set_wrapping(linear_repeat, M3G_WRAP_REPEAT, M3G_WRAP_REPEAT),
                  M3G_OK);
        m3g_transformable_set_translation(tf(linear_repeat.obj()), 0.3f, 0.1f, 0);
        ASSERT_EQ(m3g_texture2d_create(rgba4, nearest_clamp.out()), M3G_OK);
        ASSERT_EQ(m3g_texture2d_set_filtering(nearest_clamp, M3G_FILTER_BASE_LEVEL,
                                              M3G_FILTER_NEAREST),
                  M3G_OK);
        ASSERT_EQ(m3g_texture2d_set_wrapping(nearest_clamp, M3G_WRAP_CLAMP, M3G_WRAP_CLAMP),
                  M3G_OK);
        ASSERT_EQ(m3g_texture2d_set_blending(nearest_clamp, M3G_FUNC_DECAL), M3G_OK);
        ASSERT_EQ(m3g_texture2d_create(rgb2, blend_unit.out()), M3G_OK);
        ASSERT_EQ(m3g_texture2d_set_blending(blend_unit, M3G_FUNC_BLEND), M3G_OK);
        m3g_texture2d_set_blend_color(blend_unit, 0x3366CCu);
        m3g_transformable_set_scale(tf(blend_unit.obj()), 2.0f, 1.0f, 1.0f);
        ASSERT_EQ(m3g_texture2d_create(rgb2, add_unit.out()), M3G_OK);
        ASSERT_EQ(m3g_texture2d_set_blending(add_unit, M3G_FUNC_ADD), M3G_OK);
        ASSERT_EQ(m3g_texture2d_set_filtering(add_unit, M3G_FILTER_BASE_LEVEL,
                                              M3G_FILTER_LINEAR),
                  M3G_OK);

        plain_vb = quad_vb(0xFF40C080u, Ref<m3g_vertex_array>());
        colored_vb = quad_vb(0xFFFFFFFFu, bytes(4, {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255,
                                                    255, 255, 255, 0, 255}));
        translucent_vb = quad_vb(0xFFFFFFFFu, bytes(4, {255, 128, 0, 255, 0, 255, 128, 64, 128,
                                                        0, 255, 200, 255, 255, 255, 128}));
        Ref<m3g_triangle_strip_array> t = make_tsa(0, {4});
        strip = Ref<m3g_index_buffer>(M3G_INDEX_BUFFER(t.release()));

        for (auto &a : ap) ASSERT_EQ(m3g_appearance_create(a.out()), M3G_OK);
        /* 0: sprite, alpha tested */
        ASSERT_EQ(m3g_appearance_set_compositing_mode(ap[0], compositing(M3G_REPLACE, 0.3f)),
                  M3G_OK);
        /* 1: unlit, one texture, linear and repeated, moved by its transform */
        ASSERT_EQ(m3g_appearance_set_texture(ap[1], 0, linear_repeat), M3G_OK);
        /* 2: everything at once */
        {
            Ref<m3g_compositing_mode> cm = compositing(M3G_COMPOSITING_MODE_ALPHA, 0.0f);
            m3g_compositing_mode_set_depth_write_enable(cm, 0);
            ASSERT_EQ(m3g_appearance_set_compositing_mode(ap[2], cm), M3G_OK);
            Ref<m3g_polygon_mode> pm;
            ASSERT_EQ(m3g_polygon_mode_create(pm.out()), M3G_OK);
            ASSERT_EQ(m3g_polygon_mode_set_culling(pm, M3G_CULL_NONE), M3G_OK);
            ASSERT_EQ(m3g_polygon_mode_set_winding(pm, M3G_WINDING_CW), M3G_OK);
            ASSERT_EQ(m3g_polygon_mode_set_shading(pm, M3G_SHADE_FLAT), M3G_OK);
            m3g_polygon_mode_set_two_sided_lighting_enable(pm, 1);
            ASSERT_EQ(m3g_appearance_set_polygon_mode(ap[2], pm), M3G_OK);
            Ref<m3g_fog> fog;
            ASSERT_EQ(m3g_fog_create(fog.out()), M3G_OK);
            m3g_fog_set_linear(fog, 3.0f, 7.0f);
            m3g_fog_set_color(fog, 0x0000FFu);
            ASSERT_EQ(m3g_appearance_set_fog(ap[2], fog), M3G_OK);
            Ref<m3g_material> mat = material(0xFF808080u, 1);
            ASSERT_EQ(m3g_material_set_color(mat, M3G_SPECULAR, 0xFFFFFFFFu), M3G_OK);
            ASSERT_EQ(m3g_material_set_shininess(mat, 20.0f), M3G_OK);
            ASSERT_EQ(m3g_appearance_set_material(ap[2], mat), M3G_OK);
            ASSERT_EQ(m3g_appearance_set_texture(ap[2], 0, blend_unit), M3G_OK);
            ASSERT_EQ(m3g_appearance_set_texture(ap[2], 1, linear_repeat), M3G_OK);
        }
        /* 3: the default appearance (ap[3] as created) */
        /* 4: lit, no tracking (its scope leaves it the directional light) */
        Ref<m3g_material> mat4 = material(0xFFFFFFFFu, 0);
        ASSERT_EQ(m3g_material_set_color(mat4, M3G_MATERIAL_AMBIENT, 0xFF808080u), M3G_OK);
        ASSERT_EQ(m3g_material_set_color(mat4, M3G_EMISSIVE, 0xFF101010u), M3G_OK);
        ASSERT_EQ(m3g_appearance_set_material(ap[4], mat4), M3G_OK);
        /* 5: lit, tracking the default colour (its scope leaves it the spot light) */
        ASSERT_EQ(m3g_appearance_set_material(ap[5], material(0xFF202020u, 1)), M3G_OK);
        /* 6: textured and lit, added, no depth test, depth offset, EXP fog */
        {
            Ref<m3g_compositing_mode> cm = compositing(M3G_ALPHA_ADD, 0.0f);
            m3g_compositing_mode_set_depth_test_enable(cm, 0);
            m3g_compositing_mode_set_depth_offset(cm, 1.0f, 1.0f);
            ASSERT_EQ(m3g_appearance_set_compositing_mode(ap[6], cm), M3G_OK);
            Ref<m3g_fog> fog;
            ASSERT_EQ(m3g_fog_create(fog.out()), M3G_OK);
            ASSERT_EQ(m3g_fog_set_mode(fog, M3G_EXPONENTIAL), M3G_OK);
            ASSERT_EQ(m3g_fog_set_density(fog, 0.1f), M3G_OK);
            m3g_fog_set_color(fog, 0xFF0000u);
            ASSERT_EQ(m3g_appearance_set_fog(ap[6], fog), M3G_OK);
            ASSERT_EQ(m3g_appearance_set_material(ap[6], mat4), M3G_OK); /* item 4's */
            ASSERT_EQ(m3g_appearance_set_texture(ap[6], 0, nearest_clamp), M3G_OK);
        }
        /* 7: sprite, scaled, MODULATE blending */
        ASSERT_EQ(m3g_appearance_set_compositing_mode(ap[7], compositing(M3G_MODULATE, 0.0f)),
                  M3G_OK);
        /* 8: vertex colours, a texture on unit 1 only, colour write without alpha */
        {
            Ref<m3g_compositing_mode> cm = compositing(M3G_REPLACE, 0.0f);
            m3g_compositing_mode_set_alpha_write_enable(cm, 0);
            ASSERT_EQ(m3g_appearance_set_compositing_mode(ap[8], cm), M3G_OK);
            ASSERT_EQ(m3g_appearance_set_texture(ap[8], 1, add_unit), M3G_OK);
        }
    }

    static Ref<m3g_compositing_mode> compositing(int blending, float threshold) {
        Ref<m3g_compositing_mode> cm;
        EXPECT_EQ(m3g_compositing_mode_create(cm.out()), M3G_OK);
        EXPECT_EQ(m3g_compositing_mode_set_blending(cm, blending), M3G_OK);
        EXPECT_EQ(m3g_compositing_mode_set_alpha_threshold(cm, threshold), M3G_OK);
        return cm;
    }
    static Ref<m3g_material> material(uint32_t diffuse, int tracking) {
        Ref<m3g_material> m;
        EXPECT_EQ(m3g_material_create(m.out()), M3G_OK);
        EXPECT_EQ(m3g_material_set_color(m, M3G_DIFFUSE, diffuse), M3G_OK);
        m3g_material_set_vertex_color_tracking_enable(m, tracking);
        return m;
    }
    /* The quad (+-0.2, +-0.2) at z = 0 facing +Z, with normals and the same
     * texture coordinates (0,1) (1,1) (0,0) (1,0) on both units. */
    static Ref<m3g_vertex_buffer> quad_vb(uint32_t color, Ref<m3g_vertex_array> colors) {
        Ref<m3g_vertex_buffer> vb = make_vb();
        Ref<m3g_vertex_array> pos = shorts(3, {-1, -1, 0, 1, -1, 0, -1, 1, 0, 1, 1, 0});
        float bias[3] = {0, 0, 0};
        EXPECT_EQ(m3g_vertex_buffer_set_positions(vb, pos, 0.2f, bias, 3), M3G_OK);
        Ref<m3g_vertex_array> nrm = shorts(3, {0, 0, 127, 0, 0, 127, 0, 0, 127, 0, 0, 127});
        EXPECT_EQ(m3g_vertex_buffer_set_normals(vb, nrm), M3G_OK);
        Ref<m3g_vertex_array> tc = shorts(2, {0, 1, 1, 1, 0, 0, 1, 0});
        for (int u = 0; u < 2; u++)
            EXPECT_EQ(m3g_vertex_buffer_set_tex_coords(vb, u, tc, 1.0f, nullptr, 0), M3G_OK);
        if (colors.get()) {
            EXPECT_EQ(m3g_vertex_buffer_set_colors(vb, colors), M3G_OK);
        }
        m3g_vertex_buffer_set_default_color(vb, color);
        return vb;
    }

    /* Item k as a new node, placed in its cell. */
    Ref<m3g_node> item(int k) const {
        Ref<m3g_node> n;
        if (k == 0 || k == 7) {
            Ref<m3g_sprite3d> s;
            EXPECT_EQ(m3g_sprite3d_create(k == 7, k == 0 ? rgba4.get() : rgb2.get(), ap[k],
                                          s.out()),
                      M3G_OK);
            if (k == 7) /* one unit, scaled to 6 pixels */
                m3g_transformable_set_scale(tf(s.obj()), 0.4f, 0.4f, 0.4f);
            n = Ref<m3g_node>(nd(M3G_OBJECT(s.release())));
        } else {
            m3g_vertex_buffer *vb = k == 2 ? translucent_vb.get()
                                    : k == 8 ? colored_vb.get()
                                             : plain_vb.get();
            m3g_index_buffer *ib = strip.get();
            m3g_appearance *a = ap[k].get();
            Ref<m3g_mesh> m;
            EXPECT_EQ(m3g_mesh_create(vb, &ib, 1, &a, 1, m.out()), M3G_OK);
            if (k == 2) {
                EXPECT_EQ(m3g_node_set_alpha_factor(nd(m.obj()), 0.75f), M3G_OK);
            }
            if (k == 4) m3g_node_set_scope(nd(m.obj()), 2);
            if (k == 5) m3g_node_set_scope(nd(m.obj()), 8);
            n = Ref<m3g_node>(nd(M3G_OBJECT(m.release())));
        }
        m3g_transformable_set_translation(tf(M3G_OBJECT(n.get())), cell_x(k), cell_y(k), 0);
        return n;
    }

    /* A World with the camera, the lights, background `bg` (with an image
     * when `bg_image`) and the items listed, in that order. */
    Ref<m3g_world> world(std::initializer_list<int> items, uint32_t bg = 0xFF302010u,
                         bool bg_image = false) const {
        Ref<m3g_world> w = make_world();
        Ref<m3g_camera> cam;
        EXPECT_EQ(m3g_camera_create(cam.out()), M3G_OK);
        EXPECT_EQ(m3g_camera_set_parallel(cam, 2.0f, 1.0f, 1.0f, 10.0f), M3G_OK);
        m3g_transformable_set_translation(tf(cam.obj()), 0, 0, 5);
        EXPECT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), nd(cam.obj())), M3G_OK);
        EXPECT_EQ(m3g_world_set_active_camera(w, cam), M3G_OK);
        Ref<m3g_background> b;
        EXPECT_EQ(m3g_background_create(b.out()), M3G_OK);
        m3g_background_set_color(b, bg);
        if (bg_image) {
            EXPECT_EQ(m3g_background_set_image(b, rgb2), M3G_OK);
        }
        EXPECT_EQ(m3g_world_set_background(w, b), M3G_OK);
        /* an omni light near the items, a spot light (the only one in scope
         * 8), a directional light (the only one in scope 2), an ambient
         * light in scope 1 */
        struct {
            int mode;
            uint32_t color;
            float x, y, z;
            int32_t scope;
        } lights[4] = {{M3G_OMNI, 0xFFFFFF, 0.3f, 0.2f, 1.5f, ~8},
                       {M3G_SPOT, 0x80FF80, 0.5f, -0.5f, 3.0f, -1},
                       {M3G_DIRECTIONAL, 0xFF8040, 0, 0, 0, 2},
                       {M3G_LIGHT_AMBIENT, 0x202040, 0, 0, 0, 1}};
        for (auto &d : lights) {
            Ref<m3g_light> l;
            EXPECT_EQ(m3g_light_create(l.out()), M3G_OK);
            EXPECT_EQ(m3g_light_set_mode(l, d.mode), M3G_OK);
            m3g_light_set_color(l, d.color);
            if (d.mode == M3G_OMNI) {
                EXPECT_EQ(m3g_light_set_attenuation(l, 1.0f, 0.2f, 0.05f), M3G_OK);
            }
            if (d.mode == M3G_SPOT) {
                EXPECT_EQ(m3g_light_set_spot_angle(l, 40.0f), M3G_OK);
                EXPECT_EQ(m3g_light_set_spot_exponent(l, 2.0f), M3G_OK);
            }
            if (d.mode == M3G_DIRECTIONAL) /* shining down -Z turned towards -X */
                m3g_transformable_set_orientation(tf(l.obj()), 30.0f, 0, 1, 0);
            m3g_transformable_set_translation(tf(l.obj()), d.x, d.y, d.z);
            m3g_node_set_scope(nd(l.obj()), d.scope);
            EXPECT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), nd(l.obj())), M3G_OK);
        }
        for (int k : items) {
            Ref<m3g_node> n = item(k);
            EXPECT_EQ(m3g_group_add_child(M3G_GROUP(w.get()), n.get()), M3G_OK);
        }
        return w;
    }
};

/* A pixel target and how it is bound. */
struct Target {
    int w = W, h = H, depth = 1, hints = 0;
};

typedef std::vector<uint32_t> Frame;

/* "" when a and b (w pixels wide) agree inside [x0, x1) x [y0, y1), else
 * where they first differ. */
std::string difference(const Frame &a, const Frame &b, int w, int x0, int y0, int x1, int y1) {
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++)
            if (a[(size_t)(y * w + x)] != b[(size_t)(y * w + x)]) {
                char s[96];
                snprintf(s, sizeof s, "pixel (%d, %d): 0x%08X, alone 0x%08X", x, y,
                         (unsigned)a[(size_t)(y * w + x)], (unsigned)b[(size_t)(y * w + x)]);
                return s;
            }
    return "";
}

class GlStateTest : public M3GTest, public ::testing::WithParamInterface<m3g_backend> {
protected:
    void SetUp() override {
        M3GTest::SetUp();
        open_backend_or_skip(GetParam(), &g);
        if (!g) return;
        scene.build();
    }
    void TearDown() override {
        m3g_graphics3d_destroy(g);
        scene = Scene();
        M3GTest::TearDown();
    }
    /* A frame of w on ctx: bind, render_world, release. */
    Frame frame(m3g_graphics3d *ctx, m3g_world *w, const Target &t = Target()) {
        Frame px((size_t)(t.w * t.h), 0xFF000000u);
        EXPECT_EQ(m3g_graphics3d_bind_pixels(ctx, px.data(), t.w, t.h, t.w, 0, 0, t.w, t.h,
                                             t.depth, t.hints),
                  M3G_OK);
        EXPECT_EQ(m3g_graphics3d_render_world(ctx, w), M3G_OK);
        EXPECT_EQ(m3g_graphics3d_release_target(ctx), M3G_OK);
        return px;
    }
    /* The frame of w on a context made for it. */
    Frame fresh(m3g_world *w, const Target &t = Target()) {
        m3g_graphics3d *ctx = nullptr;
        EXPECT_EQ(m3g_graphics3d_create(GetParam(), &ctx), M3G_OK);
        Frame f = frame(ctx, w, t);
        m3g_graphics3d_destroy(ctx);
        return f;
    }
    /* Item k alone on a fresh context, for each k. */
    std::vector<Frame> alone_frames(const Target &t = Target()) {
        std::vector<Frame> r;
        for (int k = 0; k < 9; k++) {
            Ref<m3g_world> w = scene.world({k});
            r.push_back(fresh(w, t));
        }
        return r;
    }
    m3g_gl_counters counters() const {
        m3g_gl_counters c;
        m3g_graphics3d_get_gl_counters(g, &c);
        return c;
    }

    m3g_graphics3d *g = nullptr;
    Scene scene;
};

/* Every item of one frame draws what it draws alone: the state a draw
 * leaves is never mistaken for the state the next one needs. The
 * appearances' layers make the draw order (they change nothing else here:
 * no two items overlap); each order puts items after others that left
 * state the shadow could get wrong:
 *  - 2 then 1: unit 1's texture matrix is the one unit 0 needs next;
 *  - 4, 5, 6: 4 and 6 share a material, and 5's colour, tracked by the
 *    material between them, rewrites its ambient and diffuse;
 *  - 3, 8, 1: the colour array of 8 between two draws of one colour;
 *  - 2 then 5: light 0 goes from the omni light to the spot light, both
 *    at their origin, under other matrices;
 *  - 0 and 7 (sprites) between meshes: identity matrices, one texture
 *    unit, and 0's image, also 1's texture, sampled nearest. */
TEST_P(GlStateTest, EachDrawOfAFrameIsItsDrawAlone) {
    std::vector<Frame> alone = alone_frames();
    for (auto order : {std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8},
                       std::vector<int>{8, 2, 7, 4, 0, 6, 1, 5, 3},
                       std::vector<int>{4, 5, 6, 2, 1, 3, 8, 0, 7},
                       std::vector<int>{3, 8, 1, 0, 2, 7, 5, 4, 6}}) {
        for (int i = 0; i < 9; i++)
            ASSERT_EQ(m3g_appearance_set_layer(scene.ap[order[(size_t)i]], i), M3G_OK);
        Ref<m3g_world> all = scene.world({0, 1, 2, 3, 4, 5, 6, 7, 8});
        Frame f = frame(g, all);
        for (int k = 0; k < 9; k++) {
            int x0 = (k % 3) * CELL, y0 = (k / 3) * CELL;
            EXPECT_EQ(difference(f, alone[(size_t)k], W, x0, y0, x0 + CELL, y0 + CELL), "")
                << "item " << k << " in the order starting " << order[0];
        }
    }
}

/* Frames of different Worlds on one context, alternately, and with a
 * second context drawing in between: each frame is the frame on a fresh
 * context. */
TEST_P(GlStateTest, FramesAfterOtherFramesAreTheFreshOnes) {
    std::vector<Frame> alone = alone_frames();
    Ref<m3g_world> all = scene.world({0, 1, 2, 3, 4, 5, 6, 7, 8});
    Ref<m3g_world> all_bg = scene.world({0, 1, 2, 3, 4, 5, 6, 7, 8}, 0xFF102030u, true);
    Frame all_fresh = fresh(all), all_bg_fresh = fresh(all_bg);
    std::vector<Ref<m3g_world>> single;
    for (int k = 0; k < 9; k++) single.push_back(scene.world({k}));
    m3g_graphics3d *other = nullptr;
    ASSERT_EQ(m3g_graphics3d_create(GetParam(), &other), M3G_OK);
    const int seq[] = {2, 6, 2, 0, 8, 1, 7, 4, 5, 3, 2};
    for (int i = 0; i < (int)(sizeof seq / sizeof seq[0]); i++) {
        int k = seq[i];
        EXPECT_EQ(difference(frame(g, single[(size_t)k]), alone[(size_t)k], W, 0, 0, W, H), "")
            << "item " << k << ", step " << i;
        EXPECT_EQ(difference(frame(g, i % 2 ? all : all_bg), i % 2 ? all_fresh : all_bg_fresh,
                             W, 0, 0, W, H),
                  "")
            << "all items, step " << i;
        /* the other context draws something else in between */
        Frame o = frame(other, single[(size_t)seq[(i + 1) % 11]]);
        EXPECT_EQ(difference(o, alone[(size_t)seq[(i + 1) % 11]], W, 0, 0, W, H), "")
            << "other context, step " << i;
    }
    m3g_graphics3d_destroy(other);
}

/* A rebind to a target of another size, without a depth buffer, then with
 * one again: the frame is the fresh one in each. */
TEST_P(GlStateTest, ARebindToAnotherTargetIsFresh) {
    Ref<m3g_world> all = scene.world({0, 1, 2, 3, 4, 5, 6, 7, 8});
    Target small;
    small.w = small.h = 24;
    small.depth = 0;
    small.hints = M3G_DITHER;
    Frame want_small = fresh(all, small), want = fresh(all);
    for (int i = 0; i < 3; i++) {
        EXPECT_EQ(difference(frame(g, all), want, W, 0, 0, W, H), "") << "30 x 30, " << i;
        EXPECT_EQ(difference(frame(g, all, small), want_small, 24, 0, 0, 24, 24), "")
            << "24 x 24 without depth, " << i;
    }
}

/* Immediate mode after a World and a clear with a Background image in the
 * same binding: the pixels of the same clear and draws alone. */
TEST_P(GlStateTest, ImmediateDrawsAfterAWorldInOneBinding) {
    Ref<m3g_world> all = scene.world({0, 1, 2, 3, 4, 5, 6, 7, 8});
    Ref<m3g_background> bg;
    ASSERT_EQ(m3g_background_create(bg.out()), M3G_OK);
    ASSERT_EQ(m3g_background_set_image(bg, scene.rgb2), M3G_OK);
    Ref<m3g_camera> cam;
    ASSERT_EQ(m3g_camera_create(cam.out()), M3G_OK);
    ASSERT_EQ(m3g_camera_set_parallel(cam, 2.0f, 1.0f, 1.0f, 10.0f), M3G_OK);
    m3g_transform at, left, right;
    m3g_transform_set_identity(&at);
    m3g_transform_post_translate(&at, 0, 0, 5);
    m3g_transform_set_identity(&left);
    m3g_transform_post_translate(&left, -0.5f, 0, 0);
    m3g_transform_set_identity(&right);
    m3g_transform_post_translate(&right, 0.5f, 0, 0);
    Ref<m3g_node> fancy = scene.item(2);
    Ref<m3g_light> light;
    ASSERT_EQ(m3g_light_create(light.out()), M3G_OK);
    ASSERT_EQ(m3g_light_set_mode(light, M3G_OMNI), M3G_OK);
    m3g_transform light_at;
    m3g_transform_set_identity(&light_at);
    m3g_transform_post_translate(&light_at, 0, 0.5f, 1);
    auto immediate = [&](m3g_graphics3d *ctx, Frame &px, bool world_first) {
        ASSERT_EQ(m3g_graphics3d_bind_pixels(ctx, px.data(), W, H, W, 0, 0, W, H, 1, 0), M3G_OK);
        if (world_first) {
            ASSERT_EQ(m3g_graphics3d_render_world(ctx, all), M3G_OK);
        }
        /* render_world left the World's camera and lights in the context */
        ASSERT_EQ(m3g_graphics3d_set_camera(ctx, cam, &at), M3G_OK);
        m3g_graphics3d_reset_lights(ctx);
        ASSERT_EQ(m3g_graphics3d_add_light(ctx, light, &light_at, nullptr), M3G_OK);
        ASSERT_EQ(m3g_graphics3d_clear(ctx, bg), M3G_OK);
        ASSERT_EQ(m3g_graphics3d_render_node(ctx, fancy.get(), &left), M3G_OK);
        ASSERT_EQ(m3g_graphics3d_render_vertices(ctx, scene.plain_vb, scene.strip, scene.ap[6],
                                                 &right, -1),
                  M3G_OK);
        ASSERT_EQ(m3g_graphics3d_release_target(ctx), M3G_OK);
    };
    Frame got(W * H, 0xFF000000u), want(W * H, 0xFF000000u);
    immediate(g, got, true);
    m3g_graphics3d *ctx = nullptr;
    ASSERT_EQ(m3g_graphics3d_create(GetParam(), &ctx), M3G_OK);
    immediate(ctx, want, false);
    m3g_graphics3d_destroy(ctx);
    EXPECT_EQ(difference(got, want, W, 0, 0, W, H), "");
}

/* A frame that fails for want of memory part way leaves GL state the
 * shadow may not know; the next frame on the same context is still the
 * fresh one. */
TEST_P(GlStateTest, AFrameAfterAFailedOneIsFresh) {
    Ref<m3g_world> all = scene.world({0, 1, 2, 3, 4, 5, 6, 7, 8});
    Ref<m3g_world> fancy = scene.world({2});
    Frame want = fresh(fancy);
    int failures = 0;
    for (long n = 0; n < 64; n++) {
        Frame px(W * H, 0);
        m3g_status st = m3g_graphics3d_bind_pixels(g, px.data(), W, H, W, 0, 0, W, H, 1, 0);
        ASSERT_EQ(st, M3G_OK);
        fail_allocation_after(n);
        st = m3g_graphics3d_render_world(g, all);
        stop_failing_allocations();
        ASSERT_EQ(m3g_graphics3d_release_target(g), M3G_OK);
        EXPECT_EQ(difference(frame(g, fancy), want, W, 0, 0, W, H), "") << "after " << n;
        if (st == M3G_OK) break;
        EXPECT_EQ(st, M3G_NO_MEMORY);
        failures++;
        /* a new context, so that every allocation of the first frame can fail */
        m3g_graphics3d_destroy(g);
        g = nullptr;
        ASSERT_EQ(m3g_graphics3d_create(GetParam(), &g), M3G_OK);
    }
    EXPECT_GT(failures, 2);
}

/* The calls are saved: a second draw of the same thing in a frame sets only
 * what differs (its modelview matrix, and its vertex array: each Mesh has
 * its own converted positions), where the first sets it all; two identical
 * frames make the same calls (each binding starts from a shadow that
 * knows nothing); one draw call per submesh. */
TEST_P(GlStateTest, ASecondIdenticalDrawSetsOnlyWhatDiffers) {
    Ref<m3g_world> none = scene.world({});
    Ref<m3g_world> one = scene.world({3});
    Ref<m3g_world> two = scene.world({3});
    {
        Ref<m3g_node> again = scene.item(3);
        m3g_transformable_set_translation(tf(M3G_OBJECT(again.get())), 0.5f, 0.5f, 0);
        ASSERT_EQ(m3g_group_add_child(M3G_GROUP(two.get()), again.get()), M3G_OK);
    }
    Target t;
    t.hints = M3G_OVERWRITE; /* no copy of the target in: no draw besides the items */
    auto cost = [&](m3g_world *w) {
        m3g_gl_counters before = counters(), after;
        frame(g, w, t);
        after = counters();
        return std::make_pair(after.state_calls - before.state_calls,
                              after.draw_calls - before.draw_calls);
    };
    auto c0 = cost(none), c1 = cost(one), c2 = cost(two), c2_again = cost(two);
    uint32_t first = c1.first - c0.first, second = c2.first - c1.first;
    EXPECT_EQ(c0.second, 0u);
    EXPECT_EQ(c1.second, 1u);
    EXPECT_EQ(c2.second, 2u);
    EXPECT_GE(second, 1u);
    EXPECT_LE(second, 2u);
    /* the first draw sets at least its compositing, polygon mode, fog,
     * lighting, matrices, arrays and both texture units */
    EXPECT_GT(first, 20u);
    EXPECT_EQ(c2_again, c2);
    /* a Background image is one more draw (its quad), a target copied in one more */
    Ref<m3g_world> with_image = scene.world({3}, 0xFF000000u, true);
    EXPECT_EQ(cost(with_image).second, 2u);
    t.hints = 0;
    EXPECT_EQ(cost(one).second, 2u);
}

INSTANTIATE_TEST_SUITE_P(Backends, GlStateTest,
                         ::testing::Values(M3G_BACKEND_OSMESA, M3G_BACKEND_EGL),
                         [](const ::testing::TestParamInfo<m3g_backend> &i) {
                             return std::string(backend_name(i.param));
                         });

} // namespace
