/*
 * m3g_render_test_util.h - what the rendering tests share: backend names
 * and the rule for a backend that does not start on this machine. It
 * skips, unless the environment variable M3G_REQUIRE_BACKENDS names it
 * ("osmesa,egl", set by scripts/test.sh): then it fails. Include instead of
 * m3g_geometry_test_util.h.
 */
#ifndef M3G_RENDER_TEST_UTIL_H
#define M3G_RENDER_TEST_UTIL_H

#include "m3g_geometry_test_util.h"

namespace m3gtest {

inline const char *backend_name(m3g_backend b) {
    return b == M3G_BACKEND_OSMESA ? "osmesa" : "egl";
}

/*
 * *g <- a new context on backend b. When it cannot be made, the current
 * test fails (the backend is required) or is skipped; called from SetUp,
 * the test body then does not run, and *g stays NULL.
 */
inline void open_backend_or_skip(m3g_backend b, m3g_graphics3d **g) {
    m3g_status st = m3g_graphics3d_create(b, g);
    if (st == M3G_OK) return;
    const char *env = std::getenv("M3G_REQUIRE_BACKENDS");
    if (env && std::string(env).find(backend_name(b)) != std::string::npos)
        FAIL() << backend_name(b) << " backend required but not available: "
               << m3g_status_string(st);
    GTEST_SKIP() << backend_name(b) << " backend not available here";
}

} // namespace m3gtest

#endif
