/*
 * world.h - World: the root Group with an active Camera and a Background.
 * Camera and Background objects are created by the scene-graph classes.
 */
#ifndef M3G_WORLD_H
#define M3G_WORLD_H

#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Errors: M3G_NO_MEMORY. */
M3G_API m3g_status m3g_world_create(m3g_world **out);
M3G_API m3g_world *m3g_as_world(m3g_object *obj);

/* Errors: M3G_NULL_POINTER (camera NULL); M3G_INVALID_VALUE (not a Camera). */
M3G_API m3g_status m3g_world_set_active_camera(m3g_world *w, m3g_camera *camera);
M3G_API m3g_camera *m3g_world_get_active_camera(const m3g_world *w);
/* NULL clears the background. Errors: M3G_INVALID_VALUE (not a Background). */
M3G_API m3g_status m3g_world_set_background(m3g_world *w, m3g_background *background);
M3G_API m3g_background *m3g_world_get_background(const m3g_world *w);

/*
 * Adds a new perspective Camera to w (its last child) that frames what w
 * draws now, and makes it the active camera: for tools and importers that
 * show a scene without a camera of its own. The box bounding the positions
 * of every Mesh of any class (as m3g_mesh_get_vertices gives them: skinned,
 * morphed) outside subtrees with rendering disabled, in World coordinates
 * (the World's own transform ignored, as rendering does), is enclosed in a
 * sphere: centre c the box's centre, radius r half its diagonal (at least
 * 1e-3); nothing drawn gives c = 0, r = 1. The camera looks down -Z from
 * c + (0, 0, dist) with a 60-degree vertical field of view and `aspect`
 * (width / height); dist = r / sin(a), a the narrower half-angle (30 degrees
 * vertically, atan(aspect * tan 30) horizontally), so the sphere touches the
 * view's narrower sides; near max(0.01 r, (dist - r) / 2), far dist + 2 r.
 * *out (may be NULL) receives the camera, owned by the World (no reference
 * added). Errors (w unchanged): M3G_NULL_POINTER (w NULL); M3G_INVALID_VALUE
 * (aspect not finite and > 0); M3G_INVALID_OPERATION (a mesh's vertex data
 * cannot be computed, see m3g_mesh_get_vertices); M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_world_add_framing_camera(m3g_world *w, float aspect, m3g_camera **out);

#ifdef __cplusplus
}
#endif
#endif
