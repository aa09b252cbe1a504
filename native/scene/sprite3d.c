/* sprite3d.c - Sprite3D: image, appearance, crop rectangle. */
#include "nodes_internal.h"

static int sprite_is_compatible(int property)
{
    return property == M3G_CROP || m3g_node_is_compatible(property);
}

static int32_t clamp_size(int32_t v, int32_t max)
{
    return v < -max ? -max : (v > max ? max : v);
}

static void sprite_apply_animation(m3g_object *obj, int property, const float *v, int count)
{
    m3g_sprite3d *s = (m3g_sprite3d *)obj;
    if (property != M3G_CROP) {
        m3g_node_apply_animation(obj, property, v, count);
        return;
    }
    s->crop[0] = m3g_round_to_int(v[0]);
    s->crop[1] = m3g_round_to_int(v[1]);
    if (count >= 4) {
        s->crop[2] = clamp_size(m3g_round_to_int(v[2]), M3G_MAX_TEXTURE_DIMENSION);
        s->crop[3] = clamp_size(m3g_round_to_int(v[3]), M3G_MAX_TEXTURE_DIMENSION);
    }
}

static void sprite_destroy(m3g_object *obj)
{
    m3g_sprite3d *s = (m3g_sprite3d *)obj;
    m3g_node_destroy(obj);
    m3g_object_unref(s->image);
    m3g_object_unref(s->appearance);
}

static int sprite_references(m3g_object *obj, m3g_object **refs)
{
    m3g_sprite3d *s = (m3g_sprite3d *)obj;
    int n = 0;
    if (s->image) {
        if (refs)
            refs[n] = s->image;
        n++;
    }
    if (s->appearance) {
        if (refs)
            refs[n] = s->appearance;
        n++;
    }
    return n;
}

static m3g_status sprite_duplicate(m3g_object *src, m3g_object *dst)
{
    m3g_sprite3d *d = (m3g_sprite3d *)dst;
    m3g_status st = m3g_node_duplicate(src, dst);
    m3g_object_ref(d->image); /* shared */
    m3g_object_ref(d->appearance);
    return st;
}

static int sprite_animated_reference_count(m3g_object *obj)
{
    (void)obj;
    return 1;
}

static m3g_object *sprite_animated_reference(m3g_object *obj, int index)
{
    (void)index;
    return ((m3g_sprite3d *)obj)->appearance;
}

const m3g_node_class m3g_class_sprite3d = {
    .transformable.cls = {
        .id = M3G_CLASS_SPRITE3D,
        .name = "Sprite3D",
        .base = &m3g_class_node.transformable.cls,
        .size = sizeof(m3g_sprite3d),
        .destroy = sprite_destroy,
        .get_references = sprite_references,
        .duplicate = sprite_duplicate,
        .is_compatible = sprite_is_compatible,
        .apply_animation = sprite_apply_animation,
        .animation_storage = m3g_transformable_animation_storage,
        .animated_reference_count = sprite_animated_reference_count,
        .animated_reference = sprite_animated_reference,
    },
};

static m3g_object *obj_of(m3g_sprite3d *s)
{
    return &s->node.transformable.base;
}

m3g_sprite3d *m3g_as_sprite3d(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_SPRITE3D) ? (m3g_sprite3d *)obj : NULL;
}

static m3g_status check_image(m3g_image2d *image)
{
    if (!image)
        return M3G_NULL_POINTER;
    if (!m3g_object_is_instance((m3g_object *)image, M3G_CLASS_IMAGE2D))
        return M3G_INVALID_VALUE;
    return M3G_OK;
}

static m3g_status check_appearance(m3g_appearance *appearance)
{
    if (appearance && !m3g_object_is_instance((m3g_object *)appearance, M3G_CLASS_APPEARANCE))
        return M3G_INVALID_VALUE;
    return M3G_OK;
}

/* Takes image (checked) and resets the crop to it. */
static void take_image(m3g_sprite3d *s, m3g_image2d *image)
{
    int w = m3g_image2d_get_width(image), h = m3g_image2d_get_height(image);
    m3g_object_ref((m3g_object *)image);
    m3g_object_unref(s->image);
    s->image = (m3g_object *)image;
    s->crop[0] = s->crop[1] = 0;
    s->crop[2] = w < M3G_MAX_SPRITE_CROP_DIMENSION ? w : M3G_MAX_SPRITE_CROP_DIMENSION;
    s->crop[3] = h < M3G_MAX_SPRITE_CROP_DIMENSION ? h : M3G_MAX_SPRITE_CROP_DIMENSION;
}

m3g_status m3g_sprite3d_create(int scaled, m3g_image2d *image, m3g_appearance *appearance,
                               m3g_sprite3d **out)
{
    m3g_sprite3d *s;
    m3g_status st;
    if (!out)
        return M3G_NULL_POINTER;
    *out = NULL;
    if ((st = check_image(image)) != M3G_OK || (st = check_appearance(appearance)) != M3G_OK)
        return st;
    s = (m3g_sprite3d *)m3g_object_new(&m3g_class_sprite3d.transformable.cls);
    if (!s)
        return M3G_NO_MEMORY;
    m3g_node_init(&s->node);
    s->scaled = scaled != 0;
    take_image(s, image);
    s->appearance = m3g_object_ref((m3g_object *)appearance);
    *out = s;
    return M3G_OK;
}

int m3g_sprite3d_is_scaled(const m3g_sprite3d *s)
{
    return s->scaled;
}

m3g_status m3g_sprite3d_set_image(m3g_sprite3d *s, m3g_image2d *image)
{
    m3g_status st = check_image(image);
    if (st != M3G_OK)
        return st;
    take_image(s, image);
    return M3G_OK;
}

m3g_image2d *m3g_sprite3d_get_image(const m3g_sprite3d *s)
{
    return (m3g_image2d *)s->image;
}

m3g_status m3g_sprite3d_set_appearance(m3g_sprite3d *s, m3g_appearance *appearance)
{
    m3g_status st = check_appearance(appearance);
    if (st != M3G_OK)
        return st;
    m3g_object_ref((m3g_object *)appearance);
    m3g_object_unref(s->appearance);
    s->appearance = (m3g_object *)appearance;
    m3g_object_touch(obj_of(s));
    return M3G_OK;
}

m3g_appearance *m3g_sprite3d_get_appearance(const m3g_sprite3d *s)
{
    return (m3g_appearance *)s->appearance;
}

m3g_status m3g_sprite3d_set_crop(m3g_sprite3d *s, int32_t x, int32_t y, int32_t width,
                                 int32_t height)
{
    const int32_t max = M3G_MAX_SPRITE_CROP_DIMENSION;
    if (width < -max || width > max || height < -max || height > max)
        return M3G_INVALID_VALUE;
    s->crop[0] = x;
    s->crop[1] = y;
    s->crop[2] = width;
    s->crop[3] = height;
    return M3G_OK;
}

int32_t m3g_sprite3d_get_crop_x(const m3g_sprite3d *s)
{
    return s->crop[0];
}

int32_t m3g_sprite3d_get_crop_y(const m3g_sprite3d *s)
{
    return s->crop[1];
}

int32_t m3g_sprite3d_get_crop_width(const m3g_sprite3d *s)
{
    return s->crop[2];
}

int32_t m3g_sprite3d_get_crop_height(const m3g_sprite3d *s)
{
    return s->crop[3];
}
