/*
 * pick.c - Group.pick: the closest Mesh triangle or scaled Sprite3D hit by a
 * ray given in the group's coordinates, or cast through a camera's viewport
 * (spec semantics 5.4; contract in group.h).
 *
 * Triangles are tested in the group's coordinates (their vertices are taken
 * there), so a node transform need not be invertible and the distance, the
 * ray parameter, is the same for every node. Which face is the front is
 * decided as in the mesh's own coordinates, as the reference implementation
 * does (it takes the ray into the mesh's frame): see mesh_frame_sign.
 *
 * The walk is iterative (deep graphs must not exhaust a thread's stack): an
 * explicit stack of the nodes whose subnodes (a Group's children, a
 * SkinnedMesh's skeleton) are still to be visited, in the same depth-first
 * order as a recursion over them would take. A node's frame is dropped
 * before its last subnode is visited, so a chain (one child per level)
 * needs a single frame however deep it is.
 */
#include "nodes_internal.h"
#include "geometry_internal.h"
#include <float.h>
#include <math.h>

typedef struct pick_state {
    int32_t scope;
    vec3 origin, direction; /* in the group's coordinates */
    float t_max;
    /* camera picks only */
    int through_camera;
    m3g_transform group_to_camera;
    vec3 eye_near, eye_far; /* the ray in camera coordinates */

    /* the closest hit so far */
    float best_t;
    m3g_node *best;
    int submesh;
    /* mesh hits */
    m3g_mesh *mesh;
    m3g_appearance *appearance;
    int32_t tri[3];
    float u, v; /* barycentric weights of tri[1] and tri[2] */
    /* sprite hits */
    int is_sprite;
    float sprite_s, sprite_t;
} pick_state;

/* m * (p, 1), divided by w (a node transform may be projective). */
static void transform_point(const m3g_transform *m, const float *p, vec3 out)
{
    vec4 in = {p[0], p[1], p[2], 1.0f}, r;
    glm_mat4_mulv(M3G_MAT4(m), in, r);
    out[0] = r[0] / r[3];
    out[1] = r[1] / r[3];
    out[2] = r[2] / r[3];
}

/* Moller-Trumbore: *t, *u, *v of the hit of (o, d) with (p0, p1, p2);
 * *det > 0 when d meets the side around which p0 p1 p2 turn counter-
 * clockwise. 0 when the ray misses the triangle or is parallel to it. */
static int ray_triangle(const vec3 o, const vec3 d, vec3 p0, vec3 p1, vec3 p2, float *t, float *u,
                        float *v, float *det)
{
    vec3 e1, e2, p, s, q;
    float a, inv, scale;
    glm_vec3_sub(p1, p0, e1);
    glm_vec3_sub(p2, p0, e2);
    glm_vec3_cross((float *)d, e2, p);
    a = glm_vec3_dot(e1, p);
    scale = glm_vec3_norm(e1) * glm_vec3_norm(e2) * glm_vec3_norm((float *)d);
    if (!(fabsf(a) > 1e-12f * scale))
        return 0; /* parallel, degenerate, or NaN */
    inv = 1.0f / a;
    glm_vec3_sub((float *)o, p0, s);
    *u = inv * glm_vec3_dot(s, p);
    if (!(*u >= 0.0f && *u <= 1.0f))
        return 0;
    glm_vec3_cross(s, e1, q);
    *v = inv * glm_vec3_dot((float *)d, q);
    if (!(*v >= 0.0f && *u + *v <= 1.0f))
        return 0;
    *t = inv * glm_vec3_dot(e2, q);
    *det = a;
    return 1;
}

static int accepts(const pick_state *ps, float t)
{
    return t > 0.0f && t <= ps->t_max && t < ps->best_t;
}

/* 1 or -1: the sign that turns the winding a triangle shows in the group's
 * coordinates into the one it has in the mesh's own, M mapping the mesh's
 * frame to the group's. Moller-Trumbore's det, a triple product of two edges
 * and the direction, scales by det(M) (for a projective M its Jacobian,
 * det(M) / w^4, has that sign), while t, u and v do not change (for an
 * affine M); so this is the same test as taking the ray into the mesh's
 * frame, as the reference does, and mirroring (a negative scale on the mesh
 * or an ancestor) does not flip what is picked. A singular M has no inverse
 * frame: its flattened triangles keep the winding they show in the group. */
static float mesh_frame_sign(const m3g_transform *to_group)
{
    return glm_mat4_det(M3G_MAT4((m3g_transform *)to_group)) < 0.0f ? -1.0f : 1.0f;
}

static m3g_status pick_mesh(pick_state *ps, m3g_node *n, const m3g_transform *to_group)
{
    m3g_mesh *m = m3g_as_mesh(&n->transformable.base);
    m3g_mesh_vertices vx;
    m3g_status st;
    float sign;
    int i, any = 0;

    for (i = 0; i < m->submesh_count; i++)
        any |= m->appearances[i] != NULL;
    if (!any || (n->scope & ps->scope) == 0)
        return M3G_OK;
    st = m3g_mesh_get_vertices(m, M3G_MESH_POSITIONS, &vx);
    if (st != M3G_OK)
        return st;
    if (!vx.positions)
        return M3G_INVALID_OPERATION;
    sign = mesh_frame_sign(to_group);
    for (i = 0; i < m->submesh_count; i++) {
        m3g_appearance *app = (m3g_appearance *)m->appearances[i];
        const m3g_index_buffer *ib = m->submeshes[i];
        m3g_polygon_mode *pm;
        m3g_triangle_iter it;
        int32_t tri[3];
        int culling, ccw;
        if (!app)
            continue;
        if (ib->max_index >= vx.vertex_count)
            return M3G_INVALID_OPERATION;
        pm = m3g_appearance_get_polygon_mode(app);
        culling = pm ? m3g_polygon_mode_get_culling(pm) : M3G_CULL_BACK;
        ccw = pm ? m3g_polygon_mode_get_winding(pm) == M3G_WINDING_CCW : 1;
        for (m3g_index_buffer_first_triangle(ib, &it); m3g_index_buffer_next_triangle(&it, tri);) {
            const float *l0 = vx.positions + 3 * tri[0], *l1 = vx.positions + 3 * tri[1],
                        *l2 = vx.positions + 3 * tri[2];
            vec3 p0, p1, p2;
            float t, u, v, det;
            int front;
            if (tri[0] == tri[1] || tri[0] == tri[2] || tri[1] == tri[2])
                continue;
            transform_point(to_group, l0, p0);
            transform_point(to_group, l1, p1);
            transform_point(to_group, l2, p2);
            if (!ray_triangle(ps->origin, ps->direction, p0, p1, p2, &t, &u, &v, &det))
                continue;
            if (!accepts(ps, t))
                continue;
            /* det * sign > 0: the ray meets the side around which the
             * triangle turns counter-clockwise in the mesh's coordinates */
            front = ((det * sign > 0.0f) == (ccw != 0));
            if ((culling == M3G_CULL_BACK && !front) || (culling == M3G_CULL_FRONT && front))
                continue;
            ps->best_t = t;
            ps->best = n;
            ps->submesh = i;
            ps->mesh = m;
            ps->appearance = app;
            memcpy(ps->tri, tri, sizeof tri);
            ps->u = u;
            ps->v = v;
            ps->is_sprite = 0;
        }
    }
    return M3G_OK;
}

/* Alpha (0..1) of pixel (x, y) of an image; 1 for formats without alpha. */
static float pixel_alpha(const m3g_image2d *img, int x, int y)
{
    const uint8_t *px = m3g_image2d_get_pixels(img);
    int bpp = m3g_image2d_get_bytes_per_pixel(img);
    size_t at = ((size_t)y * (size_t)m3g_image2d_get_width(img) + (size_t)x) * (size_t)bpp;
    switch (m3g_image2d_get_format(img)) {
    case M3G_IMAGE2D_ALPHA:
        return px[at] / 255.0f;
    case M3G_LUMINANCE_ALPHA:
        return px[at + 1] / 255.0f;
    case M3G_RGBA:
        return px[at + 3] / 255.0f;
    default:
        return 1.0f;
    }
}

static void pick_sprite(pick_state *ps, m3g_node *n, const m3g_transform *to_group)
{
    const m3g_sprite3d *sp = (const m3g_sprite3d *)n;
    const m3g_image2d *img = (const m3g_image2d *)sp->image;
    m3g_transform to_camera;
    vec4 o, ax, ay, origin = {0, 0, 0, 1}, half_x = {0.5f, 0, 0, 0}, half_y = {0, 0.5f, 0, 0};
    vec3 p;
    float hx, hy, dz, t, fx, fy, px, py, threshold = 0.0f;
    const int32_t cx = sp->crop[0], cy = sp->crop[1];
    const int32_t aw = sp->crop[2] < 0 ? -sp->crop[2] : sp->crop[2];
    const int32_t ah = sp->crop[3] < 0 ? -sp->crop[3] : sp->crop[3];
    const int w = m3g_image2d_get_width(img), h = m3g_image2d_get_height(img);
    m3g_compositing_mode *cm;

    if (!ps->through_camera || !sp->scaled || !sp->appearance || aw == 0 || ah == 0 ||
        (n->scope & ps->scope) == 0)
        return;
    /* the sprite's square in camera coordinates: centred on its origin,
     * facing the camera, sized by the lengths its X and Y half units get */
    glm_mat4_mul(M3G_MAT4(&ps->group_to_camera), M3G_MAT4((m3g_transform *)to_group),
                 M3G_MAT4(&to_camera));
    glm_mat4_mulv(M3G_MAT4(&to_camera), origin, o);
    glm_mat4_mulv(M3G_MAT4(&to_camera), half_x, ax);
    glm_mat4_mulv(M3G_MAT4(&to_camera), half_y, ay);
    hx = sqrtf(ax[0] * ax[0] + ax[1] * ax[1] + ax[2] * ax[2]);
    hy = sqrtf(ay[0] * ay[0] + ay[1] * ay[1] + ay[2] * ay[2]);
    if (!(hx > 0.0f) || !(hy > 0.0f))
        return;
    dz = ps->eye_far[2] - ps->eye_near[2];
    if (dz == 0.0f)
        return;
    t = (o[2] - ps->eye_near[2]) / dz;
    if (!accepts(ps, t))
        return;
    glm_vec3_lerp(ps->eye_near, ps->eye_far, t, p);
    fx = (p[0] - (o[0] - hx)) / (2.0f * hx); /* 0 at the left edge */
    fy = ((o[1] + hy) - p[1]) / (2.0f * hy); /* 0 at the top edge */
    if (!(fx >= 0.0f && fx <= 1.0f && fy >= 0.0f && fy <= 1.0f))
        return;
    /* image position; a negative crop size mirrors */
    px = (float)cx + (sp->crop[2] >= 0 ? fx : 1.0f - fx) * (float)aw;
    py = (float)cy + (sp->crop[3] >= 0 ? fy : 1.0f - fy) * (float)ah;
    if (!(px >= 0.0f && px <= (float)w && py >= 0.0f && py <= (float)h))
        return; /* outside the image: that part of the crop is not drawn */
    cm = m3g_appearance_get_compositing_mode((m3g_appearance *)sp->appearance);
    if (cm)
        threshold = m3g_compositing_mode_get_alpha_threshold(cm);
    if (threshold > 0.0f) {
        int ix = (int)px, iy = (int)py;
        ix = ix >= w ? w - 1 : ix;
        iy = iy >= h ? h - 1 : iy;
        if (pixel_alpha(img, ix, iy) < threshold)
            return;
    }
    ps->best_t = t;
    ps->best = n;
    ps->submesh = 0;
    ps->is_sprite = 1;
    ps->sprite_s = px / (float)w;
    ps->sprite_t = py / (float)h;
}

/* A node whose subnodes are still to be visited. */
typedef struct pick_frame {
    const m3g_node *node;
    int next;               /* the subnode to visit next */
    m3g_transform to_group; /* the node's transform to the picked group */
} pick_frame;

typedef struct pick_stack {
    pick_frame *frames;
    int count, capacity;
} pick_stack;

static m3g_status push_frame(pick_stack *s, const m3g_node *n, const m3g_transform *to_group)
{
    pick_frame *f = m3g_array_grow(s->frames, &s->capacity, s->count, sizeof *f);
    if (!f)
        return M3G_NO_MEMORY;
    s->frames = f;
    f += s->count++;
    f->node = n;
    f->next = 0;
    f->to_group = *to_group;
    return M3G_OK;
}

/* to_group * (child's composite transform) */
static void child_to_group(const m3g_node *child, const m3g_transform *to_group, m3g_transform *out)
{
    m3g_transform c;
    m3g_transformable_composite(&child->transformable, &c);
    glm_mat4_mul(M3G_MAT4((m3g_transform *)to_group), M3G_MAT4(&c), M3G_MAT4(out));
}

/* Tests node n itself; a node with subnodes is pushed for the walk to go on
 * below. Nothing below a node with picking disabled is a candidate. */
static m3g_status visit(pick_state *ps, pick_stack *s, m3g_node *n, const m3g_transform *to_group)
{
    m3g_object *obj = &n->transformable.base;
    m3g_status st = M3G_OK;
    if (!n->picking_enabled)
        return M3G_OK;
    if (m3g_as_mesh(obj))
        st = pick_mesh(ps, n, to_group);
    else if (m3g_object_is_instance(obj, M3G_CLASS_SPRITE3D))
        pick_sprite(ps, n, to_group);
    if (st == M3G_OK && m3g_node_subnode_count(n) > 0)
        st = push_frame(s, n, to_group);
    return st;
}

static m3g_status walk(pick_state *ps, m3g_group *root)
{
    pick_stack s = {NULL, 0, 0};
    m3g_transform identity;
    m3g_status st;
    m3g_transform_set_identity(&identity);
    st = visit(ps, &s, &root->node, &identity);
    while (st == M3G_OK && s.count > 0) {
        pick_frame *f = &s.frames[s.count - 1];
        m3g_node *child = m3g_node_subnode(f->node, f->next++);
        m3g_transform t;
        if (child)
            child_to_group(child, &f->to_group, &t);
        if (f->next >= m3g_node_subnode_count(f->node))
            s.count--; /* done with this node: its frame is not needed below */
        if (child)
            st = visit(ps, &s, child, &t);
    }
    m3g_free_array(s.frames, (size_t)s.capacity, sizeof *s.frames);
    return st;
}

/* Normal and texture coordinates of the mesh hit, into ri. */
static m3g_status fill_mesh_hit(const pick_state *ps, m3g_ray_intersection *ri)
{
    m3g_mesh_vertices vx;
    const float w0 = 1.0f - ps->u - ps->v, w1 = ps->u, w2 = ps->v;
    vec3 nrm = {0.0f, 0.0f, 0.0f};
    int k, unit;
    m3g_status st = m3g_mesh_get_vertices(ps->mesh, M3G_MESH_NORMALS | M3G_MESH_TEX_COORDS, &vx);
    if (st != M3G_OK)
        return st;
    /* the interpolated vertex normals, in the mesh's coordinates (not
     * transformed), normalised; (0, 0, 1) without normals, as the reference */
    if (vx.normals) {
        for (k = 0; k < 3; k++)
            nrm[k] = w0 * vx.normals[3 * ps->tri[0] + k] + w1 * vx.normals[3 * ps->tri[1] + k] +
                     w2 * vx.normals[3 * ps->tri[2] + k];
    }
    if (glm_vec3_norm(nrm) > 0.0f) {
        glm_vec3_normalize(nrm);
    } else {
        nrm[0] = nrm[1] = 0.0f;
        nrm[2] = 1.0f;
    }
    memcpy(ri->normal, nrm, sizeof nrm);
    for (unit = 0; unit < M3G_NUM_TEXTURE_UNITS; unit++) {
        const float *tc = vx.tex_coords[unit];
        int c = vx.tex_coord_components[unit];
        vec4 stq = {0.0f, 0.0f, 0.0f, 1.0f};
        m3g_texture2d *tex = NULL;
        if (!tc) {
            ri->s[unit] = ri->t[unit] = 0.0f;
            continue;
        }
        for (k = 0; k < c && k < 3; k++)
            stq[k] = w0 * tc[c * ps->tri[0] + k] + w1 * tc[c * ps->tri[1] + k] +
                     w2 * tc[c * ps->tri[2] + k];
        m3g_appearance_get_texture(ps->appearance, unit, &tex);
        if (tex) {
            m3g_transform tt;
            vec4 r;
            m3g_transformable_composite((const m3g_transformable *)tex, &tt);
            glm_mat4_mulv(M3G_MAT4(&tt), stq, r);
            if (r[3] != 0.0f) {
                r[0] /= r[3];
                r[1] /= r[3];
            }
            stq[0] = r[0];
            stq[1] = r[1];
        }
        ri->s[unit] = stq[0];
        ri->t[unit] = stq[1];
    }
    return M3G_OK;
}

static void init_state(pick_state *ps, int32_t scope)
{
    memset(ps, 0, sizeof *ps);
    ps->scope = scope;
    ps->t_max = FLT_MAX;
    ps->best_t = FLT_MAX;
}

static m3g_status run(pick_state *ps, m3g_group *g, m3g_ray_intersection *ri, int *hit)
{
    m3g_status st;
    int k;
    st = walk(ps, g);
    if (st == M3G_OK && ps->best && ri) {
        m3g_ray_intersection r = *ri;
        if (ps->is_sprite) {
            for (k = 0; k < M3G_NUM_TEXTURE_UNITS; k++)
                r.s[k] = r.t[k] = 0.0f;
            r.s[0] = ps->sprite_s;
            r.t[0] = ps->sprite_t;
            r.normal[0] = r.normal[1] = 0.0f;
            r.normal[2] = 1.0f;
        } else {
            st = fill_mesh_hit(ps, &r);
        }
        if (st == M3G_OK) {
            r.intersected = ps->best;
            r.distance = ps->best_t;
            r.submesh_index = ps->submesh;
            for (k = 0; k < 3; k++) {
                r.ray[k] = ps->origin[k];
                r.ray[3 + k] = ps->direction[k];
            }
            *ri = r;
        }
    }
    if (hit)
        *hit = st == M3G_OK && ps->best != NULL;
    return st;
}

m3g_status m3g_group_pick_ray(m3g_group *g, int32_t scope, float ox, float oy, float oz,
                              float dx, float dy, float dz, m3g_ray_intersection *ri, int *hit)
{
    pick_state ps;
    if (hit)
        *hit = 0;
    if (dx == 0.0f && dy == 0.0f && dz == 0.0f)
        return M3G_INVALID_VALUE;
    init_state(&ps, scope);
    ps.origin[0] = ox;
    ps.origin[1] = oy;
    ps.origin[2] = oz;
    ps.direction[0] = dx;
    ps.direction[1] = dy;
    ps.direction[2] = dz;
    return run(&ps, g, ri, hit);
}

static const m3g_node *root_of(const m3g_node *n)
{
    while (n->parent)
        n = n->parent;
    return n;
}

/* The point of normalised device coordinates (x, y, z) in camera coordinates. */
static int unproject(const m3g_transform *inv_projection, float x, float y, float z, vec3 out)
{
    vec4 ndc = {x, y, z, 1.0f}, r;
    glm_mat4_mulv(M3G_MAT4((m3g_transform *)inv_projection), ndc, r);
    if (r[3] == 0.0f || !isfinite(r[3]))
        return 0;
    out[0] = r[0] / r[3];
    out[1] = r[1] / r[3];
    out[2] = r[2] / r[3];
    return isfinite(out[0]) && isfinite(out[1]) && isfinite(out[2]);
}

m3g_status m3g_group_pick_camera(m3g_group *g, int32_t scope, float x, float y,
                                 m3g_camera *camera, m3g_ray_intersection *ri, int *hit)
{
    pick_state ps;
    m3g_transform projection, camera_to_group;
    vec3 near_g, far_g;
    int found = 0;
    m3g_status st;

    if (hit)
        *hit = 0;
    if (!camera)
        return M3G_NULL_POINTER;
    if (!m3g_as_camera((m3g_object *)camera))
        return M3G_INVALID_VALUE;
    if (root_of(&camera->node) != root_of(&g->node))
        return M3G_INVALID_OPERATION;
    init_state(&ps, scope);
    ps.through_camera = 1;
    ps.t_max = 1.0f;
    if (!m3g_camera_projection(camera, &projection) ||
        m3g_transform_invert(&projection) != M3G_OK)
        return M3G_ARITHMETIC;
    /* viewport (0, 0) is the top left corner: y down */
    if (!unproject(&projection, 2.0f * x - 1.0f, 1.0f - 2.0f * y, -1.0f, ps.eye_near) ||
        !unproject(&projection, 2.0f * x - 1.0f, 1.0f - 2.0f * y, 1.0f, ps.eye_far))
        return M3G_ARITHMETIC;
    st = m3g_node_get_transform_to(&camera->node, &g->node, &camera_to_group, &found);
    if (st != M3G_OK)
        return st;
    if (!found)
        return M3G_INVALID_OPERATION; /* cannot happen: same root */
    ps.group_to_camera = camera_to_group;
    if (m3g_transform_invert(&ps.group_to_camera) != M3G_OK)
        return M3G_ARITHMETIC;
    transform_point(&camera_to_group, ps.eye_near, near_g);
    transform_point(&camera_to_group, ps.eye_far, far_g);
    glm_vec3_copy(near_g, ps.origin);
    glm_vec3_sub(far_g, near_g, ps.direction);
    return run(&ps, g, ri, hit);
}
