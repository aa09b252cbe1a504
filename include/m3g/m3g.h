/*
 * m3g.h - umbrella header of the M3G 1.1 (JSR 184) C core.
 *
 * Threading: the library has no global mutable state besides the allocator
 * and user-object hooks, but objects are not locked: a caller that shares a
 * scene graph between threads serialises the calls (the JNI glue does).
 */
#ifndef M3G_H
#define M3G_H

#include "m3g_types.h"
#include "m3g_version.h"
#include "m3g_reasons.h"
#include "m3g_memory.h"
#include "object3d.h"
#include "transform.h"
#include "transformable.h"
#include "node.h"
#include "group.h"
#include "world.h"
#include "keyframe_sequence.h"
#include "animation_controller.h"
#include "animation_track.h"
#include "camera.h"
#include "light.h"
#include "background.h"
#include "fog.h"
#include "appearance.h"
#include "compositing_mode.h"
#include "polygon_mode.h"
#include "material.h"
#include "image2d.h"
#include "texture2d.h"
#include "vertex_array.h"
#include "vertex_buffer.h"
#include "index_buffer.h"
#include "triangle_strip_array.h"
#include "mesh.h"
#include "skinned_mesh.h"
#include "morphing_mesh.h"
#include "sprite3d.h"
#include "ray_intersection.h"
#include "loader.h"
#include "graphics3d.h"
#include "writer.h"
#include "gltf.h"

#define M3G_VERSION_MAJOR 1
#define M3G_VERSION_MINOR 1

#endif
