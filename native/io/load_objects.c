/*
 * load_objects.c - one reader per object type (semantics 8.4), each
 * building its object through the public C API.
 *
 * Shape: every object reader parses all of its fields first (each checked:
 * counts against the bytes left before any allocation, booleans 0/1, floats
 * normal or +0, ObjectIndex to an earlier object of a fitting class), then
 * creates the object and applies them through the setters; a setter that
 * refuses a value fails the load. Any failure unwinds everything.
 */
#include "loader_internal.h"
#include "scene/geometry_internal.h"

#include <stdlib.h>

/* ---- Object3D, Transformable, Node data ------------------------------------- */

typedef struct obj3d_data {
    uint32_t user_id;
    uint32_t track_count;
    m3g_animation_track **tracks; /* borrowed entries */
    uint32_t param_count;
    uint32_t *ids;
    uint32_t *lengths;
    uint8_t **data;
} obj3d_data;

typedef struct tf_data {
    int has_component, has_general;
    float translation[3], scale[3], angle, axis[3];
    float matrix[16];
} tf_data;

typedef struct node_data {
    obj3d_data o;
    tf_data t;
    int rendering, picking;
    uint8_t alpha;
    int32_t scope;
    int has_alignment;
    uint8_t z_target, y_target;
    m3g_object *z_ref, *y_ref;
} node_data;

static void obj3d_free(obj3d_data *d)
{
    uint32_t i;
    m3g_free_array(d->tracks, d->track_count, sizeof *d->tracks);
    if (d->data && d->lengths) /* data[i] is only set once lengths exists */
        for (i = 0; i < d->param_count; i++)
            m3g_free(d->data[i], d->lengths[i] ? d->lengths[i] : 1);
    m3g_free_array(d->data, d->param_count, sizeof *d->data);
    m3g_free_array(d->ids, d->param_count, sizeof *d->ids);
    m3g_free_array(d->lengths, d->param_count, sizeof *d->lengths);
    memset(d, 0, sizeof *d);
}

static int cmp_u32(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return x < y ? -1 : x > y;
}

static m3g_status rd_object3d(file_ctx *fc, rd *r, obj3d_data *d)
{
    uint32_t i, n;
    memset(d, 0, sizeof *d);
    if (m3g_rd_u32(fc, r, "userID", &d->user_id) || m3g_rd_u32(fc, r, "animationTrackCount", &n) ||
        m3g_rd_need_count(fc, r, "animationTrackCount", n, 4))
        return M3G_IO;
    if (n) {
        if (m3g_rd_charge(fc, "animationTrackCount", (size_t)n * sizeof *d->tracks))
            return M3G_IO;
        d->tracks = m3g_alloc_array(n, sizeof *d->tracks);
        if (!d->tracks)
            return m3g_rd_fail_mem(fc, "animationTracks", "reading the animation tracks");
        d->track_count = n;
        for (i = 0; i < n; i++) {
            m3g_object *t;
            if (m3g_rd_ref(fc, r, "animationTracks", M3G_CLASS_ANIMATION_TRACK, 0, &t))
                goto fail;
            d->tracks[i] = (m3g_animation_track *)t;
        }
    }
    if (m3g_rd_u32(fc, r, "userParameterCount", &n) ||
        m3g_rd_need_count(fc, r, "userParameterCount", n, 8))
        goto fail;
    if (n) {
        uint32_t *sorted;
        if (m3g_rd_charge(fc, "userParameterCount", (size_t)n * 24))
            goto fail;
        d->ids = m3g_alloc_array(n, sizeof *d->ids);
        d->lengths = m3g_alloc_array(n, sizeof *d->lengths);
        d->data = m3g_alloc_array(n, sizeof *d->data);
        d->param_count = n;
        if (!d->ids || !d->lengths || !d->data) {
            m3g_rd_fail_mem(fc, "userParameterCount", "reading the user parameters");
            goto fail;
        }
        for (i = 0; i < n; i++) {
            uint32_t len;
            if (m3g_rd_u32(fc, r, "parameterID", &d->ids[i]) ||
                m3g_rd_u32(fc, r, "parameterValue length", &len) ||
                m3g_rd_need(fc, r, "parameterValue", len) ||
                m3g_rd_charge(fc, "parameterValue", len))
                goto fail;
            d->data[i] = m3g_alloc(len ? len : 1);
            if (!d->data[i]) {
                m3g_rd_fail_mem(fc, "parameterValue", "reading a user parameter");
                goto fail;
            }
            d->lengths[i] = len;
            memcpy(d->data[i], r->p + r->pos, len);
            r->pos += len;
        }
        sorted = m3g_alloc_array(n, sizeof *sorted);
        if (!sorted) {
            m3g_rd_fail_mem(fc, "parameterID", "checking the user parameter ids");
            goto fail;
        }
        memcpy(sorted, d->ids, (size_t)n * sizeof *sorted);
        qsort(sorted, n, sizeof *sorted, cmp_u32);
        for (i = 1; i < n; i++)
            if (sorted[i] == sorted[i - 1]) {
                uint32_t dup = sorted[i];
                m3g_free_array(sorted, n, sizeof *sorted);
                m3g_rd_fail(fc, "parameterID", "duplicate user parameter id %u", dup);
                goto fail;
            }
        m3g_free_array(sorted, n, sizeof *sorted);
    }
    return M3G_OK;
fail:
    obj3d_free(d);
    return M3G_IO;
}

static m3g_status rd_transformable(file_ctx *fc, rd *r, tf_data *t)
{
    memset(t, 0, sizeof *t);
    if (m3g_rd_bool(fc, r, "hasComponentTransform", &t->has_component))
        return M3G_IO;
    if (t->has_component &&
        (m3g_rd_floats(fc, r, "translation", t->translation, 3) ||
         m3g_rd_floats(fc, r, "scale", t->scale, 3) ||
         m3g_rd_f32(fc, r, "orientationAngle", &t->angle) ||
         m3g_rd_floats(fc, r, "orientationAxis", t->axis, 3)))
        return M3G_IO;
    if (m3g_rd_bool(fc, r, "hasGeneralTransform", &t->has_general))
        return M3G_IO;
    if (t->has_general && m3g_rd_floats(fc, r, "transform", t->matrix, 16))
        return M3G_IO;
    return M3G_OK;
}

static m3g_status rd_node(file_ctx *fc, rd *r, node_data *d)
{
    memset(d, 0, sizeof *d);
    if (rd_object3d(fc, r, &d->o))
        return M3G_IO;
    if (rd_transformable(fc, r, &d->t) || m3g_rd_bool(fc, r, "enableRendering", &d->rendering) ||
        m3g_rd_bool(fc, r, "enablePicking", &d->picking) ||
        m3g_rd_u8(fc, r, "alphaFactor", &d->alpha) ||
        m3g_rd_i32(fc, r, "scope", &d->scope) ||
        m3g_rd_bool(fc, r, "hasAlignment", &d->has_alignment))
        goto fail;
    if (d->has_alignment &&
        (m3g_rd_u8(fc, r, "zTarget", &d->z_target) || m3g_rd_u8(fc, r, "yTarget", &d->y_target) ||
         m3g_rd_ref_as(fc, r, "zReference", M3G_CLASS_NODE, 1, 1, &d->z_ref) ||
         m3g_rd_ref_as(fc, r, "yReference", M3G_CLASS_NODE, 1, 1, &d->y_ref)))
        goto fail;
    return M3G_OK;
fail:
    obj3d_free(&d->o);
    return M3G_IO;
}

/* Applies the Object3D data; moves the user parameters to the shared list. */
static m3g_status apply_object3d(file_ctx *fc, m3g_object *obj, obj3d_data *d)
{
    uint32_t i;
    shared_state *sh = fc->sh;
    m3g_object_set_user_id(obj, (int32_t)d->user_id);
    for (i = 0; i < d->track_count; i++) {
        m3g_status st = m3g_object_add_animation_track(obj, d->tracks[i]);
        if (st)
            return m3g_rd_refused(fc, st, "animationTracks");
    }
    if (d->param_count) {
        param_set *p;
        param_set *np = m3g_array_grow(sh->params, &sh->param_cap, sh->param_count, sizeof *np);
        if (!np)
            return m3g_rd_fail_mem(fc, NULL, "keeping the user parameters");
        sh->params = np;
        p = &sh->params[sh->param_count++];
        p->obj = m3g_object_ref(obj);
        p->count = d->param_count;
        p->ids = d->ids;
        p->lengths = d->lengths;
        p->data = d->data;
        d->ids = NULL;
        d->lengths = NULL;
        d->data = NULL;
        d->param_count = 0;
    }
    return M3G_OK;
}

static m3g_status apply_transformable(file_ctx *fc, m3g_transformable *t, const tf_data *d)
{
    m3g_status st;
    if (d->has_component) {
        m3g_transformable_set_translation(t, d->translation[0], d->translation[1],
                                          d->translation[2]);
        m3g_transformable_set_scale(t, d->scale[0], d->scale[1], d->scale[2]);
        st = m3g_transformable_set_orientation(t, d->angle, d->axis[0], d->axis[1], d->axis[2]);
        if (st)
            return m3g_rd_refused(fc, st, "orientation");
    }
    if (d->has_general) {
        m3g_transform m;
        m3g_transform_set_identity(&m);
        st = m3g_transform_set_matrix(&m, d->matrix, 16);
        if (!st)
            st = m3g_transformable_set_transform(t, &m);
        if (st)
            return m3g_rd_refused(fc, st, "transform");
    }
    return M3G_OK;
}

static m3g_status apply_node(file_ctx *fc, m3g_node *n, node_data *d)
{
    m3g_status st;
    if (apply_object3d(fc, M3G_OBJECT(n), &d->o) ||
        apply_transformable(fc, M3G_TRANSFORMABLE(n), &d->t))
        return M3G_IO;
    m3g_node_set_rendering_enable(n, d->rendering);
    m3g_node_set_picking_enable(n, d->picking);
    st = m3g_node_set_alpha_factor(n, d->alpha / 255.0f);
    if (st)
        return m3g_rd_refused(fc, st, "alphaFactor");
    m3g_node_set_scope(n, d->scope);
    if (d->has_alignment) {
        st = m3g_node_set_alignment(n, (m3g_node *)d->z_ref, d->z_target, (m3g_node *)d->y_ref,
                                    d->y_target);
        if (st)
            return m3g_rd_refused(fc, st, "alignment");
    }
    return M3G_OK;
}

/* ---- object readers -------------------------------------------------------- */

/* Each reader builds one object into *out (a new reference) or fails. */

static m3g_status rd_animation_controller(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    float speed, weight, ref_seq;
    int32_t start, end, ref_world;
    m3g_animation_controller *c = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (m3g_rd_f32(fc, r, "speed", &speed) || m3g_rd_f32(fc, r, "weight", &weight) ||
        m3g_rd_i32(fc, r, "activeIntervalStart", &start) ||
        m3g_rd_i32(fc, r, "activeIntervalEnd", &end) ||
        m3g_rd_f32(fc, r, "referenceSequenceTime", &ref_seq) ||
        m3g_rd_i32(fc, r, "referenceWorldTime", &ref_world))
        goto fail;
    SET(m3g_animation_controller_create(&c), "AnimationController");
    SET(m3g_animation_controller_set_weight(c, weight), "weight");
    SET(m3g_animation_controller_set_active_interval(c, start, end), "activeInterval");
    m3g_animation_controller_set_position(c, ref_seq, ref_world);
    m3g_animation_controller_set_speed(c, speed, ref_world);
    TRY(apply_object3d(fc, M3G_OBJECT(c), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(c);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (c)
        m3g_object_unref(M3G_OBJECT(c));
    return M3G_IO;
}

static m3g_status rd_animation_track(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    m3g_object *ks, *ctrl;
    uint32_t property;
    m3g_animation_track *t = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (m3g_rd_ref(fc, r, "keyframeSequence", M3G_CLASS_KEYFRAME_SEQUENCE, 0, &ks) ||
        m3g_rd_ref(fc, r, "animationController", M3G_CLASS_ANIMATION_CONTROLLER, 1, &ctrl) ||
        m3g_rd_u32(fc, r, "propertyID", &property))
        goto fail;
    if (property < M3G_ALPHA || property > M3G_VISIBILITY) {
        m3g_rd_fail(fc, "propertyID", "unknown property %u", property);
        goto fail;
    }
    SET(m3g_animation_track_create((m3g_keyframe_sequence *)ks, (int)property, &t),
        "propertyID");
    if (ctrl)
        m3g_animation_track_set_controller(t, (m3g_animation_controller *)ctrl);
    TRY(apply_object3d(fc, M3G_OBJECT(t), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(t);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (t)
        m3g_object_unref(M3G_OBJECT(t));
    return M3G_IO;
}

static m3g_status rd_appearance(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint8_t layer;
    m3g_object *cm, *fog, *pm, *mat;
    uint32_t n, i;
    m3g_appearance *a = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (m3g_rd_u8(fc, r, "layer", &layer) ||
        m3g_rd_ref(fc, r, "compositingMode", M3G_CLASS_COMPOSITING_MODE, 1, &cm) ||
        m3g_rd_ref(fc, r, "fog", M3G_CLASS_FOG, 1, &fog) ||
        m3g_rd_ref(fc, r, "polygonMode", M3G_CLASS_POLYGON_MODE, 1, &pm) ||
        m3g_rd_ref(fc, r, "material", M3G_CLASS_MATERIAL, 1, &mat) ||
        m3g_rd_u32(fc, r, "textureCount", &n) || m3g_rd_need_count(fc, r, "textureCount", n, 4))
        goto fail;
    if (n > M3G_NUM_TEXTURE_UNITS) {
        m3g_rd_fail(fc, "textureCount", "%u textures, at most %d units", n, M3G_NUM_TEXTURE_UNITS);
        goto fail;
    }
    SET(m3g_appearance_create(&a), "Appearance");
    SET(m3g_appearance_set_layer(a, (int)(int8_t)layer), "layer"); /* signed: ambiguity 4 */
    SET(m3g_appearance_set_compositing_mode(a, (m3g_compositing_mode *)cm), "compositingMode");
    SET(m3g_appearance_set_fog(a, (m3g_fog *)fog), "fog");
    SET(m3g_appearance_set_polygon_mode(a, (m3g_polygon_mode *)pm), "polygonMode");
    SET(m3g_appearance_set_material(a, (m3g_material *)mat), "material");
    for (i = 0; i < n; i++) {
        m3g_object *tex;
        if (m3g_rd_ref(fc, r, "textures", M3G_CLASS_TEXTURE2D, 1, &tex))
            goto fail;
        SET(m3g_appearance_set_texture(a, (int)i, (m3g_texture2d *)tex), "textures");
    }
    TRY(apply_object3d(fc, M3G_OBJECT(a), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(a);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (a)
        m3g_object_unref(M3G_OBJECT(a));
    return M3G_IO;
}

static m3g_status rd_background(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint32_t color;
    m3g_object *img;
    uint8_t mx, my;
    int32_t cx, cy, cw, ch;
    int depth_clear, color_clear;
    m3g_background *b = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (m3g_rd_rgba(fc, r, "backgroundColor", &color) ||
        m3g_rd_ref(fc, r, "backgroundImage", M3G_CLASS_IMAGE2D, 1, &img) ||
        m3g_rd_u8(fc, r, "backgroundImageModeX", &mx) ||
        m3g_rd_u8(fc, r, "backgroundImageModeY", &my) ||
        m3g_rd_i32(fc, r, "cropX", &cx) || m3g_rd_i32(fc, r, "cropY", &cy) ||
        m3g_rd_i32(fc, r, "cropWidth", &cw) || m3g_rd_i32(fc, r, "cropHeight", &ch) ||
        m3g_rd_bool(fc, r, "depthClearEnabled", &depth_clear) || /* spec order: ambiguity 1 */
        m3g_rd_bool(fc, r, "colorClearEnabled", &color_clear))
        goto fail;
    SET(m3g_background_create(&b), "Background");
    m3g_background_set_color(b, color);
    SET(m3g_background_set_image_mode(b, mx, my), "backgroundImageMode");
    SET(m3g_background_set_image(b, (m3g_image2d *)img), "backgroundImage");
    SET(m3g_background_set_crop(b, cx, cy, cw, ch), "crop");
    m3g_background_set_depth_clear_enable(b, depth_clear);
    m3g_background_set_color_clear_enable(b, color_clear);
    TRY(apply_object3d(fc, M3G_OBJECT(b), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(b);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (b)
        m3g_object_unref(M3G_OBJECT(b));
    return M3G_IO;
}

static m3g_status rd_camera(file_ctx *fc, rd *r, m3g_object **out)
{
    node_data d;
    uint8_t type;
    float p[16];
    m3g_camera *c = NULL;
    if (rd_node(fc, r, &d))
        return M3G_IO;
    if (m3g_rd_u8(fc, r, "projectionType", &type))
        goto fail;
    if (type == M3G_GENERIC) {
        if (m3g_rd_floats(fc, r, "projectionMatrix", p, 16))
            goto fail;
    } else if (type == M3G_PERSPECTIVE || type == M3G_PARALLEL) {
        if (m3g_rd_floats(fc, r, "projection parameters", p, 4))
            goto fail;
    } else {
        m3g_rd_fail(fc, "projectionType", "unknown projection type %u", type);
        goto fail;
    }
    SET(m3g_camera_create(&c), "Camera");
    if (type == M3G_GENERIC) {
        m3g_transform m;
        m3g_transform_set_identity(&m);
        SET(m3g_transform_set_matrix(&m, p, 16), "projectionMatrix");
        SET(m3g_camera_set_generic(c, &m), "projectionMatrix");
    } else if (type == M3G_PERSPECTIVE) {
        SET(m3g_camera_set_perspective(c, p[0], p[1], p[2], p[3]), "projection parameters");
    } else {
        SET(m3g_camera_set_parallel(c, p[0], p[1], p[2], p[3]), "projection parameters");
    }
    TRY(apply_node(fc, M3G_NODE(c), &d));
    obj3d_free(&d.o);
    *out = M3G_OBJECT(c);
    return M3G_OK;
fail:
    obj3d_free(&d.o);
    if (c)
        m3g_object_unref(M3G_OBJECT(c));
    return M3G_IO;
}

static m3g_status rd_compositing_mode(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    int dt = 0, dw = 0, cw = 0, aw = 0; /* set by rd_bool; 0 quiets -Wmaybe-uninitialized */
    uint8_t blending, threshold;
    float factor, units;
    m3g_compositing_mode *cm = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (m3g_rd_bool(fc, r, "depthTestEnabled", &dt) ||
        m3g_rd_bool(fc, r, "depthWriteEnabled", &dw) ||
        m3g_rd_bool(fc, r, "colorWriteEnabled", &cw) ||
        m3g_rd_bool(fc, r, "alphaWriteEnabled", &aw) ||
        m3g_rd_u8(fc, r, "blending", &blending) || m3g_rd_u8(fc, r, "alphaThreshold", &threshold) ||
        m3g_rd_f32(fc, r, "depthOffsetFactor", &factor) ||
        m3g_rd_f32(fc, r, "depthOffsetUnits", &units))
        goto fail;
    SET(m3g_compositing_mode_create(&cm), "CompositingMode");
    m3g_compositing_mode_set_depth_test_enable(cm, dt);
    m3g_compositing_mode_set_depth_write_enable(cm, dw);
    m3g_compositing_mode_set_color_write_enable(cm, cw);
    m3g_compositing_mode_set_alpha_write_enable(cm, aw);
    SET(m3g_compositing_mode_set_blending(cm, blending), "blending");
    SET(m3g_compositing_mode_set_alpha_threshold(cm, threshold / 255.0f), "alphaThreshold");
    m3g_compositing_mode_set_depth_offset(cm, factor, units);
    TRY(apply_object3d(fc, M3G_OBJECT(cm), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(cm);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (cm)
        m3g_object_unref(M3G_OBJECT(cm));
    return M3G_IO;
}

static m3g_status rd_fog(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint32_t color;
    uint8_t mode;
    float density = 0, fnear = 0, ffar = 0;
    m3g_fog *f = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (m3g_rd_rgb(fc, r, "color", &color) || m3g_rd_u8(fc, r, "mode", &mode))
        goto fail;
    if (mode == M3G_EXPONENTIAL) {
        if (m3g_rd_f32(fc, r, "density", &density))
            goto fail;
    } else if (mode == M3G_FOG_LINEAR) {
        if (m3g_rd_f32(fc, r, "near", &fnear) || m3g_rd_f32(fc, r, "far", &ffar))
            goto fail;
    } else {
        m3g_rd_fail(fc, "mode", "unknown fog mode %u", mode);
        goto fail;
    }
    SET(m3g_fog_create(&f), "Fog");
    m3g_fog_set_color(f, color);
    SET(m3g_fog_set_mode(f, mode), "mode");
    if (mode == M3G_EXPONENTIAL)
        SET(m3g_fog_set_density(f, density), "density");
    else
        m3g_fog_set_linear(f, fnear, ffar);
    TRY(apply_object3d(fc, M3G_OBJECT(f), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(f);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (f)
        m3g_object_unref(M3G_OBJECT(f));
    return M3G_IO;
}

static m3g_status rd_polygon_mode(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint8_t culling, shading, winding;
    int two = 0, local = 0, persp = 0;
    m3g_polygon_mode *pm = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (m3g_rd_u8(fc, r, "culling", &culling) || m3g_rd_u8(fc, r, "shading", &shading) ||
        m3g_rd_u8(fc, r, "winding", &winding) ||
        m3g_rd_bool(fc, r, "twoSidedLightingEnabled", &two) ||
        m3g_rd_bool(fc, r, "localCameraLightingEnabled", &local) ||
        m3g_rd_bool(fc, r, "perspectiveCorrectionEnabled", &persp))
        goto fail;
    SET(m3g_polygon_mode_create(&pm), "PolygonMode");
    SET(m3g_polygon_mode_set_culling(pm, culling), "culling");
    SET(m3g_polygon_mode_set_shading(pm, shading), "shading");
    SET(m3g_polygon_mode_set_winding(pm, winding), "winding");
    m3g_polygon_mode_set_two_sided_lighting_enable(pm, two);
    m3g_polygon_mode_set_local_camera_lighting_enable(pm, local);
    m3g_polygon_mode_set_perspective_correction_enable(pm, persp);
    TRY(apply_object3d(fc, M3G_OBJECT(pm), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(pm);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (pm)
        m3g_object_unref(M3G_OBJECT(pm));
    return M3G_IO;
}

/* Group children (after the Node data), added to g. */
static m3g_status rd_children(file_ctx *fc, rd *r, m3g_group *g)
{
    uint32_t n, i;
    if (m3g_rd_u32(fc, r, "childCount", &n) || m3g_rd_need_count(fc, r, "childCount", n, 4))
        return M3G_IO;
    for (i = 0; i < n; i++) {
        m3g_object *child;
        m3g_status st;
        if (m3g_rd_ref(fc, r, "children", M3G_CLASS_NODE, 0, &child))
            return M3G_IO;
        st = m3g_group_add_child(g, (m3g_node *)child);
        if (st)
            return m3g_rd_refused(fc, st, "children");
    }
    return M3G_OK;
}

static m3g_status rd_group_or_world(file_ctx *fc, rd *r, m3g_object **out, int world)
{
    node_data d;
    m3g_group *g = NULL;
    m3g_world *w = NULL;
    if (rd_node(fc, r, &d))
        return M3G_IO;
    if (world) {
        SET(m3g_world_create(&w), "World");
        g = M3G_GROUP(w);
    } else {
        SET(m3g_group_create(&g), "Group");
    }
    TRY(apply_node(fc, M3G_NODE(g), &d));
    TRY(rd_children(fc, r, g));
    if (world) {
        m3g_object *cam, *bg;
        if (m3g_rd_ref(fc, r, "activeCamera", M3G_CLASS_CAMERA, 1, &cam) ||
            m3g_rd_ref(fc, r, "background", M3G_CLASS_BACKGROUND, 1, &bg))
            goto fail;
        if (cam) /* setActiveCamera(null) is an NPE; a file may have no camera */
            SET(m3g_world_set_active_camera(w, (m3g_camera *)cam), "activeCamera");
        SET(m3g_world_set_background(w, (m3g_background *)bg), "background");
    }
    obj3d_free(&d.o);
    *out = M3G_OBJECT(g);
    return M3G_OK;
fail:
    obj3d_free(&d.o);
    if (g)
        m3g_object_unref(M3G_OBJECT(g));
    return M3G_IO;
}

static m3g_status rd_image2d(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint8_t format;
    int is_mutable = 0;
    uint32_t w, h, plen = 0, pxlen = 0;
    const uint8_t *palette = NULL, *pixels = NULL;
    m3g_image2d *img = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (m3g_rd_u8(fc, r, "format", &format) || m3g_rd_bool(fc, r, "isMutable", &is_mutable) ||
        m3g_rd_u32(fc, r, "width", &w) || m3g_rd_u32(fc, r, "height", &h))
        goto fail;
    if (format < M3G_IMAGE2D_ALPHA || format > M3G_RGBA) {
        m3g_rd_fail(fc, "format", "unknown image format %u", format);
        goto fail;
    }
    if (w == 0 || h == 0 || w > 65536 || h > 65536) {
        m3g_rd_fail(fc, "width/height", "bad image size %ux%u", w, h);
        goto fail;
    }
    if (!is_mutable) {
        if (m3g_rd_u32(fc, r, "paletteLength", &plen) || m3g_rd_need(fc, r, "palette", plen))
            goto fail;
        palette = r->p + r->pos;
        r->pos += plen;
        if (m3g_rd_u32(fc, r, "pixelsLength", &pxlen) || m3g_rd_need(fc, r, "pixels", pxlen))
            goto fail;
        pixels = r->p + r->pos;
        r->pos += pxlen;
    }
    {
        uint64_t bytes = (uint64_t)w * h * (uint64_t)m3g_image2d_format_bytes_per_pixel(format);
        if (bytes > (uint64_t)SIZE_MAX / 2) {
            m3g_rd_fail(fc, "width/height", "image too large");
            goto fail;
        }
        if (!is_mutable) {
            /* the pixel data must be there before anything is allocated */
            uint64_t want = palette && plen ? (uint64_t)w * h
                                            : bytes;
            if (pxlen != want) {
                m3g_rd_fail(fc, "pixels", "%u bytes for a %ux%u image (%llu expected)", pxlen, w, h,
                            (unsigned long long)want);
                goto fail;
            }
        }
        if (m3g_rd_charge(fc, "pixels", (size_t)bytes))
            goto fail;
    }
    if (is_mutable)
        SET(m3g_image2d_create(format, (int)w, (int)h, &img), "Image2D");
    else if (plen)
        SET(m3g_image2d_create_from_palette(format, (int)w, (int)h, palette, (int)plen, pixels,
                                            (int)pxlen, &img),
            "palette");
    else
        SET(m3g_image2d_create_from_pixels(format, (int)w, (int)h, pixels, (int)pxlen, &img),
            "pixels");
    TRY(apply_object3d(fc, M3G_OBJECT(img), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(img);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (img)
        m3g_object_unref(M3G_OBJECT(img));
    return M3G_IO;
}

static m3g_status rd_triangle_strip_array(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint8_t enc;
    uint32_t start = 0, count = 0, nstrips, i;
    int32_t *indices = NULL, *strips = NULL;
    m3g_triangle_strip_array *t = NULL;
    size_t isize = 0;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (m3g_rd_u8(fc, r, "encoding", &enc))
        goto fail;
    switch (enc) {
    case 0:
        TRY(m3g_rd_u32(fc, r, "startIndex", &start));
        break;
    case 1: {
        uint8_t b;
        TRY(m3g_rd_u8(fc, r, "startIndex", &b));
        start = b;
        break;
    }
    case 2: {
        uint16_t s;
        TRY(m3g_rd_u16(fc, r, "startIndex", &s));
        start = s;
        break;
    }
    case 128:
    case 129:
    case 130:
        isize = enc == 128 ? 4 : enc == 129 ? 1 : 2;
        TRY(m3g_rd_u32(fc, r, "indexCount", &count));
        TRY(m3g_rd_need_count(fc, r, "indexCount", count, isize));
        TRY(m3g_rd_charge(fc, "indices", (size_t)count * 4));
        indices = m3g_alloc_array(count ? count : 1, 4);
        if (!indices) {
            m3g_rd_fail_mem(fc, "indices", "reading the indices");
            goto fail;
        }
        for (i = 0; i < count; i++) {
            uint32_t v;
            if (isize == 4) {
                TRY(m3g_rd_u32(fc, r, "indices", &v));
            } else if (isize == 1) {
                uint8_t b;
                TRY(m3g_rd_u8(fc, r, "indices", &b));
                v = b;
            } else {
                uint16_t s;
                TRY(m3g_rd_u16(fc, r, "indices", &s));
                v = s;
            }
            if (v > INT32_MAX) {
                m3g_rd_fail(fc, "indices", "index %u out of range", v);
                goto fail;
            }
            indices[i] = (int32_t)v;
        }
        break;
    default:
        m3g_rd_fail(fc, "encoding", "unknown index encoding %u", enc);
        goto fail;
    }
    if (start > INT32_MAX) {
        m3g_rd_fail(fc, "startIndex", "start index %u out of range", start);
        goto fail;
    }
    TRY(m3g_rd_u32(fc, r, "stripLengthCount", &nstrips));
    TRY(m3g_rd_need_count(fc, r, "stripLengthCount", nstrips, 4));
    TRY(m3g_rd_charge(fc, "stripLengths", (size_t)nstrips * 4));
    strips = m3g_alloc_array(nstrips ? nstrips : 1, 4);
    if (!strips) {
        m3g_rd_fail_mem(fc, "stripLengths", "reading the strip lengths");
        goto fail;
    }
    for (i = 0; i < nstrips; i++) {
        uint32_t v;
        TRY(m3g_rd_u32(fc, r, "stripLengths", &v));
        if (v > INT32_MAX) {
            m3g_rd_fail(fc, "stripLengths", "strip length %u out of range", v);
            goto fail;
        }
        strips[i] = (int32_t)v;
    }
    if (isize)
        SET(m3g_triangle_strip_array_create_explicit(indices, (int)count, strips, (int)nstrips,
                                                     &t),
            "indices");
    else
        SET(m3g_triangle_strip_array_create_implicit((int)start, strips, (int)nstrips, &t),
            "stripLengths");
    TRY(apply_object3d(fc, M3G_OBJECT(t), &o));
    obj3d_free(&o);
    m3g_free_array(indices, count ? count : 1, 4);
    m3g_free_array(strips, nstrips ? nstrips : 1, 4);
    *out = M3G_OBJECT(t);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (indices)
        m3g_free_array(indices, count ? count : 1, 4);
    if (strips)
        m3g_free_array(strips, nstrips ? nstrips : 1, 4);
    if (t)
        m3g_object_unref(M3G_OBJECT(t));
    return M3G_IO;
}

static m3g_status rd_light(file_ctx *fc, rd *r, m3g_object **out)
{
    node_data d;
    float att[3], intensity, angle, exponent;
    uint32_t color;
    uint8_t mode;
    m3g_light *l = NULL;
    if (rd_node(fc, r, &d))
        return M3G_IO;
    if (m3g_rd_floats(fc, r, "attenuation", att, 3) || m3g_rd_rgb(fc, r, "color", &color) ||
        m3g_rd_u8(fc, r, "mode", &mode) || m3g_rd_f32(fc, r, "intensity", &intensity) ||
        m3g_rd_f32(fc, r, "spotAngle", &angle) || m3g_rd_f32(fc, r, "spotExponent", &exponent))
        goto fail;
    SET(m3g_light_create(&l), "Light");
    SET(m3g_light_set_attenuation(l, att[0], att[1], att[2]), "attenuation");
    m3g_light_set_color(l, color);
    SET(m3g_light_set_mode(l, mode), "mode");
    m3g_light_set_intensity(l, intensity);
    SET(m3g_light_set_spot_angle(l, angle), "spotAngle");
    SET(m3g_light_set_spot_exponent(l, exponent), "spotExponent");
    TRY(apply_node(fc, M3G_NODE(l), &d));
    obj3d_free(&d.o);
    *out = M3G_OBJECT(l);
    return M3G_OK;
fail:
    obj3d_free(&d.o);
    if (l)
        m3g_object_unref(M3G_OBJECT(l));
    return M3G_IO;
}

static m3g_status rd_material(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint32_t amb, dif, emi, spe;
    float shininess;
    int tracking;
    m3g_material *m = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (m3g_rd_rgb(fc, r, "ambientColor", &amb) || m3g_rd_rgba(fc, r, "diffuseColor", &dif) ||
        m3g_rd_rgb(fc, r, "emissiveColor", &emi) || m3g_rd_rgb(fc, r, "specularColor", &spe) ||
        m3g_rd_f32(fc, r, "shininess", &shininess) ||
        m3g_rd_bool(fc, r, "vertexColorTrackingEnabled", &tracking))
        goto fail;
    SET(m3g_material_create(&m), "Material");
    SET(m3g_material_set_color(m, M3G_MATERIAL_AMBIENT, amb), "ambientColor");
    SET(m3g_material_set_color(m, M3G_DIFFUSE, dif), "diffuseColor");
    SET(m3g_material_set_color(m, M3G_EMISSIVE, emi), "emissiveColor");
    SET(m3g_material_set_color(m, M3G_SPECULAR, spe), "specularColor");
    SET(m3g_material_set_shininess(m, shininess), "shininess");
    m3g_material_set_vertex_color_tracking_enable(m, tracking);
    TRY(apply_object3d(fc, M3G_OBJECT(m), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(m);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (m)
        m3g_object_unref(M3G_OBJECT(m));
    return M3G_IO;
}

/* 1 when adding `bone` failed on the core's cap of 65535 distinct bones
 * (m3g_skinned_mesh_add_transform says M3G_NO_MEMORY for it too): a refused
 * file, not an allocator failure. */
static int past_bone_cap(const m3g_skinned_mesh *sm, const m3g_object *bone)
{
    int i;
    if (sm->bone_count < 65535)
        return 0;
    for (i = 0; i < sm->bone_count; i++)
        if (M3G_OBJECT(sm->bones[i].node) == bone)
            return 0;
    return 1;
}

/* Mesh, SkinnedMesh (16), MorphingMesh (15). */
static m3g_status rd_mesh(file_ctx *fc, rd *r, m3g_object **out, int type)
{
    node_data d;
    m3g_object *vb;
    uint32_t n = 0, i, nt = 0;
    m3g_status st;
    m3g_index_buffer **ibs = NULL;
    m3g_appearance **aps = NULL;
    m3g_vertex_buffer **targets = NULL;
    float *weights = NULL;
    m3g_object *obj = NULL;
    if (rd_node(fc, r, &d))
        return M3G_IO;
    TRY(m3g_rd_ref(fc, r, "vertexBuffer", M3G_CLASS_VERTEX_BUFFER, 0, &vb));
    TRY(m3g_rd_u32(fc, r, "submeshCount", &n));
    TRY(m3g_rd_need_count(fc, r, "submeshCount", n, 8));
    if (n == 0) {
        m3g_rd_fail(fc, "submeshCount", "a mesh needs at least one submesh");
        goto fail;
    }
    TRY(m3g_rd_charge(fc, "submeshCount", (size_t)n * 2 * sizeof(void *)));
    ibs = m3g_alloc_array(n, sizeof *ibs);
    aps = m3g_alloc_array(n, sizeof *aps);
    if (!ibs || !aps) {
        m3g_rd_fail_mem(fc, "submeshCount", "reading the submeshes");
        goto fail;
    }
    for (i = 0; i < n; i++) {
        m3g_object *ib, *ap;
        TRY(m3g_rd_ref(fc, r, "indexBuffer", M3G_CLASS_INDEX_BUFFER, 0, &ib));
        TRY(m3g_rd_ref(fc, r, "appearance", M3G_CLASS_APPEARANCE, 1, &ap));
        ibs[i] = (m3g_index_buffer *)ib;
        aps[i] = (m3g_appearance *)ap;
    }
    if (type == M3G_CLASS_MESH) {
        m3g_mesh *m = NULL;
        SET(m3g_mesh_create((m3g_vertex_buffer *)vb, ibs, (int)n, aps, (int)n, &m), "Mesh");
        obj = M3G_OBJECT(m);
    } else if (type == M3G_CLASS_SKINNED_MESH) {
        m3g_object *skel;
        m3g_skinned_mesh *sm = NULL;
        uint32_t nb;
        TRY(m3g_rd_ref(fc, r, "skeleton", M3G_CLASS_GROUP, 0, &skel));
        SET(m3g_skinned_mesh_create((m3g_vertex_buffer *)vb, ibs, (int)n, aps, (int)n,
                                    (m3g_group *)skel, &sm),
            "SkinnedMesh");
        obj = M3G_OBJECT(sm);
        TRY(m3g_rd_u32(fc, r, "transformReferenceCount", &nb));
        TRY(m3g_rd_need_count(fc, r, "transformReferenceCount", nb, 16));
        for (i = 0; i < nb; i++) {
            m3g_object *bone;
            uint32_t first, count;
            int32_t weight;
            TRY(m3g_rd_ref(fc, r, "transformNode", M3G_CLASS_NODE, 0, &bone));
            TRY(m3g_rd_u32(fc, r, "firstVertex", &first));
            TRY(m3g_rd_u32(fc, r, "vertexCount", &count));
            TRY(m3g_rd_i32(fc, r, "weight", &weight));
            if (first > INT32_MAX || count > INT32_MAX) {
                m3g_rd_fail(fc, "firstVertex/vertexCount", "out of range");
                goto fail;
            }
            st = m3g_skinned_mesh_add_transform(sm, (m3g_node *)bone, weight, (int)first,
                                                (int)count);
            if (st == M3G_NO_MEMORY && past_bone_cap(sm, bone)) {
                m3g_rd_fail(fc, "transformReferences", "more than 65535 distinct bones");
                goto fail;
            }
            SET(st, "transformReferences");
        }
    } else {
        m3g_morphing_mesh *mm = NULL;
        TRY(m3g_rd_u32(fc, r, "morphTargetCount", &nt));
        TRY(m3g_rd_need_count(fc, r, "morphTargetCount", nt, 8));
        TRY(m3g_rd_charge(fc, "morphTargetCount", (size_t)nt * (sizeof(void *) + sizeof(float))));
        targets = m3g_alloc_array(nt ? nt : 1, sizeof *targets);
        weights = m3g_alloc_array(nt ? nt : 1, sizeof *weights);
        if (!targets || !weights) {
            m3g_rd_fail_mem(fc, "morphTargetCount", "reading the morph targets");
            goto fail;
        }
        for (i = 0; i < nt; i++) {
            m3g_object *t;
            TRY(m3g_rd_ref(fc, r, "morphTarget", M3G_CLASS_VERTEX_BUFFER, 0, &t));
            TRY(m3g_rd_f32(fc, r, "initialWeight", &weights[i]));
            targets[i] = (m3g_vertex_buffer *)t;
        }
        SET(m3g_morphing_mesh_create((m3g_vertex_buffer *)vb, targets, (int)nt, ibs, (int)n, aps,
                                     (int)n, &mm),
            "MorphingMesh");
        obj = M3G_OBJECT(mm);
        if (nt) /* ambiguity 3: applied */
            SET(m3g_morphing_mesh_set_weights(mm, weights, (int)nt), "initialWeight");
    }
    TRY(apply_node(fc, (m3g_node *)obj, &d));
    obj3d_free(&d.o);
    m3g_free_array(ibs, n, sizeof *ibs);
    m3g_free_array(aps, n, sizeof *aps);
    m3g_free_array(targets, nt ? nt : 1, sizeof *targets);
    m3g_free_array(weights, nt ? nt : 1, sizeof *weights);
    *out = obj;
    return M3G_OK;
fail:
    obj3d_free(&d.o);
    m3g_free_array(ibs, n, sizeof *ibs);
    m3g_free_array(aps, n, sizeof *aps);
    m3g_free_array(targets, nt ? nt : 1, sizeof *targets);
    m3g_free_array(weights, nt ? nt : 1, sizeof *weights);
    if (obj)
        m3g_object_unref(obj);
    return M3G_IO;
}

static m3g_status rd_texture2d(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    tf_data t;
    m3g_object *img;
    uint32_t blend_color;
    uint8_t blending, ws, wt, lf, imf;
    m3g_texture2d *tex = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (rd_transformable(fc, r, &t) ||
        m3g_rd_ref(fc, r, "image", M3G_CLASS_IMAGE2D, 0, &img) ||
        m3g_rd_rgb(fc, r, "blendColor", &blend_color) || m3g_rd_u8(fc, r, "blending", &blending) ||
        m3g_rd_u8(fc, r, "wrappingS", &ws) || m3g_rd_u8(fc, r, "wrappingT", &wt) ||
        m3g_rd_u8(fc, r, "levelFilter", &lf) || m3g_rd_u8(fc, r, "imageFilter", &imf))
        goto fail;
    SET(m3g_texture2d_create((m3g_image2d *)img, &tex), "image");
    m3g_texture2d_set_blend_color(tex, blend_color);
    SET(m3g_texture2d_set_blending(tex, blending), "blending");
    SET(m3g_texture2d_set_wrapping(tex, ws, wt), "wrapping");
    SET(m3g_texture2d_set_filtering(tex, lf, imf), "filtering");
    TRY(apply_object3d(fc, M3G_OBJECT(tex), &o));
    TRY(apply_transformable(fc, M3G_TRANSFORMABLE(tex), &t));
    obj3d_free(&o);
    *out = M3G_OBJECT(tex);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (tex)
        m3g_object_unref(M3G_OBJECT(tex));
    return M3G_IO;
}

static m3g_status rd_sprite3d(file_ctx *fc, rd *r, m3g_object **out)
{
    node_data d;
    m3g_object *img, *ap;
    int scaled = 0;
    int32_t c[4];
    m3g_sprite3d *s = NULL;
    if (rd_node(fc, r, &d))
        return M3G_IO;
    if (m3g_rd_ref(fc, r, "image", M3G_CLASS_IMAGE2D, 0, &img) ||
        m3g_rd_ref(fc, r, "appearance", M3G_CLASS_APPEARANCE, 1, &ap) ||
        m3g_rd_bool(fc, r, "isScaled", &scaled) || m3g_rd_i32(fc, r, "cropX", &c[0]) ||
        m3g_rd_i32(fc, r, "cropY", &c[1]) || m3g_rd_i32(fc, r, "cropWidth", &c[2]) ||
        m3g_rd_i32(fc, r, "cropHeight", &c[3]))
        goto fail;
    SET(m3g_sprite3d_create(scaled, (m3g_image2d *)img, (m3g_appearance *)ap, &s), "Sprite3D");
    SET(m3g_sprite3d_set_crop(s, c[0], c[1], c[2], c[3]), "crop");
    TRY(apply_node(fc, M3G_NODE(s), &d));
    obj3d_free(&d.o);
    *out = M3G_OBJECT(s);
    return M3G_OK;
fail:
    obj3d_free(&d.o);
    if (s)
        m3g_object_unref(M3G_OBJECT(s));
    return M3G_IO;
}

static m3g_status rd_keyframe_sequence(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint8_t interp, repeat, enc;
    uint32_t duration, first, last, comps = 0, keys, k, c;
    float *bias = NULL, *scale = NULL, *value = NULL;
    m3g_keyframe_sequence *ks = NULL;
    size_t per_key;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (m3g_rd_u8(fc, r, "interpolation", &interp) || m3g_rd_u8(fc, r, "repeatMode", &repeat) ||
        m3g_rd_u8(fc, r, "encoding", &enc) || m3g_rd_u32(fc, r, "duration", &duration) ||
        m3g_rd_u32(fc, r, "validRangeFirst", &first) ||
        m3g_rd_u32(fc, r, "validRangeLast", &last) ||
        m3g_rd_u32(fc, r, "componentCount", &comps) || m3g_rd_u32(fc, r, "keyframeCount", &keys))
        goto fail;
    if (interp < M3G_LINEAR || interp > M3G_STEP) {
        m3g_rd_fail(fc, "interpolation", "unknown interpolation %u", interp);
        goto fail;
    }
    if (repeat != M3G_CONSTANT && repeat != M3G_LOOP) {
        m3g_rd_fail(fc, "repeatMode", "unknown repeat mode %u", repeat);
        goto fail;
    }
    if (enc > 2) {
        m3g_rd_fail(fc, "encoding", "unknown keyframe encoding %u", enc);
        goto fail;
    }
    if (comps == 0 || keys == 0 || comps > 65536 || keys > 1u << 24) {
        m3g_rd_fail(fc, "componentCount/keyframeCount", "bad counts %u components, %u keyframes",
                    comps, keys);
        goto fail;
    }
    if (duration > INT32_MAX || first > INT32_MAX || last > INT32_MAX) {
        m3g_rd_fail(fc, "duration/validRange", "value out of range");
        goto fail;
    }
    per_key = 4 + (size_t)comps * (enc == 0 ? 4 : enc == 1 ? 1 : 2);
    if (enc && m3g_rd_need(fc, r, "vectorBias/vectorScale", (size_t)comps * 8))
        goto fail;
    if ((size_t)keys > (m3g_rd_left(r) - (enc ? (size_t)comps * 8 : 0)) / per_key) {
        m3g_rd_fail(fc, "keyframeCount", "%u keyframes do not fit in the %zu bytes left", keys,
                    m3g_rd_left(r));
        goto fail;
    }
    TRY(m3g_rd_charge(fc, "keyframes",
                      (size_t)keys * (4 + (size_t)comps * 4) + (size_t)comps * 12));
    bias = m3g_alloc_array(comps, sizeof(float));
    scale = m3g_alloc_array(comps, sizeof(float));
    value = m3g_alloc_array(comps, sizeof(float));
    if (!bias || !scale || !value) {
        m3g_rd_fail_mem(fc, "keyframes", "reading the keyframes");
        goto fail;
    }
    if (enc) {
        TRY(m3g_rd_floats(fc, r, "vectorBias", bias, (int)comps));
        TRY(m3g_rd_floats(fc, r, "vectorScale", scale, (int)comps));
    }
    SET(m3g_keyframe_sequence_create((int)keys, (int)comps, interp, &ks), "KeyframeSequence");
    for (k = 0; k < keys; k++) {
        int32_t time;
        TRY(m3g_rd_i32(fc, r, "keyframe time", &time));
        for (c = 0; c < comps; c++) {
            if (enc == 0) {
                TRY(m3g_rd_f32(fc, r, "keyframe value", &value[c]));
            } else if (enc == 1) {
                uint8_t q;
                TRY(m3g_rd_u8(fc, r, "keyframe value", &q));
                value[c] = bias[c] + scale[c] * (float)q / 255.0f;
            } else {
                uint16_t q;
                TRY(m3g_rd_u16(fc, r, "keyframe value", &q));
                value[c] = bias[c] + scale[c] * (float)q / 65535.0f;
            }
        }
        SET(m3g_keyframe_sequence_set_keyframe(ks, (int)k, time, value, (int)comps),
            "keyframe time");
    }
    SET(m3g_keyframe_sequence_set_repeat_mode(ks, repeat), "repeatMode");
    SET(m3g_keyframe_sequence_set_duration(ks, (int)duration), "duration");
    SET(m3g_keyframe_sequence_set_valid_range(ks, (int)first, (int)last), "validRange");
    TRY(apply_object3d(fc, M3G_OBJECT(ks), &o));
    obj3d_free(&o);
    m3g_free_array(bias, comps, sizeof(float));
    m3g_free_array(scale, comps, sizeof(float));
    m3g_free_array(value, comps, sizeof(float));
    *out = M3G_OBJECT(ks);
    return M3G_OK;
fail:
    obj3d_free(&o);
    m3g_free_array(bias, comps, sizeof(float));
    m3g_free_array(scale, comps, sizeof(float));
    m3g_free_array(value, comps, sizeof(float));
    if (ks)
        m3g_object_unref(M3G_OBJECT(ks));
    return M3G_IO;
}

static m3g_status rd_vertex_array(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint8_t size, comps, enc;
    uint16_t count;
    size_t n = 0, i;
    void *vals = NULL;
    m3g_vertex_array *va = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (m3g_rd_u8(fc, r, "componentSize", &size) || m3g_rd_u8(fc, r, "componentCount", &comps) ||
        m3g_rd_u8(fc, r, "encoding", &enc) || m3g_rd_u16(fc, r, "vertexCount", &count))
        goto fail;
    if (size != 1 && size != 2) {
        m3g_rd_fail(fc, "componentSize", "component size %u (must be 1 or 2)", size);
        goto fail;
    }
    if (enc > 1) {
        m3g_rd_fail(fc, "encoding", "unknown vertex encoding %u", enc);
        goto fail;
    }
    if (comps < 2 || comps > 4) {
        m3g_rd_fail(fc, "componentCount", "component count %u (must be 2..4)", comps);
        goto fail;
    }
    if (count == 0) {
        m3g_rd_fail(fc, "vertexCount", "vertex count 0");
        goto fail;
    }
    n = (size_t)count * comps;
    TRY(m3g_rd_need(fc, r, "vertices", n * size));
    TRY(m3g_rd_charge(fc, "vertices", n * size));
    vals = m3g_alloc(n * size);
    if (!vals) {
        m3g_rd_fail_mem(fc, "vertices", "reading the vertices");
        goto fail;
    }
    /* delta: a running value per component (ambiguity 2), wrapping */
    for (i = 0; i < n; i++) {
        if (size == 1) {
            uint8_t v = r->p[r->pos + i];
            if (enc && i >= comps)
                v = (uint8_t)(v + ((uint8_t *)vals)[i - comps]);
            ((uint8_t *)vals)[i] = v;
        } else {
            const uint8_t *q = r->p + r->pos + 2 * i;
            uint16_t v = (uint16_t)(q[0] | (q[1] << 8));
            if (enc && i >= comps)
                v = (uint16_t)(v + ((uint16_t *)vals)[i - comps]);
            ((uint16_t *)vals)[i] = v;
        }
    }
    r->pos += n * size;
    SET(m3g_vertex_array_create(count, comps, size, &va), "VertexArray");
    if (size == 1)
        SET(m3g_vertex_array_set_bytes(va, 0, count, (const int8_t *)vals, (int)n), "vertices");
    else
        SET(m3g_vertex_array_set_shorts(va, 0, count, (const int16_t *)vals, (int)n),
            "vertices");
    TRY(apply_object3d(fc, M3G_OBJECT(va), &o));
    obj3d_free(&o);
    m3g_free(vals, n * size);
    *out = M3G_OBJECT(va);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (vals)
        m3g_free(vals, n * size);
    if (va)
        m3g_object_unref(M3G_OBJECT(va));
    return M3G_IO;
}

static m3g_status rd_vertex_buffer(file_ctx *fc, rd *r, m3g_object **out)
{
    obj3d_data o;
    uint32_t color, n, i;
    m3g_object *pos, *normals, *colors;
    float pbias[3], pscale;
    m3g_vertex_buffer *vb = NULL;
    if (rd_object3d(fc, r, &o))
        return M3G_IO;
    if (m3g_rd_rgba(fc, r, "defaultColor", &color) ||
        m3g_rd_ref(fc, r, "positions", M3G_CLASS_VERTEX_ARRAY, 1, &pos) ||
        m3g_rd_floats(fc, r, "positionBias", pbias, 3) ||
        m3g_rd_f32(fc, r, "positionScale", &pscale) ||
        m3g_rd_ref(fc, r, "normals", M3G_CLASS_VERTEX_ARRAY, 1, &normals) ||
        m3g_rd_ref(fc, r, "colors", M3G_CLASS_VERTEX_ARRAY, 1, &colors) ||
        m3g_rd_u32(fc, r, "texcoordArrayCount", &n) ||
        m3g_rd_need_count(fc, r, "texcoordArrayCount", n, 20))
        goto fail;
    if (n > M3G_NUM_TEXTURE_UNITS) {
        m3g_rd_fail(fc, "texcoordArrayCount", "%u texture coordinate arrays, at most %d", n,
                    M3G_NUM_TEXTURE_UNITS);
        goto fail;
    }
    SET(m3g_vertex_buffer_create(&vb), "VertexBuffer");
    m3g_vertex_buffer_set_default_color(vb, color);
    if (pos)
        SET(m3g_vertex_buffer_set_positions(vb, (m3g_vertex_array *)pos, pscale, pbias, 3),
            "positions");
    if (normals)
        SET(m3g_vertex_buffer_set_normals(vb, (m3g_vertex_array *)normals), "normals");
    if (colors)
        SET(m3g_vertex_buffer_set_colors(vb, (m3g_vertex_array *)colors), "colors");
    for (i = 0; i < n; i++) {
        m3g_object *tc;
        float bias[3], scale;
        TRY(m3g_rd_ref(fc, r, "texCoords", M3G_CLASS_VERTEX_ARRAY, 1, &tc));
        TRY(m3g_rd_floats(fc, r, "texCoordBias", bias, 3));
        TRY(m3g_rd_f32(fc, r, "texCoordScale", &scale));
        if (tc)
            SET(m3g_vertex_buffer_set_tex_coords(vb, (int)i, (m3g_vertex_array *)tc, scale, bias,
                                                 3),
                "texCoords");
    }
    TRY(apply_object3d(fc, M3G_OBJECT(vb), &o));
    obj3d_free(&o);
    *out = M3G_OBJECT(vb);
    return M3G_OK;
fail:
    obj3d_free(&o);
    if (vb)
        m3g_object_unref(M3G_OBJECT(vb));
    return M3G_IO;
}


m3g_status m3g_io_read_object(file_ctx *fc, rd *r, unsigned type, m3g_object **out)
{
    switch (type) {
    case 1: return rd_animation_controller(fc, r, out);
    case 2: return rd_animation_track(fc, r, out);
    case 3: return rd_appearance(fc, r, out);
    case 4: return rd_background(fc, r, out);
    case 5: return rd_camera(fc, r, out);
    case 6: return rd_compositing_mode(fc, r, out);
    case 7: return rd_fog(fc, r, out);
    case 8: return rd_polygon_mode(fc, r, out);
    case 9: return rd_group_or_world(fc, r, out, 0);
    case 10: return rd_image2d(fc, r, out);
    case 11: return rd_triangle_strip_array(fc, r, out);
    case 12: return rd_light(fc, r, out);
    case 13: return rd_material(fc, r, out);
    case 14: return rd_mesh(fc, r, out, M3G_CLASS_MESH);
    case 15: return rd_mesh(fc, r, out, M3G_CLASS_MORPHING_MESH);
    case 16: return rd_mesh(fc, r, out, M3G_CLASS_SKINNED_MESH);
    case 17: return rd_texture2d(fc, r, out);
    case 18: return rd_sprite3d(fc, r, out);
    case 19: return rd_keyframe_sequence(fc, r, out);
    case 20: return rd_vertex_array(fc, r, out);
    case 21: return rd_vertex_buffer(fc, r, out);
    case 22: return rd_group_or_world(fc, r, out, 1);
    }
    return m3g_rd_fail(fc, "ObjectType", "unknown object type %u", type);
}
