/*
 * A loader without PNG decoding (M3G_WITH_PNG=OFF, no libpng): a PNG file
 * is recognised and refused with M3G_IO, the message naming the missing
 * feature; .m3g files still load (built only in such a build).
 */
#include "m3g_test_util.h"

using namespace m3gtest;

TEST_F(M3GTest, PngIsAbsent) {
    /* the 8-byte PNG signature, then an IHDR chunk's start: enough for the
     * loader to take it for a PNG */
    static const uint8_t png[] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A,
                                  0, 0, 0, 13, 'I', 'H', 'D', 'R'};
    m3g_object **roots = (m3g_object **)1;
    int n = 7;
    char err[256] = "";
    EXPECT_EQ(m3g_loader_load(png, sizeof png, nullptr, &roots, &n, err, sizeof err), M3G_IO);
    EXPECT_EQ(roots, nullptr);
    EXPECT_EQ(n, 0);
    EXPECT_NE(strstr(err, "PNG images are not built into this library (M3G_WITH_PNG=OFF)"), nullptr)
        << err;
}

TEST_F(M3GTest, PngAbsentStillLoadsM3g) {
    /* a real file without images */
    std::vector<uint8_t> bytes = read_bytes("simple.m3g");
    ASSERT_FALSE(bytes.empty());
    m3g_object **roots = nullptr;
    int n = 0;
    char err[256] = "";
    ASSERT_EQ(m3g_loader_load(bytes.data(), bytes.size(), nullptr, &roots, &n, err, sizeof err),
              M3G_OK)
        << err;
    EXPECT_GT(n, 0);
    m3g_loader_free_roots(roots, n);
}
