/*
 * A build without the loader (M3G_WITH_LOADER=OFF): include/m3g/loader.h is
 * still there; every load fails with M3G_IO naming the missing feature,
 * returns nothing, and the calls every build has still work (built only in
 * such a build).
 */
#include "m3g_test_util.h"

using namespace m3gtest;

static const char k_absent[] = "the .m3g loader is not built into this library (M3G_WITH_LOADER=OFF)";

TEST_F(M3GTest, LoaderIsAbsent) {
    m3g_object **roots = (m3g_object **)1;
    int n = 7;
    char err[128] = "x";
    EXPECT_EQ(m3g_loader_load((const uint8_t *)"\xABJSR184", 7, nullptr, &roots, &n, err, sizeof err),
              M3G_IO);
    EXPECT_EQ(roots, nullptr);
    EXPECT_EQ(n, 0);
    EXPECT_STREQ(err, k_absent);
    roots = (m3g_object **)1;
    n = 7;
    err[0] = 0;
    EXPECT_EQ(m3g_loader_load_file("x.m3g", nullptr, &roots, &n, err, sizeof err), M3G_IO);
    EXPECT_EQ(roots, nullptr);
    EXPECT_EQ(n, 0);
    EXPECT_STREQ(err, k_absent);
    /* the message is cut to the buffer, never overrun */
    char small[8];
    EXPECT_EQ(m3g_loader_load_file("x.m3g", nullptr, &roots, &n, small, sizeof small), M3G_IO);
    EXPECT_STREQ(small, "the .m3");
}

TEST_F(M3GTest, LoaderAbsentNullResults) {
    int n;
    m3g_object **roots;
    EXPECT_EQ(m3g_loader_load(nullptr, 0, nullptr, nullptr, &n, nullptr, 0), M3G_NULL_POINTER);
    EXPECT_EQ(m3g_loader_load_file("x.m3g", nullptr, &roots, nullptr, nullptr, 0), M3G_NULL_POINTER);
}

TEST_F(M3GTest, LoaderAbsentKeepsOptions) {
    m3g_loader_options o;
    m3g_loader_options_init(&o);
    EXPECT_EQ(o.resolve, nullptr);
    EXPECT_EQ(o.allocation_limit, M3G_LOADER_DEFAULT_ALLOCATION_LIMIT);
    EXPECT_EQ(o.max_depth, M3G_LOADER_DEFAULT_MAX_DEPTH);
    m3g_loader_free_roots(nullptr, 0);
}
