/*
 * m3g_reasons.h - why a call failed: one table of named reasons, each with
 * the status it is reported as and a message.
 *
 * The calls that explain their failures have an `_ex` variant that takes a
 * last argument `m3g_reason *why` (may be NULL). It receives
 * M3G_REASON_NONE on success and the reason of the failure otherwise; the
 * call returns m3g_reason_status(*why), so the two never disagree. The
 * variant without `_ex` is the same call with why = NULL. Nothing is kept
 * between calls (no "last error" state): the reason travels with the call.
 *
 * The messages name the arguments as the Java API does (they are what the
 * Java exceptions say, after "Class.method: "). Compare reasons by name:
 * their numbers follow the table's order, which may change when rows are
 * added.
 */
#ifndef M3G_REASONS_H
#define M3G_REASONS_H

#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* X(name, status, message). The first eight rows are the plain meaning of
 * each status, used where a call has nothing more specific to say. */
#define M3G_REASONS(X)                                                                          \
    X(M3G_REASON_NONE, M3G_OK, "ok")                                                            \
    X(M3G_REASON_INVALID_VALUE, M3G_INVALID_VALUE, "invalid value")                             \
    X(M3G_REASON_INVALID_INDEX, M3G_INVALID_INDEX, "index out of bounds")                       \
    X(M3G_REASON_INVALID_OPERATION, M3G_INVALID_OPERATION, "invalid operation")                 \
    X(M3G_REASON_NULL_POINTER, M3G_NULL_POINTER, "null pointer")                                \
    X(M3G_REASON_ARITHMETIC, M3G_ARITHMETIC, "arithmetic error")                                \
    X(M3G_REASON_IO, M3G_IO, "I/O error")                                                       \
    X(M3G_REASON_NO_MEMORY, M3G_NO_MEMORY, "out of memory")                                     \
    /* any call */                                                                              \
    X(M3G_REASON_OUT_NULL, M3G_NULL_POINTER, "the result pointer is NULL")                      \
    /* an argument named image (Texture2D's Image2D, Image2D's pixels) */                       \
    X(M3G_REASON_IMAGE_NULL, M3G_NULL_POINTER, "image is null")                                 \
    /* Object3D */                                                                              \
    X(M3G_REASON_TRACK_NULL, M3G_NULL_POINTER, "track is null")                                 \
    X(M3G_REASON_TRACK_NOT_ANIMATABLE, M3G_INVALID_VALUE,                                       \
      "the track's target property is not animatable on this object")                           \
    X(M3G_REASON_TRACK_ALREADY_ATTACHED, M3G_INVALID_VALUE,                                     \
      "the track is already attached to this object")                                           \
    X(M3G_REASON_TRACK_COMPONENTS_DIFFER, M3G_INVALID_VALUE,                                    \
      "another track of this object on the same property has a different component count")     \
    X(M3G_REASON_TRACK_INDEX, M3G_INVALID_INDEX,                                                \
      "index is outside [0, getAnimationTrackCount())")                                         \
    X(M3G_REASON_REFERENCES_TOO_SHORT, M3G_INVALID_VALUE,                                       \
      "references is shorter than the number of references")                                    \
    /* KeyframeSequence */                                                                      \
    X(M3G_REASON_KEYFRAME_COUNT, M3G_INVALID_VALUE, "numKeyframes < 1")                         \
    X(M3G_REASON_KEYFRAME_COMPONENTS, M3G_INVALID_VALUE, "numComponents < 1")                   \
    X(M3G_REASON_KEYFRAME_INTERPOLATION, M3G_INVALID_VALUE,                                     \
      "interpolation is not LINEAR, SLERP, SPLINE, SQUAD or STEP")                              \
    X(M3G_REASON_KEYFRAME_QUATERNION, M3G_INVALID_VALUE,                                        \
      "SLERP and SQUAD need numComponents 4")                                                   \
    X(M3G_REASON_KEYFRAME_TOO_LARGE, M3G_NO_MEMORY,                                             \
      "numKeyframes * numComponents does not fit the address space")                            \
    X(M3G_REASON_KEYFRAME_VALUE_NULL, M3G_NULL_POINTER, "value is null")                        \
    X(M3G_REASON_KEYFRAME_VALUE_SHORT, M3G_INVALID_VALUE,                                       \
      "value is shorter than getComponentCount()")                                              \
    X(M3G_REASON_KEYFRAME_TIME, M3G_INVALID_VALUE, "time < 0")                                  \
    X(M3G_REASON_KEYFRAME_INDEX, M3G_INVALID_INDEX, "index is outside [0, getKeyframeCount())") \
    X(M3G_REASON_VALID_RANGE, M3G_INVALID_INDEX,                                                \
      "first or last is outside [0, getKeyframeCount())")                                       \
    X(M3G_REASON_DURATION, M3G_INVALID_VALUE, "duration <= 0")                                  \
    X(M3G_REASON_REPEAT_MODE, M3G_INVALID_VALUE, "mode is neither CONSTANT nor LOOP")           \
    /* Object3D.animate: an invalid KeyframeSequence was reached (which check) */              \
    X(M3G_REASON_ANIMATE_TIMES_DECREASE, M3G_INVALID_OPERATION,                                 \
      "a reached KeyframeSequence's keyframe times decrease in valid-range order")              \
    X(M3G_REASON_ANIMATE_PAST_DURATION, M3G_INVALID_OPERATION,                                  \
      "a reached KeyframeSequence's last valid keyframe time is greater than its duration")     \
    X(M3G_REASON_ANIMATE_LOOP_NO_DURATION, M3G_INVALID_OPERATION,                               \
      "a reached KeyframeSequence is LOOP with no duration set")                                \
    /* VertexArray */                                                                           \
    X(M3G_REASON_VERTEX_COUNT, M3G_INVALID_VALUE, "numVertices is outside 1..65535")            \
    X(M3G_REASON_VERTEX_COMPONENTS, M3G_INVALID_VALUE, "numComponents is outside 2..4")        \
    X(M3G_REASON_VERTEX_COMPONENT_SIZE, M3G_INVALID_VALUE, "componentSize is neither 1 nor 2")  \
    X(M3G_REASON_VERTEX_VALUES_NULL, M3G_NULL_POINTER, "values is null")                        \
    X(M3G_REASON_VERTEX_WRONG_TYPE, M3G_INVALID_OPERATION,                                      \
      "the array's component size is not the one of this call (1 for byte[], 2 for short[])")   \
    X(M3G_REASON_VERTEX_RANGE_COUNT, M3G_INVALID_VALUE, "numVertices < 0")                      \
    X(M3G_REASON_VERTEX_RANGE, M3G_INVALID_INDEX,                                               \
      "firstVertex < 0 or firstVertex + numVertices > getVertexCount()")                        \
    X(M3G_REASON_VERTEX_VALUES_SHORT, M3G_INVALID_VALUE,                                        \
      "values is shorter than numVertices * getComponentCount()")                               \
    /* VertexBuffer */                                                                          \
    X(M3G_REASON_NOT_VERTEX_ARRAY, M3G_INVALID_VALUE, "the array is not a VertexArray")         \
    X(M3G_REASON_POSITIONS_COMPONENTS, M3G_INVALID_VALUE, "positions must have 3 components")   \
    X(M3G_REASON_POSITIONS_BIAS, M3G_INVALID_VALUE, "bias has fewer than 3 elements")           \
    X(M3G_REASON_NORMALS_COMPONENTS, M3G_INVALID_VALUE, "normals must have 3 components")       \
    X(M3G_REASON_COLORS_FORMAT, M3G_INVALID_VALUE,                                              \
      "colors must have 3 or 4 components of 1 byte")                                           \
    X(M3G_REASON_TEX_COORDS_COMPONENTS, M3G_INVALID_VALUE,                                      \
      "texture coordinates must have 2 or 3 components")                                        \
    X(M3G_REASON_TEX_COORDS_BIAS, M3G_INVALID_VALUE,                                            \
      "bias has fewer elements than the array has components")                                  \
    X(M3G_REASON_VERTEX_COUNT_DIFFERS, M3G_INVALID_VALUE,                                       \
      "the array's vertex count differs from the other arrays of this buffer")                  \
    X(M3G_REASON_TEXTURE_UNIT, M3G_INVALID_INDEX,                                               \
      "index is outside [0, numTextureUnits)")                                                  \
    X(M3G_REASON_SCALE_BIAS_SHORT, M3G_INVALID_VALUE,                                           \
      "scaleBias is shorter than 1 + the array's component count")                              \
    /* TriangleStripArray */                                                                    \
    X(M3G_REASON_STRIP_LENGTHS_NULL, M3G_NULL_POINTER, "stripLengths is null")                  \
    X(M3G_REASON_STRIP_INDICES_NULL, M3G_NULL_POINTER, "indices is null")                       \
    X(M3G_REASON_STRIP_LENGTHS_EMPTY, M3G_INVALID_VALUE, "stripLengths is empty")               \
    X(M3G_REASON_STRIP_TOO_SHORT, M3G_INVALID_VALUE, "an element of stripLengths is < 3")       \
    X(M3G_REASON_STRIP_FIRST_INDEX, M3G_INVALID_INDEX,                                          \
      "firstIndex < 0 or firstIndex + the sum of stripLengths > 65536")                         \
    X(M3G_REASON_STRIP_INDICES_SHORT, M3G_INVALID_VALUE,                                        \
      "indices is shorter than the sum of stripLengths")                                        \
    X(M3G_REASON_STRIP_INDEX, M3G_INVALID_INDEX, "a used element of indices is outside 0..65535") \
    /* Mesh, SkinnedMesh, MorphingMesh */                                                       \
    X(M3G_REASON_MESH_VERTICES_NULL, M3G_NULL_POINTER, "vertices is null")                      \
    X(M3G_REASON_MESH_SUBMESHES_NULL, M3G_NULL_POINTER, "submeshes is null")                    \
    X(M3G_REASON_MESH_SUBMESH_NULL, M3G_NULL_POINTER, "a submesh is null")                      \
    X(M3G_REASON_MESH_SUBMESHES_EMPTY, M3G_INVALID_VALUE, "submeshes is empty")                 \
    X(M3G_REASON_MESH_APPEARANCES_SHORT, M3G_INVALID_VALUE,                                     \
      "appearances is shorter than submeshes")                                                  \
    X(M3G_REASON_SKELETON_NULL, M3G_NULL_POINTER, "skeleton is null")                           \
    X(M3G_REASON_SKELETON_WORLD, M3G_INVALID_VALUE, "the skeleton is a World")                  \
    X(M3G_REASON_SKELETON_HAS_PARENT, M3G_INVALID_VALUE, "the skeleton already has a parent")   \
    X(M3G_REASON_MORPH_TARGETS_NULL, M3G_NULL_POINTER, "targets is null")                       \
    X(M3G_REASON_MORPH_TARGET_NULL, M3G_NULL_POINTER, "a target is null")                       \
    X(M3G_REASON_MORPH_TARGETS_EMPTY, M3G_INVALID_VALUE, "targets is empty")                    \
    /* Image2D */                                                                               \
    X(M3G_REASON_IMAGE_FORMAT, M3G_INVALID_VALUE,                                               \
      "format is not ALPHA, LUMINANCE, LUMINANCE_ALPHA, RGB or RGBA")                           \
    X(M3G_REASON_IMAGE_SIZE, M3G_INVALID_VALUE, "width or height < 1")                          \
    X(M3G_REASON_IMAGE_TOO_LARGE, M3G_INVALID_VALUE,                                            \
      "width * height * bytes per pixel exceeds 2^31 - 1")                                      \
    X(M3G_REASON_IMAGE_PALETTE_NULL, M3G_NULL_POINTER, "palette is null")                       \
    X(M3G_REASON_IMAGE_PIXELS_SHORT, M3G_INVALID_VALUE,                                         \
      "image is shorter than width * height * bytes per pixel")                                 \
    X(M3G_REASON_IMAGE_ARGB_SHORT, M3G_INVALID_VALUE, "argb has fewer than width * height pixels") \
    X(M3G_REASON_IMAGE_PALETTE_LENGTH, M3G_INVALID_VALUE,                                       \
      "palette has fewer than 256 entries and its length is not a whole number of entries")     \
    X(M3G_REASON_IMAGE_INDICES_SHORT, M3G_INVALID_VALUE,                                        \
      "image has fewer than width * height indices")                                            \
    X(M3G_REASON_IMAGE_INDEX_PAST_PALETTE, M3G_INVALID_VALUE,                                   \
      "an index of image is past the last entry of palette")                                    \
    X(M3G_REASON_IMAGE_IMMUTABLE, M3G_INVALID_OPERATION, "the image is immutable")              \
    X(M3G_REASON_IMAGE_REGION, M3G_INVALID_VALUE,                                               \
      "the region is empty or not inside the image")                                            \
    X(M3G_REASON_IMAGE_REGION_SHORT, M3G_INVALID_VALUE,                                         \
      "image is shorter than width * height * bytes per pixel of the region")                   \
    /* Texture2D */                                                                             \
    X(M3G_REASON_TEXTURE_NOT_IMAGE, M3G_INVALID_VALUE, "image is not an Image2D")               \
    X(M3G_REASON_TEXTURE_IMAGE_SIZE, M3G_INVALID_VALUE,                                         \
      "the image's width and height must be powers of two up to maxTextureDimension")           \
    X(M3G_REASON_TEXTURE_BLENDING, M3G_INVALID_VALUE,                                           \
      "func is not FUNC_ADD, FUNC_BLEND, FUNC_DECAL, FUNC_MODULATE or FUNC_REPLACE")            \
    X(M3G_REASON_TEXTURE_WRAPPING, M3G_INVALID_VALUE,                                           \
      "a wrapping mode is neither WRAP_CLAMP nor WRAP_REPEAT")                                  \
    X(M3G_REASON_TEXTURE_LEVEL_FILTER, M3G_INVALID_VALUE,                                       \
      "levelFilter is not FILTER_BASE_LEVEL, FILTER_LINEAR or FILTER_NEAREST")                  \
    X(M3G_REASON_TEXTURE_IMAGE_FILTER, M3G_INVALID_VALUE,                                       \
      "imageFilter is neither FILTER_LINEAR nor FILTER_NEAREST")                                \
    /* Graphics3D.bindTarget(Image2D) */                                                        \
    X(M3G_REASON_TARGET_NULL, M3G_NULL_POINTER, "target is null")                               \
    X(M3G_REASON_TARGET_BOUND, M3G_INVALID_OPERATION, "a target is already bound")              \
    X(M3G_REASON_TARGET_NOT_IMAGE, M3G_INVALID_VALUE, "the target is not an Image2D")           \
    X(M3G_REASON_TARGET_HINTS, M3G_INVALID_VALUE,                                               \
      "hints has bits other than ANTIALIAS, DITHER, TRUE_COLOR and OVERWRITE")                  \
    X(M3G_REASON_TARGET_IMMUTABLE, M3G_INVALID_VALUE, "the target Image2D is immutable")        \
    X(M3G_REASON_TARGET_FORMAT, M3G_INVALID_VALUE, "the target Image2D is not RGB or RGBA")     \
    X(M3G_REASON_TARGET_TOO_LARGE, M3G_INVALID_VALUE,                                           \
      "the target Image2D is larger than the maximum viewport")                                 \
    /* Graphics3D.bindTarget(Graphics), and C's pixel and EGL targets */                        \
    X(M3G_REASON_TARGET_PIXELS_NULL, M3G_NULL_POINTER, "the target's pixels are null")          \
    X(M3G_REASON_TARGET_SIZE, M3G_INVALID_VALUE,                                                \
      "the target is smaller than 1x1 pixel or its stride is less than its width")              \
    X(M3G_REASON_TARGET_PIXEL_FORMAT, M3G_INVALID_VALUE,                                        \
      "the target's pixel format is neither ARGB8888 nor RGB565")                               \
    X(M3G_REASON_TARGET_ALPHA, M3G_INVALID_VALUE,                                               \
      "the target's alpha mode is not RENDERED, OPAQUE or KEEP")                                \
    X(M3G_REASON_TARGET_CLIP_TOO_LARGE, M3G_INVALID_VALUE,                                      \
      "the clip rectangle, clipped to the target, is larger than the maximum viewport")         \
    X(M3G_REASON_TARGET_NO_EGL, M3G_INVALID_OPERATION,                                          \
      "this Graphics3D's backend cannot draw into an EGL surface")                              \
    X(M3G_REASON_TARGET_EGL_HANDLES, M3G_INVALID_VALUE,                                         \
      "the EGL display or surface is null")                                                     \
    /* Graphics3D.render(World) */                                                              \
    X(M3G_REASON_NO_TARGET, M3G_INVALID_OPERATION, "no target is bound")                        \
    X(M3G_REASON_WORLD_NO_CAMERA, M3G_INVALID_OPERATION, "the World has no active camera")      \
    X(M3G_REASON_WORLD_CAMERA_OUTSIDE, M3G_INVALID_OPERATION,                                   \
      "the World's active camera is not in the World")                                          \
    X(M3G_REASON_WORLD_BACKGROUND_FORMAT, M3G_INVALID_OPERATION,                                \
      "the World's background image is in a format the target does not take")

#define M3G_REASON_ENUM_ROW_(name, status, message) name,
typedef enum m3g_reason { M3G_REASONS(M3G_REASON_ENUM_ROW_) M3G_REASON_COUNT } m3g_reason;
#undef M3G_REASON_ENUM_ROW_

/* The message of a reason ("track is null", ...). Never NULL: a value
 * outside the table gives "unknown reason". */
M3G_API const char *m3g_reason_string(m3g_reason reason);
/* The status a reason is reported as. A value outside the table gives
 * M3G_INVALID_OPERATION (never M3G_OK: it is a failure of some kind). */
M3G_API m3g_status m3g_reason_status(m3g_reason reason);
/* The plain reason of a status: one of the first eight rows (M3G_REASON_NONE
 * for M3G_OK; M3G_REASON_INVALID_OPERATION for a value that is not a status). */
M3G_API m3g_reason m3g_reason_of_status(m3g_status status);

#ifdef __cplusplus
}
#endif
#endif
