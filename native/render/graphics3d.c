/* graphics3d.c - Graphics3D: targets, viewport, camera and lights, and the
 * three render calls (spec semantics 7). */
#include "render_internal.h"

#define M3G_HINT_MASK (M3G_ANTIALIAS | M3G_DITHER | M3G_TRUE_COLOR | M3G_OVERWRITE)

/* Built-in backends, in the order M3G_BACKEND_DEFAULT tries them: EGL
 * (Mesa's surfaceless platform on a desktop, the device's EGL), then OSMesa. */
static const m3g_backend_ops *const backends[] = {
#ifdef M3G_HAVE_EGL
    &m3g_backend_egl,
#endif
#ifdef M3G_HAVE_OSMESA
    &m3g_backend_osmesa,
#endif
    NULL};

static const m3g_backend_ops *find_backend(m3g_backend id)
{
    int i;
    for (i = 0; backends[i]; i++)
        if (backends[i]->id == id)
            return backends[i];
    return NULL;
}

int m3g_backend_is_built(m3g_backend backend)
{
    return find_backend(backend) != NULL;
}

/* Opens backend ops into g (a fresh context): its library, its context and
 * the GL entry points. On failure g has no backend open and `reason` says
 * why. */
static m3g_status open_backend(m3g_graphics3d *g, const m3g_backend_ops *ops, char *reason,
                               size_t reason_size)
{
    const char *missing = NULL;
    m3g_status st = ops->open(&g->backend_state, reason, reason_size);
    if (st != M3G_OK)
        return st;
    g->backend = ops;
    st = m3g_gl_load(&g->gl, ops->lookup, g->backend_state, &missing);
    if (st != M3G_OK) {
        m3g_backend_reason(reason, reason_size, "the driver has no %s", missing);
        ops->close(g->backend_state);
        g->backend_state = NULL;
    }
    return st;
}

m3g_status m3g_graphics3d_create(m3g_backend backend, m3g_graphics3d **out)
{
    return m3g_graphics3d_create_reason(backend, out, NULL, 0);
}

m3g_status m3g_graphics3d_create_reason(m3g_backend backend, m3g_graphics3d **out, char *reason,
                                        size_t reason_size)
{
    m3g_graphics3d *g;
    m3g_status st = M3G_INVALID_OPERATION;
    size_t used = 0;
    int i;
    m3g_backend_reason(reason, reason_size, "%s", "");
    if (!out)
        return M3G_NULL_POINTER;
    *out = NULL;
    if (backend != M3G_BACKEND_DEFAULT && backend != M3G_BACKEND_OSMESA &&
        backend != M3G_BACKEND_EGL)
        return M3G_INVALID_VALUE;
    if (backend != M3G_BACKEND_DEFAULT && !find_backend(backend)) {
        m3g_backend_reason(reason, reason_size, "the %s backend is not built into this library",
                   m3g_backend_name(backend));
        return M3G_INVALID_OPERATION;
    }
    g = (m3g_graphics3d *)m3g_alloc(sizeof *g);
    if (!g)
        return M3G_NO_MEMORY;
    g->depth_near = 0.0f;
    g->depth_far = 1.0f;
    g->viewport[2] = g->viewport[3] = 1;
    m3g_transform_set_identity(&g->camera_transform);
    /* DEFAULT: the first built-in backend that starts; each one that does
     * not adds "name: why" to the reason */
    for (i = 0; backends[i] && st != M3G_OK && st != M3G_NO_MEMORY; i++) {
        if (backend != M3G_BACKEND_DEFAULT && backends[i]->id != backend)
            continue;
        if (reason && used + 1 < reason_size) {
            if (backend == M3G_BACKEND_DEFAULT)
                m3g_backend_reason(reason + used, reason_size - used, "%s%s: ", used ? "; " : "",
                           backends[i]->name);
            used = strlen(reason);
            st = open_backend(g, backends[i], reason + used, reason_size - used);
            used = strlen(reason);
        } else {
            st = open_backend(g, backends[i], NULL, 0);
        }
    }
    if (st != M3G_OK) {
        m3g_free(g, sizeof *g);
        return st;
    }
    m3g_backend_reason(reason, reason_size, "%s", "");
    *out = g;
    return M3G_OK;
}

/* The GL context is current only inside a call that draws: each one makes
 * it current on the calling thread and releases it again, so a target bound
 * on one thread may be drawn and released on another. */
static m3g_status enter(m3g_graphics3d *g)
{
    m3g_status st = g->backend->begin(g->backend_state, g->clip_width, g->clip_height);
    if (st != M3G_OK)
        return st;
    /* a caller's context may have been used for anything since the last
     * call: the state shadow cannot be trusted, and all the state the
     * engine relies on is set again. A context of the engine's own (its
     * backend's, or one attach made for a caller's surface) is only ever
     * current inside these calls: its shadow stays right. */
    if (g->target_kind == M3G_TARGET_EGL) {
        if (!g->egl_own_context)
            m3g_gls_forget(g);
        m3g_gl_begin_frame(g);
    } else {
        m3g_gl_set_viewport(g); /* it may have changed since the last call */
    }
    return st;
}

static void leave(m3g_graphics3d *g)
{
    g->backend->end(g->backend_state);
}

/* Swaps the texture cache with the saved one: an EGL surface's context
 * does not share the engine's textures. */
static void swap_texture_cache(m3g_graphics3d *g)
{
    m3g_texture_slot *t = g->textures;
    int n = g->texture_count, cap = g->texture_capacity;
    g->textures = g->saved_textures;
    g->texture_count = g->saved_texture_count;
    g->texture_capacity = g->saved_texture_capacity;
    g->saved_textures = t;
    g->saved_texture_count = n;
    g->saved_texture_capacity = cap;
}

static void unbind(m3g_graphics3d *g)
{
    /* Released (or a bind failed): the next binding may draw with another
     * context (the engine's own after a caller's EGL surface, a caller's
     * after the engine's), so nothing the shadow knows outlives the
     * binding it was learnt in. */
    m3g_gls_forget(g);
    if (g->target_kind == M3G_TARGET_EGL) {
        /* release_target deleted the GL textures; destroy cannot (the
         * caller's context goes with the caller's display) */
        m3g_gl_release_textures(g, M3G_TEXTURES_FORGET);
        m3g_free_array(g->textures, (size_t)g->texture_capacity, sizeof *g->textures);
        g->textures = NULL;
        g->texture_capacity = 0;
        swap_texture_cache(g);
        g->backend->detach(g->backend_state);
    }
    m3g_object_unref((m3g_object *)g->target_image);
    g->target_image = NULL;
    g->target_pixels = NULL;
    g->target_kind = M3G_TARGET_NONE;
    g->origin_x = g->origin_y = 0;
}

void m3g_graphics3d_destroy(m3g_graphics3d *g)
{
    if (!g)
        return;
    unbind(g);
    m3g_gl_release_textures(g, M3G_TEXTURES_FORGET);
    m3g_graphics3d_set_camera(g, NULL, NULL);
    m3g_graphics3d_reset_lights(g);
    if (g->backend_state)
        g->backend->close(g->backend_state);
    m3g_free_array(g->lights, (size_t)g->light_capacity, sizeof *g->lights);
    m3g_free_array(g->items, (size_t)g->item_capacity, sizeof *g->items);
    m3g_free_array(g->world_lights, (size_t)g->world_light_capacity, sizeof *g->world_lights);
    m3g_free_array(g->frame_vertices, (size_t)g->frame_vertex_capacity,
                   sizeof *g->frame_vertices);
    m3g_free_array(g->textures, (size_t)g->texture_capacity, sizeof *g->textures);
    m3g_vertex_cache_free(&g->immediate);
    m3g_free_array(g->colors, (size_t)g->colors_cap, sizeof(float));
    m3g_free(g->readback, g->readback_size);
    m3g_free(g->pixels, g->pixels_size);
    m3g_free(g, sizeof *g);
}

m3g_backend m3g_graphics3d_get_backend(const m3g_graphics3d *g)
{
    return g->backend->id;
}

/* --- targets ------------------------------------------------------------------- */

/* 8 bits from n bits (max = 2^n - 1) and back, each rounded to nearest
 * (exact in integers: max and 255 are odd), so n -> 8 -> n is the identity. */
static uint8_t widen(unsigned c, unsigned max) { return (uint8_t)((c * 255u + max / 2u) / max); }
static unsigned narrow(unsigned c8, unsigned max) { return (c8 * max + 127u) / 255u; }

/* Pixel (tx, ty) of a pixel target as RGBA. */
static void pixel_to_rgba(const m3g_graphics3d *g, int tx, int ty, uint8_t *out)
{
    size_t i = (size_t)ty * (size_t)g->target_stride + (size_t)tx;
    if (g->target_format == M3G_PIXELS_RGB565) {
        unsigned c = ((const uint16_t *)g->target_pixels)[i];
        out[0] = widen(c >> 11, 31u);
        out[1] = widen((c >> 5) & 63u, 63u);
        out[2] = widen(c & 31u, 31u);
        out[3] = 255;
    } else {
        uint32_t c = ((const uint32_t *)g->target_pixels)[i];
        out[0] = (uint8_t)(c >> 16);
        out[1] = (uint8_t)(c >> 8);
        out[2] = (uint8_t)c;
        /* an opaque surface's top byte is not alpha */
        out[3] = g->target_alpha == M3G_ALPHA_RENDERED ? (uint8_t)(c >> 24) : 255;
    }
}

/* RGBA s into pixel (tx, ty) of a pixel target, honouring its alpha rule. */
static void rgba_to_pixel(m3g_graphics3d *g, int tx, int ty, const uint8_t *s)
{
    size_t i = (size_t)ty * (size_t)g->target_stride + (size_t)tx;
    if (g->target_format == M3G_PIXELS_RGB565) {
        ((uint16_t *)g->target_pixels)[i] =
            (uint16_t)((narrow(s[0], 31u) << 11) | (narrow(s[1], 63u) << 5) | narrow(s[2], 31u));
    } else {
        uint32_t *d = (uint32_t *)g->target_pixels + i;
        uint32_t a = g->target_alpha == M3G_ALPHA_RENDERED ? (uint32_t)s[3] << 24
                     : g->target_alpha == M3G_ALPHA_OPAQUE ? 0xFF000000u
                                                           : *d & 0xFF000000u;
        *d = a | ((uint32_t)s[0] << 16) | ((uint32_t)s[1] << 8) | (uint32_t)s[2];
    }
}

/* The target's pixels inside the clip rectangle as RGBA rows, top down. */
static void target_to_rgba(const m3g_graphics3d *g, uint8_t *out)
{
    int x, y;
    for (y = 0; y < g->clip_height; y++) {
        for (x = 0; x < g->clip_width; x++, out += 4) {
            int tx = g->clip_x + x, ty = g->clip_y + y;
            if (g->target_kind == M3G_TARGET_IMAGE) {
                const m3g_image2d *img = g->target_image;
                const uint8_t *s = img->pixels + ((size_t)ty * (size_t)img->width + (size_t)tx) *
                                                     (size_t)img->bpp;
                out[0] = s[0];
                out[1] = s[1];
                out[2] = s[2];
                out[3] = img->format == M3G_RGBA ? s[3] : 255;
            } else {
                pixel_to_rgba(g, tx, ty, out);
            }
        }
    }
}

/* g->readback (GL rows, bottom up) into the target. An RGB Image2D keeps
 * only the colour: like any target without alpha it never takes GL's. */
static void rgba_to_target(m3g_graphics3d *g)
{
    int x, y;
    for (y = 0; y < g->clip_height; y++) {
        const uint8_t *s = g->readback + (size_t)(g->clip_height - 1 - y) * (size_t)g->clip_width * 4;
        int ty = g->clip_y + y;
        for (x = 0; x < g->clip_width; x++, s += 4) {
            int tx = g->clip_x + x;
            if (g->target_kind == M3G_TARGET_IMAGE) {
                m3g_image2d *img = g->target_image;
                uint8_t *d = img->pixels + ((size_t)ty * (size_t)img->width + (size_t)tx) *
                                               (size_t)img->bpp;
                d[0] = s[0];
                d[1] = s[1];
                d[2] = s[2];
                if (img->format == M3G_RGBA)
                    d[3] = s[3];
            } else {
                rgba_to_pixel(g, tx, ty, s);
            }
        }
    }
    if (g->target_kind == M3G_TARGET_IMAGE)
        g->target_image->version++;
}

/* An empty clip: the target is bound but nothing is read, drawn or written. */
static int draws_nothing(const m3g_graphics3d *g)
{
    return g->clip_width == 0 || g->clip_height == 0;
}

/* The common part of every bind, once the target fields are set. */
static m3g_status bind(m3g_graphics3d *g, int depth_buffer, int hints)
{
    size_t bytes = (size_t)g->clip_width * (size_t)g->clip_height * 4;
    int direct = g->target_kind == M3G_TARGET_EGL; /* no copy in or out */
    m3g_status st = M3G_OK;
    uint8_t *p = NULL;
    if (!direct) {
        g->surface_x = g->clip_x;
        g->surface_y = g->clip_y;
        g->surface_width = g->clip_width;
        g->surface_height = g->clip_height;
    }
    g->depth_enabled = depth_buffer != 0;
    g->hints = hints;
    g->depth_near = 0.0f;
    g->depth_far = 1.0f;
    g->viewport[0] = g->clip_x;
    g->viewport[1] = g->clip_y;
    g->viewport[2] = g->clip_width;
    g->viewport[3] = g->clip_height;
    if (draws_nothing(g))
        return M3G_OK;
    if (!direct) {
        p = (uint8_t *)m3g_scratch_reserve(g->readback, &g->readback_size, bytes);
        if (p)
            g->readback = p;
    }
    if (p && !(hints & M3G_OVERWRITE)) {
        p = (uint8_t *)m3g_scratch_reserve(g->pixels, &g->pixels_size, bytes);
        if (p)
            g->pixels = p;
    }
    /* A new binding: the context may be a caller's that was drawn with
     * since (an EGL surface's), another one than last time, or the engine's
     * own re-created surface; whatever the shadow knew is forgotten and
     * begin_frame sets everything the engine relies on. */
    m3g_gls_forget(g);
    st = p || direct ? enter(g) : M3G_NO_MEMORY;
    if (st != M3G_OK) {
        unbind(g);
        return st;
    }
    m3g_gl_begin_frame(g);
    /* the depth buffer starts at "far"; the colour starts as the target */
    m3g_gl_clear_depth(g);
    if (!direct && !(hints & M3G_OVERWRITE)) {
        target_to_rgba(g, g->pixels);
        st = m3g_gl_draw_pixels(g, g->pixels, 0, 0, g->clip_width, g->clip_height);
    }
    leave(g);
    if (st != M3G_OK)
        unbind(g);
    return st;
}

m3g_status m3g_graphics3d_bind_image(m3g_graphics3d *g, m3g_image2d *image, int depth_buffer,
                                     int hints)
{
    return m3g_graphics3d_bind_image_ex(g, image, depth_buffer, hints, NULL);
}

m3g_status m3g_graphics3d_bind_image_ex(m3g_graphics3d *g, m3g_image2d *image, int depth_buffer,
                                        int hints, m3g_reason *why)
{
    m3g_status st;
    m3g_why_clear(why);
    if (!image)
        return m3g_fail(why, M3G_REASON_TARGET_NULL);
    if (g->target_kind != M3G_TARGET_NONE)
        return m3g_fail(why, M3G_REASON_TARGET_BOUND);
    if (!m3g_as_image2d((m3g_object *)image))
        return m3g_fail(why, M3G_REASON_TARGET_NOT_IMAGE);
    if (hints & ~M3G_HINT_MASK)
        return m3g_fail(why, M3G_REASON_TARGET_HINTS);
    if (!image->is_mutable)
        return m3g_fail(why, M3G_REASON_TARGET_IMMUTABLE);
    if (image->format != M3G_RGB && image->format != M3G_RGBA)
        return m3g_fail(why, M3G_REASON_TARGET_FORMAT);
    if (image->width > M3G_MAX_VIEWPORT_DIMENSION || image->height > M3G_MAX_VIEWPORT_DIMENSION)
        return m3g_fail(why, M3G_REASON_TARGET_TOO_LARGE);
    g->target_kind = M3G_TARGET_IMAGE;
    g->target_image = (m3g_image2d *)m3g_object_ref((m3g_object *)image);
    g->target_width = image->width;
    g->target_height = image->height;
    g->clip_x = g->clip_y = 0;
    g->clip_width = image->width;
    g->clip_height = image->height;
    st = bind(g, depth_buffer, hints);
    return st == M3G_OK ? M3G_OK : m3g_fail_status(why, st);
}

/* lo <= v <= hi */
static int64_t clamp64(int64_t v, int64_t lo, int64_t hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

/* The clip rectangle (x, y, w, h), clipped to a width x height target,
 * into g (64-bit: no overflow); an empty one keeps its clamped corner and
 * has no size. TARGET_CLIP_TOO_LARGE when it is larger than a viewport can be. */
static m3g_status set_clip(m3g_graphics3d *g, int width, int height, int x, int y, int w, int h,
                           m3g_reason *why)
{
    int64_t x0 = clamp64(x, 0, width), y0 = clamp64(y, 0, height);
    int64_t x1 = clamp64((int64_t)x + (w > 0 ? w : 0), x0, width);
    int64_t y1 = clamp64((int64_t)y + (h > 0 ? h : 0), y0, height);
    if (x1 == x0 || y1 == y0)
        x1 = x0, y1 = y0;
    if (x1 - x0 > M3G_MAX_VIEWPORT_DIMENSION || y1 - y0 > M3G_MAX_VIEWPORT_DIMENSION)
        return m3g_fail(why, M3G_REASON_TARGET_CLIP_TOO_LARGE);
    g->clip_x = (int)x0;
    g->clip_y = (int)y0;
    g->clip_width = (int)(x1 - x0);
    g->clip_height = (int)(y1 - y0);
    return M3G_OK;
}

m3g_status m3g_graphics3d_bind_pixel_target(m3g_graphics3d *g, const m3g_pixel_target *t,
                                            int depth_buffer, int hints)
{
    return m3g_graphics3d_bind_pixel_target_ex(g, t, depth_buffer, hints, NULL);
}

m3g_status m3g_graphics3d_bind_pixel_target_ex(m3g_graphics3d *g, const m3g_pixel_target *t,
                                               int depth_buffer, int hints, m3g_reason *why)
{
    m3g_status st;
    m3g_why_clear(why);
    if (!t)
        return m3g_fail(why, M3G_REASON_TARGET_NULL);
    if (!t->pixels)
        return m3g_fail(why, M3G_REASON_TARGET_PIXELS_NULL);
    if (g->target_kind != M3G_TARGET_NONE)
        return m3g_fail(why, M3G_REASON_TARGET_BOUND);
    if (hints & ~M3G_HINT_MASK)
        return m3g_fail(why, M3G_REASON_TARGET_HINTS);
    if (t->width < 1 || t->height < 1 || t->stride < t->width)
        return m3g_fail(why, M3G_REASON_TARGET_SIZE);
    if (t->format != M3G_PIXELS_ARGB8888 && t->format != M3G_PIXELS_RGB565)
        return m3g_fail(why, M3G_REASON_TARGET_PIXEL_FORMAT);
    if (t->alpha != M3G_ALPHA_RENDERED && t->alpha != M3G_ALPHA_OPAQUE &&
        t->alpha != M3G_ALPHA_KEEP)
        return m3g_fail(why, M3G_REASON_TARGET_ALPHA);
    st = set_clip(g, t->width, t->height, t->clip_x, t->clip_y, t->clip_width, t->clip_height,
                  why);
    if (st != M3G_OK)
        return st;
    g->target_kind = M3G_TARGET_PIXELS;
    g->target_pixels = t->pixels;
    g->target_format = t->format;
    g->target_alpha = t->alpha;
    g->target_width = t->width;
    g->target_height = t->height;
    g->target_stride = t->stride;
    g->origin_x = t->origin_x;
    g->origin_y = t->origin_y;
    st = bind(g, depth_buffer, hints);
    return st == M3G_OK ? M3G_OK : m3g_fail_status(why, st);
}

m3g_status m3g_graphics3d_bind_egl_surface(m3g_graphics3d *g, const m3g_egl_target *t,
                                           int depth_buffer, int hints)
{
    return m3g_graphics3d_bind_egl_surface_ex(g, t, depth_buffer, hints, NULL);
}

m3g_status m3g_graphics3d_bind_egl_surface_ex(m3g_graphics3d *g, const m3g_egl_target *t,
                                              int depth_buffer, int hints, m3g_reason *why)
{
    m3g_status st;
    m3g_why_clear(why);
    if (!t)
        return m3g_fail(why, M3G_REASON_TARGET_NULL);
    if (g->target_kind != M3G_TARGET_NONE)
        return m3g_fail(why, M3G_REASON_TARGET_BOUND);
    if (!g->backend->attach)
        return m3g_fail(why, M3G_REASON_TARGET_NO_EGL);
    if (!t->display || !t->surface)
        return m3g_fail(why, M3G_REASON_TARGET_EGL_HANDLES);
    if (hints & ~M3G_HINT_MASK)
        return m3g_fail(why, M3G_REASON_TARGET_HINTS);
    if (t->width < 1 || t->height < 1)
        return m3g_fail(why, M3G_REASON_TARGET_SIZE);
    st = set_clip(g, t->width, t->height, t->clip_x, t->clip_y, t->clip_width, t->clip_height,
                  why);
    if (st != M3G_OK)
        return st;
    st = g->backend->attach(g->backend_state, t);
    if (st != M3G_OK)
        return m3g_fail_status(why, st);
    g->target_kind = M3G_TARGET_EGL;
    g->egl_own_context = t->context == NULL;
    swap_texture_cache(g); /* an empty cache for the surface's context */
    g->target_width = t->width;
    g->target_height = t->height;
    g->origin_x = t->origin_x;
    g->origin_y = t->origin_y;
    g->surface_x = g->surface_y = 0;
    g->surface_width = t->width;
    g->surface_height = t->height;
    st = bind(g, depth_buffer, hints);
    return st == M3G_OK ? M3G_OK : m3g_fail_status(why, st);
}

m3g_status m3g_graphics3d_bind_pixels(m3g_graphics3d *g, uint32_t *pixels, int width, int height,
                                      int stride, int clip_x, int clip_y, int clip_width,
                                      int clip_height, int depth_buffer, int hints)
{
    m3g_pixel_target t;
    t.pixels = pixels;
    t.format = M3G_PIXELS_ARGB8888;
    t.alpha = M3G_ALPHA_RENDERED;
    t.width = width;
    t.height = height;
    t.stride = stride;
    t.clip_x = clip_x;
    t.clip_y = clip_y;
    t.clip_width = clip_width;
    t.clip_height = clip_height;
    t.origin_x = t.origin_y = 0;
    return m3g_graphics3d_bind_pixel_target(g, &t, depth_buffer, hints);
}

m3g_status m3g_graphics3d_release_target(m3g_graphics3d *g)
{
    m3g_status st;
    if (g->target_kind == M3G_TARGET_NONE)
        return M3G_OK;
    if (draws_nothing(g)) {
        unbind(g);
        return M3G_OK;
    }
    st = enter(g);
    if (st == M3G_OK && g->target_kind == M3G_TARGET_EGL) {
        /* the caller presents; a context of the engine's own is another
         * context than the one the caller reads or swaps with */
        m3g_gl_release_textures(g, M3G_TEXTURES_ALL);
        if (g->egl_own_context)
            g->gl.glFinish();
        else
            g->gl.glFlush();
        leave(g);
    } else if (st == M3G_OK) {
        st = m3g_gl_read_surface(g);
        if (st == M3G_OK)
            rgba_to_target(g);
        m3g_gl_release_textures(g, M3G_TEXTURES_UNUSED);
        leave(g);
    }
    unbind(g);
    return st;
}

m3g_image2d *m3g_graphics3d_get_target_image(const m3g_graphics3d *g)
{
    return g->target_image;
}

int m3g_graphics3d_has_target(const m3g_graphics3d *g)
{
    return g->target_kind != M3G_TARGET_NONE;
}

int m3g_graphics3d_is_depth_buffer_enabled(const m3g_graphics3d *g)
{
    return g->depth_enabled;
}

int m3g_graphics3d_get_hints(const m3g_graphics3d *g)
{
    return g->hints;
}

/* --- viewport and depth range ----------------------------------------------------- */

m3g_status m3g_graphics3d_set_viewport(m3g_graphics3d *g, int x, int y, int width, int height)
{
    if (width <= 0 || height <= 0 || width > M3G_MAX_VIEWPORT_DIMENSION ||
        height > M3G_MAX_VIEWPORT_DIMENSION)
        return M3G_INVALID_VALUE;
    g->viewport[0] = x + g->origin_x;
    g->viewport[1] = y + g->origin_y;
    g->viewport[2] = width;
    g->viewport[3] = height;
    return M3G_OK;
}

int m3g_graphics3d_get_viewport_x(const m3g_graphics3d *g) { return g->viewport[0] - g->origin_x; }
int m3g_graphics3d_get_viewport_y(const m3g_graphics3d *g) { return g->viewport[1] - g->origin_y; }
int m3g_graphics3d_get_viewport_width(const m3g_graphics3d *g) { return g->viewport[2]; }
int m3g_graphics3d_get_viewport_height(const m3g_graphics3d *g) { return g->viewport[3]; }

m3g_status m3g_graphics3d_set_depth_range(m3g_graphics3d *g, float near_value, float far_value)
{
    /* written so that NaN fails too */
    if (!(near_value >= 0.0f && near_value <= 1.0f && far_value >= 0.0f && far_value <= 1.0f))
        return M3G_INVALID_VALUE;
    g->depth_near = near_value;
    g->depth_far = far_value;
    return M3G_OK;
}

float m3g_graphics3d_get_depth_range_near(const m3g_graphics3d *g) { return g->depth_near; }
float m3g_graphics3d_get_depth_range_far(const m3g_graphics3d *g) { return g->depth_far; }

/* *out <- *t, or the identity for a NULL transform (the API's default). */
static void transform_or_identity(const m3g_transform *t, m3g_transform *out)
{
    if (t)
        *out = *t;
    else
        m3g_transform_set_identity(out);
}

/* --- camera and lights --------------------------------------------------------------- */

m3g_status m3g_graphics3d_set_camera(m3g_graphics3d *g, m3g_camera *camera,
                                     const m3g_transform *transform)
{
    m3g_transform t;
    if (camera && !m3g_as_camera((m3g_object *)camera))
        return M3G_INVALID_VALUE;
    transform_or_identity(transform, &t);
    if (camera) {
        m3g_transform inv = t;
        if (m3g_transform_invert(&inv) != M3G_OK)
            return M3G_ARITHMETIC;
        m3g_object_ref((m3g_object *)camera);
    }
    m3g_object_unref((m3g_object *)g->camera);
    g->camera = camera;
    g->camera_transform = t;
    return M3G_OK;
}

m3g_camera *m3g_graphics3d_get_camera(const m3g_graphics3d *g, m3g_transform *transform)
{
    if (transform && g->camera)
        *transform = g->camera_transform;
    return g->camera;
}

static void set_light_slot(m3g_render_light *slot, m3g_light *light, const m3g_transform *t)
{
    m3g_object_ref((m3g_object *)light);
    m3g_object_unref((m3g_object *)slot->light);
    slot->light = light;
    transform_or_identity(t, &slot->transform);
}

m3g_status m3g_graphics3d_add_light(m3g_graphics3d *g, m3g_light *light,
                                    const m3g_transform *transform, int *index)
{
    m3g_render_light *lights;
    if (!light)
        return M3G_NULL_POINTER;
    if (!m3g_as_light((m3g_object *)light))
        return M3G_INVALID_VALUE;
    lights = (m3g_render_light *)m3g_array_grow(g->lights, &g->light_capacity, g->light_count,
                                                sizeof *lights);
    if (!lights)
        return M3G_NO_MEMORY;
    g->lights = lights;
    g->lights[g->light_count].light = NULL;
    set_light_slot(&g->lights[g->light_count], light, transform);
    if (index)
        *index = g->light_count;
    g->light_count++;
    return M3G_OK;
}

m3g_status m3g_graphics3d_set_light(m3g_graphics3d *g, int index, m3g_light *light,
                                    const m3g_transform *transform)
{
    if (index < 0 || index >= g->light_count)
        return M3G_INVALID_INDEX;
    if (light && !m3g_as_light((m3g_object *)light))
        return M3G_INVALID_VALUE;
    set_light_slot(&g->lights[index], light, transform);
    return M3G_OK;
}

m3g_status m3g_graphics3d_get_light(const m3g_graphics3d *g, int index, m3g_light **light,
                                    m3g_transform *transform)
{
    if (!light)
        return M3G_NULL_POINTER;
    if (index < 0 || index >= g->light_count)
        return M3G_INVALID_INDEX;
    *light = g->lights[index].light;
    if (transform && *light)
        *transform = g->lights[index].transform;
    return M3G_OK;
}

int m3g_graphics3d_get_light_count(const m3g_graphics3d *g)
{
    return g->light_count;
}

void m3g_graphics3d_reset_lights(m3g_graphics3d *g)
{
    int i;
    for (i = 0; i < g->light_count; i++)
        m3g_object_unref((m3g_object *)g->lights[i].light);
    g->light_count = 0;
}

/* --- drawing ----------------------------------------------------------------------------- */

/* A background's image must match the target (spec semantics 5.5). */
static int background_fits(const m3g_graphics3d *g, const m3g_background *b)
{
    int f;
    if (!b || !b->image)
        return 1;
    f = b->image->format;
    if (g->target_kind == M3G_TARGET_IMAGE)
        return f == g->target_image->format;
    /* pixel targets and EGL surfaces take either */
    return f == M3G_RGB || f == M3G_RGBA;
}

m3g_status m3g_graphics3d_clear(m3g_graphics3d *g, m3g_background *background)
{
    if (background && !m3g_as_background((m3g_object *)background))
        return M3G_INVALID_VALUE;
    m3g_status st;
    if (g->target_kind == M3G_TARGET_NONE)
        return M3G_INVALID_OPERATION;
    /* A mismatched image is a bad argument here (IllegalArgumentException, as
     * the spec lead's engine); render(World) reports it as a state error. */
    if (!background_fits(g, background))
        return M3G_INVALID_VALUE;
    if (draws_nothing(g))
        return M3G_OK;
    st = enter(g);
    if (st != M3G_OK)
        return st;
    st = m3g_gl_clear(g, background);
    leave(g);
    return st;
}

/* Projection and view of `camera` placed by camera -> world `to_world`. */
static m3g_status make_view(const m3g_camera *camera, const m3g_transform *to_world,
                            m3g_render_view *view)
{
    if (!m3g_camera_projection(camera, &view->projection))
        return M3G_ARITHMETIC;
    view->view = *to_world;
    if (m3g_transform_invert(&view->view) != M3G_OK)
        return M3G_ARITHMETIC;
    view->camera_scope = camera->node.scope;
    return M3G_OK;
}

/* Draws the queue, after clearing with `background` when `clear` is set. */
static m3g_status draw_queue(m3g_graphics3d *g, const m3g_render_view *view, int clear,
                             m3g_background *background)
{
    m3g_status st;
    int i;
    if (draws_nothing(g)) {
        g->item_count = 0;
        return M3G_OK;
    }
    st = enter(g);
    if (st == M3G_OK && clear)
        st = m3g_gl_clear(g, background);
    for (i = 0; st == M3G_OK && i < g->item_count; i++)
        st = m3g_gl_draw_item(g, view, &g->items[i]);
    g->item_count = 0;
    leave(g);
    return st;
}

/* After render(World) the context reports the World's camera and lights
 * with their world transforms (spec semantics 7.3, as the spec lead's core:
 * its light list is the one immediate mode uses). */
static m3g_status report_world_view(m3g_graphics3d *g, m3g_camera *camera,
                                    const m3g_transform *cam_to_world)
{
    m3g_status st = m3g_graphics3d_set_camera(g, camera, cam_to_world);
    int i;
    if (st != M3G_OK)
        return st;
    m3g_graphics3d_reset_lights(g);
    for (i = 0; st == M3G_OK && i < g->world_light_count; i++)
        st = m3g_graphics3d_add_light(g, g->world_lights[i].light,
                                      &g->world_lights[i].transform, NULL);
    return st;
}

m3g_status m3g_graphics3d_render_world(m3g_graphics3d *g, m3g_world *world)
{
    return m3g_graphics3d_render_world_ex(g, world, NULL);
}

m3g_status m3g_graphics3d_render_world_ex(m3g_graphics3d *g, m3g_world *world, m3g_reason *why)
{
    m3g_camera *camera;
    m3g_node *top;
    m3g_transform cam_to_world, identity;
    m3g_render_view view;
    m3g_background *bg;
    m3g_status st;
    int found = 0;
    if (!world)
        return m3g_fail_status(why, M3G_NULL_POINTER);
    if (!m3g_as_world((m3g_object *)world))
        return m3g_fail_status(why, M3G_INVALID_VALUE);
    camera = (m3g_camera *)world->active_camera;
    bg = (m3g_background *)world->background;
    if (g->target_kind == M3G_TARGET_NONE)
        return m3g_fail(why, M3G_REASON_NO_TARGET);
    if (!camera)
        return m3g_fail(why, M3G_REASON_WORLD_NO_CAMERA);
    if (!background_fits(g, bg))
        return m3g_fail(why, M3G_REASON_WORLD_BACKGROUND_FORMAT);
    for (top = &camera->node; top->parent; top = top->parent)
        ;
    if (top != &world->group.node)
        return m3g_fail(why, M3G_REASON_WORLD_CAMERA_OUTSIDE);
    st = m3g_node_get_transform_to(&camera->node, &world->group.node, &cam_to_world, &found);
    if (st != M3G_OK)
        return m3g_fail_status(why, st);
    st = make_view(camera, &cam_to_world, &view);
    if (st != M3G_OK)
        return m3g_fail_status(why, st);
    m3g_transform_set_identity(&identity); /* the World's own transform is ignored */
    st = m3g_render_gather(g, &world->group.node, &identity, view.camera_scope, 1);
    view.lights = g->world_lights;
    view.light_count = g->world_light_count;
    if (st == M3G_OK)
        st = draw_queue(g, &view, 1, bg);
    g->item_count = 0;
    if (st == M3G_OK)
        st = report_world_view(g, camera, &cam_to_world);
    return m3g_fail_status(why, st);
}

/* The immediate-mode view: the context's camera and lights. */
static m3g_status immediate_view(m3g_graphics3d *g, m3g_render_view *view)
{
    if (g->target_kind == M3G_TARGET_NONE || !g->camera)
        return M3G_INVALID_OPERATION;
    view->lights = g->lights;
    view->light_count = g->light_count;
    return make_view(g->camera, &g->camera_transform, view);
}

m3g_status m3g_graphics3d_render_node(m3g_graphics3d *g, m3g_node *node,
                                      const m3g_transform *transform)
{
    m3g_render_view view;
    m3g_transform t;
    m3g_status st;
    const m3g_object *o = (const m3g_object *)node;
    if (!node)
        return M3G_NULL_POINTER;
    if (!m3g_object_is_instance(o, M3G_CLASS_MESH) && !m3g_object_is_instance(o, M3G_CLASS_SPRITE3D) &&
        !m3g_object_is_instance(o, M3G_CLASS_GROUP))
        return M3G_INVALID_VALUE;
    st = immediate_view(g, &view);
    if (st != M3G_OK)
        return st;
    transform_or_identity(transform, &t);
    st = m3g_render_gather(g, node, &t, view.camera_scope, 0);
    if (st == M3G_OK)
        st = draw_queue(g, &view, 0, NULL);
    g->item_count = 0;
    return st;
}

m3g_status m3g_graphics3d_render_vertices(m3g_graphics3d *g, m3g_vertex_buffer *vb,
                                          m3g_index_buffer *ib, m3g_appearance *appearance,
                                          const m3g_transform *transform, int32_t scope)
{
    m3g_render_view view;
    m3g_mesh_vertices v;
    m3g_transform t;
    m3g_status st;
    if (!vb || !ib || !appearance)
        return M3G_NULL_POINTER;
    if (!m3g_object_is_instance((m3g_object *)vb, M3G_CLASS_VERTEX_BUFFER) ||
        !m3g_object_is_instance((m3g_object *)ib, M3G_CLASS_INDEX_BUFFER) ||
        !m3g_object_is_instance((m3g_object *)appearance, M3G_CLASS_APPEARANCE))
        return M3G_INVALID_VALUE;
    st = immediate_view(g, &view);
    if (st != M3G_OK)
        return st;
    if ((scope & view.camera_scope) == 0)
        return M3G_OK;
    transform_or_identity(transform, &t);
    st = m3g_vertex_buffer_get_vertices(vb, &g->immediate, M3G_MESH_ALL_VERTEX_DATA, &v);
    if (st == M3G_OK && draws_nothing(g))
        return M3G_OK; /* the data was checked; there is nowhere to draw it */
    if (st == M3G_OK)
        st = enter(g);
    if (st != M3G_OK)
        return st;
    st = m3g_gl_draw_submesh(g, &view, &v, ib, appearance, &t, 1.0f, scope);
    leave(g);
    return st;
}
