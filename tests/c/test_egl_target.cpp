/*
 * A caller's EGL surface as the target (m3g_graphics3d_bind_egl_surface):
 * the test plays the VM. It opens libEGL itself, makes its own display (the
 * one backend_egl.c would pick), a 16 x 16 pbuffer and an OpenGL ES 1.1
 * context, binds them, and reads the pixels back with glReadPixels on its
 * own context. Expected pixels are worked by hand in the comments.
 */
#include "m3g_render_test_util.h"

#define EGL_EGL_PROTOTYPES 0
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES/gl.h>
#include <dlfcn.h>

using namespace m3gtest;

namespace {

const int W = 16, H = 16;

/* The EGL and GL calls the "VM" makes. */
struct Egl {
    void *lib = nullptr;
    PFNEGLGETPROCADDRESSPROC GetProcAddress = nullptr;
    PFNEGLQUERYSTRINGPROC QueryString = nullptr;
    PFNEGLGETDISPLAYPROC GetDisplay = nullptr;
    PFNEGLINITIALIZEPROC Initialize = nullptr;
    PFNEGLTERMINATEPROC Terminate = nullptr;
    PFNEGLCHOOSECONFIGPROC ChooseConfig = nullptr;
    PFNEGLBINDAPIPROC BindAPI = nullptr;
    PFNEGLCREATECONTEXTPROC CreateContext = nullptr;
    PFNEGLDESTROYCONTEXTPROC DestroyContext = nullptr;
    PFNEGLCREATEPBUFFERSURFACEPROC CreatePbufferSurface = nullptr;
    PFNEGLDESTROYSURFACEPROC DestroySurface = nullptr;
    PFNEGLMAKECURRENTPROC MakeCurrent = nullptr;
    PFNEGLGETCURRENTCONTEXTPROC GetCurrentContext = nullptr;
    PFNEGLGETCURRENTSURFACEPROC GetCurrentSurface = nullptr;
    PFNEGLQUERYSURFACEPROC QuerySurface = nullptr;
    void(GL_APIENTRY *ClearColor)(GLclampf, GLclampf, GLclampf, GLclampf) = nullptr;
    void(GL_APIENTRY *Clear)(GLbitfield) = nullptr;
    void(GL_APIENTRY *Disable)(GLenum) = nullptr;
    void(GL_APIENTRY *Enable)(GLenum) = nullptr;
    void(GL_APIENTRY *BlendFunc)(GLenum, GLenum) = nullptr;
    void(GL_APIENTRY *Viewport)(GLint, GLint, GLsizei, GLsizei) = nullptr;
    void(GL_APIENTRY *DepthFunc)(GLenum) = nullptr;
    void(GL_APIENTRY *MatrixMode)(GLenum) = nullptr;
    void(GL_APIENTRY *Scalef)(GLfloat, GLfloat, GLfloat) = nullptr;
    void(GL_APIENTRY *ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum,
                                  GLvoid *) = nullptr;

    template <typename F> bool sym(F &f, const char *name) {
        f = reinterpret_cast<F>(dlsym(lib, name));
        return f != nullptr;
    }
    template <typename F> bool proc(F &f, const char *name) {
        f = reinterpret_cast<F>(GetProcAddress(name));
        return f != nullptr;
    }
    bool load() {
        lib = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
        if (!lib) lib = dlopen("libEGL.so", RTLD_NOW | RTLD_LOCAL);
        return lib && sym(GetProcAddress, "eglGetProcAddress") &&
               sym(QueryString, "eglQueryString") && sym(GetDisplay, "eglGetDisplay") &&
               sym(Initialize, "eglInitialize") && sym(Terminate, "eglTerminate") &&
               sym(ChooseConfig, "eglChooseConfig") && sym(BindAPI, "eglBindAPI") &&
               sym(CreateContext, "eglCreateContext") &&
               sym(DestroyContext, "eglDestroyContext") &&
               sym(CreatePbufferSurface, "eglCreatePbufferSurface") &&
               sym(DestroySurface, "eglDestroySurface") && sym(MakeCurrent, "eglMakeCurrent") &&
               sym(GetCurrentContext, "eglGetCurrentContext") &&
               sym(GetCurrentSurface, "eglGetCurrentSurface") &&
               sym(QuerySurface, "eglQuerySurface") && proc(ClearColor, "glClearColor") &&
               proc(Clear, "glClear") && proc(Disable, "glDisable") &&
               proc(Enable, "glEnable") && proc(BlendFunc, "glBlendFunc") &&
               proc(Viewport, "glViewport") && proc(DepthFunc, "glDepthFunc") &&
               proc(MatrixMode, "glMatrixMode") && proc(Scalef, "glScalef") &&
               proc(ReadPixels, "glReadPixels");
    }
    /* Mesa's surfaceless platform when the library has it, else the default
     * display: the choice backend_egl.c makes. */
    EGLDisplay display() {
        const char *ext = QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (ext && strstr(ext, "EGL_MESA_platform_surfaceless")) {
            auto get = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
                GetProcAddress("eglGetPlatformDisplayEXT"));
            if (get) {
                EGLDisplay d = get(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
                if (d != EGL_NO_DISPLAY) return d;
            }
        }
        return GetDisplay(EGL_DEFAULT_DISPLAY);
    }
};

Ref<m3g_background> background(uint32_t argb) {
    Ref<m3g_background> b;
    EXPECT_EQ(m3g_background_create(b.out()), M3G_OK);
    m3g_background_set_color(b, argb);
    return b;
}

/* The quad (-0.5,-0.5)..(0.5,0.5) at z = 0, one strip, unlit (no
 * Material): drawn in its vertex buffer's default colour, modulated by
 * `texture` when it is not NULL. */
/* A texture of a 2 x 2 RGB image of one colour, 0x30A050, so the sampling
 * does not matter (MODULATE by a white colour keeps it); null on failure. */
Ref<m3g_texture2d> texture_30a050() {
    const uint8_t rgb[12] = {0x30, 0xA0, 0x50, 0x30, 0xA0, 0x50,
                             0x30, 0xA0, 0x50, 0x30, 0xA0, 0x50};
    Ref<m3g_image2d> img;
    Ref<m3g_texture2d> tex;
    EXPECT_EQ(m3g_image2d_create_from_pixels(M3G_RGB, 2, 2, rgb, 12, img.out()), M3G_OK);
    if (img)
        EXPECT_EQ(m3g_texture2d_create(img, tex.out()), M3G_OK);
    return tex;
}

Ref<m3g_mesh> quad_mesh(uint32_t color, m3g_texture2d *texture = nullptr) {
    Ref<m3g_vertex_buffer> vb;
    EXPECT_EQ(m3g_vertex_buffer_create(vb.out()), M3G_OK);
    Ref<m3g_vertex_array> pos = shorts(3, {-1, -1, 0, 1, -1, 0, -1, 1, 0, 1, 1, 0});
    float bias[3] = {0, 0, 0};
    EXPECT_EQ(m3g_vertex_buffer_set_positions(vb, pos, 0.5f, bias, 3), M3G_OK);
    m3g_vertex_buffer_set_default_color(vb, color);
    Ref<m3g_vertex_array> tc = shorts(2, {0, 1, 1, 1, 0, 0, 1, 0});
    EXPECT_EQ(m3g_vertex_buffer_set_tex_coords(vb, 0, tc, 1.0f, nullptr, 0), M3G_OK);
    Ref<m3g_triangle_strip_array> t;
    int32_t len[1] = {4};
    EXPECT_EQ(m3g_triangle_strip_array_create_implicit(0, len, 1, t.out()), M3G_OK);
    Ref<m3g_appearance> ap;
    EXPECT_EQ(m3g_appearance_create(ap.out()), M3G_OK);
    if (texture) {
        EXPECT_EQ(m3g_appearance_set_texture(ap, 0, texture), M3G_OK);
    }
    m3g_index_buffer *ibs[1] = {M3G_INDEX_BUFFER(t.get())};
    m3g_appearance *aps[1] = {ap};
    Ref<m3g_mesh> m;
    EXPECT_EQ(m3g_mesh_create(vb, ibs, 1, aps, 1, m.out()), M3G_OK);
    return m;
}

class EglTargetTest : public M3GTest {
protected:
    void SetUp() override {
        M3GTest::SetUp();
        /* The VM's EGL first: its display is initialised before the
         * engine's, as on a device where the VM owns EGL. */
        bool vm = egl.load();
        if (vm) {
            dpy = egl.display();
            vm = dpy != EGL_NO_DISPLAY && egl.Initialize(dpy, nullptr, nullptr);
        }
        if (vm) {
            const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_ES_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                                      EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 16,
                                      EGL_NONE};
            EGLint n = 0;
            vm = egl.ChooseConfig(dpy, attribs, &config, 1, &n) && n == 1;
        }
        if (vm) {
            const EGLint size[] = {EGL_WIDTH, W, EGL_HEIGHT, H, EGL_NONE};
            const EGLint es1[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
            surface = egl.CreatePbufferSurface(dpy, config, size);
            egl.BindAPI(EGL_OPENGL_ES_API);
            ctx = egl.CreateContext(dpy, config, EGL_NO_CONTEXT, es1);
            vm = surface != EGL_NO_SURFACE && ctx != EGL_NO_CONTEXT;
        }
        open_backend_or_skip(M3G_BACKEND_EGL, &g);
        if (!g) return;
        ASSERT_TRUE(vm) << "the engine's EGL backend starts, but the test's EGL setup failed";
        /* the whole surface green, so that what is not drawn shows */
        ASSERT_TRUE(egl.MakeCurrent(dpy, surface, surface, ctx));
        egl.ClearColor(0, 1, 0, 1);
        egl.Clear(GL_COLOR_BUFFER_BIT);
        ASSERT_TRUE(egl.MakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    }
    void TearDown() override {
        m3g_graphics3d_destroy(g);
        if (dpy != EGL_NO_DISPLAY) {
            egl.MakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (ctx != EGL_NO_CONTEXT) egl.DestroyContext(dpy, ctx);
            if (surface != EGL_NO_SURFACE) egl.DestroySurface(dpy, surface);
            egl.Terminate(dpy);
        }
        M3GTest::TearDown();
    }
    m3g_egl_target target(bool own_context) const {
        m3g_egl_target t;
        t.display = dpy;
        t.surface = surface;
        t.context = own_context ? ctx : EGL_NO_CONTEXT;
        t.width = W;
        t.height = H;
        t.clip_x = t.clip_y = 0;
        t.clip_width = W;
        t.clip_height = H;
        t.origin_x = t.origin_y = 0;
        return t;
    }
    /* The surface's pixels, read on the test's own context, as 0xAARRGGBB
     * with row 0 at the top (GL's rows are bottom up). */
    std::vector<uint32_t> read_surface() {
        std::vector<uint8_t> rgba(W * H * 4);
        EXPECT_TRUE(egl.MakeCurrent(dpy, surface, surface, ctx));
        egl.Disable(GL_SCISSOR_TEST); /* the engine leaves its scissor box set */
        egl.ReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        egl.MakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        std::vector<uint32_t> px(W * H);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                const uint8_t *p = &rgba[((H - 1 - y) * W + x) * 4];
                px[y * W + x] = (uint32_t)p[3] << 24 | (uint32_t)p[0] << 16 |
                                (uint32_t)p[1] << 8 | p[2];
            }
        return px;
    }
    /* The test's context and surface are still the thread's current ones. */
    void expect_current_is_callers(const char *after) {
        EXPECT_EQ(egl.GetCurrentContext(), ctx) << after;
        EXPECT_EQ(egl.GetCurrentSurface(EGL_DRAW), surface) << after;
        EXPECT_EQ(egl.GetCurrentSurface(EGL_READ), surface) << after;
    }
    void expect_nothing_current(const char *after) {
        EXPECT_EQ(egl.GetCurrentContext(), EGL_NO_CONTEXT) << after;
        EXPECT_EQ(egl.GetCurrentSurface(EGL_DRAW), EGL_NO_SURFACE) << after;
    }
    /* A parallel camera at z = 5 (height 2, aspect 1: x and y in [-1, 1]
     * fill the viewport), set on g; the caller keeps it alive. */
    Ref<m3g_camera> set_camera() {
        Ref<m3g_camera> cam;
        EXPECT_EQ(m3g_camera_create(cam.out()), M3G_OK);
        if (!cam)
            return cam;
        EXPECT_EQ(m3g_camera_set_parallel(cam, 2.0f, 1.0f, 1.0f, 10.0f), M3G_OK);
        m3g_transform at;
        m3g_transform_set_identity(&at);
        m3g_transform_post_translate(&at, 0, 0, 5);
        EXPECT_EQ(m3g_graphics3d_set_camera(g, cam, &at), M3G_OK);
        return cam;
    }

    /* Binds t, clears with bg and draws the quad in `quad` seen by
     * set_camera()'s camera; check() after each call. */
    template <typename Check>
    void draw(const m3g_egl_target &t, uint32_t bg, uint32_t quad, Check check,
              m3g_texture2d *texture = nullptr) {
        Ref<m3g_background> b = background(bg);
        Ref<m3g_mesh> mesh = quad_mesh(quad, texture);
        Ref<m3g_camera> cam = set_camera();
        ASSERT_FALSE(HasFailure());
        ASSERT_EQ(m3g_graphics3d_bind_egl_surface(g, &t, 1, 0), M3G_OK);
        check("bind");
        ASSERT_EQ(m3g_graphics3d_clear(g, b), M3G_OK);
        check("clear");
        ASSERT_EQ(m3g_graphics3d_render_node(g, m3g_as_node((m3g_object *)mesh.get()), nullptr),
                  M3G_OK);
        check("render_node");
        ASSERT_EQ(m3g_graphics3d_release_target(g), M3G_OK);
        check("release_target");
        m3g_graphics3d_set_camera(g, nullptr, nullptr);
    }
    /* Full-viewport quad of half the view volume: pixel centres x + 0.5 map
     * to x_ndc = (x + 0.5) / 8 - 1, inside [-0.5, 0.5) for x = 4..11 (no
     * centre on an edge); the same for y. */
    static bool in_quad(int x, int y) { return x >= 4 && x <= 11 && y >= 4 && y <= 11; }

    /* The surface read back: `quad` on pixels 4..11 both ways, `background` elsewhere. */
    void expect_quad(uint32_t background, uint32_t quad, const char *what = "") {
        std::vector<uint32_t> px = read_surface();
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                ASSERT_EQ(px[y * W + x], in_quad(x, y) ? quad : background)
                    << x << "," << y << what;
    }

    Egl egl;
    EGLDisplay dpy = EGL_NO_DISPLAY;
    EGLConfig config = nullptr;
    EGLSurface surface = EGL_NO_SURFACE;
    EGLContext ctx = EGL_NO_CONTEXT;
    m3g_graphics3d *g = nullptr;
};

TEST_F(EglTargetTest, DrawsWithTheCallersContextAndKeepsItCurrent) {
    /* the VM has its context current on its surface, as before a frame */
    ASSERT_TRUE(egl.MakeCurrent(dpy, surface, surface, ctx));
    draw(target(true), 0xFF204080u, 0xFFC03010u,
         [&](const char *after) { expect_current_is_callers(after); });
    ASSERT_TRUE(egl.MakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    expect_quad(0xFF204080u, 0xFFC03010u);
}

TEST_F(EglTargetTest, DrawsWithAContextOfItsOwnWhenGivenNone) {
    /* nothing current before: nothing current after each call */
    expect_nothing_current("setup");
    draw(target(false), 0xFF102030u, 0xFF80FF00u,
         [&](const char *after) { expect_nothing_current(after); });
    expect_quad(0xFF102030u, 0xFF80FF00u);
}

TEST_F(EglTargetTest, TexturesAreUploadedIntoEachBindingsContext) {
    Ref<m3g_texture2d> tex = texture_30a050();
    ASSERT_TRUE(tex);
    /* first into the engine's own pbuffer (a pixel target): the texture is
     * in the engine's context's cache then, and that name means nothing in
     * the contexts below */
    {
        std::vector<uint32_t> px(W * H, 0);
        Ref<m3g_mesh> mesh = quad_mesh(0xFFFFFFFFu, tex);
        Ref<m3g_camera> cam = set_camera();
        ASSERT_FALSE(HasFailure());
        ASSERT_EQ(m3g_graphics3d_bind_pixels(g, px.data(), W, H, W, 0, 0, W, H, 1, 0), M3G_OK);
        ASSERT_EQ(m3g_graphics3d_render_node(g, m3g_as_node((m3g_object *)mesh.get()), nullptr),
                  M3G_OK);
        ASSERT_EQ(m3g_graphics3d_release_target(g), M3G_OK);
        ASSERT_EQ(px[8 * W + 8], 0xFF30A050u);
        m3g_graphics3d_set_camera(g, nullptr, nullptr);
        /* tex still holds the image: release kept it in the
         * engine's context's cache */
    }
    /* the VM's context, then one of the engine's: each binding uploads the
     * texture into its own context */
    for (bool own : {true, false}) {
        draw(target(own), 0xFF000000u, 0xFFFFFFFFu, [](const char *) {}, tex);
        expect_quad(0xFF000000u, 0xFF30A050u, own ? " (VM's context)" : " (engine's context)");
    }
}

/* The VM draws with its own context between two of the engine's calls in
 * one binding, and leaves its state changed: blending that keeps the
 * destination, a 1 x 1 viewport, a depth test that always fails, a scaled
 * modelview matrix. The engine's state shadow cannot know: each call sets
 * again what it needs, and the second quad is drawn as if alone. */
TEST_F(EglTargetTest, StateTheCallerSetsBetweenCallsIsSetAgain) {
    Ref<m3g_texture2d> tex = texture_30a050();
    ASSERT_TRUE(tex);
    Ref<m3g_mesh> red = quad_mesh(0xFFFF0000u), textured = quad_mesh(0xFFFFFFFFu, tex);
    Ref<m3g_background> bg = background(0xFF000000u);
    Ref<m3g_camera> cam = set_camera();
    ASSERT_FALSE(HasFailure());
    m3g_egl_target t = target(true);
    ASSERT_TRUE(egl.MakeCurrent(dpy, surface, surface, ctx));
    ASSERT_EQ(m3g_graphics3d_bind_egl_surface(g, &t, 1, 0), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_clear(g, bg), M3G_OK);
    /* the red quad, then the same quad textured over it (the depth test is
     * LEQUAL: equal depth passes) */
    ASSERT_EQ(m3g_graphics3d_render_node(g, m3g_as_node((m3g_object *)red.get()), nullptr),
              M3G_OK);
    egl.Enable(GL_BLEND);
    egl.BlendFunc(GL_ZERO, GL_ONE);
    egl.Viewport(0, 0, 1, 1);
    egl.DepthFunc(GL_NEVER);
    egl.MatrixMode(GL_MODELVIEW);
    egl.Scalef(0.25f, 0.25f, 1.0f);
    ASSERT_EQ(m3g_graphics3d_render_node(g, m3g_as_node((m3g_object *)textured.get()), nullptr),
              M3G_OK);
    ASSERT_EQ(m3g_graphics3d_release_target(g), M3G_OK);
    m3g_graphics3d_set_camera(g, nullptr, nullptr);
    ASSERT_TRUE(egl.MakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    /* MODULATE by the white default colour keeps the texture's colour */
    expect_quad(0xFF000000u, 0xFF30A050u);
}

TEST_F(EglTargetTest, DestroyWhileBoundReleasesEverything) {
    /* the counting allocator (TearDown) sees every block returned */
    m3g_egl_target t = target(false);
    Ref<m3g_background> blue = background(0xFF0000FFu);
    ASSERT_EQ(m3g_graphics3d_bind_egl_surface(g, &t, 1, 0), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_clear(g, blue), M3G_OK);
    m3g_graphics3d_destroy(g);
    g = nullptr;
    expect_nothing_current("destroy");
}

TEST_F(EglTargetTest, ClipSmallerThanTheSurfaceLeavesTheOutsideUntouched) {
    m3g_egl_target t = target(true);
    /* clip x 3..8, y 2..6 (rows top down); origin (1, 1) */
    t.clip_x = 3;
    t.clip_y = 2;
    t.clip_width = 6;
    t.clip_height = 5;
    t.origin_x = t.origin_y = 1;
    Ref<m3g_background> blue = background(0xFF0000FFu), red = background(0xFFFF0000u);
    ASSERT_EQ(m3g_graphics3d_bind_egl_surface(g, &t, 1, 0), M3G_OK);
    /* the viewport is the clip, reported from the origin: (3 - 1, 2 - 1) */
    EXPECT_EQ(m3g_graphics3d_get_viewport_x(g), 2);
    EXPECT_EQ(m3g_graphics3d_get_viewport_y(g), 1);
    EXPECT_EQ(m3g_graphics3d_get_viewport_width(g), 6);
    EXPECT_EQ(m3g_graphics3d_get_viewport_height(g), 5);
    ASSERT_EQ(m3g_graphics3d_clear(g, blue), M3G_OK);
    /* a viewport over the whole surface, (-1, -1) from the origin: the clear
     * still stays inside the clip, here its left 4 columns (x 3..6), as the
     * viewport now starts at target (0, 0) and is 7 wide */
    ASSERT_EQ(m3g_graphics3d_set_viewport(g, -1, -1, 7, H), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_clear(g, red), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_release_target(g), M3G_OK);
    std::vector<uint32_t> px = read_surface();
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            bool clip = x >= 3 && x <= 8 && y >= 2 && y <= 6;
            uint32_t want = !clip ? 0xFF00FF00u : x <= 6 ? 0xFFFF0000u : 0xFF0000FFu;
            ASSERT_EQ(px[y * W + x], want) << x << "," << y;
        }
}

TEST_F(EglTargetTest, EmptyClipDrawsNothing) {
    m3g_egl_target t = target(true);
    t.clip_x = 20; /* off the surface */
    Ref<m3g_background> blue = background(0xFF0000FFu);
    ASSERT_EQ(m3g_graphics3d_bind_egl_surface(g, &t, 1, 0), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_clear(g, blue), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_release_target(g), M3G_OK);
    for (uint32_t p : read_surface()) ASSERT_EQ(p, 0xFF00FF00u);
}

TEST_F(EglTargetTest, BadArgumentsAreRefusedAndNothingIsBound) {
    m3g_egl_target t = target(true);
    EXPECT_EQ(m3g_graphics3d_bind_egl_surface(g, nullptr, 1, 0), M3G_NULL_POINTER);
    t.display = nullptr;
    EXPECT_EQ(m3g_graphics3d_bind_egl_surface(g, &t, 1, 0), M3G_INVALID_VALUE);
    t = target(true);
    t.surface = nullptr;
    EXPECT_EQ(m3g_graphics3d_bind_egl_surface(g, &t, 1, 0), M3G_INVALID_VALUE);
    t = target(true);
    t.width = W + 1; /* not the surface's size */
    EXPECT_EQ(m3g_graphics3d_bind_egl_surface(g, &t, 1, 0), M3G_INVALID_VALUE);
    t = target(true);
    t.height = 0;
    EXPECT_EQ(m3g_graphics3d_bind_egl_surface(g, &t, 1, 0), M3G_INVALID_VALUE);
    t = target(true);
    EXPECT_EQ(m3g_graphics3d_bind_egl_surface(g, &t, 1, 1), M3G_INVALID_VALUE); /* hint 1 */
    EXPECT_EQ(m3g_graphics3d_has_target(g), 0);
    EXPECT_EQ(m3g_graphics3d_clear(g, nullptr), M3G_INVALID_OPERATION);
}

TEST_F(EglTargetTest, RefusalsGiveTheirReasons) {
    struct {
        void (*fault)(m3g_egl_target &);
        int hints;
        m3g_status status;
        m3g_reason reason;
    } cases[] = {
        {[](m3g_egl_target &t) { t.display = nullptr; }, 0, M3G_INVALID_VALUE,
         M3G_REASON_TARGET_EGL_HANDLES},
        {[](m3g_egl_target &t) { t.surface = nullptr; }, 0, M3G_INVALID_VALUE,
         M3G_REASON_TARGET_EGL_HANDLES},
        {[](m3g_egl_target &) {}, 1, M3G_INVALID_VALUE, M3G_REASON_TARGET_HINTS},
        {[](m3g_egl_target &t) { t.width = 0; }, 0, M3G_INVALID_VALUE, M3G_REASON_TARGET_SIZE},
        {[](m3g_egl_target &t) { t.height = -1; }, 0, M3G_INVALID_VALUE, M3G_REASON_TARGET_SIZE},
    };
    for (auto &c : cases) {
        m3g_egl_target t = target(true);
        c.fault(t);
        m3g_reason why = M3G_REASON_NONE;
        EXPECT_EQ(m3g_graphics3d_bind_egl_surface_ex(g, &t, 1, c.hints, &why), c.status);
        EXPECT_EQ(why, c.reason) << m3g_reason_string(why);
        EXPECT_EQ(m3g_graphics3d_has_target(g), 0);
    }
    m3g_reason why = M3G_REASON_NONE;
    EXPECT_EQ(m3g_graphics3d_bind_egl_surface_ex(g, nullptr, 1, 0, &why), M3G_NULL_POINTER);
    EXPECT_EQ(why, M3G_REASON_TARGET_NULL);
    m3g_egl_target t = target(true);
    ASSERT_EQ(m3g_graphics3d_bind_egl_surface_ex(g, &t, 1, 0, &why), M3G_OK);
    EXPECT_EQ(why, M3G_REASON_NONE);
    EXPECT_EQ(m3g_graphics3d_bind_egl_surface_ex(g, &t, 1, 0, &why), M3G_INVALID_OPERATION);
    EXPECT_EQ(why, M3G_REASON_TARGET_BOUND);
    EXPECT_EQ(m3g_graphics3d_release_target(g), M3G_OK);
}

TEST_F(EglTargetTest, SecondBindIsRefusedAndTheFirstStaysBound) {
    m3g_egl_target t = target(true);
    ASSERT_EQ(m3g_graphics3d_bind_egl_surface(g, &t, 1, M3G_DITHER), M3G_OK);
    EXPECT_EQ(m3g_graphics3d_bind_egl_surface(g, &t, 0, 0), M3G_INVALID_OPERATION);
    uint32_t px[4];
    EXPECT_EQ(m3g_graphics3d_bind_pixels(g, px, 2, 2, 2, 0, 0, 2, 2, 1, 0),
              M3G_INVALID_OPERATION);
    EXPECT_EQ(m3g_graphics3d_has_target(g), 1);
    EXPECT_EQ(m3g_graphics3d_get_hints(g), M3G_DITHER);
    EXPECT_EQ(m3g_graphics3d_release_target(g), M3G_OK);
    /* and an EGL surface after a pixel target, and the other way round */
    ASSERT_EQ(m3g_graphics3d_bind_pixels(g, px, 2, 2, 2, 0, 0, 2, 2, 1, 0), M3G_OK);
    EXPECT_EQ(m3g_graphics3d_bind_egl_surface(g, &t, 1, 0), M3G_INVALID_OPERATION);
    EXPECT_EQ(m3g_graphics3d_release_target(g), M3G_OK);
}

TEST_F(EglTargetTest, OwnTargetsStillWorkAfterAnEglSurface) {
    /* the engine's pbuffer and texture cache come back after release */
    m3g_egl_target t = target(false);
    Ref<m3g_background> blue = background(0xFF0000FFu);
    ASSERT_EQ(m3g_graphics3d_bind_egl_surface(g, &t, 1, 0), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_clear(g, blue), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_release_target(g), M3G_OK);
    uint32_t px[4] = {0, 0, 0, 0};
    ASSERT_EQ(m3g_graphics3d_bind_pixels(g, px, 2, 2, 2, 0, 0, 2, 2, 1, 0), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_clear(g, blue), M3G_OK);
    ASSERT_EQ(m3g_graphics3d_release_target(g), M3G_OK);
    for (uint32_t p : px) EXPECT_EQ(p, 0xFF0000FFu);
}

TEST_F(EglTargetTest, DestroyKeepsTheCallersDisplayUsable) {
    /* the VM initialised the display before the engine: destroying the
     * engine's context must not terminate it */
    m3g_graphics3d_destroy(g);
    g = nullptr;
    EGLint w = 0;
    EXPECT_TRUE(egl.QuerySurface(dpy, surface, EGL_WIDTH, &w));
    EXPECT_EQ(w, W);
    EXPECT_EQ(read_surface()[0], 0xFF00FF00u);
}

/* An OSMesa context cannot draw into an EGL surface. */
class EglTargetOnOsmesaTest : public M3GTest {
protected:
    void SetUp() override {
        M3GTest::SetUp();
        open_backend_or_skip(M3G_BACKEND_OSMESA, &g);
    }
    void TearDown() override {
        m3g_graphics3d_destroy(g);
        M3GTest::TearDown();
    }
    m3g_graphics3d *g = nullptr;
};

TEST_F(EglTargetOnOsmesaTest, BindIsAnInvalidOperation) {
    int dummy_display = 0, dummy_surface = 0; /* never dereferenced: refused first */
    m3g_egl_target t = {&dummy_display, &dummy_surface, nullptr, W, H, 0, 0, W, H, 0, 0};
    EXPECT_EQ(m3g_graphics3d_bind_egl_surface(g, &t, 1, 0), M3G_INVALID_OPERATION);
    EXPECT_EQ(m3g_graphics3d_has_target(g), 0);
    m3g_reason why = M3G_REASON_NONE;
    EXPECT_EQ(m3g_graphics3d_bind_egl_surface_ex(g, &t, 1, 0, &why), M3G_INVALID_OPERATION);
    EXPECT_EQ(why, M3G_REASON_TARGET_NO_EGL);
}

} // namespace
