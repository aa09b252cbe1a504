/* group.h - Group: an ordered list of child nodes (owning references). */
#ifndef M3G_GROUP_H
#define M3G_GROUP_H

#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* New Group (one reference to the caller). Errors: M3G_NO_MEMORY. */
M3G_API m3g_status m3g_group_create(m3g_group **out);
/* NULL when obj is not a Group (a World is a Group). */
M3G_API m3g_group *m3g_as_group(m3g_object *obj);

/*
 * Errors: M3G_NULL_POINTER (child NULL); M3G_INVALID_VALUE (child is g, a
 * World, an ancestor of g, or has another parent); M3G_NO_MEMORY.
 * Adding an existing child again does nothing.
 */
M3G_API m3g_status m3g_group_add_child(m3g_group *g, m3g_node *child);
/* NULL or a node that is not a child does nothing. */
M3G_API m3g_status m3g_group_remove_child(m3g_group *g, m3g_node *child);
M3G_API int m3g_group_get_child_count(const m3g_group *g);
/* Borrowed child. Errors: M3G_INVALID_INDEX. */
M3G_API m3g_status m3g_group_get_child(const m3g_group *g, int index, m3g_node **child);

#ifdef __cplusplus
}
#endif
#endif
