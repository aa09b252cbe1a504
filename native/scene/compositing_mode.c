/* compositing_mode.c - CompositingMode: blending, alpha test, depth offset, write enables. */
#include "appearance_internal.h"

const m3g_class m3g_class_compositing_mode = {
    .id = M3G_CLASS_COMPOSITING_MODE,
    .name = "CompositingMode",
    .base = &m3g_class_object3d,
    .size = sizeof(m3g_compositing_mode),
    /* no references, nothing animatable: the defaults (NULL) */
};

m3g_compositing_mode *m3g_as_compositing_mode(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_COMPOSITING_MODE) ? (m3g_compositing_mode *)obj
                                                                    : NULL;
}

m3g_status m3g_compositing_mode_create(m3g_compositing_mode **out)
{
    m3g_compositing_mode *cm;
    if (!out)
        return M3G_NULL_POINTER;
    cm = (m3g_compositing_mode *)m3g_object_new(&m3g_class_compositing_mode);
    *out = cm;
    if (!cm)
        return M3G_NO_MEMORY;
    cm->blending = M3G_REPLACE;
    cm->depth_test = cm->depth_write = cm->color_write = cm->alpha_write = 1;
    return M3G_OK;
}

m3g_status m3g_compositing_mode_set_blending(m3g_compositing_mode *cm, int mode)
{
    if (mode < M3G_COMPOSITING_MODE_ALPHA || mode > M3G_REPLACE)
        return M3G_INVALID_VALUE;
    cm->blending = mode;
    return M3G_OK;
}

int m3g_compositing_mode_get_blending(const m3g_compositing_mode *cm)
{
    return cm->blending;
}

m3g_status m3g_compositing_mode_set_alpha_threshold(m3g_compositing_mode *cm, float threshold)
{
    if (!(threshold >= 0.0f && threshold <= 1.0f))
        return M3G_INVALID_VALUE;
    cm->alpha_threshold = threshold;
    return M3G_OK;
}

float m3g_compositing_mode_get_alpha_threshold(const m3g_compositing_mode *cm)
{
    return cm->alpha_threshold;
}

void m3g_compositing_mode_set_depth_offset(m3g_compositing_mode *cm, float factor, float units)
{
    cm->depth_offset_factor = factor;
    cm->depth_offset_units = units;
}

float m3g_compositing_mode_get_depth_offset_factor(const m3g_compositing_mode *cm)
{
    return cm->depth_offset_factor;
}

float m3g_compositing_mode_get_depth_offset_units(const m3g_compositing_mode *cm)
{
    return cm->depth_offset_units;
}

void m3g_compositing_mode_set_depth_test_enable(m3g_compositing_mode *cm, int enable)
{
    cm->depth_test = enable != 0;
}
int m3g_compositing_mode_is_depth_test_enabled(const m3g_compositing_mode *cm)
{
    return cm->depth_test;
}
void m3g_compositing_mode_set_depth_write_enable(m3g_compositing_mode *cm, int enable)
{
    cm->depth_write = enable != 0;
}
int m3g_compositing_mode_is_depth_write_enabled(const m3g_compositing_mode *cm)
{
    return cm->depth_write;
}
void m3g_compositing_mode_set_color_write_enable(m3g_compositing_mode *cm, int enable)
{
    cm->color_write = enable != 0;
}
int m3g_compositing_mode_is_color_write_enabled(const m3g_compositing_mode *cm)
{
    return cm->color_write;
}
void m3g_compositing_mode_set_alpha_write_enable(m3g_compositing_mode *cm, int enable)
{
    cm->alpha_write = enable != 0;
}
int m3g_compositing_mode_is_alpha_write_enabled(const m3g_compositing_mode *cm)
{
    return cm->alpha_write;
}
