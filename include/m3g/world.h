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

#ifdef __cplusplus
}
#endif
#endif
