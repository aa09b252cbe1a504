// The library's version: the macros, the run-time calls, CMake's project
// version and the soname all say the same (m3g_version.h).
#include <gtest/gtest.h>
#include <m3g/m3g.h>
#include <cstdio>
#include <string>

TEST(Version, RunTimeMatchesTheHeader)
{
    EXPECT_EQ(m3g_library_version(), (uint32_t)((M3G_LIB_VERSION_MAJOR << 16) |
                                                (M3G_LIB_VERSION_MINOR << 8) |
                                                M3G_LIB_VERSION_PATCH));
    unsigned major = 99, minor = 99, patch = 99;
    char tail = 0;
    ASSERT_EQ(std::sscanf(m3g_library_version_string(), "%u.%u.%u%c", &major, &minor, &patch,
                          &tail),
              3)
        << m3g_library_version_string();
    EXPECT_EQ(major, (unsigned)M3G_LIB_VERSION_MAJOR);
    EXPECT_EQ(minor, (unsigned)M3G_LIB_VERSION_MINOR);
    EXPECT_EQ(patch, (unsigned)M3G_LIB_VERSION_PATCH);
}

TEST(Version, CMakeReadTheSameVersion)
{
    EXPECT_STREQ(m3g_library_version_string(), M3G_PROJECT_VERSION);
}

TEST(Version, SonameCarriesTheAbiVersion)
{
    // libm3g.so.<ABI> on ELF platforms.
    std::string soname = M3G_SONAME_FILE;
    std::string want = "libm3g.so." + std::to_string(M3G_LIB_ABI_VERSION);
    EXPECT_EQ(soname, want);
}

TEST(Version, NotTheSpecVersion)
{
    // m3g.h's M3G_VERSION_* is JSR 184's (1.1), a different number.
    EXPECT_EQ(M3G_VERSION_MAJOR, 1);
    EXPECT_EQ(M3G_VERSION_MINOR, 1);
}
