/* texture2d.c - Texture2D: a Transformable with an image, blending, wrapping, filtering. */
#include "appearance_internal.h"

static void texture_destroy(m3g_object *obj)
{
    m3g_object_unref(&((m3g_texture2d *)obj)->image->base);
}

static int texture_references(m3g_object *obj, m3g_object **refs)
{
    if (refs)
        refs[0] = &((m3g_texture2d *)obj)->image->base;
    return 1;
}

/* A copy shares the image. */
static m3g_status texture_duplicate(m3g_object *src, m3g_object *dst)
{
    (void)src;
    m3g_object_ref(&((m3g_texture2d *)dst)->image->base);
    return M3G_OK;
}

static int texture_is_compatible(int property)
{
    return property == M3G_COLOR || m3g_transformable_is_compatible(property);
}

/* COLOR is the blend color (spec semantics 2.2); the rest is Transformable's. */
static void texture_apply_animation(m3g_object *obj, int property, const float *v, int n)
{
    if (property == M3G_COLOR)
        ((m3g_texture2d *)obj)->blend_color = m3g_color_with_rgb(0, v);
    else
        m3g_transformable_apply_animation(obj, property, v, n);
}

const m3g_transformable_class m3g_class_texture2d = {
    .cls = {
        .id = M3G_CLASS_TEXTURE2D,
        .name = "Texture2D",
        .base = &m3g_class_transformable.cls,
        .size = sizeof(m3g_texture2d),
        .destroy = texture_destroy,
        .get_references = texture_references,
        .duplicate = texture_duplicate,
        .is_compatible = texture_is_compatible,
        .apply_animation = texture_apply_animation,
        .animation_storage = m3g_transformable_animation_storage,
        /* animate() does not follow the image */
    },
    .general_matrix = 1,
};

m3g_texture2d *m3g_as_texture2d(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_TEXTURE2D) ? (m3g_texture2d *)obj : NULL;
}

static int is_power_of_two(int n)
{
    return n > 0 && (n & (n - 1)) == 0;
}

static m3g_status check_image(m3g_image2d *image, m3g_reason *why)
{
    if (!image)
        return m3g_fail(why, M3G_REASON_IMAGE_NULL);
    if (!m3g_object_is_instance(&image->base, M3G_CLASS_IMAGE2D))
        return m3g_fail(why, M3G_REASON_TEXTURE_NOT_IMAGE);
    if (!is_power_of_two(image->width) || !is_power_of_two(image->height) ||
        image->width > M3G_MAX_TEXTURE_DIMENSION || image->height > M3G_MAX_TEXTURE_DIMENSION)
        return m3g_fail(why, M3G_REASON_TEXTURE_IMAGE_SIZE);
    return M3G_OK;
}

m3g_status m3g_texture2d_create(m3g_image2d *image, m3g_texture2d **out)
{
    return m3g_texture2d_create_ex(image, out, NULL);
}

m3g_status m3g_texture2d_create_ex(m3g_image2d *image, m3g_texture2d **out, m3g_reason *why)
{
    m3g_texture2d *t;
    m3g_status st;
    m3g_why_clear(why);
    if (!out)
        return m3g_fail(why, M3G_REASON_OUT_NULL);
    *out = NULL;
    st = check_image(image, why);
    if (st != M3G_OK)
        return st;
    t = (m3g_texture2d *)m3g_object_new(&m3g_class_texture2d.cls);
    if (!t)
        return m3g_fail(why, M3G_REASON_NO_MEMORY);
    m3g_transformable_init(&t->transformable);
    t->image = (m3g_image2d *)m3g_object_ref(&image->base);
    t->blending = M3G_FUNC_MODULATE;
    t->wrap_s = t->wrap_t = M3G_WRAP_REPEAT;
    t->level_filter = M3G_FILTER_BASE_LEVEL;
    t->image_filter = M3G_FILTER_NEAREST;
    *out = t;
    return M3G_OK;
}

m3g_status m3g_texture2d_set_image(m3g_texture2d *t, m3g_image2d *image)
{
    return m3g_texture2d_set_image_ex(t, image, NULL);
}

m3g_status m3g_texture2d_set_image_ex(m3g_texture2d *t, m3g_image2d *image, m3g_reason *why)
{
    m3g_status st;
    m3g_why_clear(why);
    st = check_image(image, why);
    if (st != M3G_OK)
        return st;
    m3g_object_ref(&image->base);
    m3g_object_unref(&t->image->base);
    t->image = image;
    return M3G_OK;
}

m3g_image2d *m3g_texture2d_get_image(const m3g_texture2d *t)
{
    return t->image;
}

m3g_status m3g_texture2d_set_blending(m3g_texture2d *t, int func)
{
    return m3g_texture2d_set_blending_ex(t, func, NULL);
}

m3g_status m3g_texture2d_set_blending_ex(m3g_texture2d *t, int func, m3g_reason *why)
{
    m3g_why_clear(why);
    if (func < M3G_FUNC_ADD || func > M3G_FUNC_REPLACE)
        return m3g_fail(why, M3G_REASON_TEXTURE_BLENDING);
    t->blending = func;
    return M3G_OK;
}

int m3g_texture2d_get_blending(const m3g_texture2d *t)
{
    return t->blending;
}

static int is_wrap(int mode)
{
    return mode == M3G_WRAP_CLAMP || mode == M3G_WRAP_REPEAT;
}

m3g_status m3g_texture2d_set_wrapping(m3g_texture2d *t, int wrap_s, int wrap_t)
{
    return m3g_texture2d_set_wrapping_ex(t, wrap_s, wrap_t, NULL);
}

m3g_status m3g_texture2d_set_wrapping_ex(m3g_texture2d *t, int wrap_s, int wrap_t,
                                         m3g_reason *why)
{
    m3g_why_clear(why);
    if (!is_wrap(wrap_s) || !is_wrap(wrap_t))
        return m3g_fail(why, M3G_REASON_TEXTURE_WRAPPING);
    t->wrap_s = wrap_s;
    t->wrap_t = wrap_t;
    return M3G_OK;
}

int m3g_texture2d_get_wrapping_s(const m3g_texture2d *t)
{
    return t->wrap_s;
}

int m3g_texture2d_get_wrapping_t(const m3g_texture2d *t)
{
    return t->wrap_t;
}

m3g_status m3g_texture2d_set_filtering(m3g_texture2d *t, int level_filter, int image_filter)
{
    return m3g_texture2d_set_filtering_ex(t, level_filter, image_filter, NULL);
}

m3g_status m3g_texture2d_set_filtering_ex(m3g_texture2d *t, int level_filter, int image_filter,
                                          m3g_reason *why)
{
    m3g_why_clear(why);
    if (level_filter < M3G_FILTER_BASE_LEVEL || level_filter > M3G_FILTER_NEAREST)
        return m3g_fail(why, M3G_REASON_TEXTURE_LEVEL_FILTER);
    if (image_filter != M3G_FILTER_LINEAR && image_filter != M3G_FILTER_NEAREST)
        return m3g_fail(why, M3G_REASON_TEXTURE_IMAGE_FILTER);
    t->level_filter = level_filter;
    t->image_filter = image_filter;
    return M3G_OK;
}

int m3g_texture2d_get_level_filter(const m3g_texture2d *t)
{
    return t->level_filter;
}

int m3g_texture2d_get_image_filter(const m3g_texture2d *t)
{
    return t->image_filter;
}

void m3g_texture2d_set_blend_color(m3g_texture2d *t, uint32_t rgb)
{
    t->blend_color = rgb & 0x00FFFFFFu;
}

uint32_t m3g_texture2d_get_blend_color(const m3g_texture2d *t)
{
    return t->blend_color;
}
