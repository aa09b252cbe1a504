/* version.c - the library's version at run time (m3g_version.h). */
#include <m3g/m3g_version.h>

#define M3G_STR_(x) #x
#define M3G_STR(x) M3G_STR_(x)

uint32_t m3g_library_version(void)
{
    return M3G_LIB_VERSION;
}

const char *m3g_library_version_string(void)
{
    return M3G_STR(M3G_LIB_VERSION_MAJOR) "." M3G_STR(M3G_LIB_VERSION_MINOR) "." M3G_STR(
        M3G_LIB_VERSION_PATCH);
}
