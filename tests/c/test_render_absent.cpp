/*
 * A build without the renderer (M3G_WITH_RENDER=OFF): include/m3g/graphics3d.h
 * is still there; no context can be created (M3G_INVALID_OPERATION, the
 * reason naming the missing feature), no backend is built, and the limits
 * Graphics3D.getProperties reports are those of the full build (built only
 * in such a build).
 */
#include "m3g_test_util.h"

using namespace m3gtest;

TEST_F(M3GTest, RendererIsAbsent) {
    const m3g_backend all[] = {M3G_BACKEND_DEFAULT, M3G_BACKEND_OSMESA, M3G_BACKEND_EGL};
    for (m3g_backend b : all) {
        m3g_graphics3d *g = (m3g_graphics3d *)1;
        char why[128] = "x";
        EXPECT_EQ(m3g_graphics3d_create_reason(b, &g, why, sizeof why), M3G_INVALID_OPERATION);
        EXPECT_EQ(g, nullptr);
        EXPECT_STREQ(why, "the renderer is not built into this library (M3G_WITH_RENDER=OFF)");
        g = (m3g_graphics3d *)1;
        EXPECT_EQ(m3g_graphics3d_create(b, &g), M3G_INVALID_OPERATION);
        EXPECT_EQ(g, nullptr);
        EXPECT_EQ(m3g_backend_is_built(b), 0);
    }
    EXPECT_STREQ(m3g_backend_name(M3G_BACKEND_EGL), "egl");
    EXPECT_STREQ(m3g_backend_name(M3G_BACKEND_OSMESA), "osmesa");
}

TEST_F(M3GTest, RendererAbsentArgumentErrors) {
    m3g_graphics3d *g = (m3g_graphics3d *)1;
    char why[64] = "x";
    EXPECT_EQ(m3g_graphics3d_create_reason(M3G_BACKEND_EGL, nullptr, why, sizeof why),
              M3G_NULL_POINTER);
    EXPECT_EQ(m3g_graphics3d_create_reason((m3g_backend)7, &g, why, sizeof why), M3G_INVALID_VALUE);
    EXPECT_EQ(g, nullptr);
    EXPECT_STREQ(why, "");
    m3g_graphics3d_destroy(nullptr);
}

TEST_F(M3GTest, RendererAbsentProperties) {
    /* the limits graphics3d.h and the other headers state */
    m3g_graphics3d_properties p;
    memset(&p, 0x5a, sizeof p);
    m3g_graphics3d_get_properties(&p);
    EXPECT_EQ(p.max_lights, 8);
    EXPECT_EQ(p.max_viewport_dimension, 4096);
    EXPECT_EQ(p.max_texture_dimension, M3G_MAX_TEXTURE_DIMENSION);
    EXPECT_EQ(p.num_texture_units, 2);
    EXPECT_EQ(p.max_transforms_per_vertex, 4);
    EXPECT_EQ(p.support_antialiasing, 0);
    EXPECT_EQ(p.support_local_camera_lighting, 0);
}
