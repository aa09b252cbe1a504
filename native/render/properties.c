/* properties.c - what Graphics3D reports without a context (the limits of
 * getProperties, the backends' names): the same with and without the
 * renderer built in (M3G_WITH_RENDER). */
#include "m3g_internal.h"

#include <m3g/m3g.h>

#include "geometry_internal.h" /* M3G_MAX_TRANSFORMS_PER_VERTEX */

const char *m3g_backend_name(m3g_backend backend)
{
    switch (backend) {
    case M3G_BACKEND_DEFAULT: return "default";
    case M3G_BACKEND_OSMESA: return "osmesa";
    case M3G_BACKEND_EGL: return "egl";
    default: return "unknown";
    }
}

void m3g_graphics3d_get_properties(m3g_graphics3d_properties *p)
{
    if (!p)
        return;
    p->support_antialiasing = 0;
    p->support_true_color = 1;
    p->support_dithering = 1;
    p->support_mipmapping = 1;
    p->support_perspective_correction = 1;
    p->support_local_camera_lighting = 0; /* OpenGL ES 1.1 has no local viewer */
    p->max_lights = M3G_MAX_LIGHTS;
    p->max_viewport_width = M3G_MAX_VIEWPORT_DIMENSION;
    p->max_viewport_height = M3G_MAX_VIEWPORT_DIMENSION;
    p->max_viewport_dimension = M3G_MAX_VIEWPORT_DIMENSION;
    p->max_texture_dimension = M3G_MAX_TEXTURE_DIMENSION;
    p->max_sprite_crop_dimension = M3G_MAX_SPRITE_CROP_DIMENSION;
    p->max_transforms_per_vertex = M3G_MAX_TRANSFORMS_PER_VERTEX;
    p->num_texture_units = M3G_NUM_TEXTURE_UNITS;
}
