/*
 * scene_classes.h - the public API of the scene layer and of the layers
 * below it, for the layers above it that build scenes through that API only
 * (io, gltf) without seeing the scene's structs.
 */
#ifndef M3G_SCENE_CLASSES_H
#define M3G_SCENE_CLASSES_H

#include <m3g/m3g_types.h>
#include <m3g/m3g_memory.h>
#include <m3g/object3d.h>
#include <m3g/keyframe_sequence.h>
#include <m3g/animation_controller.h>
#include <m3g/animation_track.h>
#include <m3g/transform.h>
#include <m3g/transformable.h>
#include <m3g/node.h>
#include <m3g/group.h>
#include <m3g/world.h>
#include <m3g/camera.h>
#include <m3g/light.h>
#include <m3g/background.h>
#include <m3g/fog.h>
#include <m3g/appearance.h>
#include <m3g/compositing_mode.h>
#include <m3g/polygon_mode.h>
#include <m3g/material.h>
#include <m3g/image2d.h>
#include <m3g/texture2d.h>
#include <m3g/vertex_array.h>
#include <m3g/vertex_buffer.h>
#include <m3g/index_buffer.h>
#include <m3g/triangle_strip_array.h>
#include <m3g/mesh.h>
#include <m3g/skinned_mesh.h>
#include <m3g/morphing_mesh.h>
#include <m3g/sprite3d.h>
#include <m3g/ray_intersection.h>

/* Not public: an immutable Image2D whose pixels `fill` writes in place
 * (the loader inflates a large image straight into it instead of holding a
 * copy). The errors of m3g_image2d_create_from_pixels, or fill's status
 * (the image is released then). */
m3g_status m3g_image2d_create_filled(int format, int width, int height,
                                     m3g_status (*fill)(void *ctx, uint8_t *pixels, size_t bytes),
                                     void *ctx, m3g_image2d **out);

#endif
