/* polygon_mode.c - PolygonMode: culling, shading, winding, lighting flags. */
#include "appearance_internal.h"

const m3g_class m3g_class_polygon_mode = {
    .id = M3G_CLASS_POLYGON_MODE,
    .name = "PolygonMode",
    .base = &m3g_class_object3d,
    .size = sizeof(m3g_polygon_mode),
    /* no references, nothing animatable: the defaults (NULL) */
};

m3g_polygon_mode *m3g_as_polygon_mode(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_POLYGON_MODE) ? (m3g_polygon_mode *)obj : NULL;
}

m3g_status m3g_polygon_mode_create(m3g_polygon_mode **out)
{
    m3g_polygon_mode *pm;
    if (!out)
        return M3G_NULL_POINTER;
    pm = (m3g_polygon_mode *)m3g_object_new(&m3g_class_polygon_mode);
    *out = pm;
    if (!pm)
        return M3G_NO_MEMORY;
    pm->culling = M3G_CULL_BACK;
    pm->shading = M3G_SHADE_SMOOTH;
    pm->winding = M3G_WINDING_CCW;
    return M3G_OK;
}

m3g_status m3g_polygon_mode_set_culling(m3g_polygon_mode *pm, int mode)
{
    if (mode != M3G_CULL_BACK && mode != M3G_CULL_FRONT && mode != M3G_CULL_NONE)
        return M3G_INVALID_VALUE;
    pm->culling = mode;
    return M3G_OK;
}

int m3g_polygon_mode_get_culling(const m3g_polygon_mode *pm)
{
    return pm->culling;
}

m3g_status m3g_polygon_mode_set_shading(m3g_polygon_mode *pm, int mode)
{
    if (mode != M3G_SHADE_FLAT && mode != M3G_SHADE_SMOOTH)
        return M3G_INVALID_VALUE;
    pm->shading = mode;
    return M3G_OK;
}

int m3g_polygon_mode_get_shading(const m3g_polygon_mode *pm)
{
    return pm->shading;
}

m3g_status m3g_polygon_mode_set_winding(m3g_polygon_mode *pm, int mode)
{
    if (mode != M3G_WINDING_CCW && mode != M3G_WINDING_CW)
        return M3G_INVALID_VALUE;
    pm->winding = mode;
    return M3G_OK;
}

int m3g_polygon_mode_get_winding(const m3g_polygon_mode *pm)
{
    return pm->winding;
}

void m3g_polygon_mode_set_two_sided_lighting_enable(m3g_polygon_mode *pm, int enable)
{
    pm->two_sided_lighting = enable != 0;
}
int m3g_polygon_mode_is_two_sided_lighting_enabled(const m3g_polygon_mode *pm)
{
    return pm->two_sided_lighting;
}
void m3g_polygon_mode_set_local_camera_lighting_enable(m3g_polygon_mode *pm, int enable)
{
    pm->local_camera_lighting = enable != 0;
}
int m3g_polygon_mode_is_local_camera_lighting_enabled(const m3g_polygon_mode *pm)
{
    return pm->local_camera_lighting;
}
void m3g_polygon_mode_set_perspective_correction_enable(m3g_polygon_mode *pm, int enable)
{
    pm->perspective_correction = enable != 0;
}
int m3g_polygon_mode_is_perspective_correction_enabled(const m3g_polygon_mode *pm)
{
    return pm->perspective_correction;
}
