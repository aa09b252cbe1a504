/*
 * render_internal.h - what the parts of the renderer share: the GL function
 * table the emitter calls through, the backend interface, the render queue
 * and the Graphics3D context struct. Not installed.
 *
 * The emitter includes only <GLES/gl.h>, so it can only name the OpenGL ES
 * 1.1 subset; desktop OpenGL (OSMesa) has every one of those entry points
 * with the same meaning and enum values. The functions are fetched by name
 * from the backend (OSMesaGetProcAddress, eglGetProcAddress), so the library
 * links no GL implementation at all (the backends open theirs at run time).
 */
#ifndef M3G_RENDER_INTERNAL_H
#define M3G_RENDER_INTERNAL_H

#include "appearance_internal.h"
#include "geometry_internal.h"
#include "nodes_internal.h"
#include "backend.h"
#include "gl_state.h"
#include <GLES/gl.h>

/* --- GL function table ----------------------------------------------------- */

#define M3G_GL_FUNCTIONS(X)                                                                  \
    X(void, glActiveTexture, (GLenum texture))                                               \
    X(void, glAlphaFunc, (GLenum func, GLclampf ref))                                        \
    X(void, glBindBuffer, (GLenum target, GLuint buffer))                                    \
    X(void, glBindTexture, (GLenum target, GLuint texture))                                  \
    X(void, glBlendFunc, (GLenum sfactor, GLenum dfactor))                                   \
    X(void, glClear, (GLbitfield mask))                                                      \
    X(void, glClearColor, (GLclampf r, GLclampf g, GLclampf b, GLclampf a))                  \
    X(void, glClearDepthf, (GLclampf depth))                                                 \
    X(void, glClientActiveTexture, (GLenum texture))                                         \
    X(void, glColor4f, (GLfloat r, GLfloat g, GLfloat b, GLfloat a))                         \
    X(void, glColorMask, (GLboolean r, GLboolean g, GLboolean b, GLboolean a))               \
    X(void, glColorPointer, (GLint size, GLenum type, GLsizei stride, const GLvoid *p))      \
    X(void, glCullFace, (GLenum mode))                                                       \
    X(void, glDeleteTextures, (GLsizei n, const GLuint *textures))                           \
    X(void, glDepthFunc, (GLenum func))                                                      \
    X(void, glDepthMask, (GLboolean flag))                                                   \
    X(void, glDepthRangef, (GLclampf n, GLclampf f))                                         \
    X(void, glDisable, (GLenum cap))                                                         \
    X(void, glDisableClientState, (GLenum array))                                            \
    X(void, glDrawArrays, (GLenum mode, GLint first, GLsizei count))                         \
    X(void, glDrawElements, (GLenum mode, GLsizei count, GLenum type, const GLvoid *idx))    \
    X(void, glEnable, (GLenum cap))                                                          \
    X(void, glEnableClientState, (GLenum array))                                             \
    X(void, glFinish, (void))                                                                \
    X(void, glFlush, (void))                                                                 \
    X(void, glFogf, (GLenum pname, GLfloat param))                                           \
    X(void, glFogfv, (GLenum pname, const GLfloat *params))                                  \
    X(void, glFrontFace, (GLenum mode))                                                      \
    X(void, glGenTextures, (GLsizei n, GLuint * textures))                                   \
    X(GLenum, glGetError, (void))                                                            \
    X(void, glGetIntegerv, (GLenum pname, GLint * params))                                   \
    X(void, glHint, (GLenum target, GLenum mode))                                            \
    X(void, glLightModelf, (GLenum pname, GLfloat param))                                    \
    X(void, glLightModelfv, (GLenum pname, const GLfloat *params))                           \
    X(void, glLightf, (GLenum light, GLenum pname, GLfloat param))                           \
    X(void, glLightfv, (GLenum light, GLenum pname, const GLfloat *params))                  \
    X(void, glLoadIdentity, (void))                                                          \
    X(void, glLoadMatrixf, (const GLfloat *m))                                               \
    X(void, glMaterialf, (GLenum face, GLenum pname, GLfloat param))                         \
    X(void, glMaterialfv, (GLenum face, GLenum pname, const GLfloat *params))                \
    X(void, glMatrixMode, (GLenum mode))                                                     \
    X(void, glNormalPointer, (GLenum type, GLsizei stride, const GLvoid *p))                 \
    X(void, glPixelStorei, (GLenum pname, GLint param))                                      \
    X(void, glPolygonOffset, (GLfloat factor, GLfloat units))                                \
    X(void, glReadPixels, (GLint x, GLint y, GLsizei w, GLsizei h, GLenum format,            \
                           GLenum type, GLvoid * pixels))                                    \
    X(void, glScissor, (GLint x, GLint y, GLsizei w, GLsizei h))                             \
    X(void, glShadeModel, (GLenum mode))                                                     \
    X(void, glTexCoordPointer, (GLint size, GLenum type, GLsizei stride, const GLvoid *p))   \
    X(void, glTexEnvfv, (GLenum target, GLenum pname, const GLfloat *params))                \
    X(void, glTexEnvi, (GLenum target, GLenum pname, GLint param))                           \
    X(void, glTexImage2D, (GLenum target, GLint level, GLint internalformat, GLsizei w,      \
                           GLsizei h, GLint border, GLenum format, GLenum type,              \
                           const GLvoid *pixels))                                            \
    X(void, glTexParameteri, (GLenum target, GLenum pname, GLint param))                     \
    X(void, glTexSubImage2D, (GLenum target, GLint level, GLint x, GLint y, GLsizei w,       \
                              GLsizei h, GLenum format, GLenum type, const GLvoid *pixels))  \
    X(void, glVertexPointer, (GLint size, GLenum type, GLsizei stride, const GLvoid *p))     \
    X(void, glViewport, (GLint x, GLint y, GLsizei w, GLsizei h))

typedef struct m3g_gl {
#define M3G_GL_FIELD(ret, name, params) ret(GL_APIENTRY *name) params;
    M3G_GL_FUNCTIONS(M3G_GL_FIELD)
#undef M3G_GL_FIELD
} m3g_gl;

/* Fills every entry of *gl through lookup(state, name). Returns
 * M3G_INVALID_OPERATION (and *missing, if not NULL, names the first one)
 * when one is missing. */
m3g_status m3g_gl_load(m3g_gl *gl, m3g_gl_lookup_fn lookup, void *state, const char **missing);

/* --- render queue (render_queue.c) ------------------------------------------ */

/* One thing to draw: a submesh of a Mesh, or a Sprite3D (submesh -1). */
typedef struct m3g_render_item {
    m3g_node *node;            /* borrowed: a Mesh or a Sprite3D */
    m3g_appearance *appearance; /* borrowed, never NULL */
    int submesh;
    int vertices;              /* Mesh: its index in g->frame_vertices */
    float alpha;               /* the node's effective alpha factor, 0..1 */
    uint32_t sort_key;         /* layer, then blended after opaque */
    int order;                 /* traversal order: ties keep it */
    m3g_transform model;       /* node -> world */
} m3g_render_item;

/* A light as the emitter uses it: the Light and its light -> world matrix. */
typedef struct m3g_render_light {
    m3g_light *light; /* borrowed; NULL: an empty slot */
    m3g_transform transform;
} m3g_render_light;


/* --- context ----------------------------------------------------------------- */

/* What a texture slot holds: the image itself (a Texture2D's or a sprite's),
 * or a Background's composition of it over the viewport. */
enum { M3G_SLOT_IMAGE, M3G_SLOT_BACKGROUND };
/* What a background composition depends on besides the image's pixels:
 * crop x, y, w, h, modes x, y, colour, viewport x, y, w, h and the drawn
 * rectangle x0, y0, x1, y1. */
#define M3G_BACKGROUND_KEY 15

typedef struct m3g_texture_slot {
    m3g_image2d *image; /* counted */
    uint32_t version;   /* of the image when uploaded */
    GLuint name;
    int width, height;  /* of the GL storage (powers of two >= the image's) */
    int kind;           /* M3G_SLOT_* */
    int key[M3G_BACKGROUND_KEY]; /* M3G_SLOT_BACKGROUND: what was composed */
    m3g_texture_params params;   /* what the GL texture object's parameters are */
} m3g_texture_slot;

/* EGL: a caller's EGL surface, drawn into directly (no read-back) */
enum { M3G_TARGET_NONE, M3G_TARGET_IMAGE, M3G_TARGET_PIXELS, M3G_TARGET_EGL };

struct m3g_graphics3d {
    const m3g_backend_ops *backend;
    void *backend_state;
    m3g_gl gl;
    /* what the current GL context's state is known to be (gl_state.h) */
    m3g_gl_state gls;

    /* target */
    int target_kind;
    m3g_image2d *target_image; /* counted */
    void *target_pixels;       /* caller's */
    int target_format;         /* m3g_pixel_format */
    int target_alpha;          /* m3g_pixel_alpha */
    int target_width, target_height, target_stride;
    /* drawing stays inside this rectangle of the target; 0 x 0: draw nothing */
    int clip_x, clip_y, clip_width, clip_height;
    /* the rectangle of the target the GL surface covers: the clip for the
     * engine's own surface, the whole target for an EGL surface */
    int surface_x, surface_y, surface_width, surface_height;
    /* the API's viewport coordinates are relative to this target pixel */
    int origin_x, origin_y;
    int egl_own_context; /* an EGL surface drawn with a context made for it */
    int depth_enabled;
    int hints;
    uint8_t *readback; /* clip_width * clip_height * 4 bytes, RGBA rows bottom up */
    size_t readback_size;

    int viewport[4]; /* x, y, width, height in target pixels */
    float depth_near, depth_far;

    m3g_camera *camera; /* counted */
    m3g_transform camera_transform;
    m3g_render_light *lights; /* counted lights */
    int light_count, light_capacity;

    /* per-frame scratch, kept between frames (no allocation once sized) */
    m3g_render_item *items;
    int item_count, item_capacity;
    /* each Mesh's vertex data, computed (skinned, morphed) once per frame
     * for all its submeshes; the arrays are the mesh's own */
    m3g_mesh_vertices *frame_vertices;
    int frame_vertex_count, frame_vertex_capacity;
    m3g_render_light *world_lights; /* borrowed lights of the World being drawn */
    int world_light_count, world_light_capacity;
    m3g_vertex_cache immediate; /* render_vertices' float arrays */
    float *colors;              /* vertex colours with the alpha factor applied */
    int colors_cap;
    uint8_t *pixels;            /* RGBA staging for target loads and backgrounds */
    size_t pixels_size;

    m3g_texture_slot *textures;
    int texture_count, texture_capacity;
    /* while an EGL surface is bound, textures are the ones uploaded into its
     * context and the engine's own context's cache waits here */
    m3g_texture_slot *saved_textures;
    int saved_texture_count, saved_texture_capacity;
};

/* What the emitter needs of the frame being drawn. */
typedef struct m3g_render_view {
    m3g_transform projection;
    m3g_transform view;       /* world -> camera */
    int32_t camera_scope;
    const m3g_render_light *lights;
    int light_count;
} m3g_render_view;

/* --- render_queue.c ------------------------------------------------------------ */

/*
 * Gathers the drawable nodes under `root` (itself included) into g->items
 * (each Mesh's vertex data once into g->frame_vertices),
 * with `to_world` as root's node -> world matrix, and sorts them. Nodes are
 * skipped when rendering is disabled on them or an ancestor below `root`, or
 * their scope misses camera_scope. Lights: when `lights` is set, the enabled
 * Lights found are appended to g->world_lights with their world matrices.
 */
m3g_status m3g_render_gather(m3g_graphics3d *g, m3g_node *root, const m3g_transform *to_world,
                             int32_t camera_scope, int gather_lights);

/* --- gl_emitter.c ---------------------------------------------------------------- */

/* The viewport, its scissor box and the depth range into GL. */
void m3g_gl_set_viewport(m3g_graphics3d *g);
/* GL state for a fresh surface: viewport, scissor, depth range, defaults. */
void m3g_gl_begin_frame(m3g_graphics3d *g);
/* Clears the depth buffer inside the scissor box to "far". */
void m3g_gl_clear_depth(m3g_graphics3d *g);
/* Draws RGBA pixels (rows top down) over the surface rectangle (x, y, w, h)
 * in surface coordinates with y down, unlit, unblended, no depth, inside
 * the scissor box (the viewport); the GL viewport is restored after.
 * M3G_NO_MEMORY when no texture could be made. */
m3g_status m3g_gl_draw_pixels(m3g_graphics3d *g, const uint8_t *rgba, int x, int y, int w,
                              int h);
/* Reads the surface into g->readback. */
m3g_status m3g_gl_read_surface(m3g_graphics3d *g);
/* Clears the viewport with background (may be NULL); the viewport must be
 * in GL already (the calls that draw set it on entering). */
m3g_status m3g_gl_clear(m3g_graphics3d *g, m3g_background *background);
/* Draws one queued item. */
m3g_status m3g_gl_draw_item(m3g_graphics3d *g, const m3g_render_view *view,
                            const m3g_render_item *item);
/* Draws a submesh from explicit float vertex data (immediate mode and
 * meshes alike), one GL draw call; builds ib's joined index array on first use
 * (m3g_index_buffer_draw_list). */
m3g_status m3g_gl_draw_submesh(m3g_graphics3d *g, const m3g_render_view *view,
                               const m3g_mesh_vertices *v, m3g_index_buffer *ib, const m3g_appearance *ap,
                               const m3g_transform *model, float alpha, int32_t scope);
/* Which uploaded textures m3g_gl_release_textures drops. */
enum {
    M3G_TEXTURES_UNUSED, /* the ones nobody else holds (context current) */
    M3G_TEXTURES_ALL,    /* all of them (context current) */
    M3G_TEXTURES_FORGET  /* all, without GL calls (no context current) */
};
void m3g_gl_release_textures(m3g_graphics3d *g, int which);

#endif
