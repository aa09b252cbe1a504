/*
 * node.h - Node: alpha factor, rendering/picking enable, scope, parent,
 * getTransformTo, alignment.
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

/*
 * Alignment (spec section 5.3). Each of the node's Z and Y axes may be
 * aligned to a target of a reference node: M3G_ORIGIN (the axis points at
 * the reference's origin), M3G_X_AXIS, M3G_Y_AXIS or M3G_Z_AXIS (the axis
 * points the same way as that axis of the reference), or M3G_NONE (not
 * aligned). A NULL reference stands for the node passed to m3g_node_align.
 * The alignment is applied only by m3g_node_align.
 *
 * References are weak: the node does not keep its references alive (a node
 * may align to its own ancestor), and they are not listed by
 * m3g_object_get_references nor followed by animate() or find(). When a
 * reference is destroyed, every node aligned to it drops that axis (its
 * reference becomes NULL and its target M3G_NONE). m3g_object_duplicate
 * copies the alignment; a reference inside the duplicated subtree is
 * replaced by its copy, one outside is kept.
 *
 * A reference is stored only for a target other than M3G_NONE (with M3G_NONE
 * the reference reads back as NULL).
 * Errors, nothing changes on error: M3G_INVALID_VALUE (a target outside
 * M3G_NONE .. M3G_Z_AXIS; z_ref or y_ref is n itself; z_ref == y_ref and
 * z_target == y_target != M3G_NONE, NULL references included).
 */
M3G_API m3g_status m3g_node_set_alignment(m3g_node *n, m3g_node *z_ref, int z_target,
                                          m3g_node *y_ref, int y_target);
/* *ref <- the borrowed reference of `axis` (M3G_Z_AXIS or M3G_Y_AXIS), or NULL.
 * Errors: M3G_NULL_POINTER (ref NULL); M3G_INVALID_VALUE (another axis). */
M3G_API m3g_status m3g_node_get_alignment_reference(const m3g_node *n, int axis, m3g_node **ref);
/* *target <- the target of `axis` (M3G_Z_AXIS or M3G_Y_AXIS); M3G_NONE by default.
 * Errors: M3G_NULL_POINTER (target NULL); M3G_INVALID_VALUE (another axis). */
M3G_API m3g_status m3g_node_get_alignment_target(const m3g_node *n, int axis, int *target);
/*
 * Applies the alignments of n and of every node below it (depth first, a
 * node before its children; a SkinnedMesh's skeleton counts as its child),
 * replacing their orientations; their translation, scale and matrix stay.
 * `ref` (may be NULL: n itself) stands in for each NULL reference.
 *
 * Per node with a target other than M3G_NONE, R being the axis' reference
 * (or `ref`), and P the node's parent coordinates (for a root node the
 * coordinates its own transform maps into):
 *  - the target point or direction is R's origin (M3G_ORIGIN) or axis,
 *    expressed in P, relative to the node's translation;
 *  - Z: the orientation becomes the shortest rotation taking +Z to that
 *    direction;
 *  - Y without Z alignment: likewise, taking +Y to it;
 *  - Y with Z alignment: after the Z alignment, a rotation about the node's
 *    own Z axis that brings +Y as close as possible to the target direction
 *    (its projection on the node's XY plane).
 * A direction of (nearly) zero length, or a Y target (nearly) parallel to the
 * aligned Z axis, leaves that rotation out.
 *
 * Errors: M3G_INVALID_VALUE (ref is in another scene graph than n; nothing
 * changes); M3G_INVALID_OPERATION (reached a node whose reference is one of
 * its descendants or in another scene graph, or whose reference is NULL with
 * the node itself as `ref`); M3G_ARITHMETIC (a transform on the way to a
 * reference is singular); M3G_NO_MEMORY. On these three, the nodes aligned
 * before stay aligned.
 */
M3G_API m3g_status m3g_node_align(m3g_node *n, m3g_node *ref);

#ifdef __cplusplus
}
#endif
#endif
