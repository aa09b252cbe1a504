/* camera.c - Camera: GENERIC, PARALLEL and PERSPECTIVE projections. */
#include "nodes_internal.h"
#include <math.h>

static int camera_is_compatible(int property)
{
    return property == M3G_FIELD_OF_VIEW || property == M3G_NEAR_DISTANCE ||
           property == M3G_FAR_DISTANCE || m3g_node_is_compatible(property);
}

static void camera_apply_animation(m3g_object *obj, int property, const float *v, int count)
{
    m3g_camera *c = (m3g_camera *)obj;
    const int perspective = c->projection_type == M3G_PERSPECTIVE;
    switch (property) {
    case M3G_FIELD_OF_VIEW:
        c->fovy = perspective ? m3g_clampf(v[0], 0.0f, 180.0f) : (v[0] > 0.0f ? v[0] : 0.0f);
        break;
    case M3G_NEAR_DISTANCE:
        c->near_distance = perspective && !(v[0] > 0.0f) ? 0.0f : v[0];
        break;
    case M3G_FAR_DISTANCE:
        c->far_distance = perspective && !(v[0] > 0.0f) ? 0.0f : v[0];
        break;
    default:
        m3g_node_apply_animation(obj, property, v, count);
        break;
    }
}

static void camera_destroy(m3g_object *obj)
{
    m3g_node_destroy(obj);
}

const m3g_node_class m3g_class_camera = {
    .transformable.cls = {
        .id = M3G_CLASS_CAMERA,
        .name = "Camera",
        .base = &m3g_class_node.transformable.cls,
        .size = sizeof(m3g_camera),
        .destroy = camera_destroy,
        .duplicate = m3g_node_duplicate,
        .is_compatible = camera_is_compatible,
        .apply_animation = camera_apply_animation,
        .animation_storage = m3g_transformable_animation_storage,
    },
};

m3g_camera *m3g_as_camera(m3g_object *obj)
{
    return m3g_object_is_instance(obj, M3G_CLASS_CAMERA) ? (m3g_camera *)obj : NULL;
}

m3g_status m3g_camera_create(m3g_camera **out)
{
    m3g_camera *c;
    if (!out)
        return M3G_NULL_POINTER;
    c = (m3g_camera *)m3g_object_new(&m3g_class_camera.transformable.cls);
    *out = c;
    if (!c)
        return M3G_NO_MEMORY;
    m3g_node_init(&c->node);
    c->projection_type = M3G_GENERIC;
    m3g_transform_set_identity(&c->generic);
    return M3G_OK;
}

static int all_finite(float a, float b, float c, float d)
{
    return isfinite(a) && isfinite(b) && isfinite(c) && isfinite(d);
}

static void set_params(m3g_camera *c, int type, float fovy, float aspect, float n, float f)
{
    c->projection_type = type;
    c->fovy = fovy;
    c->aspect = aspect;
    c->near_distance = n;
    c->far_distance = f;
}

m3g_status m3g_camera_set_perspective(m3g_camera *c, float fovy, float aspect,
                                      float near_distance, float far_distance)
{
    if (!all_finite(fovy, aspect, near_distance, far_distance) || !(fovy > 0.0f) ||
        !(fovy < 180.0f) || !(aspect > 0.0f) || !(near_distance > 0.0f) ||
        !(far_distance > 0.0f))
        return M3G_INVALID_VALUE;
    set_params(c, M3G_PERSPECTIVE, fovy, aspect, near_distance, far_distance);
    return M3G_OK;
}

m3g_status m3g_camera_set_parallel(m3g_camera *c, float height, float aspect,
                                   float near_distance, float far_distance)
{
    if (!all_finite(height, aspect, near_distance, far_distance) || !(height > 0.0f) ||
        !(aspect > 0.0f))
        return M3G_INVALID_VALUE;
    set_params(c, M3G_PARALLEL, height, aspect, near_distance, far_distance);
    return M3G_OK;
}

m3g_status m3g_camera_set_generic(m3g_camera *c, const m3g_transform *t)
{
    if (!t)
        return M3G_NULL_POINTER;
    c->projection_type = M3G_GENERIC;
    c->generic = *t;
    return M3G_OK;
}

int m3g_camera_projection(const m3g_camera *c, m3g_transform *out)
{
    const float n = c->near_distance, f = c->far_distance;
    int i;
    if (c->projection_type == M3G_GENERIC) {
        *out = c->generic;
        return 1;
    }
    memset(out->m, 0, sizeof out->m);
    if (n == f || !(c->fovy > 0.0f) || !(c->aspect > 0.0f))
        return 0;
    if (c->projection_type == M3G_PERSPECTIVE) {
        glm_perspective(glm_rad(c->fovy), c->aspect, n, f, M3G_MAT4(out));
        if (c->fovy >= 180.0f) /* cot(90 degrees) is 0, not tan's rounding */
            out->m[0] = out->m[5] = 0.0f;
    } else {
        const float h = 0.5f * c->fovy, w = h * c->aspect;
        glm_ortho(-w, w, -h, h, n, f, M3G_MAT4(out));
    }
    for (i = 0; i < 16; i++) {
        if (!isfinite(out->m[i])) {
            memset(out->m, 0, sizeof out->m);
            return 0;
        }
    }
    return 1;
}

m3g_status m3g_camera_get_projection(const m3g_camera *c, m3g_transform *out, int *type)
{
    m3g_transform p;
    if (type)
        *type = c->projection_type;
    if (!out)
        return M3G_OK;
    if (!m3g_camera_projection(c, &p))
        return M3G_ARITHMETIC;
    *out = p;
    return M3G_OK;
}

m3g_status m3g_camera_get_projection_params(const m3g_camera *c, float *params, int count,
                                            int *type)
{
    if (params && count < 4)
        return M3G_INVALID_VALUE;
    if (type)
        *type = c->projection_type;
    if (params && c->projection_type != M3G_GENERIC) {
        params[0] = c->fovy;
        params[1] = c->aspect;
        params[2] = c->near_distance;
        params[3] = c->far_distance;
    }
    return M3G_OK;
}
