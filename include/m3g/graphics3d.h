/*
 * graphics3d.h - Graphics3D: binds a rendering target and draws into it,
 * retained (a World) or immediate (a Node, or a VertexBuffer + IndexBuffer
 * + Appearance).
 *
 * A context is created for one rendering backend:
 *  - M3G_BACKEND_EGL: an EGL pbuffer with an OpenGL ES 1.1 context (Mesa's
 *    surfaceless platform when it has one, else EGL's default display): what
 *    devices use;
 *  - M3G_BACKEND_OSMESA: Mesa's off-screen renderer (software, no display,
 *    no GPU; gone from Mesa since 25.1);
 *  - M3G_BACKEND_DEFAULT: the first of EGL, then OSMesa, that starts.
 * The library links neither: each backend opens its library when a context
 * is created (dlopen of libEGL.so.1, else libEGL.so; libOSMesa.so.8, else
 * libOSMesa.so.6), so libm3g loads where neither exists, and a missing one
 * is reported by m3g_graphics3d_create_reason. The environment variables
 * M3G_EGL_LIBRARY and M3G_OSMESA_LIBRARY, when set and not empty, name the
 * library to open instead (a path or a soname; no fallback then).
 * Both run the same fixed-function emitter (the OpenGL ES 1.1 subset that
 * desktop OpenGL shares) and draw the same pixels: OSMesa's desktop context
 * is told not to clamp lit vertex colours before interpolation, as GL ES
 * 1.1 on Mesa does not (tests/c/test_render_files.cpp compares every real
 * file on both).
 *
 * Targets: an Image2D (mutable, RGB or RGBA), or a block of pixels owned
 * by the caller (32-bit ARGB or 16-bit RGB565: a Java Graphics or
 * BufferedImage, a VM's framebuffer). A target without alpha (an RGB
 * Image2D, RGB565, ARGB bound as opaque) never receives the GL alpha. Binding reads the target's pixels into the backend's
 * surface (unless hints has M3G_OVERWRITE); m3g_graphics3d_release_target
 * writes the rendered pixels back. Between the two the caller keeps the
 * target alive and does not touch it. On the EGL backend a third kind: a
 * caller's EGL surface (m3g_graphics3d_bind_egl_surface), drawn into
 * directly with no copy either way.
 *
 * Ownership: the context takes counted references to the bound Image2D,
 * the camera and the lights given to it, and to the Image2D textures it has
 * uploaded (dropped on release_target when nobody else holds them); all are
 * released by m3g_graphics3d_destroy. Getters return borrowed pointers.
 *
 * Threading: a context is used by one thread at a time. Its GL context is
 * current only inside each call that draws (bind, clear, render_*,
 * release); on EGL each such call makes current again what was current on
 * the calling thread before it, so bind, render and release may run on
 * different threads.
 *
 * Feature options (CMakeLists.txt): M3G_WITH_EGL / M3G_WITH_OSMESA=OFF
 * leave a backend out (m3g_backend_is_built says 0; creating a context on it
 * fails as described at m3g_graphics3d_create_reason). A library built with
 * M3G_WITH_RENDER=OFF has every call below, but m3g_graphics3d_create(_reason)
 * fails with M3G_INVALID_OPERATION for every backend, the reason "the
 * renderer is not built into this library (M3G_WITH_RENDER=OFF)"
 * (M3G_NULL_POINTER and M3G_INVALID_VALUE still come first), so no context
 * exists; m3g_graphics3d_get_properties and m3g_backend_name answer as in a
 * full build.
 */
#ifndef M3G_GRAPHICS3D_H
#define M3G_GRAPHICS3D_H

#include "m3g_types.h"
#include "transform.h"
#include "m3g_reasons.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct m3g_graphics3d m3g_graphics3d;

/* Rendering hints (bit mask) */
#define M3G_ANTIALIAS 2
#define M3G_DITHER 4
#define M3G_TRUE_COLOR 8
#define M3G_OVERWRITE 16

typedef enum m3g_backend {
    M3G_BACKEND_DEFAULT = 0, /* EGL if it starts, else OSMesa */
    M3G_BACKEND_OSMESA = 1,
    M3G_BACKEND_EGL = 2
} m3g_backend;

/* Limits this implementation reports (Graphics3D.getProperties), with
 * M3G_MAX_TEXTURE_DIMENSION (texture2d.h), M3G_MAX_SPRITE_CROP_DIMENSION
 * (sprite3d.h) and M3G_NUM_TEXTURE_UNITS (appearance.h): the values of the
 * spec lead's J2ME-Loader build. A mesh is lit by the first M3G_MAX_LIGHTS
 * lights whose scope matches its own. */
#define M3G_MAX_LIGHTS 8
#define M3G_MAX_VIEWPORT_DIMENSION 4096

typedef struct m3g_graphics3d_properties {
    int support_antialiasing;
    int support_true_color;
    int support_dithering;
    int support_mipmapping;
    int support_perspective_correction;
    int support_local_camera_lighting;
    int max_lights;
    int max_viewport_width;
    int max_viewport_height;
    int max_viewport_dimension;
    int max_texture_dimension;
    int max_sprite_crop_dimension;
    int max_transforms_per_vertex;
    int num_texture_units;
} m3g_graphics3d_properties;

/* Fills *out with the limits and capabilities above. NULL is ignored. */
M3G_API void m3g_graphics3d_get_properties(m3g_graphics3d_properties *out);

/* 1 when `backend` was built into this library (it may still fail to start
 * on a machine without its library or driver: m3g_graphics3d_create tells);
 * 0 for M3G_BACKEND_DEFAULT. */
M3G_API int m3g_backend_is_built(m3g_backend backend);
/* "osmesa", "egl", "default", or "unknown" for another value (static text). */
M3G_API const char *m3g_backend_name(m3g_backend backend);

/*
 * New context on `backend`. The backend's display and GL context are set up
 * here, so a missing driver is reported now, not at the first bind.
 * Errors: M3G_NULL_POINTER (out NULL); M3G_INVALID_VALUE (unknown backend);
 * M3G_INVALID_OPERATION (backend not built in, or it failed to start: no
 * display, no config, no context); M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_graphics3d_create(m3g_backend backend, m3g_graphics3d **out);
/*
 * m3g_graphics3d_create, and on M3G_INVALID_OPERATION one line saying why
 * into `reason` (reason_size bytes, always terminated; may be NULL): "the
 * osmesa backend is not built into this library", the loader's message for
 * a library that cannot be opened ("libOSMesa.so.8: cannot open shared
 * object file: ..."), "the library has no eglGetProcAddress", "eglInitialize
 * failed (EGL error 0x3001)", ... For M3G_BACKEND_DEFAULT it names each
 * backend tried: "egl: ...; osmesa: ...". Empty on success.
 */
M3G_API m3g_status m3g_graphics3d_create_reason(m3g_backend backend, m3g_graphics3d **out,
                                                char *reason, size_t reason_size);
/* Releases the target (without writing back), every reference and the
 * backend. NULL is ignored. */
M3G_API void m3g_graphics3d_destroy(m3g_graphics3d *g);
/* The backend the context runs on (never M3G_BACKEND_DEFAULT). */
M3G_API m3g_backend m3g_graphics3d_get_backend(const m3g_graphics3d *g);

/* --- targets ---------------------------------------------------------------- */

/*
 * Binds an Image2D target. The viewport becomes the whole image, the depth
 * range [0, 1]. depth_buffer 0: no depth buffer (depth tests and writes are
 * off). Errors (nothing bound): M3G_NULL_POINTER (image NULL);
 * M3G_INVALID_OPERATION (a target is already bound); M3G_INVALID_VALUE
 * (hints has bits other than the four above, the image is immutable or not
 * RGB/RGBA, or larger than M3G_MAX_VIEWPORT_DIMENSION); M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_graphics3d_bind_image(m3g_graphics3d *g, m3g_image2d *image,
                                             int depth_buffer, int hints);
/* The same, also giving the reason (m3g_reasons.h; why may be NULL):
 * TARGET_NULL, TARGET_BOUND, TARGET_NOT_IMAGE, TARGET_HINTS,
 * TARGET_IMMUTABLE, TARGET_FORMAT, TARGET_TOO_LARGE, checked in that order;
 * a failure to bind the backend gives its status's plain reason. */
M3G_API m3g_status m3g_graphics3d_bind_image_ex(m3g_graphics3d *g, m3g_image2d *image,
                                                int depth_buffer, int hints, m3g_reason *why);
/* The memory layout of a pixel target. */
typedef enum m3g_pixel_format {
    /* uint32_t 0xAARRGGBB in host byte order (Java's int[]) */
    M3G_PIXELS_ARGB8888 = 0,
    /* uint16_t RRRRRGGGGGGBBBBB in host byte order (Java's short[]); read
     * as 8 bits per channel by c8 = round(c * 255 / max), written back as
     * c = round(c8 * max / 255) (max 31 or 63), so a pixel read and written
     * unchanged keeps its value */
    M3G_PIXELS_RGB565 = 1
} m3g_pixel_format;

/* What release_target writes into the top byte of an ARGB8888 target; the
 * other formats have no alpha. For OPAQUE and KEEP the top byte is not
 * alpha: it is read as 0xFF (an opaque surface) when the target is loaded. */
typedef enum m3g_pixel_alpha {
    M3G_ALPHA_RENDERED = 0, /* the rendered alpha (a translucent target) */
    M3G_ALPHA_OPAQUE = 1,   /* 0xFF */
    M3G_ALPHA_KEEP = 2      /* the byte that was there */
} m3g_pixel_alpha;

/*
 * Caller-owned pixels: width x height pixels of `format`, row r at
 * pixels + r * stride elements (stride in pixels, >= width), row 0 at the
 * top; pixels aligned to its element size. Rendering is clipped to the clip
 * rectangle (in target pixels, clipped to the target), which also becomes
 * the viewport; an empty clip (width or height <= 0, or none of it on the
 * target) is allowed and means "draw nothing": every call succeeds and no
 * pixel is read or written. The viewport is given and reported relative to
 * (origin_x, origin_y), the target pixel where a translated lcdui Graphics
 * has its origin (0, 0 for none).
 */
typedef struct m3g_pixel_target {
    void *pixels;
    m3g_pixel_format format;
    m3g_pixel_alpha alpha;
    int width, height, stride;
    int clip_x, clip_y, clip_width, clip_height;
    int origin_x, origin_y;
} m3g_pixel_target;

/*
 * Binds a pixel target (the struct is copied; the pixels are the caller's
 * until release_target). The pixels inside the clip are read here (unless
 * hints has M3G_OVERWRITE) and written back by release_target, only inside
 * the clip rectangle. Errors (nothing bound): M3G_NULL_POINTER (t or
 * t->pixels NULL); M3G_INVALID_OPERATION (already bound); M3G_INVALID_VALUE
 * (width or height < 1, stride < width, an unknown format or alpha, bad
 * hints, or a clip larger than M3G_MAX_VIEWPORT_DIMENSION once clipped);
 * M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_graphics3d_bind_pixel_target(m3g_graphics3d *g,
                                                    const m3g_pixel_target *t,
                                                    int depth_buffer, int hints);
/* The same, also giving the reason (m3g_reasons.h; why may be NULL):
 * TARGET_NULL, TARGET_PIXELS_NULL, TARGET_BOUND, TARGET_HINTS, TARGET_SIZE,
 * TARGET_PIXEL_FORMAT, TARGET_ALPHA, TARGET_CLIP_TOO_LARGE, checked in that
 * order; a failure to bind the backend gives its status's plain reason. */
M3G_API m3g_status m3g_graphics3d_bind_pixel_target_ex(m3g_graphics3d *g,
                                                       const m3g_pixel_target *t,
                                                       int depth_buffer, int hints,
                                                       m3g_reason *why);
/*
 * m3g_graphics3d_bind_pixel_target of ARGB8888 pixels with the rendered
 * alpha written back and the origin at (0, 0). Same errors.
 */
M3G_API m3g_status m3g_graphics3d_bind_pixels(m3g_graphics3d *g, uint32_t *pixels, int width,
                                              int height, int stride, int clip_x, int clip_y,
                                              int clip_width, int clip_height, int depth_buffer,
                                              int hints);
/*
 * A caller's EGL surface, drawn into directly (no read-back). Handles are
 * EGL's, passed as void * so that this header needs no EGL headers:
 *   display: the EGLDisplay, initialised by the caller;
 *   surface: the EGLSurface to draw into (window, pixmap or pbuffer), used
 *            as draw and read surface; its config must be RGBA and OpenGL
 *            ES-renderable;
 *   context: an OpenGL ES 1.x EGLContext the caller created on `display`,
 *            compatible with the surface; or EGL_NO_CONTEXT (NULL): the
 *            engine creates one on `display` from the surface's config at
 *            bind and destroys it at release.
 * width x height is the surface's size (what eglQuerySurface reports: a
 * different size is refused); clip and origin are as in m3g_pixel_target,
 * row 0 at the top. Only the clip rectangle is drawn; the rest of the
 * surface keeps its pixels.
 */
typedef struct m3g_egl_target {
    void *display;
    void *surface;
    void *context;
    int width, height;
    int clip_x, clip_y, clip_width, clip_height;
    int origin_x, origin_y;
} m3g_egl_target;

/*
 * Binds a caller's EGL surface (the struct is copied; display, surface and
 * context stay the caller's and must outlive the binding). Only for a
 * context on M3G_BACKEND_EGL: the engine's GL entry points are the ones
 * its libEGL returns, which dispatch to whichever context is current.
 * Each call that draws (bind, clear, render_*, release) saves the thread's
 * current EGL display, draw and read surfaces and context, makes
 * t->context (or the engine's one) current on t->surface, and makes the
 * saved ones current again before it returns. Nothing is read at bind
 * (M3G_OVERWRITE changes nothing: the surface holds what it holds); the
 * depth buffer is cleared to far inside the clip. release_target only
 * flushes (glFlush; glFinish on the engine's own context) and unbinds:
 * presenting the surface (eglSwapBuffers) is the caller's job.
 * A surface without a depth buffer: depth_buffer is still reported as
 * given, but GL's depth test then always passes (drawn in order).
 * The caller's own context: the engine sets the GL state it uses at each
 * call and leaves it changed; the caller may change any of it between the
 * engine's calls (each call trusts nothing it set before: within one call
 * the engine sets a state only when it changes); it uses client-side
 * vertex arrays, so no
 * buffer object may be bound to GL_ARRAY_BUFFER / GL_ELEMENT_ARRAY_BUFFER
 * (the engine unbinds them), and the textures it uploads live in that
 * context until release_target deletes them.
 * Errors (nothing bound): M3G_NULL_POINTER (t NULL); M3G_INVALID_OPERATION
 * (already bound; the context's backend is not EGL; the surface cannot be
 * queried or made current with the context; no ES 1.x context can be made
 * for the surface's config); M3G_INVALID_VALUE (display, surface NULL,
 * width or height < 1 or not the surface's, bad hints, a clip larger than
 * M3G_MAX_VIEWPORT_DIMENSION once clipped); M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_graphics3d_bind_egl_surface(m3g_graphics3d *g, const m3g_egl_target *t,
                                                   int depth_buffer, int hints);
/* The same, also giving the reason (m3g_reasons.h; why may be NULL):
 * TARGET_NULL, TARGET_BOUND, TARGET_NO_EGL, TARGET_EGL_HANDLES, TARGET_HINTS,
 * TARGET_SIZE, TARGET_CLIP_TOO_LARGE, checked in that order; the surface's
 * own failures (size, current context, config) give their status's plain
 * reason. */
M3G_API m3g_status m3g_graphics3d_bind_egl_surface_ex(m3g_graphics3d *g,
                                                      const m3g_egl_target *t,
                                                      int depth_buffer, int hints,
                                                      m3g_reason *why);
/* Finishes drawing and writes the pixels back to the target (an EGL
 * surface: flushes only), then unbinds it. Does nothing (M3G_OK) when no target is bound. Errors: M3G_NO_MEMORY
 * (the target is still released). */
M3G_API m3g_status m3g_graphics3d_release_target(m3g_graphics3d *g);
/* The bound Image2D (borrowed), or NULL (no target, a pixel target or an
 * EGL surface). */
M3G_API m3g_image2d *m3g_graphics3d_get_target_image(const m3g_graphics3d *g);
/* 1 when a target (of either kind) is bound. */
M3G_API int m3g_graphics3d_has_target(const m3g_graphics3d *g);
M3G_API int m3g_graphics3d_is_depth_buffer_enabled(const m3g_graphics3d *g);
M3G_API int m3g_graphics3d_get_hints(const m3g_graphics3d *g);

/* --- viewport and depth range -------------------------------------------------- */

/* The viewport in target pixels, (x, y) its top left corner, relative to
 * the pixel target's origin (see m3g_pixel_target); it may extend past the
 * target. Errors: M3G_INVALID_VALUE (width or height <= 0 or above
 * M3G_MAX_VIEWPORT_DIMENSION). */
M3G_API m3g_status m3g_graphics3d_set_viewport(m3g_graphics3d *g, int x, int y, int width,
                                               int height);
M3G_API int m3g_graphics3d_get_viewport_x(const m3g_graphics3d *g);
M3G_API int m3g_graphics3d_get_viewport_y(const m3g_graphics3d *g);
M3G_API int m3g_graphics3d_get_viewport_width(const m3g_graphics3d *g);
M3G_API int m3g_graphics3d_get_viewport_height(const m3g_graphics3d *g);
/* Errors: M3G_INVALID_VALUE (either value outside [0, 1] or NaN); near >
 * far is allowed. */
M3G_API m3g_status m3g_graphics3d_set_depth_range(m3g_graphics3d *g, float near_value,
                                                  float far_value);
M3G_API float m3g_graphics3d_get_depth_range_near(const m3g_graphics3d *g);
M3G_API float m3g_graphics3d_get_depth_range_far(const m3g_graphics3d *g);

/* --- camera and lights (immediate mode) ------------------------------------------ */

/*
 * The camera for immediate-mode rendering and its camera -> world transform
 * (NULL: identity). camera NULL unsets it. Errors: M3G_INVALID_VALUE (not a
 * Camera); M3G_ARITHMETIC (transform not invertible; nothing changes).
 */
M3G_API m3g_status m3g_graphics3d_set_camera(m3g_graphics3d *g, m3g_camera *camera,
                                             const m3g_transform *transform);
/* The camera (borrowed, may be NULL); its transform into *transform when
 * not NULL. */
M3G_API m3g_camera *m3g_graphics3d_get_camera(const m3g_graphics3d *g, m3g_transform *transform);
/* Appends a light with its light -> world transform (NULL: identity); the
 * new index into *index (may be NULL). Errors: M3G_NULL_POINTER (light
 * NULL); M3G_INVALID_VALUE (not a Light); M3G_NO_MEMORY. */
M3G_API m3g_status m3g_graphics3d_add_light(m3g_graphics3d *g, m3g_light *light,
                                            const m3g_transform *transform, int *index);
/* Replaces light `index` (light NULL leaves an empty slot). Errors:
 * M3G_INVALID_INDEX; M3G_INVALID_VALUE (not a Light). */
M3G_API m3g_status m3g_graphics3d_set_light(m3g_graphics3d *g, int index, m3g_light *light,
                                            const m3g_transform *transform);
/* *light <- light `index` (borrowed, may be NULL); its transform into
 * *transform when not NULL. Errors: M3G_NULL_POINTER (light NULL);
 * M3G_INVALID_INDEX. */
M3G_API m3g_status m3g_graphics3d_get_light(const m3g_graphics3d *g, int index,
                                            m3g_light **light, m3g_transform *transform);
M3G_API int m3g_graphics3d_get_light_count(const m3g_graphics3d *g);
M3G_API void m3g_graphics3d_reset_lights(m3g_graphics3d *g);

/* --- drawing ----------------------------------------------------------------------- */

/*
 * Clears the viewport with `background` (NULL: color 0x00000000 and depth
 * far). Errors: M3G_INVALID_OPERATION (no target); M3G_INVALID_VALUE (not a
 * Background, or a background image whose format does not match the target:
 * an Image2D target needs its own format, a pixel target RGB or RGBA; Java
 * IllegalArgumentException, as the spec lead's engine).
 */
M3G_API m3g_status m3g_graphics3d_clear(m3g_graphics3d *g, m3g_background *background);
/*
 * Retained mode: the World with its active camera, background and the
 * enabled lights inside it (spec semantics 7.3). Afterwards the context's
 * camera is the active camera and its lights are the World's, each with its
 * world transform (what get_camera / get_light report; the immediate-mode
 * lights set before are replaced). Errors: M3G_NULL_POINTER
 * (world NULL); M3G_INVALID_OPERATION (no target; no active camera or one
 * outside the World; a background image of the wrong format; a mesh whose
 * vertex data cannot be drawn, see m3g_mesh_get_vertices); M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_graphics3d_render_world(m3g_graphics3d *g, m3g_world *world);
/* The same, also giving the reason (m3g_reasons.h; why may be NULL):
 * world NULL or not a World gives its status's plain reason; then NO_TARGET,
 * WORLD_NO_CAMERA, WORLD_BACKGROUND_FORMAT, WORLD_CAMERA_OUTSIDE, checked in
 * that order; a failure while drawing gives its status's plain reason. */
M3G_API m3g_status m3g_graphics3d_render_world_ex(m3g_graphics3d *g, m3g_world *world,
                                                  m3g_reason *why);
/*
 * Immediate mode: `node` (a Mesh, Sprite3D or Group, World included) with
 * `transform` as its local -> world transform (NULL: identity); the node's
 * own transform and its ancestors' are ignored, its descendants' apply.
 * Lights are the ones added to the context. Errors: M3G_NULL_POINTER (node
 * NULL); M3G_INVALID_VALUE (another class); M3G_INVALID_OPERATION (no
 * target, no camera, or undrawable vertex data); M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_graphics3d_render_node(m3g_graphics3d *g, m3g_node *node,
                                              const m3g_transform *transform);
/*
 * Immediate mode: one submesh. Skipped (M3G_OK) when (scope & camera scope)
 * is 0. Errors: M3G_NULL_POINTER (vb, ib or appearance NULL);
 * M3G_INVALID_VALUE (an object of the wrong class); M3G_INVALID_OPERATION
 * (no target, no camera, vb without positions, or ib refers to vertices past
 * the vertex buffer's); M3G_NO_MEMORY.
 */
M3G_API m3g_status m3g_graphics3d_render_vertices(m3g_graphics3d *g, m3g_vertex_buffer *vb,
                                                  m3g_index_buffer *ib, m3g_appearance *appearance,
                                                  const m3g_transform *transform, int32_t scope);

#ifdef __cplusplus
}
#endif
#endif
