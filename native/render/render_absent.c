/* render_absent.c - include/m3g/graphics3d.h in a build without the
 * renderer (M3G_WITH_RENDER=OFF): m3g_graphics3d_create fails with
 * M3G_INVALID_OPERATION, as for a backend that is not built, saying so; no
 * context ever exists, so the calls on one answer M3G_INVALID_OPERATION
 * (getters 0 or NULL). properties.c is in both builds. */
#include "m3g_internal.h"

#include <m3g/graphics3d.h>
#include <stdio.h>

#define ABSENT M3G_INVALID_OPERATION

int m3g_backend_is_built(m3g_backend backend)
{
    (void)backend;
    return 0;
}

m3g_status m3g_graphics3d_create_reason(m3g_backend backend, m3g_graphics3d **out, char *reason,
                                        size_t reason_size)
{
    if (reason && reason_size)
        reason[0] = 0;
    if (!out)
        return M3G_NULL_POINTER;
    *out = NULL;
    if (backend != M3G_BACKEND_DEFAULT && backend != M3G_BACKEND_OSMESA &&
        backend != M3G_BACKEND_EGL)
        return M3G_INVALID_VALUE;
    if (reason && reason_size)
        snprintf(reason, reason_size, "%s",
                 "the renderer is not built into this library (M3G_WITH_RENDER=OFF)");
    return ABSENT;
}

m3g_status m3g_graphics3d_create(m3g_backend backend, m3g_graphics3d **out)
{
    return m3g_graphics3d_create_reason(backend, out, NULL, 0);
}

/* No context exists: what follows is only there so the API links. */
void m3g_graphics3d_destroy(m3g_graphics3d *g) { (void)g; }
m3g_backend m3g_graphics3d_get_backend(const m3g_graphics3d *g) { (void)g; return M3G_BACKEND_DEFAULT; }
m3g_status m3g_graphics3d_bind_image(m3g_graphics3d *g, m3g_image2d *image, int depth_buffer,
                                     int hints)
{
    return m3g_graphics3d_bind_image_ex(g, image, depth_buffer, hints, NULL);
}
m3g_status m3g_graphics3d_bind_image_ex(m3g_graphics3d *g, m3g_image2d *image, int depth_buffer,
                                        int hints, m3g_reason *why)
{
    (void)g; (void)image; (void)depth_buffer; (void)hints;
    return m3g_fail(why, M3G_REASON_INVALID_OPERATION);
}
m3g_status m3g_graphics3d_bind_pixel_target(m3g_graphics3d *g, const m3g_pixel_target *t,
                                            int depth_buffer, int hints)
{
    return m3g_graphics3d_bind_pixel_target_ex(g, t, depth_buffer, hints, NULL);
}
m3g_status m3g_graphics3d_bind_pixel_target_ex(m3g_graphics3d *g, const m3g_pixel_target *t,
                                               int depth_buffer, int hints, m3g_reason *why)
{
    (void)g; (void)t; (void)depth_buffer; (void)hints;
    return m3g_fail(why, M3G_REASON_INVALID_OPERATION);
}
m3g_status m3g_graphics3d_bind_pixels(m3g_graphics3d *g, uint32_t *pixels, int width, int height,
                                      int stride, int clip_x, int clip_y, int clip_width,
                                      int clip_height, int depth_buffer, int hints)
{
    (void)g; (void)pixels; (void)width; (void)height; (void)stride; (void)clip_x; (void)clip_y;
    (void)clip_width; (void)clip_height; (void)depth_buffer; (void)hints;
    return ABSENT;
}
m3g_status m3g_graphics3d_bind_egl_surface(m3g_graphics3d *g, const m3g_egl_target *t,
                                           int depth_buffer, int hints)
{
    return m3g_graphics3d_bind_egl_surface_ex(g, t, depth_buffer, hints, NULL);
}
m3g_status m3g_graphics3d_bind_egl_surface_ex(m3g_graphics3d *g, const m3g_egl_target *t,
                                              int depth_buffer, int hints, m3g_reason *why)
{
    (void)g; (void)t; (void)depth_buffer; (void)hints;
    return m3g_fail(why, M3G_REASON_INVALID_OPERATION);
}
m3g_status m3g_graphics3d_release_target(m3g_graphics3d *g) { (void)g; return ABSENT; }
m3g_image2d *m3g_graphics3d_get_target_image(const m3g_graphics3d *g) { (void)g; return NULL; }
int m3g_graphics3d_has_target(const m3g_graphics3d *g) { (void)g; return 0; }
int m3g_graphics3d_is_depth_buffer_enabled(const m3g_graphics3d *g) { (void)g; return 0; }
int m3g_graphics3d_get_hints(const m3g_graphics3d *g) { (void)g; return 0; }
m3g_status m3g_graphics3d_set_viewport(m3g_graphics3d *g, int x, int y, int width, int height)
{
    (void)g; (void)x; (void)y; (void)width; (void)height;
    return ABSENT;
}
int m3g_graphics3d_get_viewport_x(const m3g_graphics3d *g) { (void)g; return 0; }
int m3g_graphics3d_get_viewport_y(const m3g_graphics3d *g) { (void)g; return 0; }
int m3g_graphics3d_get_viewport_width(const m3g_graphics3d *g) { (void)g; return 0; }
int m3g_graphics3d_get_viewport_height(const m3g_graphics3d *g) { (void)g; return 0; }
m3g_status m3g_graphics3d_set_depth_range(m3g_graphics3d *g, float near_value, float far_value)
{
    (void)g; (void)near_value; (void)far_value;
    return ABSENT;
}
float m3g_graphics3d_get_depth_range_near(const m3g_graphics3d *g) { (void)g; return 0.0f; }
float m3g_graphics3d_get_depth_range_far(const m3g_graphics3d *g) { (void)g; return 0.0f; }
m3g_status m3g_graphics3d_set_camera(m3g_graphics3d *g, m3g_camera *camera,
                                     const m3g_transform *transform)
{
    (void)g; (void)camera; (void)transform;
    return ABSENT;
}
m3g_camera *m3g_graphics3d_get_camera(const m3g_graphics3d *g, m3g_transform *transform)
{
    (void)g; (void)transform;
    return NULL;
}
m3g_status m3g_graphics3d_add_light(m3g_graphics3d *g, m3g_light *light,
                                    const m3g_transform *transform, int *index)
{
    (void)g; (void)light; (void)transform; (void)index;
    return ABSENT;
}
m3g_status m3g_graphics3d_set_light(m3g_graphics3d *g, int index, m3g_light *light,
                                    const m3g_transform *transform)
{
    (void)g; (void)index; (void)light; (void)transform;
    return ABSENT;
}
m3g_status m3g_graphics3d_get_light(const m3g_graphics3d *g, int index, m3g_light **light,
                                    m3g_transform *transform)
{
    (void)g; (void)index; (void)light; (void)transform;
    return ABSENT;
}
int m3g_graphics3d_get_light_count(const m3g_graphics3d *g) { (void)g; return 0; }
void m3g_graphics3d_reset_lights(m3g_graphics3d *g) { (void)g; }
m3g_status m3g_graphics3d_clear(m3g_graphics3d *g, m3g_background *background)
{
    (void)g; (void)background;
    return ABSENT;
}
m3g_status m3g_graphics3d_render_world(m3g_graphics3d *g, m3g_world *world)
{
    return m3g_graphics3d_render_world_ex(g, world, NULL);
}
m3g_status m3g_graphics3d_render_world_ex(m3g_graphics3d *g, m3g_world *world, m3g_reason *why)
{
    (void)g; (void)world;
    return m3g_fail(why, M3G_REASON_INVALID_OPERATION);
}
m3g_status m3g_graphics3d_render_node(m3g_graphics3d *g, m3g_node *node,
                                      const m3g_transform *transform)
{
    (void)g; (void)node; (void)transform;
    return ABSENT;
}
m3g_status m3g_graphics3d_render_vertices(m3g_graphics3d *g, m3g_vertex_buffer *vb,
                                          m3g_index_buffer *ib, m3g_appearance *appearance,
                                          const m3g_transform *transform, int32_t scope)
{
    (void)g; (void)vb; (void)ib; (void)appearance; (void)transform; (void)scope;
    return ABSENT;
}
