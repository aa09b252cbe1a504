/*
 * gl_state.c - the emitter's GL state shadow (gl_state.h): every GL state
 * the engine sets goes through one function here, which calls GL only when
 * the value differs from what the context is known to have.
 */
#include "render_internal.h"
#include "gl_counters.h"

/* --- what is known ------------------------------------------------------------- */

static int is_known(const m3g_gl_state *s, int id)
{
    return (int)((s->known[id >> 5] >> (id & 31)) & 1u);
}

static void learn(m3g_gl_state *s, int id)
{
    s->known[id >> 5] |= 1u << (id & 31);
}

static void unlearn(m3g_gl_state *s, int id)
{
    s->known[id >> 5] &= ~(1u << (id & 31));
}

/* The shadow holds `n` bytes at `have` for `id` equal to `want`. */
static int holds(const m3g_gl_state *s, int id, const void *have, const void *want, size_t n)
{
    return is_known(s, id) && memcmp(have, want, n) == 0;
}

/* A cap that may be on: its bit unknown, or known on. */
static int may_be_on(const m3g_gl_state *s, int cap)
{
    return !is_known(s, M3G_GLS_CAP + cap) || s->cap[cap];
}

void m3g_gls_forget(m3g_graphics3d *g)
{
    int i;
    memset(g->gls.known, 0, sizeof g->gls.known);
    for (i = 0; i < g->texture_count; i++)
        g->textures[i].params.known = 0;
}

m3g_status m3g_gls_check_error(m3g_graphics3d *g)
{
    GLenum e = g->gl.glGetError();
    if (e == GL_NO_ERROR)
        return M3G_OK;
    /* A call that failed changed nothing, so the shadow may hold a value
     * GL never took; after GL_OUT_OF_MEMORY all GL state is undefined. */
    m3g_gls_forget(g);
    return e == GL_OUT_OF_MEMORY ? M3G_NO_MEMORY : M3G_OK;
}

void m3g_graphics3d_get_gl_counters(const m3g_graphics3d *g, m3g_gl_counters *out)
{
    out->state_calls = g->gls.state_calls;
    out->draw_calls = g->gls.draw_calls;
}

/* --- capabilities and arrays ---------------------------------------------------- */

static GLenum cap_enum(int cap)
{
    static const GLenum caps[M3G_CAP_LIGHT0] = {
        GL_SCISSOR_TEST, GL_NORMALIZE,  GL_DITHER,    GL_LIGHTING,
        GL_FOG,          GL_BLEND,      GL_ALPHA_TEST, GL_CULL_FACE,
        GL_DEPTH_TEST,   GL_POLYGON_OFFSET_FILL, GL_COLOR_MATERIAL};
    return cap < M3G_CAP_LIGHT0 ? caps[cap] : GL_LIGHT0 + (GLenum)(cap - M3G_CAP_LIGHT0);
}

/* The two material colours COLOR_MATERIAL makes follow the current colour. */
static void forget_tracked_material(m3g_gl_state *s)
{
    unlearn(s, M3G_GLS_MATERIAL_AMBIENT);
    unlearn(s, M3G_GLS_MATERIAL_DIFFUSE);
}

void m3g_gls_enable(m3g_graphics3d *g, int cap, int on)
{
    m3g_gl_state *s = &g->gls;
    uint8_t v = on ? 1 : 0;
    if (holds(s, M3G_GLS_CAP + cap, &s->cap[cap], &v, 1))
        return;
    if (on)
        g->gl.glEnable(cap_enum(cap));
    else
        g->gl.glDisable(cap_enum(cap));
    s->state_calls++;
    s->cap[cap] = v;
    learn(s, M3G_GLS_CAP + cap);
    /* enabling COLOR_MATERIAL copies the current colour into the material */
    if (cap == M3G_CAP_COLOR_MATERIAL && on)
        forget_tracked_material(s);
}

void m3g_gls_texture_2d(m3g_graphics3d *g, int unit, int on)
{
    m3g_gl_state *s = &g->gls;
    uint8_t v = on ? 1 : 0;
    if (holds(s, M3G_GLS_TEXTURE_2D + unit, &s->texture_2d[unit], &v, 1))
        return;
    m3g_gls_active_texture(g, unit);
    if (on)
        g->gl.glEnable(GL_TEXTURE_2D);
    else
        g->gl.glDisable(GL_TEXTURE_2D);
    s->state_calls++;
    s->texture_2d[unit] = v;
    learn(s, M3G_GLS_TEXTURE_2D + unit);
}

static GLenum array_enum(int array)
{
    switch (array) {
    case M3G_ARRAY_VERTEX: return GL_VERTEX_ARRAY;
    case M3G_ARRAY_NORMAL: return GL_NORMAL_ARRAY;
    case M3G_ARRAY_COLOR: return GL_COLOR_ARRAY;
    default: return GL_TEXTURE_COORD_ARRAY;
    }
}

void m3g_gls_array(m3g_graphics3d *g, int array, int on)
{
    m3g_gl_state *s = &g->gls;
    uint8_t v = on ? 1 : 0;
    if (holds(s, M3G_GLS_ARRAY + array, &s->array[array], &v, 1))
        return;
    if (array >= M3G_ARRAY_TEXCOORD0)
        m3g_gls_client_active_texture(g, array - M3G_ARRAY_TEXCOORD0);
    if (on)
        g->gl.glEnableClientState(array_enum(array));
    else
        g->gl.glDisableClientState(array_enum(array));
    s->state_calls++;
    s->array[array] = v;
    learn(s, M3G_GLS_ARRAY + array);
}

/* The same pointer is the same array: GL reads client arrays when it draws,
 * so new contents at an address it already has need no call. */
void m3g_gls_pointer(m3g_graphics3d *g, int array, GLint size, const void *data)
{
    m3g_gl_state *s = &g->gls;
    if (is_known(s, M3G_GLS_POINTER + array) && s->pointer[array].size == size &&
        s->pointer[array].data == data)
        return;
    switch (array) {
    case M3G_ARRAY_VERTEX: g->gl.glVertexPointer(size, GL_FLOAT, 0, data); break;
    case M3G_ARRAY_NORMAL: g->gl.glNormalPointer(GL_FLOAT, 0, data); break;
    case M3G_ARRAY_COLOR: g->gl.glColorPointer(size, GL_FLOAT, 0, data); break;
    default:
        m3g_gls_client_active_texture(g, array - M3G_ARRAY_TEXCOORD0);
        g->gl.glTexCoordPointer(size, GL_FLOAT, 0, data);
        break;
    }
    s->state_calls++;
    s->pointer[array].size = size;
    s->pointer[array].data = data;
    learn(s, M3G_GLS_POINTER + array);
}

/* --- texture units -------------------------------------------------------------- */

void m3g_gls_active_texture(m3g_graphics3d *g, int unit)
{
    m3g_gl_state *s = &g->gls;
    GLenum u = (GLenum)unit;
    if (holds(s, M3G_GLS_ACTIVE_TEXTURE, &s->active_texture, &u, sizeof u))
        return;
    g->gl.glActiveTexture(GL_TEXTURE0 + u);
    s->state_calls++;
    s->active_texture = u;
    learn(s, M3G_GLS_ACTIVE_TEXTURE);
}

void m3g_gls_client_active_texture(m3g_graphics3d *g, int unit)
{
    m3g_gl_state *s = &g->gls;
    GLenum u = (GLenum)unit;
    if (holds(s, M3G_GLS_CLIENT_ACTIVE_TEXTURE, &s->client_active_texture, &u, sizeof u))
        return;
    g->gl.glClientActiveTexture(GL_TEXTURE0 + u);
    s->state_calls++;
    s->client_active_texture = u;
    learn(s, M3G_GLS_CLIENT_ACTIVE_TEXTURE);
}

void m3g_gls_bind_texture(m3g_graphics3d *g, int unit, GLuint name)
{
    m3g_gl_state *s = &g->gls;
    m3g_gls_active_texture(g, unit);
    if (holds(s, M3G_GLS_BINDING + unit, &s->binding[unit], &name, sizeof name))
        return;
    g->gl.glBindTexture(GL_TEXTURE_2D, name);
    s->state_calls++;
    s->binding[unit] = name;
    learn(s, M3G_GLS_BINDING + unit);
}

void m3g_gls_texture_deleted(m3g_graphics3d *g, GLuint name)
{
    m3g_gl_state *s = &g->gls;
    int u;
    /* GL binds 0 where the name was bound; where the binding is unknown it
     * stays unknown */
    for (u = 0; u < M3G_NUM_TEXTURE_UNITS; u++)
        if (is_known(s, M3G_GLS_BINDING + u) && s->binding[u] == name)
            s->binding[u] = 0;
}

static GLenum texparam_enum(int which)
{
    switch (which) {
    case M3G_TEXPARAM_MIN_FILTER: return GL_TEXTURE_MIN_FILTER;
    case M3G_TEXPARAM_MAG_FILTER: return GL_TEXTURE_MAG_FILTER;
    case M3G_TEXPARAM_WRAP_S: return GL_TEXTURE_WRAP_S;
    case M3G_TEXPARAM_WRAP_T: return GL_TEXTURE_WRAP_T;
    default: return GL_GENERATE_MIPMAP;
    }
}

void m3g_gls_tex_parameter(m3g_graphics3d *g, m3g_texture_params *p, int which, GLint value)
{
    if (p && (p->known >> which & 1u) && p->value[which] == value)
        return;
    g->gl.glTexParameteri(GL_TEXTURE_2D, texparam_enum(which), value);
    g->gls.state_calls++;
    if (p) {
        p->value[which] = value;
        p->known |= 1u << which;
    }
}

void m3g_gls_tex_env_mode(m3g_graphics3d *g, int unit, GLint mode)
{
    m3g_gl_state *s = &g->gls;
    if (holds(s, M3G_GLS_ENV_MODE + unit, &s->env_mode[unit], &mode, sizeof mode))
        return;
    m3g_gls_active_texture(g, unit);
    g->gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode);
    s->state_calls++;
    s->env_mode[unit] = mode;
    learn(s, M3G_GLS_ENV_MODE + unit);
}

void m3g_gls_tex_env_color(m3g_graphics3d *g, int unit, const GLfloat c[4])
{
    m3g_gl_state *s = &g->gls;
    if (holds(s, M3G_GLS_ENV_COLOR + unit, s->env_color[unit], c, sizeof s->env_color[unit]))
        return;
    m3g_gls_active_texture(g, unit);
    g->gl.glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
    s->state_calls++;
    memcpy(s->env_color[unit], c, sizeof s->env_color[unit]);
    learn(s, M3G_GLS_ENV_COLOR + unit);
}

/* --- matrices ---------------------------------------------------------------------- */

static void matrix_mode(m3g_graphics3d *g, GLenum mode)
{
    m3g_gl_state *s = &g->gls;
    if (holds(s, M3G_GLS_MATRIX_MODE, &s->matrix_mode, &mode, sizeof mode))
        return;
    g->gl.glMatrixMode(mode);
    s->state_calls++;
    s->matrix_mode = mode;
    learn(s, M3G_GLS_MATRIX_MODE);
}

void m3g_gls_matrix(m3g_graphics3d *g, GLenum mode, int unit, const GLfloat *m)
{
    static const GLfloat identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    m3g_gl_state *s = &g->gls;
    const GLfloat *want = m ? m : identity;
    GLfloat *have;
    int id;
    if (mode == GL_PROJECTION) {
        have = s->projection;
        id = M3G_GLS_PROJECTION;
    } else if (mode == GL_MODELVIEW) {
        have = s->modelview;
        id = M3G_GLS_MODELVIEW;
    } else {
        have = s->texture_matrix[unit];
        id = M3G_GLS_TEXTURE_MATRIX + unit;
    }
    if (holds(s, id, have, want, 16 * sizeof *want))
        return;
    if (mode == GL_TEXTURE)
        m3g_gls_active_texture(g, unit); /* the texture matrix is the active unit's */
    matrix_mode(g, mode);
    if (m)
        g->gl.glLoadMatrixf(m);
    else
        g->gl.glLoadIdentity();
    s->state_calls++;
    memcpy(have, want, 16 * sizeof *want);
    learn(s, id);
}

/* --- per-fragment and rasterisation state -------------------------------------------- */

void m3g_gls_blend_func(m3g_graphics3d *g, GLenum src, GLenum dst)
{
    m3g_gl_state *s = &g->gls;
    if (is_known(s, M3G_GLS_BLEND_FUNC) && s->blend_src == src && s->blend_dst == dst)
        return;
    g->gl.glBlendFunc(src, dst);
    s->state_calls++;
    s->blend_src = src;
    s->blend_dst = dst;
    learn(s, M3G_GLS_BLEND_FUNC);
}

void m3g_gls_alpha_func(m3g_graphics3d *g, GLenum func, GLfloat ref)
{
    m3g_gl_state *s = &g->gls;
    if (is_known(s, M3G_GLS_ALPHA_FUNC) && s->alpha_func == func &&
        memcmp(&s->alpha_ref, &ref, sizeof ref) == 0)
        return;
    g->gl.glAlphaFunc(func, ref);
    s->state_calls++;
    s->alpha_func = func;
    s->alpha_ref = ref;
    learn(s, M3G_GLS_ALPHA_FUNC);
}

/* The shadow's `field` of `id` set by `call` when it is not `value` already. */
#define M3G_GLS_SCALAR(id, field, value, call)                                               \
    do {                                                                                     \
        m3g_gl_state *s_ = &g->gls;                                                          \
        if (holds(s_, id, &s_->field, &(value), sizeof s_->field))                           \
            return;                                                                          \
        call;                                                                                \
        s_->state_calls++;                                                                   \
        s_->field = value;                                                                   \
        learn(s_, id);                                                                       \
    } while (0)

void m3g_gls_depth_func(m3g_graphics3d *g, GLenum func)
{
    M3G_GLS_SCALAR(M3G_GLS_DEPTH_FUNC, depth_func, func, g->gl.glDepthFunc(func));
}

void m3g_gls_depth_mask(m3g_graphics3d *g, GLboolean on)
{
    M3G_GLS_SCALAR(M3G_GLS_DEPTH_MASK, depth_mask, on, g->gl.glDepthMask(on));
}

void m3g_gls_color_mask(m3g_graphics3d *g, GLboolean r, GLboolean gr, GLboolean b, GLboolean a)
{
    m3g_gl_state *s = &g->gls;
    GLboolean want[4];
    want[0] = r;
    want[1] = gr;
    want[2] = b;
    want[3] = a;
    if (holds(s, M3G_GLS_COLOR_MASK, s->color_mask, want, sizeof want))
        return;
    g->gl.glColorMask(r, gr, b, a);
    s->state_calls++;
    memcpy(s->color_mask, want, sizeof want);
    learn(s, M3G_GLS_COLOR_MASK);
}

void m3g_gls_polygon_offset(m3g_graphics3d *g, GLfloat factor, GLfloat units)
{
    m3g_gl_state *s = &g->gls;
    if (is_known(s, M3G_GLS_POLYGON_OFFSET) &&
        memcmp(&s->offset_factor, &factor, sizeof factor) == 0 &&
        memcmp(&s->offset_units, &units, sizeof units) == 0)
        return;
    g->gl.glPolygonOffset(factor, units);
    s->state_calls++;
    s->offset_factor = factor;
    s->offset_units = units;
    learn(s, M3G_GLS_POLYGON_OFFSET);
}

void m3g_gls_cull_face(m3g_graphics3d *g, GLenum mode)
{
    M3G_GLS_SCALAR(M3G_GLS_CULL_FACE, cull_face, mode, g->gl.glCullFace(mode));
}

void m3g_gls_front_face(m3g_graphics3d *g, GLenum mode)
{
    M3G_GLS_SCALAR(M3G_GLS_FRONT_FACE, front_face, mode, g->gl.glFrontFace(mode));
}

void m3g_gls_shade_model(m3g_graphics3d *g, GLenum mode)
{
    M3G_GLS_SCALAR(M3G_GLS_SHADE_MODEL, shade_model, mode, g->gl.glShadeModel(mode));
}

void m3g_gls_perspective_hint(m3g_graphics3d *g, GLenum mode)
{
    M3G_GLS_SCALAR(M3G_GLS_PERSPECTIVE_HINT, perspective_hint, mode,
                   g->gl.glHint(GL_PERSPECTIVE_CORRECTION_HINT, mode));
}

/* --- lighting and fog ---------------------------------------------------------------- */

void m3g_gls_light_model_two_side(m3g_graphics3d *g, GLfloat on)
{
    M3G_GLS_SCALAR(M3G_GLS_LIGHT_MODEL_TWO_SIDE, two_side, on,
                   g->gl.glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, on));
}

/* The shadow's 4-vector `field` of `id` set by `call` when it differs. */
#define M3G_GLS_VEC4(id, field, c, call)                                                     \
    do {                                                                                     \
        m3g_gl_state *s_ = &g->gls;                                                          \
        if (holds(s_, id, s_->field, c, sizeof s_->field))                                   \
            return;                                                                          \
        call;                                                                                \
        s_->state_calls++;                                                                   \
        memcpy(s_->field, c, sizeof s_->field);                                              \
        learn(s_, id);                                                                       \
    } while (0)

void m3g_gls_light_model_ambient(m3g_graphics3d *g, const GLfloat c[4])
{
    M3G_GLS_VEC4(M3G_GLS_LIGHT_MODEL_AMBIENT, model_ambient, c,
                 g->gl.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, c));
}

void m3g_gls_fog_color(m3g_graphics3d *g, const GLfloat c[4])
{
    M3G_GLS_VEC4(M3G_GLS_FOG_COLOR, fog_color, c, g->gl.glFogfv(GL_FOG_COLOR, c));
}

void m3g_gls_fog(m3g_graphics3d *g, GLenum pname, GLfloat value)
{
    switch (pname) {
    case GL_FOG_MODE:
        M3G_GLS_SCALAR(M3G_GLS_FOG_MODE, fog_mode, value, g->gl.glFogf(pname, value));
        break;
    case GL_FOG_START:
        M3G_GLS_SCALAR(M3G_GLS_FOG_START, fog_start, value, g->gl.glFogf(pname, value));
        break;
    case GL_FOG_END:
        M3G_GLS_SCALAR(M3G_GLS_FOG_END, fog_end, value, g->gl.glFogf(pname, value));
        break;
    default:
        M3G_GLS_SCALAR(M3G_GLS_FOG_DENSITY, fog_density, value, g->gl.glFogf(pname, value));
        break;
    }
}

static int light_id(int light, int param)
{
    return M3G_GLS_LIGHT + light * M3G_LP_PARAMS + param;
}

void m3g_gls_light_color(m3g_graphics3d *g, int light, GLenum pname, const GLfloat c[4])
{
    GLenum id = GL_LIGHT0 + (GLenum)light;
    switch (pname) {
    case GL_AMBIENT:
        M3G_GLS_VEC4(light_id(light, M3G_LP_AMBIENT), light[light].ambient, c,
                     g->gl.glLightfv(id, pname, c));
        break;
    case GL_DIFFUSE:
        M3G_GLS_VEC4(light_id(light, M3G_LP_DIFFUSE), light[light].diffuse, c,
                     g->gl.glLightfv(id, pname, c));
        break;
    default:
        M3G_GLS_VEC4(light_id(light, M3G_LP_SPECULAR), light[light].specular, c,
                     g->gl.glLightfv(id, pname, c));
        break;
    }
}

void m3g_gls_light_placement(m3g_graphics3d *g, int light, const GLfloat m[16],
                             const GLfloat position[4], const GLfloat direction[3])
{
    m3g_gl_state *s = &g->gls;
    m3g_gl_light_state *l = &s->light[light];
    int id = light_id(light, M3G_LP_PLACEMENT);
    GLenum gl_id = GL_LIGHT0 + (GLenum)light;
    if (is_known(s, id) && memcmp(l->placement_matrix, m, sizeof l->placement_matrix) == 0 &&
        memcmp(l->position, position, sizeof l->position) == 0 &&
        memcmp(l->spot_direction, direction, sizeof l->spot_direction) == 0)
        return;
    /* GL keeps both in eye space: transformed by the modelview matrix now */
    m3g_gls_matrix(g, GL_MODELVIEW, 0, m);
    g->gl.glLightfv(gl_id, GL_POSITION, position);
    g->gl.glLightfv(gl_id, GL_SPOT_DIRECTION, direction);
    s->state_calls += 2;
    memcpy(l->placement_matrix, m, sizeof l->placement_matrix);
    memcpy(l->position, position, sizeof l->position);
    memcpy(l->spot_direction, direction, sizeof l->spot_direction);
    learn(s, id);
}

void m3g_gls_light_param(m3g_graphics3d *g, int light, GLenum pname, GLfloat value)
{
    GLenum id = GL_LIGHT0 + (GLenum)light;
    switch (pname) {
    case GL_SPOT_CUTOFF:
        M3G_GLS_SCALAR(light_id(light, M3G_LP_SPOT_CUTOFF), light[light].spot_cutoff, value,
                       g->gl.glLightf(id, pname, value));
        break;
    case GL_SPOT_EXPONENT:
        M3G_GLS_SCALAR(light_id(light, M3G_LP_SPOT_EXPONENT), light[light].spot_exponent,
                       value, g->gl.glLightf(id, pname, value));
        break;
    case GL_CONSTANT_ATTENUATION:
        M3G_GLS_SCALAR(light_id(light, M3G_LP_CONSTANT_ATTENUATION),
                       light[light].attenuation[0], value, g->gl.glLightf(id, pname, value));
        break;
    case GL_LINEAR_ATTENUATION:
        M3G_GLS_SCALAR(light_id(light, M3G_LP_LINEAR_ATTENUATION),
                       light[light].attenuation[1], value, g->gl.glLightf(id, pname, value));
        break;
    default:
        M3G_GLS_SCALAR(light_id(light, M3G_LP_QUADRATIC_ATTENUATION),
                       light[light].attenuation[2], value, g->gl.glLightf(id, pname, value));
        break;
    }
}

/* --- material and colour --------------------------------------------------------------- */

void m3g_gls_material_color(m3g_graphics3d *g, GLenum pname, const GLfloat c[4])
{
    m3g_gl_state *s = &g->gls;
    GLfloat *have;
    int id;
    switch (pname) {
    case GL_AMBIENT: have = s->material_ambient; id = M3G_GLS_MATERIAL_AMBIENT; break;
    case GL_DIFFUSE: have = s->material_diffuse; id = M3G_GLS_MATERIAL_DIFFUSE; break;
    case GL_EMISSION: have = s->material_emission; id = M3G_GLS_MATERIAL_EMISSION; break;
    default: have = s->material_specular; id = M3G_GLS_MATERIAL_SPECULAR; break;
    }
    if (holds(s, id, have, c, 4 * sizeof *c))
        return;
    g->gl.glMaterialfv(GL_FRONT_AND_BACK, pname, c);
    s->state_calls++;
    memcpy(have, c, 4 * sizeof *c);
    learn(s, id);
    if ((pname == GL_AMBIENT || pname == GL_DIFFUSE) && may_be_on(s, M3G_CAP_COLOR_MATERIAL)) {
        /* a tracked colour set by hand: what GL keeps is not certain, and the
         * current colour must be given again to be what is drawn */
        unlearn(s, id);
        unlearn(s, M3G_GLS_COLOR);
    }
}

void m3g_gls_material_shininess(m3g_graphics3d *g, GLfloat v)
{
    M3G_GLS_SCALAR(M3G_GLS_MATERIAL_SHININESS, material_shininess, v,
                   g->gl.glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, v));
}

void m3g_gls_color(m3g_graphics3d *g, const GLfloat c[4])
{
    m3g_gl_state *s = &g->gls;
    if (holds(s, M3G_GLS_COLOR, s->color, c, sizeof s->color))
        return;
    g->gl.glColor4f(c[0], c[1], c[2], c[3]);
    s->state_calls++;
    memcpy(s->color, c, sizeof s->color);
    learn(s, M3G_GLS_COLOR);
    if (may_be_on(s, M3G_CAP_COLOR_MATERIAL))
        forget_tracked_material(s); /* the material follows the colour */
}

/* --- viewport, clears, pixel store, buffers ---------------------------------------------- */

void m3g_gls_viewport(m3g_graphics3d *g, GLint x, GLint y, GLsizei w, GLsizei h)
{
    GLint r[4];
    r[0] = x;
    r[1] = y;
    r[2] = w;
    r[3] = h;
    M3G_GLS_VEC4(M3G_GLS_VIEWPORT, viewport, r, g->gl.glViewport(x, y, w, h));
}

void m3g_gls_scissor(m3g_graphics3d *g, GLint x, GLint y, GLsizei w, GLsizei h)
{
    GLint r[4];
    r[0] = x;
    r[1] = y;
    r[2] = w;
    r[3] = h;
    M3G_GLS_VEC4(M3G_GLS_SCISSOR, scissor, r, g->gl.glScissor(x, y, w, h));
}

void m3g_gls_depth_range(m3g_graphics3d *g, GLfloat n, GLfloat f)
{
    m3g_gl_state *s = &g->gls;
    GLfloat want[2];
    want[0] = n;
    want[1] = f;
    if (holds(s, M3G_GLS_DEPTH_RANGE, s->depth_range, want, sizeof want))
        return;
    g->gl.glDepthRangef(n, f);
    s->state_calls++;
    memcpy(s->depth_range, want, sizeof want);
    learn(s, M3G_GLS_DEPTH_RANGE);
}

void m3g_gls_clear_color(m3g_graphics3d *g, const GLfloat c[4])
{
    M3G_GLS_VEC4(M3G_GLS_CLEAR_COLOR, clear_color, c,
                 g->gl.glClearColor(c[0], c[1], c[2], c[3]));
}

void m3g_gls_clear_depth(m3g_graphics3d *g, GLfloat d)
{
    M3G_GLS_SCALAR(M3G_GLS_CLEAR_DEPTH, clear_depth, d, g->gl.glClearDepthf(d));
}

void m3g_gls_pixel_store(m3g_graphics3d *g, GLenum pname, GLint value)
{
    if (pname == GL_UNPACK_ALIGNMENT)
        M3G_GLS_SCALAR(M3G_GLS_UNPACK_ALIGNMENT, unpack_alignment, value,
                       g->gl.glPixelStorei(pname, value));
    else
        M3G_GLS_SCALAR(M3G_GLS_PACK_ALIGNMENT, pack_alignment, value,
                       g->gl.glPixelStorei(pname, value));
}

void m3g_gls_bind_buffer(m3g_graphics3d *g, GLenum target, GLuint buffer)
{
    if (target == GL_ARRAY_BUFFER)
        M3G_GLS_SCALAR(M3G_GLS_ARRAY_BUFFER, array_buffer, buffer,
                       g->gl.glBindBuffer(target, buffer));
    else
        M3G_GLS_SCALAR(M3G_GLS_ELEMENT_ARRAY_BUFFER, element_array_buffer, buffer,
                       g->gl.glBindBuffer(target, buffer));
}

/* --- draws ---------------------------------------------------------------------------------- */

/* What a draw leaves undefined or changes: with the colour array enabled
 * the current colour (GL: undefined after the draw) and, under
 * COLOR_MATERIAL, the tracked material colours (the vertex colours). */
static void after_draw(m3g_gl_state *s)
{
    s->draw_calls++;
    if (!is_known(s, M3G_GLS_ARRAY + M3G_ARRAY_COLOR) || s->array[M3G_ARRAY_COLOR]) {
        unlearn(s, M3G_GLS_COLOR);
        if (may_be_on(s, M3G_CAP_COLOR_MATERIAL))
            forget_tracked_material(s);
    }
}

void m3g_gls_draw_arrays(m3g_graphics3d *g, GLenum mode, GLint first, GLsizei count)
{
    g->gl.glDrawArrays(mode, first, count);
    after_draw(&g->gls);
}

void m3g_gls_draw_elements(m3g_graphics3d *g, GLenum mode, GLsizei count, const GLushort *idx)
{
    g->gl.glDrawElements(mode, count, GL_UNSIGNED_SHORT, idx);
    after_draw(&g->gls);
}
