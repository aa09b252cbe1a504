/*
 * texture2d.h - Texture2D: a Transformable (its composite transform maps
 * texture coordinates) holding an Image2D, with blending, wrapping, filtering
 * and a blend color.
 *
 * Ownership: the texture holds a counted reference to its image; the getter
 * returns it borrowed. getReferences lists the image; duplicate shares it.
 * Unlike a Node, a Texture2D accepts any matrix in
 * m3g_transformable_set_transform (no bottom-row rule).
 *
 * Animatable (spec semantics 2.2): M3G_ORIENTATION, M3G_SCALE,
 * M3G_TRANSLATION (as any Transformable) and M3G_COLOR (the blend color: each
 * component clamped to [0, 1], times 255, rounded half away from zero).
 * animate() does not follow the image.
 */
#ifndef M3G_TEXTURE2D_H
#define M3G_TEXTURE2D_H

#include "m3g_reasons.h"
#include "m3g_types.h"
#include "transformable.h"

#ifdef __cplusplus
extern "C" {
#endif

#define M3G_FILTER_BASE_LEVEL 208
#define M3G_FILTER_LINEAR 209
#define M3G_FILTER_NEAREST 210
#define M3G_FUNC_ADD 224
#define M3G_FUNC_BLEND 225
#define M3G_FUNC_DECAL 226
#define M3G_FUNC_MODULATE 227
#define M3G_FUNC_REPLACE 228
#define M3G_WRAP_CLAMP 240
#define M3G_WRAP_REPEAT 241

/* Largest image width or height a texture accepts (Graphics3D property
 * maxTextureDimension, spec semantics 7.5). */
#define M3G_MAX_TEXTURE_DIMENSION 4096

/*
 * New texture of `image` (one reference to the caller; the texture takes its
 * own reference to the image): identity transform, M3G_FUNC_MODULATE,
 * M3G_WRAP_REPEAT in S and T, level filter M3G_FILTER_BASE_LEVEL, image
 * filter M3G_FILTER_NEAREST, blend color 0x00000000.
 * Errors (reason): M3G_NULL_POINTER (OUT_NULL; IMAGE_NULL);
 * M3G_INVALID_VALUE (TEXTURE_NOT_IMAGE: image is not an Image2D;
 * TEXTURE_IMAGE_SIZE: its width or height is not a power of two or exceeds
 * M3G_MAX_TEXTURE_DIMENSION); M3G_NO_MEMORY.
 * Every call of this header that fails has an _ex variant that also gives
 * the reason (m3g_reasons.h).
 */
M3G_API m3g_status m3g_texture2d_create(m3g_image2d *image, m3g_texture2d **out);
M3G_API m3g_status m3g_texture2d_create_ex(m3g_image2d *image, m3g_texture2d **out,
                                           m3g_reason *why);
/* NULL when obj is not a Texture2D. */
M3G_API m3g_texture2d *m3g_as_texture2d(m3g_object *obj);

/* Errors: as m3g_texture2d_create (M3G_NULL_POINTER, M3G_INVALID_VALUE, with
 * the same reasons); the old image is kept on error. */
M3G_API m3g_status m3g_texture2d_set_image(m3g_texture2d *t, m3g_image2d *image);
M3G_API m3g_status m3g_texture2d_set_image_ex(m3g_texture2d *t, m3g_image2d *image,
                                              m3g_reason *why);
/* Borrowed; never NULL. */
M3G_API m3g_image2d *m3g_texture2d_get_image(const m3g_texture2d *t);

/* Errors: M3G_INVALID_VALUE (TEXTURE_BLENDING: not M3G_FUNC_ADD ..
 * M3G_FUNC_REPLACE, 224..228). */
M3G_API m3g_status m3g_texture2d_set_blending(m3g_texture2d *t, int func);
M3G_API m3g_status m3g_texture2d_set_blending_ex(m3g_texture2d *t, int func, m3g_reason *why);
M3G_API int m3g_texture2d_get_blending(const m3g_texture2d *t);
/* Errors: M3G_INVALID_VALUE (TEXTURE_WRAPPING: either not M3G_WRAP_CLAMP or
 * M3G_WRAP_REPEAT; nothing changes). */
M3G_API m3g_status m3g_texture2d_set_wrapping(m3g_texture2d *t, int wrap_s, int wrap_t);
M3G_API m3g_status m3g_texture2d_set_wrapping_ex(m3g_texture2d *t, int wrap_s, int wrap_t,
                                                 m3g_reason *why);
M3G_API int m3g_texture2d_get_wrapping_s(const m3g_texture2d *t);
M3G_API int m3g_texture2d_get_wrapping_t(const m3g_texture2d *t);
/* level_filter: M3G_FILTER_BASE_LEVEL, M3G_FILTER_LINEAR or
 * M3G_FILTER_NEAREST; image_filter: M3G_FILTER_LINEAR or M3G_FILTER_NEAREST.
 * Drawing an RGB or RGBA image made from a palette uses the base level
 * whatever the level filter (image2d.h); the getters report what was set.
 * Errors: M3G_INVALID_VALUE (TEXTURE_LEVEL_FILTER, TEXTURE_IMAGE_FILTER:
 * anything else; nothing changes). */
M3G_API m3g_status m3g_texture2d_set_filtering(m3g_texture2d *t, int level_filter,
                                               int image_filter);
M3G_API m3g_status m3g_texture2d_set_filtering_ex(m3g_texture2d *t, int level_filter,
                                                  int image_filter, m3g_reason *why);
M3G_API int m3g_texture2d_get_level_filter(const m3g_texture2d *t);
M3G_API int m3g_texture2d_get_image_filter(const m3g_texture2d *t);
/* rgb as 0x??RRGGBB; the top byte is ignored. */
M3G_API void m3g_texture2d_set_blend_color(m3g_texture2d *t, uint32_t rgb);
/* 0x00RRGGBB. */
M3G_API uint32_t m3g_texture2d_get_blend_color(const m3g_texture2d *t);

#ifdef __cplusplus
}
#endif
#endif
