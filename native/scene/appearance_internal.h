/*
 * appearance_internal.h - structs of the appearance class group
 * (Appearance, CompositingMode, PolygonMode, Material, Fog, Image2D,
 * Texture2D, Background) and the color helpers they share. Readers outside
 * this group use the public API.
 */
#ifndef M3G_APPEARANCE_INTERNAL_H
#define M3G_APPEARANCE_INTERNAL_H

#include "scene_internal.h"

struct m3g_compositing_mode {
    m3g_object base;
    int blending;
    float alpha_threshold;
    float depth_offset_factor;
    float depth_offset_units;
    uint8_t depth_test;
    uint8_t depth_write;
    uint8_t color_write;
    uint8_t alpha_write;
};

struct m3g_polygon_mode {
    m3g_object base;
    int culling;
    int shading;
    int winding;
    uint8_t two_sided_lighting;
    uint8_t local_camera_lighting;
    uint8_t perspective_correction;
};

struct m3g_material {
    m3g_object base;
    uint32_t ambient;  /* 0x00RRGGBB */
    uint32_t diffuse;  /* 0xAARRGGBB */
    uint32_t emissive; /* 0x00RRGGBB */
    uint32_t specular; /* 0x00RRGGBB */
    float shininess;
    uint8_t vertex_color_tracking;
};

struct m3g_fog {
    m3g_object base;
    int mode;
    float density;
    float near_distance;
    float far_distance;
    uint32_t color; /* 0x00RRGGBB */
};

struct m3g_image2d {
    m3g_object base;
    int format;
    int width;
    int height;
    int bpp;          /* bytes per pixel of format */
    uint8_t is_mutable;
    /* made from a palette in RGB or RGBA: the spec lead's core keeps such an
     * image paletted and draws it without mipmaps (see gl_emitter.c) */
    uint8_t is_paletted;
    uint8_t *pixels;  /* owned, pixel_bytes long (NULL only in a failed duplicate) */
    size_t pixel_bytes;
    uint32_t version; /* bumped by every change of the pixels (set, rendering into it) */
};

struct m3g_texture2d {
    m3g_transformable transformable;
    m3g_image2d *image; /* counted, never NULL after creation */
    uint32_t blend_color; /* 0x00RRGGBB */
    int blending;
    int wrap_s;
    int wrap_t;
    int level_filter;
    int image_filter;
};

struct m3g_background {
    m3g_object base;
    uint32_t color; /* 0xAARRGGBB */
    m3g_image2d *image; /* counted, or NULL */
    int mode_x;
    int mode_y;
    int32_t crop_x, crop_y, crop_width, crop_height;
    uint8_t color_clear;
    uint8_t depth_clear;
};

struct m3g_appearance {
    m3g_object base;
    int layer;
    /* counted, or NULL */
    m3g_compositing_mode *compositing_mode;
    m3g_fog *fog;
    m3g_polygon_mode *polygon_mode;
    m3g_material *material;
    m3g_texture2d *textures[M3G_NUM_TEXTURE_UNITS];
};

extern const m3g_class m3g_class_compositing_mode;
extern const m3g_class m3g_class_polygon_mode;
extern const m3g_class m3g_class_material;
extern const m3g_class m3g_class_fog;
extern const m3g_class m3g_class_image2d;
extern const m3g_transformable_class m3g_class_texture2d;
extern const m3g_class m3g_class_background;
extern const m3g_class m3g_class_appearance;

/* An animated color component (spec semantics 2.2): clamped to [0, 1], times
 * 255, rounded half away from zero. */
static inline uint32_t m3g_color_byte(float c)
{
    return (uint32_t)m3g_round_to_int((double)m3g_clampf(c, 0.0f, 1.0f) * 255.0);
}

/* rgb (3 components) into the low 24 bits of `color`, keeping its alpha. */
static inline uint32_t m3g_color_with_rgb(uint32_t color, const float *rgb)
{
    return (color & 0xFF000000u) | (m3g_color_byte(rgb[0]) << 16) |
           (m3g_color_byte(rgb[1]) << 8) | m3g_color_byte(rgb[2]);
}

/* `alpha` into the top byte of `color`, keeping its RGB. */
static inline uint32_t m3g_color_with_alpha(uint32_t color, float alpha)
{
    return (color & 0x00FFFFFFu) | (m3g_color_byte(alpha) << 24);
}

#endif
