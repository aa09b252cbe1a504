/*
 * format.h - the .m3g file format (semantics section 8), stated once for the
 * loader and the writer (not installed): the object types and the parts
 * their data starts with, the section and header layout, and the encodings
 * of the basic field types. Everything both sides must agree on is here.
 */
#ifndef M3G_IO_FORMAT_H
#define M3G_IO_FORMAT_H

#include "m3g_internal.h"

/* ---- file and sections (8.2) ------------------------------------------- */

/* The 12-byte file identifier: "\xABJSR184\xBB\r\n\x1A\n". */
extern const uint8_t m3g_io_file_identifier[12];

/* Section CompressionScheme values. */
#define M3G_IO_SCHEME_NONE 0
#define M3G_IO_SCHEME_ZLIB 1

/* A section: CompressionScheme (1), TotalSectionLength (4),
 * UncompressedLength (4), the objects, Checksum (4, Adler-32 over all the
 * bytes before it). */
#define M3G_IO_SECTION_HEAD 9
#define M3G_IO_SECTION_OVERHEAD 13

/* An object: ObjectType (1), Length (4), then Length bytes of data. */
#define M3G_IO_OBJECT_HEAD 5

/* The Adler-32 a section stores for its first n bytes. */
uint32_t m3g_io_section_checksum(const uint8_t *p, size_t n);

/* zlib allocation hooks routed to m3g_alloc (so the allocator hooks and the
 * out-of-memory tests see zlib's blocks). opaque is unused. */
void *m3g_io_zalloc(void *opaque, unsigned items, unsigned size);
void m3g_io_zfree(void *opaque, void *p);

/* ---- the header object (8.4) ------------------------------------------- */

/* The only file format version (ambiguity 5). */
#define M3G_IO_VERSION_MAJOR 1
#define M3G_IO_VERSION_MINOR 0

/* Header data before AuthoringField: VersionNumber (2),
 * hasExternalReferences (1), TotalFileSize (4), ApproximateContentSize (4). */
#define M3G_IO_HEADER_FIXED 11

/* ---- object types (8.3) ------------------------------------------------- */

#define M3G_IO_TYPE_HEADER 0
#define M3G_IO_TYPE_EXTERNAL_REFERENCE 255

/* ObjectIndex 0 is null; 1 is the header, so the first object is 2. */
#define M3G_IO_NULL_INDEX 0
#define M3G_IO_FIRST_OBJECT_INDEX 2

/*
 * The common data an object's data starts with (8.4); each part follows
 * the ones before it: Object3D, then Transformable, then Node, then the
 * Mesh data (vertex buffer and submeshes) that MorphingMesh and
 * SkinnedMesh extend.
 */
typedef enum m3g_io_part {
    M3G_IO_PART_OBJECT3D,
    M3G_IO_PART_TRANSFORMABLE,
    M3G_IO_PART_NODE,
    M3G_IO_PART_MESH
} m3g_io_part;

/*
 * The object types of the scene classes: X(ObjectType, class id, name,
 * common part, function stem). A concrete class id is its object type, so
 * the writer writes m3g_object_get_class() as the ObjectType. The loader
 * and the writer each build their table of rd_<stem> / wr_<stem> from it.
 */
#define M3G_IO_OBJECT_TYPES(X)                                                             \
    X(1, M3G_CLASS_ANIMATION_CONTROLLER, "AnimationController", OBJECT3D,                 \
      animation_controller)                                                                \
    X(2, M3G_CLASS_ANIMATION_TRACK, "AnimationTrack", OBJECT3D, animation_track)           \
    X(3, M3G_CLASS_APPEARANCE, "Appearance", OBJECT3D, appearance)                         \
    X(4, M3G_CLASS_BACKGROUND, "Background", OBJECT3D, background)                         \
    X(5, M3G_CLASS_CAMERA, "Camera", NODE, camera)                                         \
    X(6, M3G_CLASS_COMPOSITING_MODE, "CompositingMode", OBJECT3D, compositing_mode)        \
    X(7, M3G_CLASS_FOG, "Fog", OBJECT3D, fog)                                              \
    X(8, M3G_CLASS_POLYGON_MODE, "PolygonMode", OBJECT3D, polygon_mode)                    \
    X(9, M3G_CLASS_GROUP, "Group", NODE, group)                                            \
    X(10, M3G_CLASS_IMAGE2D, "Image2D", OBJECT3D, image2d)                                 \
    X(11, M3G_CLASS_TRIANGLE_STRIP_ARRAY, "TriangleStripArray", OBJECT3D,                  \
      triangle_strip_array)                                                                \
    X(12, M3G_CLASS_LIGHT, "Light", NODE, light)                                           \
    X(13, M3G_CLASS_MATERIAL, "Material", OBJECT3D, material)                              \
    X(14, M3G_CLASS_MESH, "Mesh", MESH, mesh)                                              \
    X(15, M3G_CLASS_MORPHING_MESH, "MorphingMesh", MESH, morphing_mesh)                    \
    X(16, M3G_CLASS_SKINNED_MESH, "SkinnedMesh", MESH, skinned_mesh)                       \
    X(17, M3G_CLASS_TEXTURE2D, "Texture2D", TRANSFORMABLE, texture2d)                      \
    X(18, M3G_CLASS_SPRITE3D, "Sprite3D", NODE, sprite3d)                                  \
    X(19, M3G_CLASS_KEYFRAME_SEQUENCE, "KeyframeSequence", OBJECT3D, keyframe_sequence)    \
    X(20, M3G_CLASS_VERTEX_ARRAY, "VertexArray", OBJECT3D, vertex_array)                   \
    X(21, M3G_CLASS_VERTEX_BUFFER, "VertexBuffer", OBJECT3D, vertex_buffer)                \
    X(22, M3G_CLASS_WORLD, "World", NODE, world)

/* Object types 1 .. M3G_IO_LAST_SCENE_TYPE are the table's. */
#define M3G_IO_LAST_SCENE_TYPE 22

/* Java class name of a class id ("?" for none). */
const char *m3g_io_class_name(m3g_class_id id);

/* Name of an object type for messages ("reserved type" for none). */
const char *m3g_io_type_name(unsigned type);

/* ---- field encodings (8.1, 8.4) ---------------------------------------- */

/* Little-endian integers; byte by byte, so never an unaligned access. */
static inline uint16_t m3g_io_get_le16(const uint8_t *p)
{
    return (uint16_t)(p[0] | (p[1] << 8));
}

static inline uint32_t m3g_io_get_le32(const uint8_t *p)
{
    return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) |
           ((uint32_t)p[3] << 24);
}

static inline void m3g_io_put_le16(uint8_t *p, unsigned v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
}

static inline void m3g_io_put_le32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
    p[2] = (uint8_t)(v >> 16);
    p[3] = (uint8_t)(v >> 24);
}

/* ColorRGB: R G B <-> 0x00RRGGBB; ColorRGBA: R G B A <-> 0xAARRGGBB. */
static inline uint32_t m3g_io_get_rgb(const uint8_t *p)
{
    return ((uint32_t)p[0] << 16) | ((uint32_t)p[1] << 8) | p[2];
}

static inline uint32_t m3g_io_get_rgba(const uint8_t *p)
{
    return ((uint32_t)p[3] << 24) | m3g_io_get_rgb(p);
}

static inline void m3g_io_put_rgb(uint8_t *p, uint32_t c)
{
    p[0] = (uint8_t)(c >> 16);
    p[1] = (uint8_t)(c >> 8);
    p[2] = (uint8_t)c;
}

static inline void m3g_io_put_rgba(uint8_t *p, uint32_t c)
{
    m3g_io_put_rgb(p, c);
    p[3] = (uint8_t)(c >> 24);
}

/* 1 when the bits of a Float32 are allowed in a file: normal or +0. */
static inline int m3g_io_float_bits_ok(uint32_t u)
{
    uint32_t e = (u >> 23) & 0xFF;
    return e != 0xFF && (e != 0 || u == 0);
}

/* A factor in 0..1 stored as a Byte (Node alphaFactor, CompositingMode
 * alphaThreshold): b / 255, and back rounded. */
static inline float m3g_io_unit_from_byte(uint8_t b)
{
    return b / 255.0f;
}

static inline unsigned m3g_io_byte_from_unit(float f)
{
    return (unsigned)m3g_round_to_int((double)m3g_clampf(f, 0.0f, 1.0f) * 255.0);
}

/* TriangleStripArray encoding: the width of startIndex (implicit indices),
 * or, plus M3G_IO_INDICES_EXPLICIT, of each explicit index. */
#define M3G_IO_INDICES_UINT32 0
#define M3G_IO_INDICES_UINT8 1
#define M3G_IO_INDICES_UINT16 2
#define M3G_IO_INDICES_EXPLICIT 128

/* KeyframeSequence encoding: Float32 values, or Byte / UInt16 quantised
 * between vectorBias and vectorBias + vectorScale. */
#define M3G_IO_KEYS_FLOAT 0
#define M3G_IO_KEYS_BYTE 1
#define M3G_IO_KEYS_UINT16 2

/* VertexArray encoding: values, or differences to the previous vertex's
 * (per component, wrapping: ambiguity 2). */
#define M3G_IO_VERTICES_RAW 0
#define M3G_IO_VERTICES_DELTA 1

/*
 * User parameter ids must be unique within an object. Sorts a copy of
 * ids[0..n-1]: 0 when they are unique, 1 with the duplicate in *dup, -1 when
 * the copy could not be allocated.
 */
int m3g_io_find_duplicate_id(const uint32_t *ids, uint32_t n, uint32_t *dup);

#endif
