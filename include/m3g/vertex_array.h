/* vertex_array.h - VertexArray. (Declarations come with the scene-graph issue.) */
#ifndef M3G_VERTEX_ARRAY_H
#define M3G_VERTEX_ARRAY_H

#include "m3g_types.h"
#include "transform.h"

#ifdef __cplusplus
extern "C" {
#endif

#ifdef __cplusplus
}
#endif
#endif
