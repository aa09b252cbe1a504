/* background.c - Background: clear color, optional image with crop and modes, clear enables. */
#include "appearance_internal.h"

static void background_destroy(m3g_object *obj)
{
    m3g_image2d *img = ((m3g_background *)obj)->image;
    if (img)
        m3g_object_unref(&img->base);
}

static int background_references(m3g_object *obj, m3g_object **refs)
{
    m3g_image2d *img = ((m3g_background *)obj)->image;
    if (!img)
        return 0;
    if (refs)
        refs[0] = &img->base;
    return 1;
}

/* A copy shares the image. */
static m3g_status background_duplicate(m3g_object *src, m3g_object *dst)
{
    m3g_image2d *img = ((m3g_background *)dst)->image;
    (void)src;
    if (img)
        m3g_object_ref(&img->base);
    return M3G_OK;
}

static int background_is_compatible(int property)
{
    return property == M3G_ALPHA || property == M3G_COLOR || property == M3G_CROP;
}

/* Spec semantics 2.2: ALPHA/COLOR clamped to [0, 1], x255, rounded, each
 * keeping the other part of the color; CROP rounded, width/height >= 0. */
static void background_apply_animation(m3g_object *obj, int property, const float *v, int n)
{
    m3g_background *b = (m3g_background *)obj;
    switch (property) {
    case M3G_ALPHA:
        b->color = m3g_color_with_alpha(b->color, v[0]);
        break;
    case M3G_COLOR:
        b->color = m3g_color_with_rgb(b->color, v);
        break;
    case M3G_CROP:
        b->crop_x = m3g_round_to_int(v[0]);
        b->crop_y = m3g_round_to_int(v[1]);
        if (n == 4) {
            int32_t w = m3g_round_to_int(v[2]), h = m3g_round_to_int(v[3]);
            b->crop_width = w > 0 ? w : 0;
            b->crop_height = h > 0 ? h : 0;
        }
        break;
    default:
        break;
    }
}

const m3g_class m3g_class_background = {
    .id = M3G_CLASS_BACKGROUND,
    .name = "Background",
    .base = &m3g_class_object3d,
    .size = sizeof(m3g_background),
    .destroy = background_destroy,
    .get_references = background_references,
    .duplicate = background_duplicate,
    .is_compatible = background_is_compatible,
    .apply_animation = background_apply_animation,
    /* animate() does not follow the image */
};

m3g_background *m3g_as_background(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_BACKGROUND) ? (m3g_background *)obj : NULL;
}

m3g_status m3g_background_create(m3g_background **out)
{
    m3g_background *b;
    if (!out)
        return M3G_NULL_POINTER;
    b = (m3g_background *)m3g_object_new(&m3g_class_background);
    *out = b;
    if (!b)
        return M3G_NO_MEMORY;
    b->mode_x = b->mode_y = M3G_BORDER;
    b->color_clear = b->depth_clear = 1;
    return M3G_OK;
}

void m3g_background_set_color(m3g_background *b, uint32_t argb)
{
    b->color = argb;
}

uint32_t m3g_background_get_color(const m3g_background *b)
{
    return b->color;
}

m3g_status m3g_background_set_image(m3g_background *b, m3g_image2d *image)
{
    if (image) {
        if (!m3g_object_is_instance(&image->base, M3G_CLASS_IMAGE2D) ||
            (image->format != M3G_RGB && image->format != M3G_RGBA))
            return M3G_INVALID_VALUE;
        m3g_object_ref(&image->base);
        b->crop_x = b->crop_y = 0;
        b->crop_width = image->width;
        b->crop_height = image->height;
    }
    if (b->image)
        m3g_object_unref(&b->image->base);
    b->image = image;
    return M3G_OK;
}

m3g_image2d *m3g_background_get_image(const m3g_background *b)
{
    return b->image;
}

static int is_mode(int mode)
{
    return mode == M3G_BORDER || mode == M3G_REPEAT;
}

m3g_status m3g_background_set_image_mode(m3g_background *b, int mode_x, int mode_y)
{
    if (!is_mode(mode_x) || !is_mode(mode_y))
        return M3G_INVALID_VALUE;
    b->mode_x = mode_x;
    b->mode_y = mode_y;
    return M3G_OK;
}

int m3g_background_get_image_mode_x(const m3g_background *b)
{
    return b->mode_x;
}

int m3g_background_get_image_mode_y(const m3g_background *b)
{
    return b->mode_y;
}

m3g_status m3g_background_set_crop(m3g_background *b, int32_t x, int32_t y, int32_t width,
                                   int32_t height)
{
    if (width < 0 || height < 0)
        return M3G_INVALID_VALUE;
    b->crop_x = x;
    b->crop_y = y;
    b->crop_width = width;
    b->crop_height = height;
    return M3G_OK;
}

int32_t m3g_background_get_crop_x(const m3g_background *b)
{
    return b->crop_x;
}

int32_t m3g_background_get_crop_y(const m3g_background *b)
{
    return b->crop_y;
}

int32_t m3g_background_get_crop_width(const m3g_background *b)
{
    return b->crop_width;
}

int32_t m3g_background_get_crop_height(const m3g_background *b)
{
    return b->crop_height;
}

void m3g_background_set_color_clear_enable(m3g_background *b, int enable)
{
    b->color_clear = enable != 0;
}

int m3g_background_is_color_clear_enabled(const m3g_background *b)
{
    return b->color_clear;
}

void m3g_background_set_depth_clear_enable(m3g_background *b, int enable)
{
    b->depth_clear = enable != 0;
}

int m3g_background_is_depth_clear_enabled(const m3g_background *b)
{
    return b->depth_clear;
}
