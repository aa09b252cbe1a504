/*
 * gl_emitter.c - turns M3G state into fixed-function OpenGL (ES 1.1 subset)
 * calls: clears and backgrounds, appearances, lights, vertex arrays, target
 * pixels in and out. Every call goes through g->gl (render_internal.h), and
 * every state it sets through the state shadow (gl_state.h), which calls GL
 * only for the values that change from draw to draw.
 */
#include "render_internal.h"
#include <math.h>

m3g_status m3g_gl_load(m3g_gl *gl, m3g_gl_lookup_fn lookup, void *state, const char **missing)
{
#define M3G_GL_LOAD(ret, name, params)                                                       \
    gl->name = (ret(GL_APIENTRY *) params)lookup(state, #name);                              \
    if (!gl->name) {                                                                         \
        if (missing)                                                                         \
            *missing = #name;                                                                \
        return M3G_INVALID_OPERATION;                                                        \
    }
    M3G_GL_FUNCTIONS(M3G_GL_LOAD)
#undef M3G_GL_LOAD
    return M3G_OK;
}

/* --- surface coordinates ------------------------------------------------------ */

/* The viewport in GL window coordinates of the surface (origin bottom left). */
static void viewport_rect(const m3g_graphics3d *g, GLint r[4])
{
    r[0] = g->viewport[0] - g->surface_x;
    r[1] = g->surface_height - (g->viewport[1] - g->surface_y) - g->viewport[3];
    r[2] = g->viewport[2];
    r[3] = g->viewport[3];
}

/* The part of the viewport inside the clip, in surface coordinates with y
 * down: [x0, x1) x [y0, y1), empty when x1 <= x0 or y1 <= y0. */
static void visible_rect(const m3g_graphics3d *g, int *x0, int *y0, int *x1, int *y1)
{
    int cx = g->clip_x - g->surface_x, cy = g->clip_y - g->surface_y;
    int vx = g->viewport[0] - g->surface_x, vy = g->viewport[1] - g->surface_y;
    *x0 = vx > cx ? vx : cx;
    *y0 = vy > cy ? vy : cy;
    *x1 = vx + g->viewport[2] < cx + g->clip_width ? vx + g->viewport[2] : cx + g->clip_width;
    *y1 = vy + g->viewport[3] < cy + g->clip_height ? vy + g->viewport[3] : cy + g->clip_height;
}

void m3g_gl_set_viewport(m3g_graphics3d *g)
{
    GLint r[4];
    int x0, y0, x1, y1;
    viewport_rect(g, r);
    m3g_gls_viewport(g, r[0], r[1], r[2], r[3]);
    /* Drawing and clearing stay inside the viewport (spec: clear() clears
     * the viewport only) and the clip (the engine's own surface is the
     * clip; a caller's EGL surface is larger). */
    visible_rect(g, &x0, &y0, &x1, &y1);
    if (x1 < x0)
        x1 = x0;
    if (y1 < y0)
        y1 = y0;
    m3g_gls_scissor(g, x0, g->surface_height - y1, x1 - x0, y1 - y0);
    m3g_gls_depth_range(g, g->depth_near, g->depth_far);
}

void m3g_gl_begin_frame(m3g_graphics3d *g)
{
    static const GLfloat zero[4] = {0, 0, 0, 1};
    m3g_gls_enable(g, M3G_CAP_SCISSOR_TEST, 1);
    m3g_gl_set_viewport(g);
    m3g_gls_pixel_store(g, GL_UNPACK_ALIGNMENT, 1);
    m3g_gls_pixel_store(g, GL_PACK_ALIGNMENT, 1);
    /* M3G has no global ambient light; GL's default is 0.2. */
    m3g_gls_light_model_ambient(g, zero);
    /* Normals come in raw integer units and through scaled transforms. */
    m3g_gls_enable(g, M3G_CAP_NORMALIZE, 1);
    m3g_gls_enable(g, M3G_CAP_DITHER, (g->hints & M3G_DITHER) != 0);
    m3g_gls_array(g, M3G_ARRAY_VERTEX, 1);
    /* vertex data is client-side: a caller's context may have buffers bound */
    m3g_gls_bind_buffer(g, GL_ARRAY_BUFFER, 0);
    m3g_gls_bind_buffer(g, GL_ELEMENT_ARRAY_BUFFER, 0);
}

void m3g_gl_clear_depth(m3g_graphics3d *g)
{
    m3g_gls_depth_mask(g, GL_TRUE);
    m3g_gls_clear_depth(g, 1.0f);
    g->gl.glClear(GL_DEPTH_BUFFER_BIT);
}

/* --- pixels in and out ------------------------------------------------------------ */

static int pot(int n)
{
    int p = 1;
    while (p < n)
        p <<= 1;
    return p;
}

/* Units above 0 off: the 2D copies and sprites use one texture. */
static void single_texture_unit(m3g_graphics3d *g)
{
    int u;
    for (u = 1; u < M3G_NUM_TEXTURE_UNITS; u++) {
        m3g_gls_texture_2d(g, u, 0);
        m3g_gls_array(g, M3G_ARRAY_TEXCOORD0 + u, 0);
    }
}

/* Loads an orthographic projection mapping surface pixels (y down) to clip
 * space over a viewport of the whole surface (the scissor box, the M3G
 * viewport, still limits what is drawn), identity modelview, and neutral
 * state for a 2D copy. m3g_gl_set_viewport undoes the viewport. Like every
 * other state here it goes through the shadow, so the draws after a 2D
 * copy (a Background image, a target's pixels) know what it left: nothing
 * is forgotten for it. */
static void begin_2d(m3g_graphics3d *g)
{
    static const GLfloat white[4] = {1, 1, 1, 1};
    float m[16] = {0};
    m3g_gls_viewport(g, 0, 0, g->surface_width, g->surface_height);
    m[0] = 2.0f / (float)g->surface_width;
    m[5] = -2.0f / (float)g->surface_height;
    m[10] = 1.0f;
    m[12] = -1.0f;
    m[13] = 1.0f;
    m[15] = 1.0f;
    m3g_gls_matrix(g, GL_PROJECTION, 0, m);
    m3g_gls_matrix(g, GL_MODELVIEW, 0, NULL);
    m3g_gls_enable(g, M3G_CAP_LIGHTING, 0);
    m3g_gls_enable(g, M3G_CAP_FOG, 0);
    m3g_gls_enable(g, M3G_CAP_BLEND, 0);
    m3g_gls_enable(g, M3G_CAP_ALPHA_TEST, 0);
    m3g_gls_enable(g, M3G_CAP_CULL_FACE, 0);
    m3g_gls_enable(g, M3G_CAP_DEPTH_TEST, 0);
    m3g_gls_enable(g, M3G_CAP_POLYGON_OFFSET_FILL, 0);
    m3g_gls_enable(g, M3G_CAP_COLOR_MATERIAL, 0);
    m3g_gls_depth_mask(g, GL_FALSE);
    m3g_gls_color_mask(g, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    m3g_gls_array(g, M3G_ARRAY_NORMAL, 0);
    m3g_gls_array(g, M3G_ARRAY_COLOR, 0);
    single_texture_unit(g);
    m3g_gls_matrix(g, GL_TEXTURE, 0, NULL);
    m3g_gls_color(g, white);
}

/* Nearest sampling, clamped: texel centres copy the texels exactly. `p`:
 * the texture's parameter cache (NULL: none). */
static void nearest_clamped(m3g_graphics3d *g, m3g_texture_params *p)
{
    m3g_gls_tex_parameter(g, p, M3G_TEXPARAM_MIN_FILTER, GL_NEAREST);
    m3g_gls_tex_parameter(g, p, M3G_TEXPARAM_MAG_FILTER, GL_NEAREST);
    m3g_gls_tex_parameter(g, p, M3G_TEXPARAM_WRAP_S, GL_CLAMP_TO_EDGE);
    m3g_gls_tex_parameter(g, p, M3G_TEXPARAM_WRAP_T, GL_CLAMP_TO_EDGE);
}

/* Power-of-two storage (ES 1.1 has no NPOT) for a w x h texture, the RGBA
 * pixels in its corner, into the texture bound on unit 0 (active), whose
 * parameter cache is `p` (NULL: none), sampled nearest. */
static void upload_pixels(m3g_graphics3d *g, m3g_texture_params *p, const uint8_t *rgba, int w,
                          int h)
{
    const m3g_gl *gl = &g->gl;
    gl->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, pot(w), pot(h), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     NULL);
    gl->glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    nearest_clamped(g, p);
}

/* Draws the w x h corner of the bound texture (made by upload_pixels) over
 * the surface rectangle (x, y, w, h); begin_2d must have been called. */
static void draw_pixels_quad(m3g_graphics3d *g, int x, int y, int w, int h)
{
    GLfloat s1 = (GLfloat)w / (GLfloat)pot(w), t1 = (GLfloat)h / (GLfloat)pot(h);
    GLfloat verts[8], tex[8];
    verts[0] = (GLfloat)x;       verts[1] = (GLfloat)y;       tex[0] = 0;  tex[1] = 0;
    verts[2] = (GLfloat)(x + w); verts[3] = (GLfloat)y;       tex[2] = s1; tex[3] = 0;
    verts[4] = (GLfloat)x;       verts[5] = (GLfloat)(y + h); tex[4] = 0;  tex[5] = t1;
    verts[6] = (GLfloat)(x + w); verts[7] = (GLfloat)(y + h); tex[6] = s1; tex[7] = t1;
    m3g_gls_tex_env_mode(g, 0, GL_REPLACE);
    m3g_gls_texture_2d(g, 0, 1);
    m3g_gls_array(g, M3G_ARRAY_TEXCOORD0, 1);
    m3g_gls_pointer(g, M3G_ARRAY_VERTEX, 2, verts);
    m3g_gls_pointer(g, M3G_ARRAY_TEXCOORD0, 2, tex);
    m3g_gls_draw_arrays(g, GL_TRIANGLE_STRIP, 0, 4);
}

m3g_status m3g_gl_draw_pixels(m3g_graphics3d *g, const uint8_t *rgba, int x, int y, int w,
                              int h)
{
    const m3g_gl *gl = &g->gl;
    GLuint name = 0;
    begin_2d(g);
    gl->glGenTextures(1, &name);
    if (!name) {
        m3g_gl_set_viewport(g);
        return M3G_NO_MEMORY;
    }
    m3g_gls_bind_texture(g, 0, name);
    upload_pixels(g, NULL, rgba, w, h);
    draw_pixels_quad(g, x, y, w, h);
    gl->glDeleteTextures(1, &name);
    m3g_gls_texture_deleted(g, name); /* GL unbound it: the name may come back */
    m3g_gl_set_viewport(g);
    return M3G_OK;
}

m3g_status m3g_gl_read_surface(m3g_graphics3d *g)
{
    g->gl.glFinish();
    g->gl.glReadPixels(0, 0, g->clip_width, g->clip_height, GL_RGBA, GL_UNSIGNED_BYTE,
                       g->readback);
    return m3g_gls_check_error(g);
}

/* --- texture slots ------------------------------------------------------------------ */

/* The slot of `kind` for img, NULL when there is none. */
static m3g_texture_slot *find_slot(m3g_graphics3d *g, const m3g_image2d *img, int kind)
{
    int i;
    for (i = 0; i < g->texture_count; i++)
        if (g->textures[i].image == img && g->textures[i].kind == kind)
            return &g->textures[i];
    return NULL;
}

/* A new slot of `kind` for img with a GL texture name, its version one
 * behind the image's (so the caller uploads). The slot keeps a reference,
 * so the image's address cannot be reused while it is cached. */
static m3g_status new_slot(m3g_graphics3d *g, m3g_image2d *img, int kind,
                           m3g_texture_slot **out)
{
    m3g_texture_slot *slot;
    m3g_texture_slot *slots = (m3g_texture_slot *)m3g_array_grow(
        g->textures, &g->texture_capacity, g->texture_count, sizeof *slots);
    if (!slots)
        return M3G_NO_MEMORY;
    g->textures = slots;
    slot = &g->textures[g->texture_count];
    memset(slot, 0, sizeof *slot);
    g->gl.glGenTextures(1, &slot->name);
    if (!slot->name)
        return M3G_NO_MEMORY;
    g->texture_count++;
    slot->image = (m3g_image2d *)m3g_object_ref((m3g_object *)img);
    slot->version = img->version - 1;
    slot->kind = kind;
    *out = slot;
    return M3G_OK;
}

/* --- clear and background ---------------------------------------------------------- */

static void color4(uint32_t argb, float alpha_scale, GLfloat out[4])
{
    out[0] = (GLfloat)((argb >> 16) & 0xFF) / 255.0f;
    out[1] = (GLfloat)((argb >> 8) & 0xFF) / 255.0f;
    out[2] = (GLfloat)(argb & 0xFF) / 255.0f;
    out[3] = (GLfloat)((argb >> 24) & 0xFF) / 255.0f * alpha_scale;
}

/* Floor division and modulo for the REPEAT mode. */
static int wrap(int v, int n)
{
    int r = v % n;
    return r < 0 ? r + n : r;
}

/* The background image's composition over the drawn rectangle [x0, x1) x
 * [y0, y1) into g->pixels, on the CPU: the crop rectangle is scaled to the
 * viewport, nearest texel per pixel centre; in BORDER mode pixels outside
 * the image keep the clear colour. */
static m3g_status compose_background(m3g_graphics3d *g, const m3g_background *b, int x0,
                                     int y0, int x1, int y1)
{
    const m3g_image2d *img = b->image;
    int vx = g->viewport[0] - g->surface_x, vy = g->viewport[1] - g->surface_y;
    int vw = g->viewport[2], vh = g->viewport[3];
    size_t need;
    int px, py;
    uint8_t bg[4];
    need = (size_t)(x1 - x0) * (size_t)(y1 - y0) * 4;
    {
        uint8_t *p = (uint8_t *)m3g_scratch_reserve(g->pixels, &g->pixels_size, need);
        if (!p)
            return M3G_NO_MEMORY;
        g->pixels = p;
    }
    bg[0] = (uint8_t)(b->color >> 16);
    bg[1] = (uint8_t)(b->color >> 8);
    bg[2] = (uint8_t)b->color;
    bg[3] = (uint8_t)(b->color >> 24);
    for (py = y0; py < y1; py++) {
        /* image row of this pixel centre: crop_y + (py - vy + 0.5) * ch / vh */
        double fy = (double)b->crop_y + ((double)(py - vy) + 0.5) * b->crop_height / vh;
        int iy = (int)(fy >= 0 ? fy : fy - 1.0); /* floor, fy is far from INT range limits */
        uint8_t *out = g->pixels + (size_t)(py - y0) * (size_t)(x1 - x0) * 4;
        int row_out = b->mode_y == M3G_BORDER && (iy < 0 || iy >= img->height);
        if (b->mode_y == M3G_REPEAT)
            iy = wrap(iy, img->height);
        for (px = x0; px < x1; px++, out += 4) {
            double fx = (double)b->crop_x + ((double)(px - vx) + 0.5) * b->crop_width / vw;
            int ix = (int)(fx >= 0 ? fx : fx - 1.0);
            const uint8_t *s;
            if (b->mode_x == M3G_REPEAT)
                ix = wrap(ix, img->width);
            if (row_out || ix < 0 || ix >= img->width) {
                memcpy(out, bg, 4);
                continue;
            }
            s = img->pixels + ((size_t)iy * (size_t)img->width + (size_t)ix) * (size_t)img->bpp;
            out[0] = s[0];
            out[1] = s[1];
            out[2] = s[2];
            out[3] = img->format == M3G_RGBA ? s[3] : 255;
        }
    }
    return M3G_OK;
}

/* The background image over the viewport. The composition is cached in a
 * texture slot of the image and composed and uploaded again only when the
 * image's pixels (its version) or anything else it depends on changed:
 * a still background costs one textured quad a frame. */
static m3g_status draw_background_image(m3g_graphics3d *g, const m3g_background *b)
{
    m3g_texture_slot *slot;
    int x0, y0, x1, y1;
    m3g_status st;
    visible_rect(g, &x0, &y0, &x1, &y1); /* only the part that is drawn */
    if (x1 <= x0 || y1 <= y0 || b->crop_width <= 0 || b->crop_height <= 0)
        return M3G_OK;
    {
        const int key[M3G_BACKGROUND_KEY] = {
            b->crop_x, b->crop_y, b->crop_width, b->crop_height, b->mode_x, b->mode_y,
            (int)b->color, g->viewport[0] - g->surface_x, g->viewport[1] - g->surface_y,
            g->viewport[2], g->viewport[3], x0, y0, x1, y1};
        slot = find_slot(g, b->image, M3G_SLOT_BACKGROUND);
        if (!slot) {
            st = new_slot(g, b->image, M3G_SLOT_BACKGROUND, &slot);
            if (st != M3G_OK)
                return st;
        }
        begin_2d(g);
        m3g_gls_bind_texture(g, 0, slot->name);
        if (slot->version != b->image->version || memcmp(slot->key, key, sizeof key) != 0) {
            st = compose_background(g, b, x0, y0, x1, y1);
            if (st == M3G_OK) {
                upload_pixels(g, &slot->params, g->pixels, x1 - x0, y1 - y0);
                st = m3g_gls_check_error(g);
            }
            if (st != M3G_OK) {
                slot->version = b->image->version - 1; /* not uploaded */
                m3g_gl_set_viewport(g);
                return st;
            }
            slot->version = b->image->version;
            memcpy(slot->key, key, sizeof key);
            slot->width = pot(x1 - x0);
            slot->height = pot(y1 - y0);
        }
    }
    draw_pixels_quad(g, x0, y0, x1 - x0, y1 - y0);
    m3g_gl_set_viewport(g);
    return M3G_OK;
}

m3g_status m3g_gl_clear(m3g_graphics3d *g, m3g_background *b)
{
    GLbitfield mask = 0;
    GLfloat c[4] = {0, 0, 0, 0};
    m3g_status st = M3G_OK;
    if (!b || b->color_clear) {
        if (b)
            color4(b->color, 1.0f, c);
        m3g_gls_clear_color(g, c);
        mask |= GL_COLOR_BUFFER_BIT;
    }
    if (g->depth_enabled && (!b || b->depth_clear)) {
        m3g_gls_clear_depth(g, 1.0f);
        mask |= GL_DEPTH_BUFFER_BIT;
    }
    m3g_gls_color_mask(g, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    m3g_gls_depth_mask(g, GL_TRUE);
    /* the scissor box is the viewport (set when the call entered) */
    if (mask)
        g->gl.glClear(mask);
    if (b && b->color_clear && b->image)
        st = draw_background_image(g, b);
    return st;
}

/* --- textures ---------------------------------------------------------------------- */

static GLenum image_format(int format)
{
    switch (format) {
    case M3G_IMAGE2D_ALPHA: return GL_ALPHA;
    case M3G_LUMINANCE: return GL_LUMINANCE;
    case M3G_LUMINANCE_ALPHA: return GL_LUMINANCE_ALPHA;
    case M3G_RGB: return GL_RGB;
    default: return GL_RGBA;
    }
}

/* Binds the GL texture holding `img` on `unit` (active after), uploaded
 * (again) when its pixels changed; its slot into *out. The slot keeps a
 * reference, so the address cannot be reused meanwhile. */
static m3g_status texture_for(m3g_graphics3d *g, int unit, m3g_image2d *img,
                              m3g_texture_slot **out)
{
    const m3g_gl *gl = &g->gl;
    m3g_texture_slot *slot = find_slot(g, img, M3G_SLOT_IMAGE);
    GLenum fmt = image_format(img->format);
    if (!slot) {
        m3g_status st = new_slot(g, img, M3G_SLOT_IMAGE, &slot);
        if (st != M3G_OK)
            return st;
    }
    m3g_gls_bind_texture(g, unit, slot->name);
    if (slot->version != img->version) {
        /* Texture2D images are powers of two already; a sprite's image may
         * not be (ES 1.1 has no NPOT textures): it goes in the corner of
         * power-of-two storage, without mipmaps (sprites use none). */
        slot->width = pot(img->width);
        slot->height = pot(img->height);
        if (slot->width == img->width && slot->height == img->height) {
            m3g_gls_tex_parameter(g, &slot->params, M3G_TEXPARAM_GENERATE_MIPMAP, GL_TRUE);
            gl->glTexImage2D(GL_TEXTURE_2D, 0, (GLint)fmt, img->width, img->height, 0, fmt,
                             GL_UNSIGNED_BYTE, img->pixels);
        } else {
            m3g_gls_tex_parameter(g, &slot->params, M3G_TEXPARAM_GENERATE_MIPMAP, GL_FALSE);
            gl->glTexImage2D(GL_TEXTURE_2D, 0, (GLint)fmt, slot->width, slot->height, 0, fmt,
                             GL_UNSIGNED_BYTE, NULL);
            gl->glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, img->width, img->height, fmt,
                                GL_UNSIGNED_BYTE, img->pixels);
        }
        if (m3g_gls_check_error(g) != M3G_OK)
            return M3G_NO_MEMORY;
        slot->version = img->version;
    }
    *out = slot;
    return M3G_OK;
}

void m3g_gl_release_textures(m3g_graphics3d *g, int which)
{
    int i = 0;
    while (i < g->texture_count) {
        m3g_texture_slot *s = &g->textures[i];
        if (which != M3G_TEXTURES_UNUSED ||
            m3g_object_get_ref_count((m3g_object *)s->image) == 1) {
            if (which != M3G_TEXTURES_FORGET) {
                g->gl.glDeleteTextures(1, &s->name);
                /* GL unbound it; a later glGenTextures may give the name to
                 * another image, which the shadow must not take as bound */
                m3g_gls_texture_deleted(g, s->name);
            }
            m3g_object_unref((m3g_object *)s->image);
            *s = g->textures[--g->texture_count];
        } else {
            i++;
        }
    }
}

static GLenum texture_function(int blending)
{
    switch (blending) {
    case M3G_FUNC_ADD: return GL_ADD;
    case M3G_FUNC_BLEND: return GL_BLEND;
    case M3G_FUNC_DECAL: return GL_DECAL;
    case M3G_FUNC_REPLACE: return GL_REPLACE;
    default: return GL_MODULATE;
    }
}

/* The minification filter of t. An RGB or RGBA image made from a palette
 * is drawn from its base level whatever the level filter: the spec lead's
 * core keeps such images paletted and has no mipmap generation for them
 * (its texture binding forces FILTER_BASE_LEVEL), so files made for it,
 * e.g. viewer_teapot.m3g (a 16-colour texture, level filter NEAREST), are
 * drawn sharp there. The image filter still applies. */
static GLint min_filter(const m3g_texture2d *t)
{
    int lin = t->image_filter == M3G_FILTER_LINEAR;
    switch (t->image->is_paletted ? M3G_FILTER_BASE_LEVEL : t->level_filter) {
    case M3G_FILTER_LINEAR: return lin ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
    case M3G_FILTER_NEAREST: return lin ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
    default: return lin ? GL_LINEAR : GL_NEAREST;
    }
}

/* Unit u: the texture of the appearance with its coordinates, or off. */
static m3g_status set_texture_unit(m3g_graphics3d *g, int u, const m3g_texture2d *t,
                                   const float *coords, int comps)
{
    if (t && coords) {
        GLfloat blend[4];
        m3g_transform m;
        m3g_texture_slot *slot;
        m3g_status st = texture_for(g, u, t->image, &slot);
        if (st != M3G_OK)
            return st;
        m3g_gls_tex_parameter(g, &slot->params, M3G_TEXPARAM_MIN_FILTER, min_filter(t));
        m3g_gls_tex_parameter(g, &slot->params, M3G_TEXPARAM_MAG_FILTER,
                              t->image_filter == M3G_FILTER_LINEAR ? GL_LINEAR : GL_NEAREST);
        m3g_gls_tex_parameter(g, &slot->params, M3G_TEXPARAM_WRAP_S,
                              t->wrap_s == M3G_WRAP_CLAMP ? GL_CLAMP_TO_EDGE : GL_REPEAT);
        m3g_gls_tex_parameter(g, &slot->params, M3G_TEXPARAM_WRAP_T,
                              t->wrap_t == M3G_WRAP_CLAMP ? GL_CLAMP_TO_EDGE : GL_REPEAT);
        m3g_gls_tex_env_mode(g, u, (GLint)texture_function(t->blending));
        color4(t->blend_color | 0xFF000000u, 1.0f, blend);
        m3g_gls_tex_env_color(g, u, blend);
        /* the Texture2D's own transform maps the coordinates (spec) */
        m3g_transformable_composite(&t->transformable, &m);
        m3g_gls_matrix(g, GL_TEXTURE, u, m.m);
        m3g_gls_texture_2d(g, u, 1);
        m3g_gls_array(g, M3G_ARRAY_TEXCOORD0 + u, 1);
        m3g_gls_pointer(g, M3G_ARRAY_TEXCOORD0 + u, comps, coords);
    } else {
        m3g_gls_texture_2d(g, u, 0);
        m3g_gls_array(g, M3G_ARRAY_TEXCOORD0 + u, 0);
    }
    return M3G_OK;
}

/* --- appearance ---------------------------------------------------------------------- */

static void set_compositing(m3g_graphics3d *g, const m3g_compositing_mode *cm)
{
    int blending = cm ? cm->blending : M3G_REPLACE;
    float threshold = cm ? cm->alpha_threshold : 0.0f;
    int depth_test = cm ? cm->depth_test : 1, depth_write = cm ? cm->depth_write : 1;
    int color_write = cm ? cm->color_write : 1, alpha_write = cm ? cm->alpha_write : 1;
    switch (blending) {
    case M3G_COMPOSITING_MODE_ALPHA:
        m3g_gls_enable(g, M3G_CAP_BLEND, 1);
        m3g_gls_blend_func(g, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        break;
    case M3G_ALPHA_ADD:
        m3g_gls_enable(g, M3G_CAP_BLEND, 1);
        m3g_gls_blend_func(g, GL_SRC_ALPHA, GL_ONE);
        break;
    case M3G_MODULATE:
        m3g_gls_enable(g, M3G_CAP_BLEND, 1);
        m3g_gls_blend_func(g, GL_DST_COLOR, GL_ZERO);
        break;
    case M3G_MODULATE_X2:
        m3g_gls_enable(g, M3G_CAP_BLEND, 1);
        m3g_gls_blend_func(g, GL_DST_COLOR, GL_SRC_COLOR);
        break;
    default:
        m3g_gls_enable(g, M3G_CAP_BLEND, 0);
        break;
    }
    if (threshold > 0.0f) {
        m3g_gls_enable(g, M3G_CAP_ALPHA_TEST, 1);
        m3g_gls_alpha_func(g, GL_GEQUAL, threshold);
    } else {
        m3g_gls_enable(g, M3G_CAP_ALPHA_TEST, 0);
    }
    if (g->depth_enabled) {
        /* a disabled depth test still writes depth in M3G: GL_ALWAYS */
        m3g_gls_enable(g, M3G_CAP_DEPTH_TEST, 1);
        m3g_gls_depth_func(g, depth_test ? GL_LEQUAL : GL_ALWAYS);
        m3g_gls_depth_mask(g, depth_write ? GL_TRUE : GL_FALSE);
    } else {
        m3g_gls_enable(g, M3G_CAP_DEPTH_TEST, 0);
        m3g_gls_depth_mask(g, GL_FALSE);
    }
    if (cm && (cm->depth_offset_factor != 0.0f || cm->depth_offset_units != 0.0f)) {
        m3g_gls_enable(g, M3G_CAP_POLYGON_OFFSET_FILL, 1);
        m3g_gls_polygon_offset(g, cm->depth_offset_factor, cm->depth_offset_units);
    } else {
        m3g_gls_enable(g, M3G_CAP_POLYGON_OFFSET_FILL, 0);
    }
    m3g_gls_color_mask(g, (GLboolean)color_write, (GLboolean)color_write,
                       (GLboolean)color_write, (GLboolean)alpha_write);
}

static void set_polygon_mode(m3g_graphics3d *g, const m3g_polygon_mode *pm)
{
    int culling = pm ? pm->culling : M3G_CULL_BACK;
    if (culling == M3G_CULL_NONE) {
        m3g_gls_enable(g, M3G_CAP_CULL_FACE, 0);
    } else {
        m3g_gls_enable(g, M3G_CAP_CULL_FACE, 1);
        m3g_gls_cull_face(g, culling == M3G_CULL_FRONT ? GL_FRONT : GL_BACK);
    }
    m3g_gls_front_face(g, pm && pm->winding == M3G_WINDING_CW ? GL_CW : GL_CCW);
    m3g_gls_shade_model(g, pm && pm->shading == M3G_SHADE_FLAT ? GL_FLAT : GL_SMOOTH);
    m3g_gls_light_model_two_side(g, pm && pm->two_sided_lighting ? 1.0f : 0.0f);
    m3g_gls_perspective_hint(g, !pm || pm->perspective_correction ? GL_NICEST : GL_FASTEST);
}

static void set_fog(m3g_graphics3d *g, const m3g_fog *f)
{
    GLfloat c[4];
    if (!f) {
        m3g_gls_enable(g, M3G_CAP_FOG, 0);
        return;
    }
    m3g_gls_enable(g, M3G_CAP_FOG, 1);
    color4(f->color | 0xFF000000u, 1.0f, c);
    m3g_gls_fog_color(g, c);
    if (f->mode == M3G_FOG_LINEAR) {
        m3g_gls_fog(g, GL_FOG_MODE, (GLfloat)GL_LINEAR);
        m3g_gls_fog(g, GL_FOG_START, f->near_distance);
        m3g_gls_fog(g, GL_FOG_END, f->far_distance);
    } else {
        m3g_gls_fog(g, GL_FOG_MODE, (GLfloat)GL_EXP);
        m3g_gls_fog(g, GL_FOG_DENSITY, f->density);
    }
}

/* Lights: the first M3G_MAX_LIGHTS whose scope meets the mesh's. Positions
 * are given in world space through the view matrix. */
static void set_lights(m3g_graphics3d *g, const m3g_render_view *view, int32_t scope)
{
    static const GLfloat black[4] = {0, 0, 0, 1};
    static const GLfloat origin[4] = {0, 0, 0, 1};
    static const GLfloat backward[4] = {0, 0, 1, 0}; /* towards a light shining down -Z */
    static const GLfloat forward[3] = {0, 0, -1};
    int used = 0, i;
    for (i = 0; i < view->light_count && used < M3G_MAX_LIGHTS; i++) {
        const m3g_light *l = view->lights[i].light;
        int id = used;
        GLfloat c[4];
        m3g_transform m = view->view;
        if (!l || (l->node.scope & scope) == 0)
            continue;
        used++;
        m3g_transform_post_multiply(&m, &view->lights[i].transform);
        color4(l->color | 0xFF000000u, 1.0f, c);
        c[0] *= l->intensity;
        c[1] *= l->intensity;
        c[2] *= l->intensity;
        m3g_gls_enable(g, M3G_CAP_LIGHT0 + id, 1);
        if (l->mode == M3G_LIGHT_AMBIENT) {
            m3g_gls_light_color(g, id, GL_AMBIENT, c);
            m3g_gls_light_color(g, id, GL_DIFFUSE, black);
            m3g_gls_light_color(g, id, GL_SPECULAR, black);
        } else {
            m3g_gls_light_color(g, id, GL_AMBIENT, black);
            m3g_gls_light_color(g, id, GL_DIFFUSE, c);
            m3g_gls_light_color(g, id, GL_SPECULAR, c);
        }
        m3g_gls_light_placement(g, id, m.m, l->mode == M3G_DIRECTIONAL ? backward : origin,
                                forward);
        m3g_gls_light_param(g, id, GL_SPOT_CUTOFF, l->mode == M3G_SPOT ? l->spot_angle : 180.0f);
        m3g_gls_light_param(g, id, GL_SPOT_EXPONENT,
                            l->mode == M3G_SPOT ? l->spot_exponent : 0.0f);
        if (l->mode == M3G_OMNI || l->mode == M3G_SPOT) {
            m3g_gls_light_param(g, id, GL_CONSTANT_ATTENUATION, l->attenuation[0]);
            m3g_gls_light_param(g, id, GL_LINEAR_ATTENUATION, l->attenuation[1]);
            m3g_gls_light_param(g, id, GL_QUADRATIC_ATTENUATION, l->attenuation[2]);
        } else {
            m3g_gls_light_param(g, id, GL_CONSTANT_ATTENUATION, 1.0f);
            m3g_gls_light_param(g, id, GL_LINEAR_ATTENUATION, 0.0f);
            m3g_gls_light_param(g, id, GL_QUADRATIC_ATTENUATION, 0.0f);
        }
    }
    for (i = used; i < M3G_MAX_LIGHTS; i++)
        m3g_gls_enable(g, M3G_CAP_LIGHT0 + i, 0);
}

/* With vertex colour tracking, ambient and diffuse follow the colour (ES
 * 1.1's COLOR_MATERIAL), given after this: they are not set here. Without
 * it COLOR_MATERIAL goes off first, so that the colours set are the ones
 * GL keeps. */
static void set_material(m3g_graphics3d *g, const m3g_material *m, float alpha)
{
    GLfloat c[4];
    if (m->vertex_color_tracking) {
        m3g_gls_enable(g, M3G_CAP_COLOR_MATERIAL, 1);
    } else {
        m3g_gls_enable(g, M3G_CAP_COLOR_MATERIAL, 0);
        color4(m->ambient | 0xFF000000u, 1.0f, c);
        m3g_gls_material_color(g, GL_AMBIENT, c);
        color4(m->diffuse, alpha, c);
        m3g_gls_material_color(g, GL_DIFFUSE, c);
    }
    color4(m->emissive | 0xFF000000u, 1.0f, c);
    m3g_gls_material_color(g, GL_EMISSION, c);
    color4(m->specular | 0xFF000000u, 1.0f, c);
    m3g_gls_material_color(g, GL_SPECULAR, c);
    m3g_gls_material_shininess(g, m->shininess);
}

/* --- drawing -------------------------------------------------------------------------- */

/* One draw call per submesh: a single strip as it is, several as the index
 * buffer's cached joined strip or triangle list (the same pixels, see
 * m3g_index_buffer_draw_list). Without memory for the list, strip by strip:
 * slower, never wrong. */
static void draw_strips(m3g_graphics3d *g, m3g_index_buffer *ib)
{
    m3g_draw_list list;
    int s, offset;
    if (ib->strip_count > 1 && m3g_index_buffer_draw_list(ib, &list) == M3G_OK) {
        m3g_gls_draw_elements(g, list.strip ? GL_TRIANGLE_STRIP : GL_TRIANGLES, list.count,
                              list.indices);
        return;
    }
    for (s = 0, offset = 0; s < ib->strip_count; offset += ib->strip_lengths[s++]) {
        if (ib->indices)
            m3g_gls_draw_elements(g, GL_TRIANGLE_STRIP, ib->strip_lengths[s],
                                  ib->indices + offset);
        else
            m3g_gls_draw_arrays(g, GL_TRIANGLE_STRIP, ib->first_index + offset,
                                ib->strip_lengths[s]);
    }
}

m3g_status m3g_gl_draw_submesh(m3g_graphics3d *g, const m3g_render_view *view,
                               const m3g_mesh_vertices *v, m3g_index_buffer *ib, const m3g_appearance *ap,
                               const m3g_transform *model, float alpha, int32_t scope)
{
    m3g_transform mv;
    m3g_status st;
    int u;

    if (!v->positions)
        return M3G_INVALID_OPERATION; /* nothing to draw with */
    if (ib->strip_index_count > 0 && ib->max_index >= v->vertex_count)
        return M3G_INVALID_OPERATION;

    set_compositing(g, ap->compositing_mode);
    set_polygon_mode(g, ap->polygon_mode);
    set_fog(g, ap->fog);

    m3g_gls_matrix(g, GL_PROJECTION, 0, view->projection.m);
    if (ap->material) {
        m3g_gls_enable(g, M3G_CAP_LIGHTING, 1);
        set_lights(g, view, scope);
        set_material(g, ap->material, alpha);
    } else {
        m3g_gls_enable(g, M3G_CAP_LIGHTING, 0);
        m3g_gls_enable(g, M3G_CAP_COLOR_MATERIAL, 0);
    }
    mv = view->view;
    m3g_transform_post_multiply(&mv, model);
    m3g_gls_matrix(g, GL_MODELVIEW, 0, mv.m);

    m3g_gls_pointer(g, M3G_ARRAY_VERTEX, 3, v->positions);
    if (v->normals && ap->material) {
        m3g_gls_array(g, M3G_ARRAY_NORMAL, 1);
        m3g_gls_pointer(g, M3G_ARRAY_NORMAL, 3, v->normals);
    } else {
        m3g_gls_array(g, M3G_ARRAY_NORMAL, 0);
    }
    if (v->colors) {
        const float *colors = v->colors;
        if (alpha < 1.0f) {
            /* the alpha factor scales every vertex alpha */
            int i, n = v->vertex_count;
            st = m3g_vertex_cache_reserve(&g->colors, &g->colors_cap, 4 * n);
            if (st != M3G_OK)
                return st;
            for (i = 0; i < 4 * n; i++)
                g->colors[i] = (i & 3) == 3 ? v->colors[i] * alpha : v->colors[i];
            colors = g->colors;
        }
        m3g_gls_array(g, M3G_ARRAY_COLOR, 1);
        m3g_gls_pointer(g, M3G_ARRAY_COLOR, 4, colors);
    } else {
        GLfloat c[4];
        c[0] = v->default_color[0];
        c[1] = v->default_color[1];
        c[2] = v->default_color[2];
        c[3] = v->default_color[3] * alpha;
        m3g_gls_array(g, M3G_ARRAY_COLOR, 0);
        m3g_gls_color(g, c);
    }
    for (u = 0; u < M3G_NUM_TEXTURE_UNITS; u++) {
        st = set_texture_unit(g, u, ap->textures[u], v->tex_coords[u], v->tex_coord_components[u]);
        if (st != M3G_OK)
            return st;
    }

    draw_strips(g, ib);
    return m3g_gls_check_error(g);
}

/* --- sprites ---------------------------------------------------------------------------- */

static void mat_vec4(const m3g_transform *t, const float v[4], float out[4])
{
    int r;
    for (r = 0; r < 4; r++)
        out[r] = t->m[r] * v[0] + t->m[4 + r] * v[1] + t->m[8 + r] * v[2] + t->m[12 + r] * v[3];
}

/*
 * A Sprite3D: a screen-aligned quad centred on its projected origin, drawn
 * from clip-space corners with identity matrices. Scaled: one local unit
 * wide and high (its axes' lengths in eye space), so it shrinks with
 * distance; unscaled: the crop rectangle's size in pixels. Only the part of
 * the crop rectangle inside the image is drawn; negative sizes mirror.
 */
static m3g_status draw_sprite(m3g_graphics3d *g, const m3g_render_view *view,
                              const m3g_render_item *item)
{
    static const GLfloat white[3] = {1, 1, 1};
    const m3g_sprite3d *sp = (const m3g_sprite3d *)item->node;
    const m3g_image2d *img = (const m3g_image2d *)sp->image;
    const m3g_appearance *ap = item->appearance;
    static const float o4[4] = {0, 0, 0, 1}, x4[4] = {1, 0, 0, 0}, y4[4] = {0, 1, 0, 0};
    float eye[4], ex[4], ey[4], clip[4], corners[16], tex[8];
    float half_w, half_h; /* in eye units (scaled) or NDC (unscaled) */
    /* the crop rectangle, normalised, and its part inside the image */
    int cx = sp->crop[0], cy = sp->crop[1], cw = sp->crop[2], ch = sp->crop[3];
    int x0 = cx, x1 = cx + (cw >= 0 ? cw : -cw); /* as picking: |size| from the corner */
    int y0 = cy, y1 = cy + (ch >= 0 ? ch : -ch);
    int ix0 = x0 < 0 ? 0 : x0, ix1 = x1 > img->width ? img->width : x1;
    int iy0 = y0 < 0 ? 0 : y0, iy1 = y1 > img->height ? img->height : y1;
    float fx0, fx1, fy0, fy1; /* the visible part as fractions of the quad, left to right, top down */
    m3g_transform mv = view->view;
    m3g_texture_slot *slot;
    GLfloat color[4];
    m3g_status st;
    int i;

    if (ix1 <= ix0 || iy1 <= iy0)
        return M3G_OK; /* crop and image do not overlap: nothing is drawn */
    fx0 = (float)(ix0 - x0) / (float)(x1 - x0);
    fx1 = (float)(ix1 - x0) / (float)(x1 - x0);
    fy0 = (float)(iy0 - y0) / (float)(y1 - y0);
    fy1 = (float)(iy1 - y0) / (float)(y1 - y0);
    if (cw < 0) {
        float t = 1.0f - fx0;
        fx0 = 1.0f - fx1;
        fx1 = t;
    }
    if (ch < 0) {
        float t = 1.0f - fy0;
        fy0 = 1.0f - fy1;
        fy1 = t;
    }

    m3g_transform_post_multiply(&mv, &item->model);
    mat_vec4(&mv, o4, eye);
    {
        /* corner k: (left|right, top|bottom) of the visible part */
        float fx[2] = {fx0, fx1}, fy[2] = {fy0, fy1};
        int k;
        if (sp->scaled) {
            mat_vec4(&mv, x4, ex);
            mat_vec4(&mv, y4, ey);
            half_w = 0.5f * sqrtf(ex[0] * ex[0] + ex[1] * ex[1] + ex[2] * ex[2]);
            half_h = 0.5f * sqrtf(ey[0] * ey[0] + ey[1] * ey[1] + ey[2] * ey[2]);
            for (k = 0; k < 4; k++) {
                float p[4];
                p[0] = eye[0] + half_w * (2.0f * fx[k & 1] - 1.0f);
                p[1] = eye[1] - half_h * (2.0f * fy[k >> 1] - 1.0f);
                p[2] = eye[2];
                p[3] = eye[3];
                mat_vec4(&view->projection, p, corners + 4 * k);
            }
        } else {
            mat_vec4(&view->projection, eye, clip);
            /* NDC spans 2 over the viewport's pixels */
            half_w = (float)(x1 - x0) / (float)g->viewport[2];
            half_h = (float)(y1 - y0) / (float)g->viewport[3];
            for (k = 0; k < 4; k++) {
                float *c = corners + 4 * k;
                c[0] = clip[0] + clip[3] * half_w * (2.0f * fx[k & 1] - 1.0f);
                c[1] = clip[1] - clip[3] * half_h * (2.0f * fy[k >> 1] - 1.0f);
                c[2] = clip[2];
                c[3] = clip[3];
            }
        }
        if (eye[2] >= 0.0f && !sp->scaled)
            return M3G_OK; /* behind the camera */
        for (k = 0; k < 4; k++) {
            /* texture space: the visible image rectangle, mirrored as the crop */
            float s = (float)ix0 + (float)(ix1 - ix0) * (float)(k & 1);
            float t = (float)iy0 + (float)(iy1 - iy0) * (float)(k >> 1);
            if (cw < 0)
                s = (float)(ix0 + ix1) - s;
            if (ch < 0)
                t = (float)(iy0 + iy1) - t;
            tex[2 * k] = s;
            tex[2 * k + 1] = t;
        }
    }

    set_compositing(g, ap->compositing_mode);
    set_fog(g, ap->fog);
    m3g_gls_enable(g, M3G_CAP_CULL_FACE, 0);
    m3g_gls_enable(g, M3G_CAP_LIGHTING, 0);
    m3g_gls_enable(g, M3G_CAP_COLOR_MATERIAL, 0);
    m3g_gls_array(g, M3G_ARRAY_NORMAL, 0);
    m3g_gls_array(g, M3G_ARRAY_COLOR, 0);
    memcpy(color, white, sizeof white);
    color[3] = item->alpha;
    m3g_gls_color(g, color);
    m3g_gls_matrix(g, GL_PROJECTION, 0, NULL);
    m3g_gls_matrix(g, GL_MODELVIEW, 0, NULL);
    single_texture_unit(g);
    st = texture_for(g, 0, (m3g_image2d *)img, &slot);
    if (st != M3G_OK)
        return st;
    for (i = 0; i < 4; i++) {
        /* texel units -> the power-of-two storage's coordinates */
        tex[2 * i] /= (float)slot->width;
        tex[2 * i + 1] /= (float)slot->height;
    }
    nearest_clamped(g, &slot->params);
    m3g_gls_tex_env_mode(g, 0, GL_MODULATE);
    m3g_gls_matrix(g, GL_TEXTURE, 0, NULL);
    m3g_gls_texture_2d(g, 0, 1);
    m3g_gls_array(g, M3G_ARRAY_TEXCOORD0, 1);
    m3g_gls_pointer(g, M3G_ARRAY_TEXCOORD0, 2, tex);
    m3g_gls_pointer(g, M3G_ARRAY_VERTEX, 4, corners);
    m3g_gls_draw_arrays(g, GL_TRIANGLE_STRIP, 0, 4);
    return m3g_gls_check_error(g);
}

m3g_status m3g_gl_draw_item(m3g_graphics3d *g, const m3g_render_view *view,
                            const m3g_render_item *item)
{
    m3g_mesh *m;
    if (item->submesh < 0)
        return draw_sprite(g, view, item);
    m = (m3g_mesh *)item->node;
    return m3g_gl_draw_submesh(g, view, &g->frame_vertices[item->vertices],
                               m->submeshes[item->submesh], item->appearance, &item->model,
                               item->alpha, item->node->scope);
}
