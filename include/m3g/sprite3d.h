/*
 * sprite3d.h - Sprite3D: a Node drawing a rectangle of an Image2D facing
 * the screen, scaled (a 1 x 1 square in its own coordinates, centred on its
 * origin, shrinking with distance) or unscaled (crop-sized in pixels), with
 * an optional Appearance (of which a sprite uses the CompositingMode and
 * Fog).
 *
 * Crop: the source rectangle (x, y, width, height) in image pixels, x and y
 * anything; a negative width or height mirrors the image in that direction.
 * Only the part of the rectangle inside the image is drawn (and picked).
 *
 * Ownership: the sprite holds counted references to its image (never NULL)
 * and appearance (may be NULL); the getters return them borrowed.
 * getReferences lists the image, then the appearance when set. duplicate
 * shares both. animate() follows the appearance, not the image (spec 4).
 *
 * Animatable (spec semantics 2.2), besides the Node properties: M3G_CROP
 * with 2 components (x, y, rounded half away from zero) or 4 (x, y, width,
 * height, rounded, width and height then clamped to
 * [-M3G_MAX_TEXTURE_DIMENSION, M3G_MAX_TEXTURE_DIMENSION]).
 */
#ifndef M3G_SPRITE3D_H
#define M3G_SPRITE3D_H

#include "m3g_types.h"
#include "transform.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Largest |width| and |height| of a crop rectangle (Graphics3D property
 * maxSpriteCropDimension, spec semantics 7.5). */
#define M3G_MAX_SPRITE_CROP_DIMENSION 4096

/*
 * New Sprite3D (one reference to the caller; the sprite takes its own
 * references to image and appearance). The crop is (0, 0, width, height) of
 * the image, each size clamped to M3G_MAX_SPRITE_CROP_DIMENSION. `scaled`:
 * any non-zero value is true.
 * Errors: M3G_NULL_POINTER (out or image NULL); M3G_INVALID_VALUE (image is
 * not an Image2D, or appearance, when not NULL, is not an Appearance);
 * M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_sprite3d_create(int scaled, m3g_image2d *image, m3g_appearance *appearance,
                                       m3g_sprite3d **out);
/* NULL when obj is not a Sprite3D. */
M3G_API m3g_sprite3d *m3g_as_sprite3d(m3g_object *obj);

/* 1 for a scaled sprite, else 0 (fixed at creation). */
M3G_API int m3g_sprite3d_is_scaled(const m3g_sprite3d *s);

/* Replaces the image and resets the crop to (0, 0, width, height) as in
 * m3g_sprite3d_create. Errors (nothing changes): M3G_NULL_POINTER (image
 * NULL); M3G_INVALID_VALUE (not an Image2D). */
M3G_API m3g_status m3g_sprite3d_set_image(m3g_sprite3d *s, m3g_image2d *image);
/* Borrowed; never NULL. */
M3G_API m3g_image2d *m3g_sprite3d_get_image(const m3g_sprite3d *s);

/* NULL removes the appearance (the sprite is then not drawn nor picked).
 * Errors: M3G_INVALID_VALUE (not an Appearance; nothing changes). */
M3G_API m3g_status m3g_sprite3d_set_appearance(m3g_sprite3d *s, m3g_appearance *appearance);
/* Borrowed, or NULL. */
M3G_API m3g_appearance *m3g_sprite3d_get_appearance(const m3g_sprite3d *s);

/* Errors (nothing changes): M3G_INVALID_VALUE (|width| or |height| greater
 * than M3G_MAX_SPRITE_CROP_DIMENSION). */
M3G_API m3g_status m3g_sprite3d_set_crop(m3g_sprite3d *s, int32_t x, int32_t y, int32_t width,
                                         int32_t height);
M3G_API int32_t m3g_sprite3d_get_crop_x(const m3g_sprite3d *s);
M3G_API int32_t m3g_sprite3d_get_crop_y(const m3g_sprite3d *s);
/* Negative when mirrored. */
M3G_API int32_t m3g_sprite3d_get_crop_width(const m3g_sprite3d *s);
M3G_API int32_t m3g_sprite3d_get_crop_height(const m3g_sprite3d *s);

#ifdef __cplusplus
}
#endif
#endif
