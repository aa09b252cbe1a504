/*
 * m3g_cglm.h - cglm for the core, from one place. cglm declares its
 * functions static inline with always_inline; in a build optimised for size
 * (MinSizeRel: M3G_OPTIMISE_SIZE) they are plain static inline, so the
 * compiler inlines them only where that is smaller (on ARMv5TE soft float
 * forcing them costs ~8 KB of code).
 */
#ifndef M3G_CGLM_H
#define M3G_CGLM_H

#include <cglm/common.h>
#if defined(M3G_OPTIMISE_SIZE) && !defined(_MSC_VER)
#undef CGLM_INLINE
#define CGLM_INLINE static inline
#endif
#include <cglm/cglm.h>

#endif
