/*
 * node.h - Node: alpha factor, rendering/picking enable, scope, parent,
 * getTransformTo. (Alignment comes with the scene-graph classes.)
 */
#ifndef M3G_NODE_H
#define M3G_NODE_H

#include "m3g_types.h"
#include "transform.h"

#ifdef __cplusplus
extern "C" {
#endif

/* NULL when obj is not a Node. */
M3G_API m3g_node *m3g_as_node(m3g_object *obj);

/* Errors: M3G_INVALID_VALUE (alpha outside [0, 1] or NaN). Stored as 16-bit
 * fixed point, so the getter returns round(alpha * 65535) / 65535. */
M3G_API m3g_status m3g_node_set_alpha_factor(m3g_node *n, float alpha);
M3G_API float m3g_node_get_alpha_factor(const m3g_node *n);
M3G_API void m3g_node_set_rendering_enable(m3g_node *n, int enable);
M3G_API int m3g_node_is_rendering_enabled(const m3g_node *n);
M3G_API void m3g_node_set_picking_enable(m3g_node *n, int enable);
M3G_API int m3g_node_is_picking_enabled(const m3g_node *n);
M3G_API void m3g_node_set_scope(m3g_node *n, int32_t scope);
M3G_API int32_t m3g_node_get_scope(const m3g_node *n);
/* Borrowed parent, or NULL. */
M3G_API m3g_node *m3g_node_get_parent(const m3g_node *n);
/*
 * *out <- the transform from n's coordinates to target's; *found (may be
 * NULL) is 1 on success, 0 (out unchanged) when the two have no common
 * ancestor or on error. Transforms above the common ancestor, such as a
 * World's own, are not involved.
 * Errors: M3G_NULL_POINTER (target or out NULL), M3G_ARITHMETIC (a transform
 * on the path from target up to the common ancestor is singular).
 */
M3G_API m3g_status m3g_node_get_transform_to(m3g_node *n, m3g_node *target, m3g_transform *out,
                                             int *found);

#ifdef __cplusplus
}
#endif
#endif
