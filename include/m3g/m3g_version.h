/*
 * m3g_version.h - the library's own version (not the JSR 184 version, which
 * is M3G_VERSION_MAJOR/MINOR in m3g.h).
 *
 * CMakeLists.txt reads the three numbers below, so this header is the one
 * place the version is written. The shared library's soname carries
 * M3G_LIB_ABI_VERSION: it changes when the binary interface breaks.
 */
#ifndef M3G_VERSION_H
#define M3G_VERSION_H

#include "m3g_types.h"

#define M3G_LIB_VERSION_MAJOR 0
#define M3G_LIB_VERSION_MINOR 1
#define M3G_LIB_VERSION_PATCH 0
#define M3G_LIB_ABI_VERSION 0

/* MAJOR << 16 | MINOR << 8 | PATCH, comparable with m3g_library_version(). */
#define M3G_LIB_VERSION \
    ((M3G_LIB_VERSION_MAJOR << 16) | (M3G_LIB_VERSION_MINOR << 8) | M3G_LIB_VERSION_PATCH)

#ifdef __cplusplus
extern "C" {
#endif

/* The version of the library linked at run time, encoded as M3G_LIB_VERSION:
 * an application built against one version can check the one it runs with.
 * Never fails. */
M3G_API uint32_t m3g_library_version(void);

/* The same as "MAJOR.MINOR.PATCH", a static string the caller must not free.
 * Never fails. */
M3G_API const char *m3g_library_version_string(void);

#ifdef __cplusplus
}
#endif

#endif
