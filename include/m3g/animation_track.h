/*
 * animation_track.h - AnimationTrack: binds a KeyframeSequence (fixed at
 * creation) and an AnimationController (may be NULL: the track then
 * contributes nothing) to one animatable property (M3G_ALPHA .. M3G_VISIBILITY).
 */
#ifndef M3G_ANIMATION_TRACK_H
#define M3G_ANIMATION_TRACK_H

#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * Errors: M3G_NULL_POINTER (sequence NULL); M3G_INVALID_VALUE (property
 * outside 256..276, or the sequence's component count does not fit the
 * property: 1 or 3 for SCALE, 2 or 4 for CROP, 4 for ORIENTATION, 3 for
 * TRANSLATION and the colors, any for MORPH_WEIGHTS, else 1); M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_animation_track_create(m3g_keyframe_sequence *sequence, int property,
                                              m3g_animation_track **out);
M3G_API m3g_animation_track *m3g_as_animation_track(m3g_object *obj);

/* NULL detaches the controller. */
M3G_API void m3g_animation_track_set_controller(m3g_animation_track *t,
                                                m3g_animation_controller *controller);
/* Borrowed. */
M3G_API m3g_animation_controller *m3g_animation_track_get_controller(const m3g_animation_track *t);
M3G_API m3g_keyframe_sequence *m3g_animation_track_get_keyframe_sequence(const m3g_animation_track *t);
M3G_API int m3g_animation_track_get_target_property(const m3g_animation_track *t);

/* 1 when `property` (256..276) accepts sequences of `component_count` components. */
M3G_API int m3g_animation_track_is_valid_size(int property, int component_count);

#ifdef __cplusplus
}
#endif
#endif
