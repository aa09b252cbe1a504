/* status.c - status descriptions and small numeric helpers shared by all layers. */
#include "m3g_internal.h"
#include <math.h>

const char *m3g_status_string(m3g_status status)
{
    switch (status) {
    case M3G_OK: return "ok";
    case M3G_INVALID_VALUE: return "invalid value";
    case M3G_INVALID_INDEX: return "index out of bounds";
    case M3G_INVALID_OPERATION: return "invalid operation";
    case M3G_NULL_POINTER: return "null pointer";
    case M3G_ARITHMETIC: return "arithmetic error";
    case M3G_IO: return "I/O error";
    case M3G_NO_MEMORY: return "out of memory";
    }
    return "unknown status";
}

void m3g_quat_normalize(float q[4])
{
    float n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if (!(n2 > 1e-12f) || !isfinite(n2)) {
        q[0] = q[1] = q[2] = 0.0f;
        q[3] = 1.0f;
    } else {
        float inv = 1.0f / sqrtf(n2);
        q[0] *= inv;
        q[1] *= inv;
        q[2] *= inv;
        q[3] *= inv;
    }
}
