/*
 * write_objects.c - one writer per object type (semantics 8.4), the inverse
 * of load_objects.c: every field the loader reads is written here in the
 * same order.
 */
#include "writer_internal.h"
#include "appearance_internal.h"
#include "geometry_internal.h"

/* ---- stable floats -----------------------------------------------------------------
 *
 * Float round trips that are not exact. The loader turns some values into
 * others with float arithmetic (angle/axis -> quaternion, quaternion keys
 * normalised again), and the obvious inverse can land an ulp off; repeated
 * load/write cycles then drift (near 180 degrees an axis component creeps
 * one ulp per cycle with no end). So the writer searches, among the
 * writable floats within a couple of ulps of the obvious inverse, for the
 * values the loader turns back into exactly the stored ones, and writes the
 * smallest of them (by bits). When the stored value has no exact preimage
 * (it did not come from a file), it does the same for what the loader will
 * make of the obvious inverse; that value has preimages, and loading the
 * file written gives it exactly, so a second write gives the same bytes.
 */
typedef void (*inverse_fn)(const float q[4], float w[4]); /* the obvious inverse */
typedef int (*forward_fn)(const float w[4], float q[4]);  /* what the loader does */

static int bits_less(const float a[4], const float b[4])
{
    int i;
    for (i = 0; i < 4; i++) {
        uint32_t x, y;
        memcpy(&x, &a[i], 4);
        memcpy(&y, &b[i], 4);
        if (x != y)
            return x < y;
    }
    return 0;
}

/* f moved by k ulps in value order; 0 when the result cannot be written. */
static int nudge(float f, int k, float *out)
{
    uint32_t u, r;
    int64_t o;
    memcpy(&u, &f, 4);
    o = (u & 0x80000000u) ? -(int64_t)(u & 0x7FFFFFFFu) : (int64_t)u;
    o += k;
    r = o < 0 ? (uint32_t)(-o) | 0x80000000u : (uint32_t)o;
    if (!m3g_io_float_bits_ok(r))
        return 0;
    memcpy(out, &r, 4);
    return 1;
}

/* Smallest w within k ulps of c (per component) with forward(w) == q. */
static int search_preimage(const float q[4], const float c[4], int k, forward_fn forward,
                           float out[4])
{
    int d[4], found = 0;
    float w[4], got[4];
    for (d[0] = -k; d[0] <= k; d[0]++)
        for (d[1] = -k; d[1] <= k; d[1]++)
            for (d[2] = -k; d[2] <= k; d[2]++)
                for (d[3] = -k; d[3] <= k; d[3]++) {
                    int i, ok = 1;
                    for (i = 0; i < 4 && ok; i++)
                        ok = nudge(c[i], d[i], &w[i]);
                    if (!ok || !forward(w, got) || memcmp(got, q, sizeof got) != 0)
                        continue;
                    if (!found || bits_less(w, out)) {
                        memcpy(out, w, sizeof w);
                        found = 1;
                    }
                }
    return found;
}

/* -0 and denormals as put_f32 writes them (+0); NaN and infinities are
 * left for put_f32 to refuse. */
static void writable(float v[4])
{
    int i;
    for (i = 0; i < 4; i++) {
        uint32_t u;
        memcpy(&u, &v[i], 4);
        if (!m3g_io_float_bits_ok(u) && ((u >> 23) & 0xFF) != 0xFF)
            v[i] = 0.0f;
    }
}

static int preimage(const float q[4], inverse_fn inverse, forward_fn forward, float out[4])
{
    float c[4];
    inverse(q, c);
    return search_preimage(q, c, 1, forward, out) || search_preimage(q, c, 2, forward, out);
}

static void stable_value(const float q[4], inverse_fn inverse, forward_fn forward, float out[4])
{
    float c[4], q2[4];
    if (preimage(q, inverse, forward, out))
        return;
    inverse(q, c);
    writable(c); /* what the file will hold, so what the loader will see */
    if (forward(c, q2) && preimage(q2, inverse, forward, out))
        return;
    memcpy(out, c, sizeof c); /* not expected; still a faithful value */
}

/* Orientation: the loader's setOrientation, and getOrientation as the inverse. */
static int orientation_forward(const float w[4], float q[4])
{
    m3g_transformable probe;
    memset(&probe, 0, sizeof probe);
    if (m3g_transformable_set_orientation(&probe, w[0], w[1], w[2], w[3]) != M3G_OK)
        return 0;
    memcpy(q, probe.orientation, sizeof probe.orientation);
    return 1;
}

static void orientation_inverse(const float q[4], float w[4])
{
    m3g_transformable probe;
    memset(&probe, 0, sizeof probe);
    memcpy(probe.orientation, q, sizeof probe.orientation);
    m3g_transformable_get_orientation(&probe, w, 4);
}

/* Quaternion keys: the loader normalises them (setKeyframe); written as they are. */
static int key_forward(const float w[4], float q[4])
{
    memcpy(q, w, 4 * sizeof *q);
    m3g_quat_normalize(q);
    return 1;
}

static void key_inverse(const float q[4], float w[4])
{
    memcpy(w, q, 4 * sizeof *w);
}

/* The orientation as the file keeps it (angle, axis). */
static void file_orientation(const m3g_transformable *t, float out[4])
{
    stable_value(t->orientation, orientation_inverse, orientation_forward, out);
}

/* ---- the common part: Object3D, Transformable, Node, Mesh data (8.4) ------------ */

static void wr_user_parameters(writer *w, m3g_object *obj)
{
    int count = 0, i;
    const uint32_t *ids = NULL, *lengths = NULL;
    const uint8_t *const *data = NULL;
    m3g_status st;
    w->field = "userParameters";
    if (!w->opts->user_parameters) {
        m3g_wr_u32(w, 0);
        return;
    }
    st = w->opts->user_parameters(w->opts->user_parameters_ctx, obj, &count, &ids, &data,
                                  &lengths);
    if (st) {
        m3g_wr_fail(w, st, "the user parameter callback failed (%s)", m3g_status_string(st));
        return;
    }
    if (count < 0 || (count > 0 && (!ids || !data || !lengths))) {
        m3g_wr_fail(w, M3G_INVALID_VALUE, "the user parameter callback gave %d entries%s",
                    count, count > 0 ? " without arrays" : "");
        return;
    }
    if (count > 1) { /* the loader refuses duplicate ids */
        uint32_t dup;
        int found = m3g_io_find_duplicate_id(ids, (uint32_t)count, &dup);
        if (found < 0) {
            m3g_wr_fail_status(w, M3G_NO_MEMORY);
            return;
        }
        if (found)
            m3g_wr_fail(w, M3G_INVALID_VALUE, "duplicate user parameter id %u", dup);
    }
    m3g_wr_u32(w, (uint32_t)count);
    for (i = 0; i < count && !w->st; i++) {
        if (lengths[i] && !data[i]) {
            m3g_wr_fail(w, M3G_INVALID_VALUE, "parameter %u has %u bytes and no data", ids[i],
                        lengths[i]);
            return;
        }
        m3g_wr_u32(w, ids[i]);
        m3g_wr_u32(w, lengths[i]);
        m3g_wr_bytes(w, &w->objs, data[i], lengths[i]);
    }
}

static void wr_object3d(writer *w, m3g_object *obj)
{
    int i;
    w->field = "userID";
    m3g_wr_u32(w, (uint32_t)obj->user_id);
    w->field = "animationTracks";
    m3g_wr_u32(w, (uint32_t)obj->track_count);
    for (i = 0; i < obj->track_count; i++)
        m3g_wr_ref(w, M3G_OBJECT(obj->tracks[i]));
    wr_user_parameters(w, obj);
}

static int is_identity(const m3g_transform *t)
{
    int i;
    for (i = 0; i < 16; i++)
        if (t->m[i] != ((i % 5) == 0 ? 1.0f : 0.0f))
            return 0;
    return 1;
}

static void wr_transformable(writer *w, m3g_transformable *t)
{
    const float *tr = t->translation, *sc = t->scale, *q = t->orientation;
    int component = tr[0] != 0.0f || tr[1] != 0.0f || tr[2] != 0.0f || sc[0] != 1.0f ||
                    sc[1] != 1.0f || sc[2] != 1.0f || q[0] != 0.0f || q[1] != 0.0f ||
                    q[2] != 0.0f || q[3] != 1.0f;
    w->field = "hasComponentTransform";
    m3g_wr_bool(w, component);
    if (component) {
        float aa[4];
        file_orientation(t, aa);
        m3g_wr_floats(w, "translation", tr, 3);
        m3g_wr_floats(w, "scale", sc, 3);
        m3g_wr_f32(w, "orientationAngle", aa[0]);
        m3g_wr_floats(w, "orientationAxis", aa + 1, 3);
    }
    w->field = "hasGeneralTransform";
    m3g_wr_bool(w, !is_identity(&t->matrix));
    if (!is_identity(&t->matrix)) {
        float rows[16];
        m3g_transform_get(&t->matrix, rows, 16); /* row-major, as Transform.get */
        m3g_wr_floats(w, "transform", rows, 16);
    }
}

static void wr_node(writer *w, m3g_node *n)
{
    int align = n->align[0].target != M3G_NONE || n->align[1].target != M3G_NONE;
    w->field = "enableRendering";
    m3g_wr_bool(w, n->rendering_enabled);
    m3g_wr_bool(w, n->picking_enabled);
    w->field = "alphaFactor";
    m3g_wr_u8(w, m3g_io_byte_from_unit(m3g_node_get_alpha_factor(n)));
    m3g_wr_i32(w, n->scope);
    w->field = "alignment";
    m3g_wr_bool(w, align);
    if (align) {
        m3g_wr_u8(w, (unsigned)n->align[0].target);
        m3g_wr_u8(w, (unsigned)n->align[1].target);
        m3g_wr_ref(w, M3G_OBJECT(n->align[0].ref));
        m3g_wr_ref(w, M3G_OBJECT(n->align[1].ref));
    }
}

static void wr_mesh_data(writer *w, const m3g_mesh *m)
{
    int i;
    w->field = "vertexBuffer";
    m3g_wr_ref(w, M3G_OBJECT(m->vertex_buffer));
    w->field = "submeshes";
    m3g_wr_u32(w, (uint32_t)m->submesh_count);
    for (i = 0; i < m->submesh_count; i++) {
        m3g_wr_ref(w, M3G_OBJECT(m->submeshes[i]));
        m3g_wr_ref(w, m->appearances[i]);
    }
}

/* Writes the common data of `part` (format.h) for obj. */
static void wr_common(writer *w, m3g_object *obj, m3g_io_part part)
{
    wr_object3d(w, obj);
    if (part >= M3G_IO_PART_TRANSFORMABLE)
        wr_transformable(w, M3G_TRANSFORMABLE(obj));
    if (part >= M3G_IO_PART_NODE)
        wr_node(w, M3G_NODE(obj));
    if (part >= M3G_IO_PART_MESH)
        wr_mesh_data(w, M3G_MESH(obj));
}

/* ---- object writers ----------------------------------------------------------------
 *
 * Each writes its class's fields, after the common part.
 */

typedef void (*write_fn)(writer *w, m3g_object *obj);

static void wr_children(writer *w, const m3g_group *g)
{
    int i;
    w->field = "children";
    m3g_wr_u32(w, (uint32_t)g->child_count);
    for (i = 0; i < g->child_count; i++)
        m3g_wr_ref(w, M3G_OBJECT(g->children[i]));
}

static void wr_group(writer *w, m3g_object *obj)
{
    wr_children(w, M3G_GROUP(obj));
}

static void wr_world(writer *w, m3g_object *obj)
{
    m3g_world *wd = (m3g_world *)obj;
    wr_children(w, M3G_GROUP(wd));
    w->field = "activeCamera";
    m3g_wr_ref(w, wd->active_camera);
    m3g_wr_ref(w, wd->background);
}

static void wr_camera(writer *w, m3g_object *obj)
{
    m3g_camera *c = (m3g_camera *)obj;
    w->field = "projectionType";
    m3g_wr_u8(w, (unsigned)c->projection_type);
    if (c->projection_type == M3G_GENERIC) {
        float rows[16];
        m3g_transform_get(&c->generic, rows, 16);
        m3g_wr_floats(w, "projectionMatrix", rows, 16);
    } else {
        m3g_wr_f32(w, "fovy", c->fovy);
        m3g_wr_f32(w, "aspectRatio", c->aspect);
        m3g_wr_f32(w, "near", c->near_distance);
        m3g_wr_f32(w, "far", c->far_distance);
    }
}

static void wr_light(writer *w, m3g_object *obj)
{
    m3g_light *l = (m3g_light *)obj;
    m3g_wr_floats(w, "attenuation", l->attenuation, 3);
    m3g_wr_rgb(w, l->color);
    m3g_wr_u8(w, (unsigned)l->mode);
    m3g_wr_f32(w, "intensity", l->intensity);
    m3g_wr_f32(w, "spotAngle", l->spot_angle);
    m3g_wr_f32(w, "spotExponent", l->spot_exponent);
}

/* The transform references rebuilt from the per-vertex influences: for each
 * bone (in order of its first addTransform), each run of consecutive
 * vertices with the same summed weight is one entry. Replaying them with
 * addTransform gives every vertex the same bones and weights (at most 4 per
 * vertex, so the loader's replacement rule never triggers). `emit` 0 only
 * counts. */
static uint32_t skin_entries(writer *w, const m3g_skinned_mesh *sm, int emit)
{
    uint32_t count = 0;
    int b, v, j;
    for (b = 0; b < sm->bone_count; b++) {
        v = 0;
        while (v < sm->weighted_count) {
            uint32_t wt = 0;
            int first = v, end;
            for (j = 0; j < M3G_MAX_TRANSFORMS_PER_VERTEX; j++) {
                size_t k = (size_t)v * M3G_MAX_TRANSFORMS_PER_VERTEX + (size_t)j;
                if (sm->influence_weight[k] && sm->influence_bone[k] == b)
                    wt = sm->influence_weight[k];
            }
            end = v + 1;
            while (wt && end < sm->weighted_count) {
                uint32_t wn = 0;
                for (j = 0; j < M3G_MAX_TRANSFORMS_PER_VERTEX; j++) {
                    size_t k = (size_t)end * M3G_MAX_TRANSFORMS_PER_VERTEX + (size_t)j;
                    if (sm->influence_weight[k] && sm->influence_bone[k] == b)
                        wn = sm->influence_weight[k];
                }
                if (wn != wt)
                    break;
                end++;
            }
            v = wt ? end : v + 1;
            /* weights are Int32 in the file: a sum past INT32_MAX takes
             * several entries (addTransform adds them up again) */
            while (wt) {
                uint32_t part = wt > (uint32_t)INT32_MAX ? (uint32_t)INT32_MAX : wt;
                if (emit) {
                    m3g_wr_ref(w, M3G_OBJECT(sm->bones[b].node));
                    m3g_wr_u32(w, (uint32_t)first);
                    m3g_wr_u32(w, (uint32_t)(end - first));
                    m3g_wr_i32(w, (int32_t)part);
                }
                count++;
                wt -= part;
            }
        }
    }
    return count;
}

/* A Mesh's data is all in the common part. */
static void wr_mesh(writer *w, m3g_object *obj)
{
    (void)w;
    (void)obj;
}

static void wr_skinned_mesh(writer *w, m3g_object *obj)
{
    m3g_skinned_mesh *sm = (m3g_skinned_mesh *)obj;
    w->field = "skeleton";
    m3g_wr_ref(w, M3G_OBJECT(sm->skeleton));
    w->field = "transformReferences";
    m3g_wr_u32(w, skin_entries(w, sm, 0));
    skin_entries(w, sm, 1);
}

static void wr_morphing_mesh(writer *w, m3g_object *obj)
{
    m3g_morphing_mesh *mm = (m3g_morphing_mesh *)obj;
    int i;
    w->field = "morphTargets";
    m3g_wr_u32(w, (uint32_t)mm->target_count);
    for (i = 0; i < mm->target_count; i++) {
        m3g_wr_ref(w, M3G_OBJECT(mm->targets[i]));
        m3g_wr_f32(w, "initialWeight", mm->weights[i]);
    }
}

static void wr_sprite3d(writer *w, m3g_object *obj)
{
    m3g_sprite3d *s = (m3g_sprite3d *)obj;
    w->field = "image";
    m3g_wr_ref(w, s->image);
    m3g_wr_ref(w, s->appearance);
    m3g_wr_bool(w, s->scaled);
    w->field = "crop";
    m3g_wr_i32(w, s->crop[0]);
    m3g_wr_i32(w, s->crop[1]);
    m3g_wr_i32(w, s->crop[2]);
    m3g_wr_i32(w, s->crop[3]);
}

static void wr_appearance(writer *w, m3g_object *obj)
{
    m3g_appearance *a = (m3g_appearance *)obj;
    int i, n = 0;
    w->field = "layer";
    m3g_wr_u8(w, (unsigned)(a->layer & 0xFF)); /* signed byte: ambiguity 4 */
    w->field = "compositingMode";
    m3g_wr_ref(w, M3G_OBJECT(a->compositing_mode));
    m3g_wr_ref(w, M3G_OBJECT(a->fog));
    m3g_wr_ref(w, M3G_OBJECT(a->polygon_mode));
    m3g_wr_ref(w, M3G_OBJECT(a->material));
    for (i = 0; i < M3G_NUM_TEXTURE_UNITS; i++)
        if (a->textures[i])
            n = i + 1;
    w->field = "textures";
    m3g_wr_u32(w, (uint32_t)n);
    for (i = 0; i < n; i++)
        m3g_wr_ref(w, M3G_OBJECT(a->textures[i]));
}

static void wr_compositing_mode(writer *w, m3g_object *obj)
{
    m3g_compositing_mode *cm = (m3g_compositing_mode *)obj;
    w->field = "depthTestEnabled";
    m3g_wr_bool(w, cm->depth_test);
    m3g_wr_bool(w, cm->depth_write);
    m3g_wr_bool(w, cm->color_write);
    m3g_wr_bool(w, cm->alpha_write);
    m3g_wr_u8(w, (unsigned)cm->blending);
    m3g_wr_u8(w, m3g_io_byte_from_unit(cm->alpha_threshold));
    m3g_wr_f32(w, "depthOffsetFactor", cm->depth_offset_factor);
    m3g_wr_f32(w, "depthOffsetUnits", cm->depth_offset_units);
}

static void wr_polygon_mode(writer *w, m3g_object *obj)
{
    m3g_polygon_mode *pm = (m3g_polygon_mode *)obj;
    w->field = "culling";
    m3g_wr_u8(w, (unsigned)pm->culling);
    m3g_wr_u8(w, (unsigned)pm->shading);
    m3g_wr_u8(w, (unsigned)pm->winding);
    m3g_wr_bool(w, pm->two_sided_lighting);
    m3g_wr_bool(w, pm->local_camera_lighting);
    m3g_wr_bool(w, pm->perspective_correction);
}

static void wr_material(writer *w, m3g_object *obj)
{
    m3g_material *m = (m3g_material *)obj;
    w->field = "colors";
    m3g_wr_rgb(w, m->ambient);
    m3g_wr_rgba(w, m->diffuse);
    m3g_wr_rgb(w, m->emissive);
    m3g_wr_rgb(w, m->specular);
    m3g_wr_f32(w, "shininess", m->shininess);
    m3g_wr_bool(w, m->vertex_color_tracking);
}

static void wr_fog(writer *w, m3g_object *obj)
{
    m3g_fog *f = (m3g_fog *)obj;
    w->field = "color";
    m3g_wr_rgb(w, f->color);
    m3g_wr_u8(w, (unsigned)f->mode);
    if (f->mode == M3G_EXPONENTIAL) {
        m3g_wr_f32(w, "density", f->density);
    } else {
        m3g_wr_f32(w, "near", f->near_distance);
        m3g_wr_f32(w, "far", f->far_distance);
    }
}

static void wr_background(writer *w, m3g_object *obj)
{
    m3g_background *b = (m3g_background *)obj;
    w->field = "backgroundColor";
    m3g_wr_rgba(w, b->color);
    m3g_wr_ref(w, M3G_OBJECT(b->image));
    m3g_wr_u8(w, (unsigned)b->mode_x);
    m3g_wr_u8(w, (unsigned)b->mode_y);
    w->field = "crop";
    m3g_wr_i32(w, b->crop_x);
    m3g_wr_i32(w, b->crop_y);
    m3g_wr_i32(w, b->crop_width);
    m3g_wr_i32(w, b->crop_height);
    m3g_wr_bool(w, b->depth_clear); /* spec order: ambiguity 1 */
    m3g_wr_bool(w, b->color_clear);
}

static void wr_image2d(writer *w, m3g_object *obj)
{
    m3g_image2d *img = (m3g_image2d *)obj;
    w->field = "format";
    m3g_wr_u8(w, (unsigned)img->format);
    m3g_wr_bool(w, img->is_mutable);
    m3g_wr_u32(w, (uint32_t)img->width);
    m3g_wr_u32(w, (uint32_t)img->height);
    if (!img->is_mutable) {
        /* palettes are expanded at creation: the pixels are the image */
        w->field = "pixels";
        m3g_wr_u32(w, 0);
        if (img->pixel_bytes > (size_t)UINT32_MAX) {
            m3g_wr_fail(w, M3G_INVALID_VALUE, "image data past 4 GiB");
            return;
        }
        m3g_wr_u32(w, (uint32_t)img->pixel_bytes);
        m3g_wr_bytes(w, &w->objs, img->pixels, img->pixel_bytes);
    }
}

static void wr_texture2d(writer *w, m3g_object *obj)
{
    m3g_texture2d *t = (m3g_texture2d *)obj;
    w->field = "image";
    m3g_wr_ref(w, M3G_OBJECT(t->image));
    m3g_wr_rgb(w, t->blend_color);
    m3g_wr_u8(w, (unsigned)t->blending);
    m3g_wr_u8(w, (unsigned)t->wrap_s);
    m3g_wr_u8(w, (unsigned)t->wrap_t);
    m3g_wr_u8(w, (unsigned)t->level_filter);
    m3g_wr_u8(w, (unsigned)t->image_filter);
}

static void wr_vertex_array(writer *w, m3g_object *obj)
{
    m3g_vertex_array *va = (m3g_vertex_array *)obj;
    size_t n = (size_t)va->vertex_count * (size_t)va->component_count, i;
    w->field = "componentSize";
    m3g_wr_u8(w, (unsigned)va->component_size);
    m3g_wr_u8(w, (unsigned)va->component_count);
    m3g_wr_u8(w, M3G_IO_VERTICES_RAW); /* exact and simple; zlib takes care of size */
    m3g_wr_u16(w, (unsigned)va->vertex_count);
    w->field = "vertices";
    if (va->component_size == 1) {
        m3g_wr_bytes(w, &w->objs, va->data, n);
    } else {
        const int16_t *s = (const int16_t *)va->data;
        for (i = 0; i < n && !w->st; i++)
            m3g_wr_u16(w, (uint16_t)s[i]);
    }
}

static void wr_vertex_buffer(writer *w, m3g_object *obj)
{
    m3g_vertex_buffer *vb = (m3g_vertex_buffer *)obj;
    int i, n = 0;
    uint32_t argb = ((uint32_t)vb->default_color[3] << 24) |
                    ((uint32_t)vb->default_color[0] << 16) |
                    ((uint32_t)vb->default_color[1] << 8) | vb->default_color[2];
    w->field = "defaultColor";
    m3g_wr_rgba(w, argb);
    w->field = "positions";
    m3g_wr_ref(w, M3G_OBJECT(vb->positions));
    m3g_wr_floats(w, "positionBias", vb->position_bias, 3);
    m3g_wr_f32(w, "positionScale", vb->position_scale);
    w->field = "normals";
    m3g_wr_ref(w, M3G_OBJECT(vb->normals));
    m3g_wr_ref(w, M3G_OBJECT(vb->colors));
    for (i = 0; i < M3G_NUM_TEXTURE_UNITS; i++)
        if (vb->tex_coords[i])
            n = i + 1;
    w->field = "texCoords";
    m3g_wr_u32(w, (uint32_t)n);
    for (i = 0; i < n; i++) {
        m3g_wr_ref(w, M3G_OBJECT(vb->tex_coords[i]));
        m3g_wr_floats(w, "texCoordBias", vb->tex_coord_bias[i], 3);
        m3g_wr_f32(w, "texCoordScale", vb->tex_coord_scale[i]);
    }
}

static void wr_triangle_strip_array(writer *w, m3g_object *obj)
{
    m3g_triangle_strip_array *t = (m3g_triangle_strip_array *)obj;
    const m3g_index_buffer *ib = &t->ib;
    int i;
    w->field = "encoding";
    if (!ib->indices) {
        /* the smallest startIndex encoding that holds it */
        if (ib->first_index <= 0xFF) {
            m3g_wr_u8(w, M3G_IO_INDICES_UINT8);
            m3g_wr_u8(w, (unsigned)ib->first_index);
        } else if (ib->first_index <= 0xFFFF) {
            m3g_wr_u8(w, M3G_IO_INDICES_UINT16);
            m3g_wr_u16(w, (unsigned)ib->first_index);
        } else {
            m3g_wr_u8(w, M3G_IO_INDICES_UINT32);
            m3g_wr_u32(w, (uint32_t)ib->first_index);
        }
    } else {
        int max = 0;
        for (i = 0; i < ib->strip_index_count; i++)
            if (ib->indices[i] > max)
                max = ib->indices[i];
        /* indices are 16-bit in memory */
        m3g_wr_u8(w, M3G_IO_INDICES_EXPLICIT +
                         (max <= 0xFF ? M3G_IO_INDICES_UINT8 : M3G_IO_INDICES_UINT16));
        m3g_wr_u32(w, (uint32_t)ib->strip_index_count);
        w->field = "indices";
        for (i = 0; i < ib->strip_index_count; i++) {
            if (max <= 0xFF)
                m3g_wr_u8(w, ib->indices[i]);
            else
                m3g_wr_u16(w, ib->indices[i]);
        }
    }
    w->field = "stripLengths";
    m3g_wr_u32(w, (uint32_t)ib->strip_count);
    for (i = 0; i < ib->strip_count; i++)
        m3g_wr_u32(w, (uint32_t)ib->strip_lengths[i]);
}

static void wr_keyframe_sequence(writer *w, m3g_object *obj)
{
    m3g_keyframe_sequence *ks = (m3g_keyframe_sequence *)obj;
    int k;
    w->field = "duration";
    if (ks->duration <= 0) {
        m3g_wr_fail(w, M3G_INVALID_VALUE,
              "duration %d cannot be stored: the loader applies it with setDuration, which "
              "refuses values < 1 (set a duration first)",
              ks->duration);
        return;
    }
    w->field = "interpolation";
    m3g_wr_u8(w, (unsigned)ks->interpolation);
    m3g_wr_u8(w, (unsigned)ks->repeat_mode);
    m3g_wr_u8(w, M3G_IO_KEYS_FLOAT); /* exact */
    m3g_wr_u32(w, (uint32_t)ks->duration);
    m3g_wr_u32(w, (uint32_t)ks->first);
    m3g_wr_u32(w, (uint32_t)ks->last);
    m3g_wr_u32(w, (uint32_t)ks->component_count);
    m3g_wr_u32(w, (uint32_t)ks->keyframe_count);
    for (k = 0; k < ks->keyframe_count && !w->st; k++) {
        const float *v = ks->values + (size_t)k * (size_t)ks->component_count;
        w->field = "keyframes";
        m3g_wr_i32(w, ks->times[k]);
        if ((ks->interpolation == M3G_SLERP || ks->interpolation == M3G_SQUAD) &&
            ks->component_count == 4) {
            /* the loader normalises quaternion keys again */
            float q[4];
            stable_value(v, key_inverse, key_forward, q);
            m3g_wr_floats(w, "keyframe value", q, 4);
        } else {
            m3g_wr_floats(w, "keyframe value", v, ks->component_count);
        }
    }
}

static void wr_animation_controller(writer *w, m3g_object *obj)
{
    m3g_animation_controller *c = (m3g_animation_controller *)obj;
    m3g_wr_f32(w, "speed", c->speed);
    m3g_wr_f32(w, "weight", c->weight);
    w->field = "activeInterval";
    m3g_wr_i32(w, c->start);
    m3g_wr_i32(w, c->end);
    m3g_wr_f32(w, "referenceSequenceTime", (float)c->ref_sequence_time);
    w->field = "referenceWorldTime";
    m3g_wr_i32(w, c->ref_world_time);
}

static void wr_animation_track(writer *w, m3g_object *obj)
{
    m3g_animation_track *t = (m3g_animation_track *)obj;
    w->field = "keyframeSequence";
    m3g_wr_ref(w, M3G_OBJECT(t->sequence));
    m3g_wr_ref(w, M3G_OBJECT(t->controller));
    m3g_wr_u32(w, (uint32_t)t->property);
}

/* ---- the object types ---------------------------------------------------------- */

static const struct write_type {
    m3g_io_part part;
    write_fn write;
} write_types[M3G_IO_LAST_SCENE_TYPE + 1] = {
#define X(type, cls, name, part, stem) [type] = {M3G_IO_PART_##part, wr_##stem},
    M3G_IO_OBJECT_TYPES(X)
#undef X
};

m3g_status m3g_io_write_object(writer *w, m3g_object *obj)
{
    m3g_class_id cls = m3g_object_get_class(obj);
    const struct write_type *t;
    size_t at;
    w->cur = obj;
    w->field = NULL;
    m3g_wr_u8(w, (unsigned)cls); /* concrete class ids are the file's object types */
    at = w->objs.n;
    m3g_wr_u32(w, 0); /* Length, patched below */
    if (cls < 1 || cls > M3G_IO_LAST_SCENE_TYPE)
        return m3g_wr_fail(w, M3G_INVALID_VALUE, "class %d has no .m3g object type", (int)cls);
    t = &write_types[cls];
    wr_common(w, obj, t->part);
    t->write(w, obj);
    if (!w->st)
        m3g_io_put_le32(w->objs.p + at, (uint32_t)(w->objs.n - at - 4));
    return w->st;
}
