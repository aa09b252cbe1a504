/* transform.c - Transform: a 4x4 matrix on cglm (column-major storage). */
#include "scene_internal.h"
#include <math.h>

void m3g_transform_set_identity(m3g_transform *t)
{
    glm_mat4_identity(M3G_MAT4(t));
}

void m3g_transform_set(m3g_transform *t, const m3g_transform *src)
{
    if (t != src)
        memcpy(t->m, src->m, sizeof t->m);
}

m3g_status m3g_transform_set_matrix(m3g_transform *t, const float *matrix, int count)
{
    int r, c;
    if (!matrix)
        return M3G_NULL_POINTER;
    if (count < 16)
        return M3G_INVALID_VALUE;
    for (r = 0; r < 4; r++)
        for (c = 0; c < 4; c++)
            t->m[4 * c + r] = matrix[4 * r + c];
    return M3G_OK;
}

m3g_status m3g_transform_get(const m3g_transform *t, float *matrix, int count)
{
    int r, c;
    if (!matrix)
        return M3G_NULL_POINTER;
    if (count < 16)
        return M3G_INVALID_VALUE;
    for (r = 0; r < 4; r++)
        for (c = 0; c < 4; c++)
            matrix[4 * r + c] = t->m[4 * c + r];
    return M3G_OK;
}

m3g_status m3g_transform_invert(m3g_transform *t)
{
    m3g_transform inv;
    float det = glm_mat4_det(M3G_MAT4(t));
    int i;
    if (det == 0.0f || !isfinite(det))
        return M3G_ARITHMETIC;
    glm_mat4_inv(M3G_MAT4(t), M3G_MAT4(&inv));
    for (i = 0; i < 16; i++)
        if (!isfinite(inv.m[i]))
            return M3G_ARITHMETIC;
    *t = inv;
    return M3G_OK;
}

void m3g_transform_transpose(m3g_transform *t)
{
    glm_mat4_transpose(M3G_MAT4(t));
}

void m3g_transform_post_multiply(m3g_transform *t, const m3g_transform *b)
{
    m3g_transform r;
    glm_mat4_mul(M3G_MAT4(t), M3G_CMAT4(b), M3G_MAT4(&r));
    *t = r;
}

void m3g_transform_post_scale(m3g_transform *t, float sx, float sy, float sz)
{
    vec3 s = {sx, sy, sz};
    glm_scale(M3G_MAT4(t), s);
}

void m3g_transform_post_translate(m3g_transform *t, float tx, float ty, float tz)
{
    vec3 v = {tx, ty, tz};
    glm_translate(M3G_MAT4(t), v);
}

m3g_status m3g_transform_post_rotate(m3g_transform *t, float angle, float ax, float ay, float az)
{
    vec3 axis = {ax, ay, az};
    if (angle == 0.0f)
        return M3G_OK;
    if (ax == 0.0f && ay == 0.0f && az == 0.0f)
        return M3G_INVALID_VALUE;
    glm_rotate(M3G_MAT4(t), glm_rad(angle), axis);
    return M3G_OK;
}

m3g_status m3g_transform_post_rotate_quat(m3g_transform *t, float qx, float qy, float qz, float qw)
{
    float q[4] = {qx, qy, qz, qw};
    m3g_transform r;
    if (qx == 0.0f && qy == 0.0f && qz == 0.0f && qw == 0.0f)
        return M3G_INVALID_VALUE;
    m3g_quat_normalize(q);
    glm_quat_rotate(M3G_MAT4(t), q, M3G_MAT4(&r));
    *t = r;
    return M3G_OK;
}

m3g_status m3g_transform_transform(const m3g_transform *t, float *v, int count)
{
    int i;
    if (!v)
        return M3G_NULL_POINTER;
    if (count % 4 != 0 || count < 0)
        return M3G_INVALID_VALUE;
    for (i = 0; i < count; i += 4) {
        vec4 in = {v[i], v[i + 1], v[i + 2], v[i + 3]}, out;
        glm_mat4_mulv(M3G_CMAT4(t), in, out);
        memcpy(v + i, out, sizeof out);
    }
    return M3G_OK;
}
