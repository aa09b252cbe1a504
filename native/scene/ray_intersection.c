/* ray_intersection.c - RayIntersection: the result record of Group.pick. */
#include "nodes_internal.h"

void m3g_ray_intersection_init(m3g_ray_intersection *ri)
{
    memset(ri, 0, sizeof *ri);
    ri->normal[2] = 1.0f;
    ri->ray[5] = 1.0f;
}

m3g_node *m3g_ray_intersection_get_intersected(const m3g_ray_intersection *ri)
{
    return ri->intersected;
}

float m3g_ray_intersection_get_distance(const m3g_ray_intersection *ri)
{
    return ri->distance;
}

int m3g_ray_intersection_get_submesh_index(const m3g_ray_intersection *ri)
{
    return ri->submesh_index;
}

static m3g_status texture_coordinate(const float *v, int index, float *out)
{
    if (!out)
        return M3G_NULL_POINTER;
    if (index < 0 || index >= M3G_NUM_TEXTURE_UNITS)
        return M3G_INVALID_INDEX;
    *out = v[index];
    return M3G_OK;
}

m3g_status m3g_ray_intersection_get_texture_s(const m3g_ray_intersection *ri, int index, float *s)
{
    return texture_coordinate(ri->s, index, s);
}

m3g_status m3g_ray_intersection_get_texture_t(const m3g_ray_intersection *ri, int index, float *t)
{
    return texture_coordinate(ri->t, index, t);
}

float m3g_ray_intersection_get_normal_x(const m3g_ray_intersection *ri)
{
    return ri->normal[0];
}

float m3g_ray_intersection_get_normal_y(const m3g_ray_intersection *ri)
{
    return ri->normal[1];
}

float m3g_ray_intersection_get_normal_z(const m3g_ray_intersection *ri)
{
    return ri->normal[2];
}

m3g_status m3g_ray_intersection_get_ray(const m3g_ray_intersection *ri, float *ray, int count)
{
    if (!ray)
        return M3G_NULL_POINTER;
    if (count < 6)
        return M3G_INVALID_VALUE;
    memcpy(ray, ri->ray, sizeof ri->ray);
    return M3G_OK;
}
