/* transformable.c - Transformable: T, R, S, M and the composite T R S M. */
#include "scene_internal.h"
#include <math.h>

/* Abstract: the Transformable classes chain to these entries. */
const m3g_transformable_class m3g_class_transformable = {
    .cls = {
        .id = M3G_CLASS_TRANSFORMABLE,
        .name = "Transformable",
        .base = &m3g_class_object3d,
        .is_compatible = m3g_transformable_is_compatible,
        .apply_animation = m3g_transformable_apply_animation,
        .animation_storage = m3g_transformable_animation_storage,
    },
};

m3g_transformable *m3g_as_transformable(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_TRANSFORMABLE) ? (m3g_transformable *)obj : NULL;
}

void m3g_transformable_init(m3g_transformable *t)
{
    t->orientation[3] = 1.0f;
    t->scale[0] = t->scale[1] = t->scale[2] = 1.0f;
    m3g_transform_set_identity(&t->matrix);
}

int m3g_transformable_is_compatible(int property)
{
    return property == M3G_ORIENTATION || property == M3G_SCALE || property == M3G_TRANSLATION;
}

void m3g_transformable_apply_animation(m3g_object *obj, int property, const float *v, int n)
{
    m3g_transformable *t = (m3g_transformable *)obj;
    switch (property) {
    case M3G_ORIENTATION:
        memcpy(t->orientation, v, sizeof t->orientation);
        m3g_quat_normalize(t->orientation);
        break;
    case M3G_SCALE:
        if (n == 1) {
            t->scale[0] = t->scale[1] = t->scale[2] = v[0];
        } else {
            memcpy(t->scale, v, sizeof t->scale);
        }
        break;
    case M3G_TRANSLATION:
        memcpy(t->translation, v, sizeof t->translation);
        break;
    default:
        break;
    }
}

/* The storage m3g_transformable_apply_animation copies T, R and S into
 * (a uniform, 1-component SCALE is spread: not a plain copy). */
float *m3g_transformable_animation_storage(m3g_object *obj, int property, int count, int *how)
{
    m3g_transformable *t = (m3g_transformable *)obj;
    *how = M3G_ANIM_STORE_COPY;
    if (property == M3G_ORIENTATION && count == 4) {
        *how = M3G_ANIM_STORE_QUAT;
        return t->orientation;
    }
    if (property == M3G_SCALE && count == 3)
        return t->scale;
    if (property == M3G_TRANSLATION && count == 3)
        return t->translation;
    return NULL;
}

/* Unit quaternion for `angle` degrees about (ax, ay, az). */
static m3g_status angle_axis(float angle, float ax, float ay, float az, float q[4])
{
    float len, h;
    if (angle == 0.0f) {
        q[0] = q[1] = q[2] = 0.0f;
        q[3] = 1.0f;
        return M3G_OK;
    }
    len = sqrtf(ax * ax + ay * ay + az * az);
    if (!(len > 0.0f))
        return M3G_INVALID_VALUE;
    h = glm_rad(angle) * 0.5f;
    q[0] = ax / len * sinf(h);
    q[1] = ay / len * sinf(h);
    q[2] = az / len * sinf(h);
    q[3] = cosf(h);
    return M3G_OK;
}

m3g_status m3g_transformable_set_orientation(m3g_transformable *t, float angle, float ax,
                                             float ay, float az)
{
    return angle_axis(angle, ax, ay, az, t->orientation);
}

m3g_status m3g_transformable_post_rotate(m3g_transformable *t, float angle, float ax, float ay,
                                         float az)
{
    float q[4];
    m3g_status st = angle_axis(angle, ax, ay, az, q);
    if (st != M3G_OK)
        return st;
    float r[4];
    glm_quat_mul(t->orientation, q, r); /* R <- R Rnew (cglm's mul must not alias) */
    memcpy(t->orientation, r, sizeof r);
    m3g_quat_normalize(t->orientation);
    return M3G_OK;
}

m3g_status m3g_transformable_pre_rotate(m3g_transformable *t, float angle, float ax, float ay,
                                        float az)
{
    float q[4];
    m3g_status st = angle_axis(angle, ax, ay, az, q);
    if (st != M3G_OK)
        return st;
    float r[4];
    glm_quat_mul(q, t->orientation, r); /* R <- Rnew R */
    memcpy(t->orientation, r, sizeof r);
    m3g_quat_normalize(t->orientation);
    return M3G_OK;
}

m3g_status m3g_transformable_get_orientation(const m3g_transformable *t, float *out, int count)
{
    const float *q = t->orientation;
    float len;
    if (!out)
        return M3G_NULL_POINTER;
    if (count < 4)
        return M3G_INVALID_VALUE;
    len = sqrtf(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    if (len < 1e-7f) {
        out[0] = 0.0f;
        out[1] = out[2] = 0.0f;
        out[3] = 1.0f;
        return M3G_OK;
    }
    out[0] = glm_deg(2.0f * acosf(glm_clamp(q[3], -1.0f, 1.0f)));
    out[1] = q[0] / len;
    out[2] = q[1] / len;
    out[3] = q[2] / len;
    return M3G_OK;
}

void m3g_transformable_get_orientation_quat(const m3g_transformable *t, float out[4])
{
    memcpy(out, t->orientation, sizeof t->orientation);
}

void m3g_transformable_set_scale(m3g_transformable *t, float sx, float sy, float sz)
{
    t->scale[0] = sx;
    t->scale[1] = sy;
    t->scale[2] = sz;
}

void m3g_transformable_scale(m3g_transformable *t, float sx, float sy, float sz)
{
    t->scale[0] *= sx;
    t->scale[1] *= sy;
    t->scale[2] *= sz;
}

static m3g_status get3(const float *v, float *out, int count)
{
    if (!out)
        return M3G_NULL_POINTER;
    if (count < 3)
        return M3G_INVALID_VALUE;
    memcpy(out, v, 3 * sizeof(float));
    return M3G_OK;
}

m3g_status m3g_transformable_get_scale(const m3g_transformable *t, float *out, int count)
{
    return get3(t->scale, out, count);
}

void m3g_transformable_set_translation(m3g_transformable *t, float tx, float ty, float tz)
{
    t->translation[0] = tx;
    t->translation[1] = ty;
    t->translation[2] = tz;
}

void m3g_transformable_translate(m3g_transformable *t, float tx, float ty, float tz)
{
    t->translation[0] += tx;
    t->translation[1] += ty;
    t->translation[2] += tz;
}

m3g_status m3g_transformable_get_translation(const m3g_transformable *t, float *out, int count)
{
    return get3(t->translation, out, count);
}

m3g_status m3g_transformable_set_transform(m3g_transformable *t, const m3g_transform *m)
{
    if (!m) {
        m3g_transform_set_identity(&t->matrix);
        return M3G_OK;
    }
    /* Nodes need an affine M: bottom row (0 0 0 1), i.e. m[3], m[7], m[11], m[15]. */
    if (!m3g_transformable_class_of(t)->general_matrix &&
        (m->m[3] != 0.0f || m->m[7] != 0.0f || m->m[11] != 0.0f || m->m[15] != 1.0f))
        return M3G_INVALID_VALUE;
    t->matrix = *m;
    return M3G_OK;
}

m3g_status m3g_transformable_get_transform(const m3g_transformable *t, m3g_transform *out)
{
    if (!out)
        return M3G_NULL_POINTER;
    *out = t->matrix;
    return M3G_OK;
}

void m3g_transformable_composite(const m3g_transformable *t, m3g_transform *out)
{
    m3g_transform r;
    vec3 tr = {t->translation[0], t->translation[1], t->translation[2]};
    vec3 sc = {t->scale[0], t->scale[1], t->scale[2]};
    float q[4];
    memcpy(q, t->orientation, sizeof q);
    glm_translate_make(M3G_MAT4(out), tr);
    glm_quat_rotate(M3G_MAT4(out), q, M3G_MAT4(&r));
    glm_scale(M3G_MAT4(&r), sc);
    glm_mat4_mul(M3G_MAT4(&r), M3G_CMAT4(&t->matrix), M3G_MAT4(out));
}

m3g_status m3g_transformable_get_composite_transform(const m3g_transformable *t,
                                                     m3g_transform *out)
{
    if (!out)
        return M3G_NULL_POINTER;
    m3g_transformable_composite(t, out);
    return M3G_OK;
}
