/*
 * m3g_types.h - status codes, constants and opaque handle types of the
 * M3G 1.1 (JSR 184) C API.
 *
 * Naming: the Java class Foo is the C type m3g_foo; the Java method
 * Foo.barBaz(...) is m3g_foo_bar_baz(m3g_foo *, ...); the constant Foo.BAR is
 * M3G_BAR (class prefix only where two classes share a name).
 *
 * Ownership: every m3g_*_create and m3g_object_duplicate hands the caller one
 * reference, released with m3g_object_unref. Getters that return objects
 * return *borrowed* pointers (no reference added); call m3g_object_ref to keep
 * one. Objects hold counted references to the objects they use.
 *
 * Receivers: the object a call acts on (its first parameter, m3g_foo *) is
 * never NULL; passing NULL is a programming error, caught by an assertion in
 * debug builds and undefined otherwise (the Java peers always hold one).
 * Release calls are the exception: m3g_object_unref(NULL) and the other
 * destroy/free calls ignore NULL. Other pointer arguments are checked where
 * the spec throws NullPointerException (M3G_NULL_POINTER), and documented.
 */
#ifndef M3G_TYPES_H
#define M3G_TYPES_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32) && defined(M3G_SHARED_BUILD)
#define M3G_API __declspec(dllexport)
#elif defined(__GNUC__)
#define M3G_API __attribute__((visibility("default")))
#else
#define M3G_API
#endif

/*
 * Result of every call that can fail. Each code maps to exactly one Java
 * exception (see native/jni/m3g_jni_errors.c). Why a call failed, where it
 * can say more than the status: the _ex calls and m3g_reasons.h.
 */
typedef enum m3g_status {
    M3G_OK = 0,
    M3G_INVALID_VALUE = 1,     /* IllegalArgumentException */
    M3G_INVALID_INDEX = 2,     /* IndexOutOfBoundsException */
    M3G_INVALID_OPERATION = 3, /* IllegalStateException */
    M3G_NULL_POINTER = 4,      /* NullPointerException */
    M3G_ARITHMETIC = 5,        /* ArithmeticException */
    M3G_IO = 6,                /* java.io.IOException */
    M3G_NO_MEMORY = 7          /* OutOfMemoryError */
} m3g_status;

/* A short English description of a status ("invalid value", ...). Never NULL. */
M3G_API const char *m3g_status_string(m3g_status status);

/* "Infinite" validity returned by animate(): the values never change. */
#define M3G_VALIDITY_INFINITE 0x7FFFFFFF

/* Class identifiers. Concrete classes use their .m3g file object type. */
typedef enum m3g_class_id {
    M3G_CLASS_ANIMATION_CONTROLLER = 1,
    M3G_CLASS_ANIMATION_TRACK = 2,
    M3G_CLASS_APPEARANCE = 3,
    M3G_CLASS_BACKGROUND = 4,
    M3G_CLASS_CAMERA = 5,
    M3G_CLASS_COMPOSITING_MODE = 6,
    M3G_CLASS_FOG = 7,
    M3G_CLASS_POLYGON_MODE = 8,
    M3G_CLASS_GROUP = 9,
    M3G_CLASS_IMAGE2D = 10,
    M3G_CLASS_TRIANGLE_STRIP_ARRAY = 11,
    M3G_CLASS_LIGHT = 12,
    M3G_CLASS_MATERIAL = 13,
    M3G_CLASS_MESH = 14,
    M3G_CLASS_MORPHING_MESH = 15,
    M3G_CLASS_SKINNED_MESH = 16,
    M3G_CLASS_TEXTURE2D = 17,
    M3G_CLASS_SPRITE3D = 18,
    M3G_CLASS_KEYFRAME_SEQUENCE = 19,
    M3G_CLASS_VERTEX_ARRAY = 20,
    M3G_CLASS_VERTEX_BUFFER = 21,
    M3G_CLASS_WORLD = 22,
    /* abstract classes */
    M3G_CLASS_OBJECT3D = 100,
    M3G_CLASS_TRANSFORMABLE = 101,
    M3G_CLASS_NODE = 102,
    M3G_CLASS_INDEX_BUFFER = 103
} m3g_class_id;

/* Opaque handles. Every one of them is an m3g_object and may be passed to
 * the m3g_object_* calls through M3G_OBJECT(). */
typedef struct m3g_object m3g_object;
typedef struct m3g_transformable m3g_transformable;
typedef struct m3g_node m3g_node;
typedef struct m3g_group m3g_group;
typedef struct m3g_world m3g_world;
typedef struct m3g_camera m3g_camera;
typedef struct m3g_light m3g_light;
typedef struct m3g_background m3g_background;
typedef struct m3g_fog m3g_fog;
typedef struct m3g_keyframe_sequence m3g_keyframe_sequence;
typedef struct m3g_animation_controller m3g_animation_controller;
typedef struct m3g_animation_track m3g_animation_track;
typedef struct m3g_appearance m3g_appearance;
typedef struct m3g_compositing_mode m3g_compositing_mode;
typedef struct m3g_polygon_mode m3g_polygon_mode;
typedef struct m3g_material m3g_material;
typedef struct m3g_image2d m3g_image2d;
typedef struct m3g_texture2d m3g_texture2d;
typedef struct m3g_vertex_array m3g_vertex_array;
typedef struct m3g_vertex_buffer m3g_vertex_buffer;
typedef struct m3g_index_buffer m3g_index_buffer;
typedef struct m3g_triangle_strip_array m3g_triangle_strip_array;
typedef struct m3g_mesh m3g_mesh;
typedef struct m3g_skinned_mesh m3g_skinned_mesh;
typedef struct m3g_morphing_mesh m3g_morphing_mesh;
typedef struct m3g_sprite3d m3g_sprite3d;
typedef struct m3g_ray_intersection m3g_ray_intersection;

/* Unchecked upcasts (a derived handle is always a valid base handle). */
#define M3G_OBJECT(p) ((m3g_object *)(p))
#define M3G_TRANSFORMABLE(p) ((m3g_transformable *)(p))
#define M3G_NODE(p) ((m3g_node *)(p))
#define M3G_GROUP(p) ((m3g_group *)(p))
#define M3G_MESH(p) ((m3g_mesh *)(p))
#define M3G_INDEX_BUFFER(p) ((m3g_index_buffer *)(p))

/* KeyframeSequence */
#define M3G_LINEAR 176
#define M3G_SLERP 177
#define M3G_SPLINE 178
#define M3G_SQUAD 179
#define M3G_STEP 180
#define M3G_CONSTANT 192
#define M3G_LOOP 193

/* AnimationTrack properties */
#define M3G_ALPHA 256
#define M3G_AMBIENT_COLOR 257
#define M3G_COLOR 258
#define M3G_CROP 259
#define M3G_DENSITY 260
#define M3G_DIFFUSE_COLOR 261
#define M3G_EMISSIVE_COLOR 262
#define M3G_FAR_DISTANCE 263
#define M3G_FIELD_OF_VIEW 264
#define M3G_INTENSITY 265
#define M3G_MORPH_WEIGHTS 266
#define M3G_NEAR_DISTANCE 267
#define M3G_ORIENTATION 268
#define M3G_PICKABILITY 269
#define M3G_SCALE 270
#define M3G_SHININESS 271
#define M3G_SPECULAR_COLOR 272
#define M3G_SPOT_ANGLE 273
#define M3G_SPOT_EXPONENT 274
#define M3G_TRANSLATION 275
#define M3G_VISIBILITY 276

/* Node alignment targets */
#define M3G_NONE 144
#define M3G_ORIGIN 145
#define M3G_X_AXIS 146
#define M3G_Y_AXIS 147
#define M3G_Z_AXIS 148

#ifdef __cplusplus
}
#endif
#endif
