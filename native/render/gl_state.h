/*
 * gl_state.h - the emitter's shadow of the GL state of the context it
 * draws with, and the "set if changed" calls every piece of that state is
 * written through: each compares the wanted value with the shadow and calls
 * GL only when they differ (or the shadow does not know the value). Not
 * installed.
 *
 * A value is known only after the engine set it itself; m3g_gls_forget
 * makes the shadow know nothing, so the next writes all reach GL. Values
 * compare bit for bit (floats too): the same bits give GL the same input,
 * so a skipped call can never change a pixel. The shadow is only right while
 * nobody else changes the context; graphics3d.c forgets it wherever that
 * may have happened (see the calls of m3g_gls_forget there).
 *
 * Some GL state moves by itself, and the calls below follow it: a draw
 * with the colour array enabled leaves the current colour undefined; with
 * COLOR_MATERIAL enabled, glColor and every vertex colour drawn rewrite
 * the material's ambient and diffuse; deleting a bound texture unbinds it;
 * a call GL refuses changes nothing, and GL_OUT_OF_MEMORY leaves all state
 * undefined (m3g_gls_check_error forgets the shadow on any GL error).
 */
#ifndef M3G_GL_STATE_H
#define M3G_GL_STATE_H

#include <m3g/appearance.h> /* M3G_NUM_TEXTURE_UNITS */
#include <m3g/graphics3d.h> /* M3G_MAX_LIGHTS */
#include <GLES/gl.h>
#include <stdint.h>

/* The capabilities the engine turns on and off (glEnable, glDisable);
 * GL_TEXTURE_2D is per texture unit and kept apart. */
enum {
    M3G_CAP_SCISSOR_TEST,
    M3G_CAP_NORMALIZE,
    M3G_CAP_DITHER,
    M3G_CAP_LIGHTING,
    M3G_CAP_FOG,
    M3G_CAP_BLEND,
    M3G_CAP_ALPHA_TEST,
    M3G_CAP_CULL_FACE,
    M3G_CAP_DEPTH_TEST,
    M3G_CAP_POLYGON_OFFSET_FILL,
    M3G_CAP_COLOR_MATERIAL,
    M3G_CAP_LIGHT0, /* ... M3G_CAP_LIGHT0 + M3G_MAX_LIGHTS - 1 */
    M3G_CAP_COUNT = M3G_CAP_LIGHT0 + M3G_MAX_LIGHTS
};

/* The client-side arrays (glEnableClientState, gl*Pointer); texture
 * coordinates are per texture unit. Every one is GL_FLOAT, tightly packed. */
enum {
    M3G_ARRAY_VERTEX,
    M3G_ARRAY_NORMAL,
    M3G_ARRAY_COLOR,
    M3G_ARRAY_TEXCOORD0, /* ... + M3G_NUM_TEXTURE_UNITS - 1 */
    M3G_ARRAY_COUNT = M3G_ARRAY_TEXCOORD0 + M3G_NUM_TEXTURE_UNITS
};

/* The parameters of a light (glLightfv, glLightf). POSITION and
 * SPOT_DIRECTION are kept as one placement: GL transforms both by the
 * modelview matrix current when they are set. */
enum {
    M3G_LP_AMBIENT,
    M3G_LP_DIFFUSE,
    M3G_LP_SPECULAR,
    M3G_LP_PLACEMENT,
    M3G_LP_SPOT_CUTOFF,
    M3G_LP_SPOT_EXPONENT,
    M3G_LP_CONSTANT_ATTENUATION,
    M3G_LP_LINEAR_ATTENUATION,
    M3G_LP_QUADRATIC_ATTENUATION,
    M3G_LP_PARAMS
};

/* What the shadow can know, one bit each in m3g_gl_state.known. */
enum {
    M3G_GLS_CAP = 0,
    M3G_GLS_TEXTURE_2D = M3G_GLS_CAP + M3G_CAP_COUNT, /* per unit */
    M3G_GLS_ARRAY = M3G_GLS_TEXTURE_2D + M3G_NUM_TEXTURE_UNITS,
    M3G_GLS_POINTER = M3G_GLS_ARRAY + M3G_ARRAY_COUNT,
    M3G_GLS_BINDING = M3G_GLS_POINTER + M3G_ARRAY_COUNT,         /* per unit */
    M3G_GLS_ENV_MODE = M3G_GLS_BINDING + M3G_NUM_TEXTURE_UNITS,  /* per unit */
    M3G_GLS_ENV_COLOR = M3G_GLS_ENV_MODE + M3G_NUM_TEXTURE_UNITS, /* per unit */
    M3G_GLS_TEXTURE_MATRIX = M3G_GLS_ENV_COLOR + M3G_NUM_TEXTURE_UNITS, /* per unit */
    M3G_GLS_LIGHT = M3G_GLS_TEXTURE_MATRIX + M3G_NUM_TEXTURE_UNITS, /* per light and parameter */
    M3G_GLS_ACTIVE_TEXTURE = M3G_GLS_LIGHT + M3G_MAX_LIGHTS * M3G_LP_PARAMS,
    M3G_GLS_CLIENT_ACTIVE_TEXTURE,
    M3G_GLS_MATRIX_MODE,
    M3G_GLS_PROJECTION,
    M3G_GLS_MODELVIEW,
    M3G_GLS_BLEND_FUNC,
    M3G_GLS_ALPHA_FUNC,
    M3G_GLS_DEPTH_FUNC,
    M3G_GLS_DEPTH_MASK,
    M3G_GLS_COLOR_MASK,
    M3G_GLS_POLYGON_OFFSET,
    M3G_GLS_CULL_FACE,
    M3G_GLS_FRONT_FACE,
    M3G_GLS_SHADE_MODEL,
    M3G_GLS_PERSPECTIVE_HINT,
    M3G_GLS_LIGHT_MODEL_TWO_SIDE,
    M3G_GLS_LIGHT_MODEL_AMBIENT,
    M3G_GLS_FOG_COLOR,
    M3G_GLS_FOG_MODE,
    M3G_GLS_FOG_START,
    M3G_GLS_FOG_END,
    M3G_GLS_FOG_DENSITY,
    M3G_GLS_MATERIAL_AMBIENT,
    M3G_GLS_MATERIAL_DIFFUSE,
    M3G_GLS_MATERIAL_EMISSION,
    M3G_GLS_MATERIAL_SPECULAR,
    M3G_GLS_MATERIAL_SHININESS,
    M3G_GLS_COLOR,
    M3G_GLS_VIEWPORT,
    M3G_GLS_SCISSOR,
    M3G_GLS_DEPTH_RANGE,
    M3G_GLS_CLEAR_COLOR,
    M3G_GLS_CLEAR_DEPTH,
    M3G_GLS_UNPACK_ALIGNMENT,
    M3G_GLS_PACK_ALIGNMENT,
    M3G_GLS_ARRAY_BUFFER,
    M3G_GLS_ELEMENT_ARRAY_BUFFER,
    M3G_GLS_COUNT
};

typedef struct m3g_gl_light_state {
    GLfloat ambient[4], diffuse[4], specular[4];
    GLfloat placement_matrix[16]; /* the modelview matrix when these were set */
    GLfloat position[4], spot_direction[3];
    GLfloat spot_cutoff, spot_exponent, attenuation[3];
} m3g_gl_light_state;

/* The shadow: a field is meaningful only while its bit in `known` is set. */
typedef struct m3g_gl_state {
    uint32_t known[(M3G_GLS_COUNT + 31) / 32];
    uint8_t cap[M3G_CAP_COUNT];
    uint8_t texture_2d[M3G_NUM_TEXTURE_UNITS];
    uint8_t array[M3G_ARRAY_COUNT];
    struct {
        GLint size;
        const void *data;
    } pointer[M3G_ARRAY_COUNT];
    GLenum active_texture, client_active_texture; /* unit numbers, 0-based */
    GLuint binding[M3G_NUM_TEXTURE_UNITS];
    GLint env_mode[M3G_NUM_TEXTURE_UNITS];
    GLfloat env_color[M3G_NUM_TEXTURE_UNITS][4];
    GLenum matrix_mode;
    GLfloat projection[16], modelview[16], texture_matrix[M3G_NUM_TEXTURE_UNITS][16];
    GLenum blend_src, blend_dst;
    GLenum alpha_func;
    GLfloat alpha_ref;
    GLenum depth_func;
    GLboolean depth_mask;
    GLboolean color_mask[4];
    GLfloat offset_factor, offset_units;
    GLenum cull_face, front_face, shade_model, perspective_hint;
    GLfloat two_side, model_ambient[4];
    GLfloat fog_color[4];
    GLfloat fog_mode, fog_start, fog_end, fog_density;
    m3g_gl_light_state light[M3G_MAX_LIGHTS];
    GLfloat material_ambient[4], material_diffuse[4], material_emission[4],
        material_specular[4], material_shininess;
    GLfloat color[4];
    GLint viewport[4], scissor[4];
    GLfloat depth_range[2];
    GLfloat clear_color[4], clear_depth;
    GLint unpack_alignment, pack_alignment;
    GLuint array_buffer, element_array_buffer;

    /* Counters for tests and benchmarks (gl_counters.h): GL calls that set
     * state and draw calls, since the context was made. */
    uint32_t state_calls, draw_calls;
} m3g_gl_state;

/* The parameters of a texture object (glTexParameteri), kept with the
 * texture (m3g_texture_slot): they belong to the object, not to a unit. */
enum {
    M3G_TEXPARAM_MIN_FILTER,
    M3G_TEXPARAM_MAG_FILTER,
    M3G_TEXPARAM_WRAP_S,
    M3G_TEXPARAM_WRAP_T,
    M3G_TEXPARAM_GENERATE_MIPMAP,
    M3G_TEXPARAM_COUNT
};
typedef struct m3g_texture_params {
    unsigned known; /* one bit per M3G_TEXPARAM_* */
    GLint value[M3G_TEXPARAM_COUNT];
} m3g_texture_params;

/* The shadow knows nothing: every next write reaches GL. The texture
 * objects' parameters of g's texture slots are forgotten too. */
void m3g_gls_forget(m3g_graphics3d *g);
/* glGetError: on any error the shadow is forgotten; M3G_NO_MEMORY for
 * GL_OUT_OF_MEMORY, else M3G_OK. */
m3g_status m3g_gls_check_error(m3g_graphics3d *g);

void m3g_gls_enable(m3g_graphics3d *g, int cap, int on);
void m3g_gls_texture_2d(m3g_graphics3d *g, int unit, int on);
void m3g_gls_array(m3g_graphics3d *g, int array, int on);
/* The array's pointer (size components of GL_FLOAT, stride 0). */
void m3g_gls_pointer(m3g_graphics3d *g, int array, GLint size, const void *data);
void m3g_gls_active_texture(m3g_graphics3d *g, int unit);
void m3g_gls_client_active_texture(m3g_graphics3d *g, int unit);
/* Binds GL_TEXTURE_2D texture `name` on `unit`; the unit is active after
 * (for uploads and parameters). */
void m3g_gls_bind_texture(m3g_graphics3d *g, int unit, GLuint name);
/* After glDeleteTextures of `name`: GL unbound it wherever it was bound. */
void m3g_gls_texture_deleted(m3g_graphics3d *g, GLuint name);
/* A parameter of the texture object bound on the active unit, whose
 * parameters `p` holds (NULL: an object without a cache, always set). */
void m3g_gls_tex_parameter(m3g_graphics3d *g, m3g_texture_params *p, int which, GLint value);
void m3g_gls_tex_env_mode(m3g_graphics3d *g, int unit, GLint mode);
void m3g_gls_tex_env_color(m3g_graphics3d *g, int unit, const GLfloat c[4]);
/* m (NULL: the identity) into the matrix of `mode` (GL_PROJECTION,
 * GL_MODELVIEW, or GL_TEXTURE of `unit`). */
void m3g_gls_matrix(m3g_graphics3d *g, GLenum mode, int unit, const GLfloat *m);
void m3g_gls_blend_func(m3g_graphics3d *g, GLenum src, GLenum dst);
void m3g_gls_alpha_func(m3g_graphics3d *g, GLenum func, GLfloat ref);
void m3g_gls_depth_func(m3g_graphics3d *g, GLenum func);
void m3g_gls_depth_mask(m3g_graphics3d *g, GLboolean on);
void m3g_gls_color_mask(m3g_graphics3d *g, GLboolean r, GLboolean gr, GLboolean b, GLboolean a);
void m3g_gls_polygon_offset(m3g_graphics3d *g, GLfloat factor, GLfloat units);
void m3g_gls_cull_face(m3g_graphics3d *g, GLenum mode);
void m3g_gls_front_face(m3g_graphics3d *g, GLenum mode);
void m3g_gls_shade_model(m3g_graphics3d *g, GLenum mode);
void m3g_gls_perspective_hint(m3g_graphics3d *g, GLenum mode);
void m3g_gls_light_model_two_side(m3g_graphics3d *g, GLfloat on);
void m3g_gls_light_model_ambient(m3g_graphics3d *g, const GLfloat c[4]);
void m3g_gls_fog_color(m3g_graphics3d *g, const GLfloat c[4]);
/* GL_FOG_MODE, GL_FOG_START, GL_FOG_END or GL_FOG_DENSITY */
void m3g_gls_fog(m3g_graphics3d *g, GLenum pname, GLfloat value);
/* A light's colour (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR). */
void m3g_gls_light_color(m3g_graphics3d *g, int light, GLenum pname, const GLfloat c[4]);
/* A light's GL_POSITION and GL_SPOT_DIRECTION under modelview matrix m
 * (loaded when they are set). */
void m3g_gls_light_placement(m3g_graphics3d *g, int light, const GLfloat m[16],
                             const GLfloat position[4], const GLfloat direction[3]);
/* GL_SPOT_CUTOFF, GL_SPOT_EXPONENT or an attenuation factor. */
void m3g_gls_light_param(m3g_graphics3d *g, int light, GLenum pname, GLfloat value);
/* GL_AMBIENT, GL_DIFFUSE, GL_EMISSION or GL_SPECULAR of both faces. */
void m3g_gls_material_color(m3g_graphics3d *g, GLenum pname, const GLfloat c[4]);
void m3g_gls_material_shininess(m3g_graphics3d *g, GLfloat s);
void m3g_gls_color(m3g_graphics3d *g, const GLfloat c[4]);
void m3g_gls_viewport(m3g_graphics3d *g, GLint x, GLint y, GLsizei w, GLsizei h);
void m3g_gls_scissor(m3g_graphics3d *g, GLint x, GLint y, GLsizei w, GLsizei h);
void m3g_gls_depth_range(m3g_graphics3d *g, GLfloat n, GLfloat f);
void m3g_gls_clear_color(m3g_graphics3d *g, const GLfloat c[4]);
void m3g_gls_clear_depth(m3g_graphics3d *g, GLfloat d);
/* GL_UNPACK_ALIGNMENT or GL_PACK_ALIGNMENT */
void m3g_gls_pixel_store(m3g_graphics3d *g, GLenum pname, GLint value);
/* GL_ARRAY_BUFFER or GL_ELEMENT_ARRAY_BUFFER */
void m3g_gls_bind_buffer(m3g_graphics3d *g, GLenum target, GLuint buffer);

/* The draw calls: what they leave undefined is forgotten after them. */
void m3g_gls_draw_arrays(m3g_graphics3d *g, GLenum mode, GLint first, GLsizei count);
void m3g_gls_draw_elements(m3g_graphics3d *g, GLenum mode, GLsizei count, const GLushort *idx);

#endif
