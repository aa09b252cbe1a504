/* material.h - Material. (Declarations come with the scene-graph issue.) */
#ifndef M3G_MATERIAL_H
#define M3G_MATERIAL_H

#include "m3g_types.h"
#include "transform.h"

#ifdef __cplusplus
extern "C" {
#endif

#ifdef __cplusplus
}
#endif
#endif
