/*
 * A build without the glTF importer (M3G_WITH_GLTF=OFF, the small ARM
 * builds): include/m3g/gltf.h is still there and every import fails with
 * M3G_IO naming the missing feature (built only in such a build).
 */
#include "m3g_test_util.h"

using namespace m3gtest;

TEST_F(M3GTest, GltfImportIsAbsent) {
    EXPECT_EQ(m3g_gltf_available(), 0);
    m3g_object **roots = (m3g_object **)1;
    int n = 7;
    char err[128];
    m3g_gltf_summary s;
    EXPECT_EQ(m3g_gltf_import((const uint8_t *)"{}", 2, nullptr, &roots, &n, &s, err, sizeof err), M3G_IO);
    EXPECT_EQ(roots, nullptr);
    EXPECT_EQ(n, 0);
    EXPECT_STREQ(err, "glTF import is not built into this library (M3G_WITH_GLTF=OFF)");
    EXPECT_EQ(m3g_gltf_import_file("x.gltf", nullptr, &roots, &n, nullptr, err, sizeof err), M3G_IO);
    EXPECT_STREQ(err, "glTF import is not built into this library (M3G_WITH_GLTF=OFF)");
    m3g_gltf_options o;
    m3g_gltf_options_init(&o);
    EXPECT_EQ(o.active_animation, 0);
    EXPECT_EQ(o.loader.resolve, nullptr);
}
