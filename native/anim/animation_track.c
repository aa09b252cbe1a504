/* animation_track.c - AnimationTrack: a sequence, a controller, a property. */
#include "anim_internal.h"

static void track_destroy(m3g_object *obj)
{
    m3g_animation_track *t = (m3g_animation_track *)obj;
    m3g_object_unref(&t->sequence->base);
    m3g_object_unref((m3g_object *)t->controller);
}

static int track_references(m3g_object *obj, m3g_object **refs)
{
    m3g_animation_track *t = (m3g_animation_track *)obj;
    int n = 0;
    if (refs)
        refs[n] = &t->sequence->base;
    n++;
    if (t->controller) {
        if (refs)
            refs[n] = &t->controller->base;
        n++;
    }
    return n;
}

static m3g_status track_duplicate(m3g_object *src, m3g_object *dst)
{
    m3g_animation_track *t = (m3g_animation_track *)dst;
    (void)src;
    m3g_object_ref(&t->sequence->base);
    m3g_object_ref((m3g_object *)t->controller);
    memset(&t->cursor, 0, sizeof t->cursor);
    return M3G_OK;
}

const m3g_class m3g_class_animation_track = {
    .id = M3G_CLASS_ANIMATION_TRACK,
    .name = "AnimationTrack",
    .base = &m3g_class_object3d,
    .size = sizeof(m3g_animation_track),
    .destroy = track_destroy,
    .get_references = track_references,
    .duplicate = track_duplicate,
};

m3g_animation_track *m3g_as_animation_track(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_ANIMATION_TRACK) ? (m3g_animation_track *)obj
                                                                    : NULL;
}

int m3g_animation_track_is_valid_size(int property, int n)
{
    switch (property) {
    case M3G_ALPHA:
    case M3G_DENSITY:
    case M3G_FAR_DISTANCE:
    case M3G_FIELD_OF_VIEW:
    case M3G_INTENSITY:
    case M3G_NEAR_DISTANCE:
    case M3G_PICKABILITY:
    case M3G_SHININESS:
    case M3G_SPOT_ANGLE:
    case M3G_SPOT_EXPONENT:
    case M3G_VISIBILITY:
        return n == 1;
    case M3G_AMBIENT_COLOR:
    case M3G_COLOR:
    case M3G_DIFFUSE_COLOR:
    case M3G_EMISSIVE_COLOR:
    case M3G_SPECULAR_COLOR:
    case M3G_TRANSLATION:
        return n == 3;
    case M3G_CROP:
        return n == 2 || n == 4;
    case M3G_MORPH_WEIGHTS:
        return n >= 1;
    case M3G_ORIENTATION:
        return n == 4;
    case M3G_SCALE:
        return n == 1 || n == 3;
    default:
        return 0;
    }
}

m3g_status m3g_animation_track_create(m3g_keyframe_sequence *sequence, int property,
                                      m3g_animation_track **out)
{
    m3g_animation_track *t;
    if (!out)
        return M3G_NULL_POINTER;
    *out = NULL;
    if (!sequence)
        return M3G_NULL_POINTER;
    if (property < M3G_ALPHA || property > M3G_VISIBILITY ||
        !m3g_animation_track_is_valid_size(property, sequence->component_count))
        return M3G_INVALID_VALUE;
    t = (m3g_animation_track *)m3g_object_new(&m3g_class_animation_track);
    if (!t)
        return M3G_NO_MEMORY;
    t->sequence = (m3g_keyframe_sequence *)m3g_object_ref(&sequence->base);
    t->property = property;
    *out = t;
    return M3G_OK;
}

void m3g_animation_track_set_controller(m3g_animation_track *t,
                                        m3g_animation_controller *controller)
{
    m3g_object_ref((m3g_object *)controller);
    m3g_object_unref((m3g_object *)t->controller);
    t->controller = controller;
    m3g_object_touch(&t->base); /* animation plans list the track's controller */
}

m3g_animation_controller *m3g_animation_track_get_controller(const m3g_animation_track *t)
{
    return t->controller;
}
m3g_keyframe_sequence *m3g_animation_track_get_keyframe_sequence(const m3g_animation_track *t)
{
    return t->sequence;
}
int m3g_animation_track_get_target_property(const m3g_animation_track *t)
{
    return t->property;
}
