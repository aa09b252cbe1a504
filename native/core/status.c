/* status.c - status descriptions, the reason table (m3g_reasons.h) and small
 * numeric helpers shared by all layers. */
#include "m3g_internal.h"
#include <math.h>

/* The reason table (m3g_reasons.h), expanded once. */
typedef struct reason_row {
    m3g_status status;
    const char *message;
} reason_row;

#define REASON_ROW(name, status, message) {status, message},
static const reason_row reasons[M3G_REASON_COUNT] = {M3G_REASONS(REASON_ROW)};
#undef REASON_ROW

/* m3g_reason_of_status relies on the first rows being the statuses in order. */
_Static_assert(M3G_REASON_NONE == (int)M3G_OK && M3G_REASON_NO_MEMORY == (int)M3G_NO_MEMORY,
               "the plain reasons are the statuses in order");

const char *m3g_reason_string(m3g_reason reason)
{
    return (unsigned)reason < M3G_REASON_COUNT ? reasons[reason].message : "unknown reason";
}

m3g_status m3g_reason_status(m3g_reason reason)
{
    return (unsigned)reason < M3G_REASON_COUNT ? reasons[reason].status : M3G_INVALID_OPERATION;
}

m3g_reason m3g_reason_of_status(m3g_status status)
{
    return (unsigned)status <= (unsigned)M3G_NO_MEMORY ? (m3g_reason)status
                                                       : M3G_REASON_INVALID_OPERATION;
}

const char *m3g_status_string(m3g_status status)
{
    return (unsigned)status <= (unsigned)M3G_NO_MEMORY ? reasons[status].message
                                                       : "unknown status";
}

m3g_status m3g_fail(m3g_reason *why, m3g_reason reason)
{
    if (why)
        *why = reason;
    return m3g_reason_status(reason);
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
