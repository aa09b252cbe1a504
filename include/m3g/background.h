/*
 * background.h - Background: how the color and depth buffers are cleared:
 * a color, an optional Image2D (RGB or RGBA) with a crop rectangle and
 * BORDER/REPEAT modes, and the color/depth clear enables.
 *
 * Ownership: the background holds a counted reference to its image; the getter
 * returns it borrowed. getReferences lists the image; duplicate shares it.
 *
 * Animatable (spec semantics 2.2): M3G_ALPHA (the color's alpha) and M3G_COLOR
 * (its RGB), each component clamped to [0, 1], times 255, rounded half away
 * from zero; M3G_CROP with 2 components (x, y rounded) or 4 (x, y, width,
 * height rounded, width and height clamped to >= 0). animate() does not
 * follow the image.
 */
#ifndef M3G_BACKGROUND_H
#define M3G_BACKGROUND_H

#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Image modes */
#define M3G_BORDER 32
#define M3G_REPEAT 33

/*
 * New Background (one reference to the caller): color 0x00000000, no image,
 * M3G_BORDER in X and Y, crop (0, 0, 0, 0), color and depth clear enabled.
 * Errors: M3G_NULL_POINTER (out NULL); M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_background_create(m3g_background **out);
/* NULL when obj is not a Background. */
M3G_API m3g_background *m3g_as_background(m3g_object *obj);

/* 0xAARRGGBB, alpha included. */
M3G_API void m3g_background_set_color(m3g_background *b, uint32_t argb);
M3G_API uint32_t m3g_background_get_color(const m3g_background *b);

/*
 * Sets the image (NULL: none; the background takes its own reference). A
 * non-NULL image resets the crop rectangle to (0, 0, width, height); NULL
 * leaves the crop as it is.
 * Errors: M3G_INVALID_VALUE (not an Image2D, or its format is neither M3G_RGB
 * nor M3G_RGBA); the old image is kept on error.
 */
M3G_API m3g_status m3g_background_set_image(m3g_background *b, m3g_image2d *image);
/* Borrowed, or NULL. */
M3G_API m3g_image2d *m3g_background_get_image(const m3g_background *b);
/* Errors: M3G_INVALID_VALUE (either not M3G_BORDER or M3G_REPEAT; nothing changes). */
M3G_API m3g_status m3g_background_set_image_mode(m3g_background *b, int mode_x, int mode_y);
M3G_API int m3g_background_get_image_mode_x(const m3g_background *b);
M3G_API int m3g_background_get_image_mode_y(const m3g_background *b);

/* The source rectangle of the image; x and y may be anything (also negative
 * or outside the image). Errors: M3G_INVALID_VALUE (width or height < 0;
 * nothing changes). */
M3G_API m3g_status m3g_background_set_crop(m3g_background *b, int32_t x, int32_t y,
                                           int32_t width, int32_t height);
M3G_API int32_t m3g_background_get_crop_x(const m3g_background *b);
M3G_API int32_t m3g_background_get_crop_y(const m3g_background *b);
M3G_API int32_t m3g_background_get_crop_width(const m3g_background *b);
M3G_API int32_t m3g_background_get_crop_height(const m3g_background *b);

/* Enables: any non-zero value is true; the getters return 0 or 1. */
M3G_API void m3g_background_set_color_clear_enable(m3g_background *b, int enable);
M3G_API int m3g_background_is_color_clear_enabled(const m3g_background *b);
M3G_API void m3g_background_set_depth_clear_enable(m3g_background *b, int enable);
M3G_API int m3g_background_is_depth_clear_enabled(const m3g_background *b);

#ifdef __cplusplus
}
#endif
#endif
