/*
 * load_objects.c - one reader per object type (semantics 8.4), each
 * building its object through the public C API.
 *
 * Shape: m3g_io_read_object reads the common part the type's data starts
 * with (format.h: Object3D, Transformable, Node, Mesh data), then calls the
 * type's reader (the table at the end, built from M3G_IO_OBJECT_TYPES),
 * then applies the Object3D, Transformable and Node data to the object the
 * reader built, and on any failure releases both. A reader sees only its
 * class's fields: it parses them all first (each checked: counts against
 * the bytes left before any allocation, booleans 0/1, floats normal or +0,
 * ObjectIndex to an earlier object of a fitting class), then creates the
 * object, sets *out at once, and applies its fields through the setters; a
 * setter that refuses a value fails the load.
 */
#include "loader_internal.h"

/* ---- the common part ------------------------------------------------------- */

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
    int rendering, picking;
    uint8_t alpha;
    int32_t scope;
    int has_alignment;
    uint8_t z_target, y_target;
    m3g_object *z_ref, *y_ref;
} node_data;

typedef struct mesh_data {
    m3g_vertex_buffer *vb;
    uint32_t submesh_count;
    m3g_index_buffer **ibs; /* submesh_count of each; borrowed entries */
    m3g_appearance **aps;
} mesh_data;

typedef struct common_data {
    m3g_io_part part;
    obj3d_data o;
    tf_data t;    /* part >= M3G_IO_PART_TRANSFORMABLE */
    node_data n;  /* part >= M3G_IO_PART_NODE */
    mesh_data m;  /* part >= M3G_IO_PART_MESH: for the reader's create call */
    int applied;  /* apply_common done */
} common_data;

static void free_common(common_data *c)
{
    uint32_t i;
    obj3d_data *d = &c->o;
    m3g_free_array(d->tracks, d->track_count, sizeof *d->tracks);
    if (d->data && d->lengths) /* data[i] is only set once lengths exists */
        for (i = 0; i < d->param_count; i++)
            m3g_free(d->data[i], d->lengths[i] ? d->lengths[i] : 1);
    m3g_free_array(d->data, d->param_count, sizeof *d->data);
    m3g_free_array(d->ids, d->param_count, sizeof *d->ids);
    m3g_free_array(d->lengths, d->param_count, sizeof *d->lengths);
    m3g_free_array(c->m.ibs, c->m.submesh_count, sizeof *c->m.ibs);
    m3g_free_array(c->m.aps, c->m.submesh_count, sizeof *c->m.aps);
}

static m3g_status rd_object3d(file_ctx *fc, rd *r, obj3d_data *d)
{
    uint32_t i, n, dup;
    int found;
    if (m3g_rd_u32(fc, r, "userID", &d->user_id) ||
        m3g_rd_u32(fc, r, "animationTrackCount", &n) ||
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
                return M3G_IO;
            d->tracks[i] = (m3g_animation_track *)t;
        }
    }
    if (m3g_rd_u32(fc, r, "userParameterCount", &n) ||
        m3g_rd_need_count(fc, r, "userParameterCount", n, 8))
        return M3G_IO;
    if (!n)
        return M3G_OK;
    if (m3g_rd_charge(fc, "userParameterCount", (size_t)n * 24))
        return M3G_IO;
    d->ids = m3g_alloc_array(n, sizeof *d->ids);
    d->lengths = m3g_alloc_array(n, sizeof *d->lengths);
    d->data = m3g_alloc_array(n, sizeof *d->data);
    d->param_count = n;
    if (!d->ids || !d->lengths || !d->data)
        return m3g_rd_fail_mem(fc, "userParameterCount", "reading the user parameters");
    for (i = 0; i < n; i++) {
        uint32_t len;
        if (m3g_rd_u32(fc, r, "parameterID", &d->ids[i]) ||
            m3g_rd_u32(fc, r, "parameterValue length", &len) ||
            m3g_rd_need(fc, r, "parameterValue", len) ||
            m3g_rd_charge(fc, "parameterValue", len))
            return M3G_IO;
        d->data[i] = m3g_alloc(len ? len : 1);
        if (!d->data[i])
            return m3g_rd_fail_mem(fc, "parameterValue", "reading a user parameter");
        d->lengths[i] = len;
        memcpy(d->data[i], r->p + r->pos, len);
        r->pos += len;
    }
    found = m3g_io_find_duplicate_id(d->ids, n, &dup);
    if (found < 0)
        return m3g_rd_fail_mem(fc, "parameterID", "checking the user parameter ids");
    if (found)
        return m3g_rd_fail(fc, "parameterID", "duplicate user parameter id %u", dup);
    return M3G_OK;
}

static m3g_status rd_transformable(file_ctx *fc, rd *r, tf_data *t)
{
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
    if (m3g_rd_bool(fc, r, "enableRendering", &d->rendering) ||
        m3g_rd_bool(fc, r, "enablePicking", &d->picking) ||
        m3g_rd_u8(fc, r, "alphaFactor", &d->alpha) || m3g_rd_i32(fc, r, "scope", &d->scope) ||
        m3g_rd_bool(fc, r, "hasAlignment", &d->has_alignment))
        return M3G_IO;
    if (d->has_alignment &&
        (m3g_rd_u8(fc, r, "zTarget", &d->z_target) || m3g_rd_u8(fc, r, "yTarget", &d->y_target) ||
         m3g_rd_weak_ref(fc, r, "zReference", M3G_CLASS_NODE, &d->z_ref) ||
         m3g_rd_weak_ref(fc, r, "yReference", M3G_CLASS_NODE, &d->y_ref)))
        return M3G_IO;
    return M3G_OK;
}

static m3g_status rd_mesh_data(file_ctx *fc, rd *r, mesh_data *m)
{
    m3g_object *vb;
    uint32_t i, n;
    if (m3g_rd_ref(fc, r, "vertexBuffer", M3G_CLASS_VERTEX_BUFFER, 0, &vb) ||
        m3g_rd_u32(fc, r, "submeshCount", &n))
        return M3G_IO;
    m->vb = (m3g_vertex_buffer *)vb;
    m->submesh_count = n;
    if (m3g_rd_need_count(fc, r, "submeshCount", n, 8))
        return M3G_IO;
    if (n == 0)
        return m3g_rd_fail(fc, "submeshCount", "a mesh needs at least one submesh");
    if (m3g_rd_charge(fc, "submeshCount", (size_t)n * 2 * sizeof(void *)))
        return M3G_IO;
    m->ibs = m3g_alloc_array(n, sizeof *m->ibs);
    m->aps = m3g_alloc_array(n, sizeof *m->aps);
    if (!m->ibs || !m->aps)
        return m3g_rd_fail_mem(fc, "submeshCount", "reading the submeshes");
    for (i = 0; i < n; i++) {
        m3g_object *ib, *ap;
        if (m3g_rd_ref(fc, r, "indexBuffer", M3G_CLASS_INDEX_BUFFER, 0, &ib) ||
            m3g_rd_ref(fc, r, "appearance", M3G_CLASS_APPEARANCE, 1, &ap))
            return M3G_IO;
        m->ibs[i] = (m3g_index_buffer *)ib;
        m->aps[i] = (m3g_appearance *)ap;
    }
    return M3G_OK;
}

/* Reads the common data of `part` into c (freed with free_common, also
 * after a failure). */
static m3g_status read_common(file_ctx *fc, rd *r, m3g_io_part part, common_data *c)
{
    memset(c, 0, sizeof *c);
    c->part = part;
    if (rd_object3d(fc, r, &c->o))
        return M3G_IO;
    if (part >= M3G_IO_PART_TRANSFORMABLE && rd_transformable(fc, r, &c->t))
        return M3G_IO;
    if (part >= M3G_IO_PART_NODE && rd_node(fc, r, &c->n))
        return M3G_IO;
    if (part >= M3G_IO_PART_MESH && rd_mesh_data(fc, r, &c->m))
        return M3G_IO;
    return M3G_OK;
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

static m3g_status apply_node(file_ctx *fc, m3g_node *n, const node_data *d)
{
    m3g_status st;
    m3g_node_set_rendering_enable(n, d->rendering);
    m3g_node_set_picking_enable(n, d->picking);
    st = m3g_node_set_alpha_factor(n, m3g_io_unit_from_byte(d->alpha));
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

/* Applies the Object3D, Transformable and Node data to obj, once. */
static m3g_status apply_common(file_ctx *fc, common_data *c, m3g_object *obj)
{
    c->applied = 1;
    if (apply_object3d(fc, obj, &c->o))
        return M3G_IO;
    if (c->part >= M3G_IO_PART_TRANSFORMABLE &&
        apply_transformable(fc, M3G_TRANSFORMABLE(obj), &c->t))
        return M3G_IO;
    if (c->part >= M3G_IO_PART_NODE && apply_node(fc, M3G_NODE(obj), &c->n))
        return M3G_IO;
    return M3G_OK;
}

/* ---- object readers ----------------------------------------------------------
 *
 * Each reads its class's fields after the common part and builds the object
 * into *out (a new reference, set as soon as it exists: the caller releases
 * it when the load fails). The common data is applied after the reader
 * returns, unless the reader applied it itself (Group).
 */

typedef m3g_status (*read_fn)(file_ctx *fc, rd *r, common_data *c, m3g_object **out);

/* A step that failed (and said why), and a create call or setter whose
 * refusal fails the load. */
#define TRY(x)                                                                             \
    do {                                                                                   \
        if ((x) != M3G_OK)                                                                 \
            return M3G_IO;                                                                 \
    } while (0)
#define SET(x, field)                                                                      \
    do {                                                                                   \
        m3g_status set_st_ = (x);                                                          \
        if (set_st_ != M3G_OK)                                                             \
            return m3g_rd_refused(fc, set_st_, field);                                     \
    } while (0)

static m3g_status rd_animation_controller(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    float speed, weight, ref_seq;
    int32_t start, end, ref_world;
    m3g_animation_controller *ac;
    (void)c;
    TRY(m3g_rd_f32(fc, r, "speed", &speed));
    TRY(m3g_rd_f32(fc, r, "weight", &weight));
    TRY(m3g_rd_i32(fc, r, "activeIntervalStart", &start));
    TRY(m3g_rd_i32(fc, r, "activeIntervalEnd", &end));
    TRY(m3g_rd_f32(fc, r, "referenceSequenceTime", &ref_seq));
    TRY(m3g_rd_i32(fc, r, "referenceWorldTime", &ref_world));
    SET(m3g_animation_controller_create(&ac), "AnimationController");
    *out = M3G_OBJECT(ac);
    SET(m3g_animation_controller_set_weight(ac, weight), "weight");
    SET(m3g_animation_controller_set_active_interval(ac, start, end), "activeInterval");
    m3g_animation_controller_set_position(ac, ref_seq, ref_world);
    m3g_animation_controller_set_speed(ac, speed, ref_world);
    return M3G_OK;
}

static m3g_status rd_animation_track(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    m3g_object *ks, *ctrl;
    uint32_t property;
    m3g_animation_track *t;
    (void)c;
    TRY(m3g_rd_ref(fc, r, "keyframeSequence", M3G_CLASS_KEYFRAME_SEQUENCE, 0, &ks));
    TRY(m3g_rd_ref(fc, r, "animationController", M3G_CLASS_ANIMATION_CONTROLLER, 1, &ctrl));
    TRY(m3g_rd_u32(fc, r, "propertyID", &property));
    if (property < M3G_ALPHA || property > M3G_VISIBILITY)
        return m3g_rd_fail(fc, "propertyID", "unknown property %u", property);
    SET(m3g_animation_track_create((m3g_keyframe_sequence *)ks, (int)property, &t),
        "propertyID");
    *out = M3G_OBJECT(t);
    if (ctrl)
        m3g_animation_track_set_controller(t, (m3g_animation_controller *)ctrl);
    return M3G_OK;
}

static m3g_status rd_appearance(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    uint8_t layer;
    m3g_object *cm, *fog, *pm, *mat;
    uint32_t n, i;
    m3g_appearance *a;
    (void)c;
    TRY(m3g_rd_u8(fc, r, "layer", &layer));
    TRY(m3g_rd_ref(fc, r, "compositingMode", M3G_CLASS_COMPOSITING_MODE, 1, &cm));
    TRY(m3g_rd_ref(fc, r, "fog", M3G_CLASS_FOG, 1, &fog));
    TRY(m3g_rd_ref(fc, r, "polygonMode", M3G_CLASS_POLYGON_MODE, 1, &pm));
    TRY(m3g_rd_ref(fc, r, "material", M3G_CLASS_MATERIAL, 1, &mat));
    TRY(m3g_rd_u32(fc, r, "textureCount", &n));
    TRY(m3g_rd_need_count(fc, r, "textureCount", n, 4));
    if (n > M3G_NUM_TEXTURE_UNITS)
        return m3g_rd_fail(fc, "textureCount", "%u textures, at most %d units", n,
                           M3G_NUM_TEXTURE_UNITS);
    SET(m3g_appearance_create(&a), "Appearance");
    *out = M3G_OBJECT(a);
    SET(m3g_appearance_set_layer(a, (int)(int8_t)layer), "layer"); /* signed: ambiguity 4 */
    SET(m3g_appearance_set_compositing_mode(a, (m3g_compositing_mode *)cm), "compositingMode");
    SET(m3g_appearance_set_fog(a, (m3g_fog *)fog), "fog");
    SET(m3g_appearance_set_polygon_mode(a, (m3g_polygon_mode *)pm), "polygonMode");
    SET(m3g_appearance_set_material(a, (m3g_material *)mat), "material");
    for (i = 0; i < n; i++) {
        m3g_object *tex;
        TRY(m3g_rd_ref(fc, r, "textures", M3G_CLASS_TEXTURE2D, 1, &tex));
        SET(m3g_appearance_set_texture(a, (int)i, (m3g_texture2d *)tex), "textures");
    }
    return M3G_OK;
}

static m3g_status rd_background(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    uint32_t color;
    m3g_object *img;
    uint8_t mx, my;
    int32_t cx, cy, cw, ch;
    int depth_clear, color_clear;
    m3g_background *b;
    (void)c;
    TRY(m3g_rd_rgba(fc, r, "backgroundColor", &color));
    TRY(m3g_rd_ref(fc, r, "backgroundImage", M3G_CLASS_IMAGE2D, 1, &img));
    TRY(m3g_rd_u8(fc, r, "backgroundImageModeX", &mx));
    TRY(m3g_rd_u8(fc, r, "backgroundImageModeY", &my));
    TRY(m3g_rd_i32(fc, r, "cropX", &cx));
    TRY(m3g_rd_i32(fc, r, "cropY", &cy));
    TRY(m3g_rd_i32(fc, r, "cropWidth", &cw));
    TRY(m3g_rd_i32(fc, r, "cropHeight", &ch));
    TRY(m3g_rd_bool(fc, r, "depthClearEnabled", &depth_clear)); /* spec order: ambiguity 1 */
    TRY(m3g_rd_bool(fc, r, "colorClearEnabled", &color_clear));
    SET(m3g_background_create(&b), "Background");
    *out = M3G_OBJECT(b);
    m3g_background_set_color(b, color);
    SET(m3g_background_set_image_mode(b, mx, my), "backgroundImageMode");
    SET(m3g_background_set_image(b, (m3g_image2d *)img), "backgroundImage");
    SET(m3g_background_set_crop(b, cx, cy, cw, ch), "crop");
    m3g_background_set_depth_clear_enable(b, depth_clear);
    m3g_background_set_color_clear_enable(b, color_clear);
    return M3G_OK;
}

static m3g_status rd_camera(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    uint8_t type;
    float p[16];
    m3g_camera *cam;
    (void)c;
    TRY(m3g_rd_u8(fc, r, "projectionType", &type));
    if (type == M3G_GENERIC)
        TRY(m3g_rd_floats(fc, r, "projectionMatrix", p, 16));
    else if (type == M3G_PERSPECTIVE || type == M3G_PARALLEL)
        TRY(m3g_rd_floats(fc, r, "projection parameters", p, 4));
    else
        return m3g_rd_fail(fc, "projectionType", "unknown projection type %u", type);
    SET(m3g_camera_create(&cam), "Camera");
    *out = M3G_OBJECT(cam);
    if (type == M3G_GENERIC) {
        m3g_transform m;
        m3g_transform_set_identity(&m);
        SET(m3g_transform_set_matrix(&m, p, 16), "projectionMatrix");
        SET(m3g_camera_set_generic(cam, &m), "projectionMatrix");
    } else if (type == M3G_PERSPECTIVE) {
        SET(m3g_camera_set_perspective(cam, p[0], p[1], p[2], p[3]), "projection parameters");
    } else {
        SET(m3g_camera_set_parallel(cam, p[0], p[1], p[2], p[3]), "projection parameters");
    }
    return M3G_OK;
}

static m3g_status rd_compositing_mode(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    int dt = 0, dw = 0, cw = 0, aw = 0; /* set by m3g_rd_bool; 0 quiets -Wmaybe-uninitialized */
    uint8_t blending, threshold;
    float factor, units;
    m3g_compositing_mode *cm;
    (void)c;
    TRY(m3g_rd_bool(fc, r, "depthTestEnabled", &dt));
    TRY(m3g_rd_bool(fc, r, "depthWriteEnabled", &dw));
    TRY(m3g_rd_bool(fc, r, "colorWriteEnabled", &cw));
    TRY(m3g_rd_bool(fc, r, "alphaWriteEnabled", &aw));
    TRY(m3g_rd_u8(fc, r, "blending", &blending));
    TRY(m3g_rd_u8(fc, r, "alphaThreshold", &threshold));
    TRY(m3g_rd_f32(fc, r, "depthOffsetFactor", &factor));
    TRY(m3g_rd_f32(fc, r, "depthOffsetUnits", &units));
    SET(m3g_compositing_mode_create(&cm), "CompositingMode");
    *out = M3G_OBJECT(cm);
    m3g_compositing_mode_set_depth_test_enable(cm, dt);
    m3g_compositing_mode_set_depth_write_enable(cm, dw);
    m3g_compositing_mode_set_color_write_enable(cm, cw);
    m3g_compositing_mode_set_alpha_write_enable(cm, aw);
    SET(m3g_compositing_mode_set_blending(cm, blending), "blending");
    SET(m3g_compositing_mode_set_alpha_threshold(cm, m3g_io_unit_from_byte(threshold)),
        "alphaThreshold");
    m3g_compositing_mode_set_depth_offset(cm, factor, units);
    return M3G_OK;
}

static m3g_status rd_fog(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    uint32_t color;
    uint8_t mode;
    float density = 0, fnear = 0, ffar = 0;
    m3g_fog *f;
    (void)c;
    TRY(m3g_rd_rgb(fc, r, "color", &color));
    TRY(m3g_rd_u8(fc, r, "mode", &mode));
    if (mode == M3G_EXPONENTIAL) {
        TRY(m3g_rd_f32(fc, r, "density", &density));
    } else if (mode == M3G_FOG_LINEAR) {
        TRY(m3g_rd_f32(fc, r, "near", &fnear));
        TRY(m3g_rd_f32(fc, r, "far", &ffar));
    } else {
        return m3g_rd_fail(fc, "mode", "unknown fog mode %u", mode);
    }
    SET(m3g_fog_create(&f), "Fog");
    *out = M3G_OBJECT(f);
    m3g_fog_set_color(f, color);
    SET(m3g_fog_set_mode(f, mode), "mode");
    if (mode == M3G_EXPONENTIAL)
        SET(m3g_fog_set_density(f, density), "density");
    else
        m3g_fog_set_linear(f, fnear, ffar);
    return M3G_OK;
}

static m3g_status rd_polygon_mode(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    uint8_t culling, shading, winding;
    int two = 0, local = 0, persp = 0;
    m3g_polygon_mode *pm;
    (void)c;
    TRY(m3g_rd_u8(fc, r, "culling", &culling));
    TRY(m3g_rd_u8(fc, r, "shading", &shading));
    TRY(m3g_rd_u8(fc, r, "winding", &winding));
    TRY(m3g_rd_bool(fc, r, "twoSidedLightingEnabled", &two));
    TRY(m3g_rd_bool(fc, r, "localCameraLightingEnabled", &local));
    TRY(m3g_rd_bool(fc, r, "perspectiveCorrectionEnabled", &persp));
    SET(m3g_polygon_mode_create(&pm), "PolygonMode");
    *out = M3G_OBJECT(pm);
    SET(m3g_polygon_mode_set_culling(pm, culling), "culling");
    SET(m3g_polygon_mode_set_shading(pm, shading), "shading");
    SET(m3g_polygon_mode_set_winding(pm, winding), "winding");
    m3g_polygon_mode_set_two_sided_lighting_enable(pm, two);
    m3g_polygon_mode_set_local_camera_lighting_enable(pm, local);
    m3g_polygon_mode_set_perspective_correction_enable(pm, persp);
    return M3G_OK;
}

/* The Group data of g (a Group or World, just created): its Node data is
 * applied first, then each child is added as it is read. */
static m3g_status rd_children(file_ctx *fc, rd *r, common_data *c, m3g_group *g)
{
    uint32_t n, i;
    TRY(apply_common(fc, c, M3G_OBJECT(g)));
    TRY(m3g_rd_u32(fc, r, "childCount", &n));
    TRY(m3g_rd_need_count(fc, r, "childCount", n, 4));
    for (i = 0; i < n; i++) {
        m3g_object *child;
        TRY(m3g_rd_ref(fc, r, "children", M3G_CLASS_NODE, 0, &child));
        SET(m3g_group_add_child(g, (m3g_node *)child), "children");
    }
    return M3G_OK;
}

static m3g_status rd_group(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    m3g_group *g;
    SET(m3g_group_create(&g), "Group");
    *out = M3G_OBJECT(g);
    return rd_children(fc, r, c, g);
}

static m3g_status rd_world(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    m3g_world *w;
    m3g_object *cam, *bg;
    SET(m3g_world_create(&w), "World");
    *out = M3G_OBJECT(w);
    TRY(rd_children(fc, r, c, M3G_GROUP(w)));
    TRY(m3g_rd_ref(fc, r, "activeCamera", M3G_CLASS_CAMERA, 1, &cam));
    TRY(m3g_rd_ref(fc, r, "background", M3G_CLASS_BACKGROUND, 1, &bg));
    if (cam) /* setActiveCamera(null) is an NPE; a file may have no camera */
        SET(m3g_world_set_active_camera(w, (m3g_camera *)cam), "activeCamera");
    SET(m3g_world_set_background(w, (m3g_background *)bg), "background");
    return M3G_OK;
}

typedef struct fill_ctx {
    file_ctx *fc;
    rd *r;
} fill_ctx;

/* A streamed image's pixels, read into the new image (m3g_image2d_create_filled). */
static m3g_status fill_pixels(void *ctx, uint8_t *pixels, size_t bytes)
{
    fill_ctx *f = (fill_ctx *)ctx;
    return m3g_rd_bulk(f->fc, f->r, pixels, bytes);
}

static m3g_status rd_image2d(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    uint8_t format;
    int is_mutable = 0;
    uint32_t w, h, plen = 0, pxlen = 0;
    const uint8_t *palette = NULL, *pixels = NULL;
    uint64_t bytes;
    m3g_image2d *img;
    (void)c;
    TRY(m3g_rd_u8(fc, r, "format", &format));
    TRY(m3g_rd_bool(fc, r, "isMutable", &is_mutable));
    TRY(m3g_rd_u32(fc, r, "width", &w));
    TRY(m3g_rd_u32(fc, r, "height", &h));
    if (format < M3G_IMAGE2D_ALPHA || format > M3G_RGBA)
        return m3g_rd_fail(fc, "format", "unknown image format %u", format);
    if (w == 0 || h == 0 || w > 65536 || h > 65536)
        return m3g_rd_fail(fc, "width/height", "bad image size %ux%u", w, h);
    if (!is_mutable) {
        TRY(m3g_rd_u32(fc, r, "paletteLength", &plen));
        /* a streamed object (large, in a zlib section): the palette and the
         * indices are held together, so all of it is made resident */
        if (plen && m3g_rd_streamed(r))
            TRY(m3g_io_rd_resident(fc, r));
        TRY(m3g_rd_need(fc, r, "palette", plen));
        palette = r->p + r->pos;
        r->pos += plen;
        TRY(m3g_rd_u32(fc, r, "pixelsLength", &pxlen));
        if (m3g_rd_streamed(r)) {
            TRY(m3g_rd_check(fc, r, "pixels", pxlen)); /* read into the image below */
        } else {
            TRY(m3g_rd_need(fc, r, "pixels", pxlen));
            pixels = r->p + r->pos;
            r->pos += pxlen;
        }
    }
    bytes = (uint64_t)w * h * (uint64_t)m3g_image2d_format_bytes_per_pixel(format);
    if (bytes > (uint64_t)SIZE_MAX / 2)
        return m3g_rd_fail(fc, "width/height", "image too large");
    if (!is_mutable) {
        /* the pixel data must be there before anything is allocated */
        uint64_t want = palette && plen ? (uint64_t)w * h : bytes;
        if (pxlen != want)
            return m3g_rd_fail(fc, "pixels", "%u bytes for a %ux%u image (%llu expected)", pxlen,
                               w, h, (unsigned long long)want);
    }
    TRY(m3g_rd_charge(fc, "pixels", (size_t)bytes));
    if (is_mutable)
        SET(m3g_image2d_create(format, (int)w, (int)h, &img), "Image2D");
    else if (!pixels)
        SET(m3g_image2d_create_filled(format, (int)w, (int)h, fill_pixels, &(fill_ctx){fc, r},
                                      &img),
            "pixels");
    else if (plen)
        SET(m3g_image2d_create_from_palette(format, (int)w, (int)h, palette, (int)plen, pixels,
                                            (int)pxlen, &img),
            "palette");
    else
        SET(m3g_image2d_create_from_pixels(format, (int)w, (int)h, pixels, (int)pxlen, &img),
            "pixels");
    *out = M3G_OBJECT(img);
    return M3G_OK;
}

typedef struct strips {
    uint32_t index_count, strip_count;
    int32_t *indices; /* index_count (at least 1) when explicit, else NULL */
    int32_t *lengths; /* strip_count (at least 1) */
} strips;

static m3g_status rd_strips(file_ctx *fc, rd *r, strips *s, m3g_object **out)
{
    uint8_t enc;
    uint32_t start = 0, i;
    size_t isize = 0;
    m3g_triangle_strip_array *t;
    TRY(m3g_rd_u8(fc, r, "encoding", &enc));
    switch (enc) {
    case M3G_IO_INDICES_UINT32:
        TRY(m3g_rd_u32(fc, r, "startIndex", &start));
        break;
    case M3G_IO_INDICES_UINT8: {
        uint8_t b;
        TRY(m3g_rd_u8(fc, r, "startIndex", &b));
        start = b;
        break;
    }
    case M3G_IO_INDICES_UINT16: {
        uint16_t v;
        TRY(m3g_rd_u16(fc, r, "startIndex", &v));
        start = v;
        break;
    }
    case M3G_IO_INDICES_EXPLICIT + M3G_IO_INDICES_UINT32:
    case M3G_IO_INDICES_EXPLICIT + M3G_IO_INDICES_UINT8:
    case M3G_IO_INDICES_EXPLICIT + M3G_IO_INDICES_UINT16:
        isize = enc == M3G_IO_INDICES_EXPLICIT + M3G_IO_INDICES_UINT32  ? 4
                : enc == M3G_IO_INDICES_EXPLICIT + M3G_IO_INDICES_UINT8 ? 1
                                                                        : 2;
        TRY(m3g_rd_u32(fc, r, "indexCount", &s->index_count));
        TRY(m3g_rd_need_count(fc, r, "indexCount", s->index_count, isize));
        TRY(m3g_rd_charge(fc, "indices", (size_t)s->index_count * 4));
        s->indices = m3g_alloc_array(s->index_count ? s->index_count : 1, 4);
        if (!s->indices)
            return m3g_rd_fail_mem(fc, "indices", "reading the indices");
        for (i = 0; i < s->index_count; i++) {
            uint32_t v;
            if (isize == 4) {
                TRY(m3g_rd_u32(fc, r, "indices", &v));
            } else if (isize == 1) {
                uint8_t b;
                TRY(m3g_rd_u8(fc, r, "indices", &b));
                v = b;
            } else {
                uint16_t h;
                TRY(m3g_rd_u16(fc, r, "indices", &h));
                v = h;
            }
            if (v > INT32_MAX)
                return m3g_rd_fail(fc, "indices", "index %u out of range", v);
            s->indices[i] = (int32_t)v;
        }
        break;
    default:
        return m3g_rd_fail(fc, "encoding", "unknown index encoding %u", enc);
    }
    if (start > INT32_MAX)
        return m3g_rd_fail(fc, "startIndex", "start index %u out of range", start);
    TRY(m3g_rd_u32(fc, r, "stripLengthCount", &s->strip_count));
    TRY(m3g_rd_need_count(fc, r, "stripLengthCount", s->strip_count, 4));
    TRY(m3g_rd_charge(fc, "stripLengths", (size_t)s->strip_count * 4));
    s->lengths = m3g_alloc_array(s->strip_count ? s->strip_count : 1, 4);
    if (!s->lengths)
        return m3g_rd_fail_mem(fc, "stripLengths", "reading the strip lengths");
    for (i = 0; i < s->strip_count; i++) {
        uint32_t v;
        TRY(m3g_rd_u32(fc, r, "stripLengths", &v));
        if (v > INT32_MAX)
            return m3g_rd_fail(fc, "stripLengths", "strip length %u out of range", v);
        s->lengths[i] = (int32_t)v;
    }
    if (isize)
        SET(m3g_triangle_strip_array_create_explicit(s->indices, (int)s->index_count,
                                                     s->lengths, (int)s->strip_count, &t),
            "indices");
    else
        SET(m3g_triangle_strip_array_create_implicit((int)start, s->lengths, (int)s->strip_count,
                                                     &t),
            "stripLengths");
    *out = M3G_OBJECT(t);
    return M3G_OK;
}

static m3g_status rd_triangle_strip_array(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    strips s;
    m3g_status st;
    (void)c;
    memset(&s, 0, sizeof s);
    st = rd_strips(fc, r, &s, out);
    m3g_free_array(s.indices, s.index_count ? s.index_count : 1, 4);
    m3g_free_array(s.lengths, s.strip_count ? s.strip_count : 1, 4);
    return st;
}

static m3g_status rd_light(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    float att[3], intensity, angle, exponent;
    uint32_t color;
    uint8_t mode;
    m3g_light *l;
    (void)c;
    TRY(m3g_rd_floats(fc, r, "attenuation", att, 3));
    TRY(m3g_rd_rgb(fc, r, "color", &color));
    TRY(m3g_rd_u8(fc, r, "mode", &mode));
    TRY(m3g_rd_f32(fc, r, "intensity", &intensity));
    TRY(m3g_rd_f32(fc, r, "spotAngle", &angle));
    TRY(m3g_rd_f32(fc, r, "spotExponent", &exponent));
    SET(m3g_light_create(&l), "Light");
    *out = M3G_OBJECT(l);
    SET(m3g_light_set_attenuation(l, att[0], att[1], att[2]), "attenuation");
    m3g_light_set_color(l, color);
    SET(m3g_light_set_mode(l, mode), "mode");
    m3g_light_set_intensity(l, intensity);
    SET(m3g_light_set_spot_angle(l, angle), "spotAngle");
    SET(m3g_light_set_spot_exponent(l, exponent), "spotExponent");
    return M3G_OK;
}

static m3g_status rd_material(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    uint32_t amb, dif, emi, spe;
    float shininess;
    int tracking;
    m3g_material *m;
    (void)c;
    TRY(m3g_rd_rgb(fc, r, "ambientColor", &amb));
    TRY(m3g_rd_rgba(fc, r, "diffuseColor", &dif));
    TRY(m3g_rd_rgb(fc, r, "emissiveColor", &emi));
    TRY(m3g_rd_rgb(fc, r, "specularColor", &spe));
    TRY(m3g_rd_f32(fc, r, "shininess", &shininess));
    TRY(m3g_rd_bool(fc, r, "vertexColorTrackingEnabled", &tracking));
    SET(m3g_material_create(&m), "Material");
    *out = M3G_OBJECT(m);
    SET(m3g_material_set_color(m, M3G_MATERIAL_AMBIENT, amb), "ambientColor");
    SET(m3g_material_set_color(m, M3G_DIFFUSE, dif), "diffuseColor");
    SET(m3g_material_set_color(m, M3G_EMISSIVE, emi), "emissiveColor");
    SET(m3g_material_set_color(m, M3G_SPECULAR, spe), "specularColor");
    SET(m3g_material_set_shininess(m, shininess), "shininess");
    m3g_material_set_vertex_color_tracking_enable(m, tracking);
    return M3G_OK;
}

/* The Mesh data is all in the common part. */
static m3g_status rd_mesh(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    const mesh_data *d = &c->m;
    m3g_mesh *m;
    (void)r;
    SET(m3g_mesh_create(d->vb, d->ibs, (int)d->submesh_count, d->aps, (int)d->submesh_count, &m),
        "Mesh");
    *out = M3G_OBJECT(m);
    return M3G_OK;
}

typedef struct targets {
    uint32_t count;
    m3g_vertex_buffer **vbs; /* count (at least 1) */
    float *weights;
} targets;

static m3g_status rd_targets(file_ctx *fc, rd *r, const mesh_data *d, targets *t,
                             m3g_object **out)
{
    uint32_t i, n;
    m3g_morphing_mesh *mm;
    TRY(m3g_rd_u32(fc, r, "morphTargetCount", &t->count));
    n = t->count;
    TRY(m3g_rd_need_count(fc, r, "morphTargetCount", n, 8));
    TRY(m3g_rd_charge(fc, "morphTargetCount", (size_t)n * (sizeof(void *) + sizeof(float))));
    t->vbs = m3g_alloc_array(n ? n : 1, sizeof *t->vbs);
    t->weights = m3g_alloc_array(n ? n : 1, sizeof *t->weights);
    if (!t->vbs || !t->weights)
        return m3g_rd_fail_mem(fc, "morphTargetCount", "reading the morph targets");
    for (i = 0; i < n; i++) {
        m3g_object *vb;
        TRY(m3g_rd_ref(fc, r, "morphTarget", M3G_CLASS_VERTEX_BUFFER, 0, &vb));
        TRY(m3g_rd_f32(fc, r, "initialWeight", &t->weights[i]));
        t->vbs[i] = (m3g_vertex_buffer *)vb;
    }
    SET(m3g_morphing_mesh_create(d->vb, t->vbs, (int)n, d->ibs, (int)d->submesh_count, d->aps,
                                 (int)d->submesh_count, &mm),
        "MorphingMesh");
    *out = M3G_OBJECT(mm);
    if (n) /* ambiguity 3: applied */
        SET(m3g_morphing_mesh_set_weights(mm, t->weights, (int)n), "initialWeight");
    return M3G_OK;
}

static m3g_status rd_morphing_mesh(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    targets t;
    m3g_status st;
    memset(&t, 0, sizeof t);
    st = rd_targets(fc, r, &c->m, &t, out);
    m3g_free_array(t.vbs, t.count ? t.count : 1, sizeof *t.vbs);
    m3g_free_array(t.weights, t.count ? t.count : 1, sizeof *t.weights);
    return st;
}

/* The entry that stands for e's object: ExternalReferences to one file (or
 * to files whose root is another's) bring one object in through several. */
static entry *object_entry(file_ctx *fc, entry *e)
{
    int i;
    if (e->external)
        for (i = 0; i < fc->count; i++)
            if (fc->objs[i].external && fc->objs[i].obj == e->obj)
                return &fc->objs[i];
    return e;
}

static m3g_status rd_skinned_mesh(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    const mesh_data *d = &c->m;
    m3g_object *skel;
    m3g_skinned_mesh *sm;
    uint32_t n, i;
    int bones = 0; /* distinct bones added: the mesh's bone count */
    TRY(m3g_rd_ref(fc, r, "skeleton", M3G_CLASS_GROUP, 0, &skel));
    SET(m3g_skinned_mesh_create(d->vb, d->ibs, (int)d->submesh_count, d->aps,
                                (int)d->submesh_count, (m3g_group *)skel, &sm),
        "SkinnedMesh");
    *out = M3G_OBJECT(sm);
    TRY(m3g_rd_u32(fc, r, "transformReferenceCount", &n));
    TRY(m3g_rd_need_count(fc, r, "transformReferenceCount", n, 16));
    for (i = 0; i < n; i++) {
        entry *bone;
        uint32_t first, count;
        int32_t weight;
        int is_new;
        m3g_status st;
        TRY(m3g_rd_ref_entry(fc, r, "transformNode", M3G_CLASS_NODE, 0, 0, &bone));
        TRY(m3g_rd_u32(fc, r, "firstVertex", &first));
        TRY(m3g_rd_u32(fc, r, "vertexCount", &count));
        TRY(m3g_rd_i32(fc, r, "weight", &weight));
        if (first > INT32_MAX || count > INT32_MAX)
            return m3g_rd_fail(fc, "firstVertex/vertexCount", "out of range");
        bone = object_entry(fc, bone);
        is_new = bone->bone_of != fc->object_index;
        st = m3g_skinned_mesh_add_transform(sm, (m3g_node *)bone->obj, weight, (int)first,
                                            (int)count);
        /* the core says M3G_NO_MEMORY past its bone cap too: a refused
         * file, not an allocator failure */
        if (st == M3G_NO_MEMORY && is_new && bones >= M3G_SKINNED_MESH_MAX_BONES)
            return m3g_rd_fail(fc, "transformReferences", "more than %d distinct bones",
                               M3G_SKINNED_MESH_MAX_BONES);
        SET(st, "transformReferences");
        if (is_new) {
            bone->bone_of = fc->object_index;
            bones++;
        }
    }
    return M3G_OK;
}

static m3g_status rd_texture2d(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    m3g_object *img;
    uint32_t blend_color;
    uint8_t blending, ws, wt, lf, imf;
    m3g_texture2d *tex;
    (void)c;
    TRY(m3g_rd_ref(fc, r, "image", M3G_CLASS_IMAGE2D, 0, &img));
    TRY(m3g_rd_rgb(fc, r, "blendColor", &blend_color));
    TRY(m3g_rd_u8(fc, r, "blending", &blending));
    TRY(m3g_rd_u8(fc, r, "wrappingS", &ws));
    TRY(m3g_rd_u8(fc, r, "wrappingT", &wt));
    TRY(m3g_rd_u8(fc, r, "levelFilter", &lf));
    TRY(m3g_rd_u8(fc, r, "imageFilter", &imf));
    SET(m3g_texture2d_create((m3g_image2d *)img, &tex), "image");
    *out = M3G_OBJECT(tex);
    m3g_texture2d_set_blend_color(tex, blend_color);
    SET(m3g_texture2d_set_blending(tex, blending), "blending");
    SET(m3g_texture2d_set_wrapping(tex, ws, wt), "wrapping");
    SET(m3g_texture2d_set_filtering(tex, lf, imf), "filtering");
    return M3G_OK;
}

static m3g_status rd_sprite3d(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    m3g_object *img, *ap;
    int scaled = 0;
    int32_t crop[4];
    m3g_sprite3d *s;
    (void)c;
    TRY(m3g_rd_ref(fc, r, "image", M3G_CLASS_IMAGE2D, 0, &img));
    TRY(m3g_rd_ref(fc, r, "appearance", M3G_CLASS_APPEARANCE, 1, &ap));
    TRY(m3g_rd_bool(fc, r, "isScaled", &scaled));
    TRY(m3g_rd_i32(fc, r, "cropX", &crop[0]));
    TRY(m3g_rd_i32(fc, r, "cropY", &crop[1]));
    TRY(m3g_rd_i32(fc, r, "cropWidth", &crop[2]));
    TRY(m3g_rd_i32(fc, r, "cropHeight", &crop[3]));
    SET(m3g_sprite3d_create(scaled, (m3g_image2d *)img, (m3g_appearance *)ap, &s), "Sprite3D");
    *out = M3G_OBJECT(s);
    SET(m3g_sprite3d_set_crop(s, crop[0], crop[1], crop[2], crop[3]), "crop");
    return M3G_OK;
}

typedef struct key_scratch {
    uint32_t comps;
    float *bias, *scale, *value; /* comps each */
} key_scratch;

static m3g_status rd_keys(file_ctx *fc, rd *r, key_scratch *s, m3g_object **out)
{
    uint8_t interp, repeat, enc;
    uint32_t duration, first, last, keys, k, i, comps;
    size_t per_key;
    m3g_keyframe_sequence *ks;
    TRY(m3g_rd_u8(fc, r, "interpolation", &interp));
    TRY(m3g_rd_u8(fc, r, "repeatMode", &repeat));
    TRY(m3g_rd_u8(fc, r, "encoding", &enc));
    TRY(m3g_rd_u32(fc, r, "duration", &duration));
    TRY(m3g_rd_u32(fc, r, "validRangeFirst", &first));
    TRY(m3g_rd_u32(fc, r, "validRangeLast", &last));
    TRY(m3g_rd_u32(fc, r, "componentCount", &s->comps));
    TRY(m3g_rd_u32(fc, r, "keyframeCount", &keys));
    comps = s->comps;
    if (interp < M3G_LINEAR || interp > M3G_STEP)
        return m3g_rd_fail(fc, "interpolation", "unknown interpolation %u", interp);
    if (repeat != M3G_CONSTANT && repeat != M3G_LOOP)
        return m3g_rd_fail(fc, "repeatMode", "unknown repeat mode %u", repeat);
    if (enc > M3G_IO_KEYS_UINT16)
        return m3g_rd_fail(fc, "encoding", "unknown keyframe encoding %u", enc);
    if (comps == 0 || keys == 0 || comps > 65536 || keys > 1u << 24)
        return m3g_rd_fail(fc, "componentCount/keyframeCount",
                           "bad counts %u components, %u keyframes", comps, keys);
    if (duration > INT32_MAX || first > INT32_MAX || last > INT32_MAX)
        return m3g_rd_fail(fc, "duration/validRange", "value out of range");
    per_key = 4 + (size_t)comps * (enc == M3G_IO_KEYS_FLOAT  ? 4
                                   : enc == M3G_IO_KEYS_BYTE ? 1
                                                             : 2);
    if (enc != M3G_IO_KEYS_FLOAT)
        TRY(m3g_rd_need(fc, r, "vectorBias/vectorScale", (size_t)comps * 8));
    if ((size_t)keys > (m3g_rd_left(r) - (enc ? (size_t)comps * 8 : 0)) / per_key)
        return m3g_rd_fail(fc, "keyframeCount", "%u keyframes do not fit in the %zu bytes left",
                           keys, m3g_rd_left(r));
    TRY(m3g_rd_charge(fc, "keyframes",
                      (size_t)keys * (4 + (size_t)comps * 4) + (size_t)comps * 12));
    s->bias = m3g_alloc_array(comps, sizeof(float));
    s->scale = m3g_alloc_array(comps, sizeof(float));
    s->value = m3g_alloc_array(comps, sizeof(float));
    if (!s->bias || !s->scale || !s->value)
        return m3g_rd_fail_mem(fc, "keyframes", "reading the keyframes");
    if (enc != M3G_IO_KEYS_FLOAT) {
        TRY(m3g_rd_floats(fc, r, "vectorBias", s->bias, (int)comps));
        TRY(m3g_rd_floats(fc, r, "vectorScale", s->scale, (int)comps));
    }
    SET(m3g_keyframe_sequence_create((int)keys, (int)comps, interp, &ks), "KeyframeSequence");
    *out = M3G_OBJECT(ks);
    for (k = 0; k < keys; k++) {
        int32_t time;
        TRY(m3g_rd_i32(fc, r, "keyframe time", &time));
        for (i = 0; i < comps; i++) {
            if (enc == M3G_IO_KEYS_FLOAT) {
                TRY(m3g_rd_f32(fc, r, "keyframe value", &s->value[i]));
            } else if (enc == M3G_IO_KEYS_BYTE) {
                uint8_t q;
                TRY(m3g_rd_u8(fc, r, "keyframe value", &q));
                s->value[i] = s->bias[i] + s->scale[i] * (float)q / 255.0f;
            } else {
                uint16_t q;
                TRY(m3g_rd_u16(fc, r, "keyframe value", &q));
                s->value[i] = s->bias[i] + s->scale[i] * (float)q / 65535.0f;
            }
        }
        SET(m3g_keyframe_sequence_set_keyframe(ks, (int)k, time, s->value, (int)comps),
            "keyframe time");
    }
    SET(m3g_keyframe_sequence_set_repeat_mode(ks, repeat), "repeatMode");
    SET(m3g_keyframe_sequence_set_duration(ks, (int)duration), "duration");
    SET(m3g_keyframe_sequence_set_valid_range(ks, (int)first, (int)last), "validRange");
    return M3G_OK;
}

static m3g_status rd_keyframe_sequence(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    key_scratch s;
    m3g_status st;
    (void)c;
    memset(&s, 0, sizeof s);
    st = rd_keys(fc, r, &s, out);
    m3g_free_array(s.bias, s.comps, sizeof(float));
    m3g_free_array(s.scale, s.comps, sizeof(float));
    m3g_free_array(s.value, s.comps, sizeof(float));
    return st;
}

/* Reads n values of `size` bytes into vals, undoing the delta encoding: a
 * running value per component (ambiguity 2), wrapping. */
static void rd_vertex_values(rd *r, uint8_t size, uint8_t comps, int delta, void *vals,
                             size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        if (size == 1) {
            uint8_t v = r->p[r->pos + i];
            if (delta && i >= comps)
                v = (uint8_t)(v + ((uint8_t *)vals)[i - comps]);
            ((uint8_t *)vals)[i] = v;
        } else {
            uint16_t v = m3g_io_get_le16(r->p + r->pos + 2 * i);
            if (delta && i >= comps)
                v = (uint16_t)(v + ((uint16_t *)vals)[i - comps]);
            ((uint16_t *)vals)[i] = v;
        }
    }
    r->pos += n * size;
}

typedef struct vertex_scratch {
    size_t bytes;
    void *vals; /* bytes */
} vertex_scratch;

static m3g_status rd_vertices(file_ctx *fc, rd *r, vertex_scratch *s, m3g_object **out)
{
    uint8_t size, comps, enc;
    uint16_t count;
    size_t n;
    m3g_vertex_array *va;
    TRY(m3g_rd_u8(fc, r, "componentSize", &size));
    TRY(m3g_rd_u8(fc, r, "componentCount", &comps));
    TRY(m3g_rd_u8(fc, r, "encoding", &enc));
    TRY(m3g_rd_u16(fc, r, "vertexCount", &count));
    if (size != 1 && size != 2)
        return m3g_rd_fail(fc, "componentSize", "component size %u (must be 1 or 2)", size);
    if (enc != M3G_IO_VERTICES_RAW && enc != M3G_IO_VERTICES_DELTA)
        return m3g_rd_fail(fc, "encoding", "unknown vertex encoding %u", enc);
    if (comps < 2 || comps > 4)
        return m3g_rd_fail(fc, "componentCount", "component count %u (must be 2..4)", comps);
    if (count == 0)
        return m3g_rd_fail(fc, "vertexCount", "vertex count 0");
    n = (size_t)count * comps;
    TRY(m3g_rd_need(fc, r, "vertices", n * size));
    TRY(m3g_rd_charge(fc, "vertices", n * size));
    s->vals = m3g_alloc(n * size);
    if (!s->vals)
        return m3g_rd_fail_mem(fc, "vertices", "reading the vertices");
    s->bytes = n * size;
    rd_vertex_values(r, size, comps, enc == M3G_IO_VERTICES_DELTA, s->vals, n);
    SET(m3g_vertex_array_create(count, comps, size, &va), "VertexArray");
    *out = M3G_OBJECT(va);
    if (size == 1)
        SET(m3g_vertex_array_set_bytes(va, 0, count, (const int8_t *)s->vals, (int)n),
            "vertices");
    else
        SET(m3g_vertex_array_set_shorts(va, 0, count, (const int16_t *)s->vals, (int)n),
            "vertices");
    return M3G_OK;
}

static m3g_status rd_vertex_array(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    vertex_scratch s;
    m3g_status st;
    (void)c;
    memset(&s, 0, sizeof s);
    st = rd_vertices(fc, r, &s, out);
    m3g_free(s.vals, s.bytes);
    return st;
}

static m3g_status rd_vertex_buffer(file_ctx *fc, rd *r, common_data *c, m3g_object **out)
{
    uint32_t color, n, i;
    m3g_object *pos, *normals, *colors;
    float pbias[3], pscale;
    m3g_vertex_buffer *vb;
    (void)c;
    TRY(m3g_rd_rgba(fc, r, "defaultColor", &color));
    TRY(m3g_rd_ref(fc, r, "positions", M3G_CLASS_VERTEX_ARRAY, 1, &pos));
    TRY(m3g_rd_floats(fc, r, "positionBias", pbias, 3));
    TRY(m3g_rd_f32(fc, r, "positionScale", &pscale));
    TRY(m3g_rd_ref(fc, r, "normals", M3G_CLASS_VERTEX_ARRAY, 1, &normals));
    TRY(m3g_rd_ref(fc, r, "colors", M3G_CLASS_VERTEX_ARRAY, 1, &colors));
    TRY(m3g_rd_u32(fc, r, "texcoordArrayCount", &n));
    TRY(m3g_rd_need_count(fc, r, "texcoordArrayCount", n, 20));
    if (n > M3G_NUM_TEXTURE_UNITS)
        return m3g_rd_fail(fc, "texcoordArrayCount", "%u texture coordinate arrays, at most %d",
                           n, M3G_NUM_TEXTURE_UNITS);
    SET(m3g_vertex_buffer_create(&vb), "VertexBuffer");
    *out = M3G_OBJECT(vb);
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
    return M3G_OK;
}

/* ---- the object types ---------------------------------------------------------- */

static const struct load_type {
    m3g_io_part part;
    read_fn read;
} load_types[M3G_IO_LAST_SCENE_TYPE + 1] = {
#define X(type, cls, name, part, stem) [type] = {M3G_IO_PART_##part, rd_##stem},
    M3G_IO_OBJECT_TYPES(X)
#undef X
};

m3g_status m3g_io_read_object(file_ctx *fc, rd *r, unsigned type, m3g_object **out)
{
    const struct load_type *t = &load_types[type];
    common_data c;
    m3g_object *obj = NULL;
    m3g_status st = read_common(fc, r, t->part, &c);
    if (st == M3G_OK)
        st = t->read(fc, r, &c, &obj);
    if (st == M3G_OK && !c.applied)
        st = apply_common(fc, &c, obj);
    free_common(&c);
    if (st != M3G_OK) {
        if (obj)
            m3g_object_unref(obj);
        return M3G_IO;
    }
    *out = obj;
    return M3G_OK;
}
