/*
 * object3d.h - Object3D: reference counting, user ID and user object,
 * animation tracks, animate(), find(), getReferences(), duplicate().
 */
#ifndef M3G_OBJECT3D_H
#define M3G_OBJECT3D_H

#include "m3g_reasons.h"
#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Adds a reference; returns obj. NULL is allowed and returned. */
M3G_API m3g_object *m3g_object_ref(m3g_object *obj);
/* Drops a reference; the object is destroyed at zero, and with it what only
 * it referenced, scene graphs of any depth included (no recursion, no
 * allocation). NULL is allowed. */
M3G_API void m3g_object_unref(m3g_object *obj);
/* Current reference count (for tests and embedders). */
M3G_API int m3g_object_get_ref_count(const m3g_object *obj);

M3G_API m3g_class_id m3g_object_get_class(const m3g_object *obj);
/* True (1) when obj is an instance of `cls` or of a class derived from it. */
M3G_API int m3g_object_is_instance(const m3g_object *obj, m3g_class_id cls);

/* The user ID is 0 on creation. */
M3G_API int32_t m3g_object_get_user_id(const m3g_object *obj);
M3G_API void m3g_object_set_user_id(m3g_object *obj, int32_t user_id);

/*
 * User object: an opaque pointer the library keeps but never looks into.
 * `release(user, ctx)` (may be NULL) is called when the user object is
 * replaced by a different one and when obj is destroyed, never with NULL. A duplicate stores
 * `retain(user, ctx)` (the same pointer when retain is NULL), so a binding
 * can hand each holder its own handle.
 */
typedef struct m3g_user_object_hooks {
    void *(*retain)(void *user, void *ctx);
    void (*release)(void *user, void *ctx);
    void *ctx;
} m3g_user_object_hooks;
/* Installs the hooks used for all user objects (host-wide, set once at start-up). */
M3G_API void m3g_set_user_object_hooks(const m3g_user_object_hooks *hooks);
M3G_API void *m3g_object_get_user_object(const m3g_object *obj);
M3G_API void m3g_object_set_user_object(m3g_object *obj, void *user);

/*
 * Peer slot: a non-owning pointer for a language binding (the JNI glue keeps
 * a weak reference to the Java peer here). Not copied by duplicate.
 */
M3G_API void *m3g_object_get_peer(const m3g_object *obj);
M3G_API void m3g_object_set_peer(m3g_object *obj, void *peer);

/*
 * Adds an animation track. Tracks are kept ordered by target property.
 * Errors (reason): M3G_NULL_POINTER (TRACK_NULL); M3G_INVALID_VALUE
 * (TRACK_NOT_ANIMATABLE: property not animatable on this class;
 * TRACK_ALREADY_ATTACHED; TRACK_COMPONENTS_DIFFER: another attached track on
 * the same property has a different component count); M3G_NO_MEMORY.
 * The _ex variant also gives the reason (m3g_reasons.h).
 */
M3G_API m3g_status m3g_object_add_animation_track(m3g_object *obj, m3g_animation_track *track);
M3G_API m3g_status m3g_object_add_animation_track_ex(m3g_object *obj, m3g_animation_track *track,
                                                     m3g_reason *why);
/* Removes a track; NULL or a track not attached does nothing. */
M3G_API void m3g_object_remove_animation_track(m3g_object *obj, m3g_animation_track *track);
M3G_API int m3g_object_get_animation_track_count(const m3g_object *obj);
/* Borrowed track at `index`. Errors: M3G_INVALID_INDEX (TRACK_INDEX). */
M3G_API m3g_status m3g_object_get_animation_track(const m3g_object *obj, int index,
                                                  m3g_animation_track **track);
M3G_API m3g_status m3g_object_get_animation_track_ex(const m3g_object *obj, int index,
                                                     m3g_animation_track **track,
                                                     m3g_reason *why);

/*
 * Applies the animations of obj and of the objects it references (spec
 * section 4) at `world_time`. *validity (may be NULL) receives the time in
 * world units during which the animated values stay valid: animate(t + d)
 * gives the same values for every d in [0, *validity) (a conservative
 * figure, at least 1; M3G_VALIDITY_INFINITE: they never change).
 * Errors: M3G_INVALID_OPERATION (an invalid
 * KeyframeSequence was reached; values already written stay written);
 * M3G_NO_MEMORY (the first sample of a sequence after a change could not
 * build its caches, or the walk's stack could not grow: the graph is walked
 * without recursion, so any depth works, and a graph deeper than 16 levels
 * needs a block for it; values already written stay written).
 *
 * The first call on a root, and the first after any change to what it
 * reaches (tracks, controllers set on them, sequences, animated references),
 * builds the root's animation plan, which the root owns and frees; the calls
 * after it allocate nothing. When the plan cannot be built for lack of
 * memory (its blocks, the walk's stack, a reached sequence's caches), the
 * call fails with M3G_NO_MEMORY before writing any value, and the next call
 * tries again.
 */
M3G_API m3g_status m3g_object_animate(m3g_object *obj, int32_t world_time, int32_t *validity);
/* The same; *why (may be NULL) names the failure: M3G_REASON_ANIMATE_* for
 * an invalid KeyframeSequence (which check failed), M3G_REASON_NO_MEMORY. */
M3G_API m3g_status m3g_object_animate_ex(m3g_object *obj, int32_t world_time, int32_t *validity,
                                         m3g_reason *why);

/* *out <- borrowed pointer to obj or the first object reachable from it with
 * that user ID (depth first, references in getReferences order), or NULL when
 * there is none (status M3G_OK). Any depth works (no recursion).
 * Errors: M3G_NULL_POINTER (out NULL); M3G_NO_MEMORY (the walk's stack could
 * not grow; *out is NULL, which then does not mean "not found"). */
M3G_API m3g_status m3g_object_find(m3g_object *obj, int32_t user_id, m3g_object **out);

/*
 * Direct references of obj (animation tracks first, then class-specific
 * ones), borrowed. *count receives the number; with refs non-NULL the first
 * *count entries are filled.
 * Errors: M3G_INVALID_VALUE (REFERENCES_TOO_SHORT: refs non-NULL and
 * capacity < count).
 */
M3G_API m3g_status m3g_object_get_references(m3g_object *obj, m3g_object **refs, int capacity,
                                             int *count);
M3G_API m3g_status m3g_object_get_references_ex(m3g_object *obj, m3g_object **refs,
                                                int capacity, int *count, m3g_reason *why);

/*
 * A copy of obj (new reference in *out). User ID, user object and animation
 * tracks are copied; a Group's children and a SkinnedMesh's skeleton are
 * duplicated, to any depth (no recursion); a duplicated node has no parent.
 * Errors: M3G_NO_MEMORY (nothing is left behind).
 */
M3G_API m3g_status m3g_object_duplicate(m3g_object *obj, m3g_object **out);

#ifdef __cplusplus
}
#endif
#endif
