/* m3g_render.c - m3g-render IN OUT.png|OUT.gif [options]: loads a .m3g file
 * (external references beside it) or imports a glTF 2.0 asset (.gltf, .glb
 * or the GLB magic; its first animation active), animates its first World
 * to a time (or to each time of --frames), renders it with its active
 * camera (or, with --camera auto and none, one that frames the scene) and
 * writes PNGs (libpng) or an animated GIF (giflib, when built with it).
 * Prints what it drew and how long it took. */
#define _POSIX_C_SOURCE 199309L /* clock_gettime under -std=c11 */
#include "tool_input.h"
#include "tool_options.h"
#ifdef M3G_TOOLS_WITH_GIF
#include "tool_gif.h"
#endif

#include <limits.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* --frames makes at most this many (so a typo cannot fill the disk). */
#define MAX_FRAMES 10000

enum { OPT_SIZE = 's', OPT_TIME = 't', OPT_FRAMES = 'f', OPT_BACKEND = 0x100, OPT_CAMERA };

static const struct option long_options[] = {
    {"size", required_argument, NULL, OPT_SIZE},
    {"time", required_argument, NULL, OPT_TIME},
    {"frames", required_argument, NULL, OPT_FRAMES},
    {"backend", required_argument, NULL, OPT_BACKEND},
    {"camera", required_argument, NULL, OPT_CAMERA},
    {NULL, 0, NULL, 0}};

static const tool_cli cli = {
    "m3g-render", "IN.m3g|IN.gltf|IN.glb OUT.png|OUT.gif [options]",
    "Renders the first World of IN, animated to a time, with Graphics3D and writes\n"
    "OUT: a PNG, or a GIF (the format from OUT's extension; anything else is refused).",
    "  -s, --size WxH       the image size in pixels (default 256x256)\n"
    "  -t, --time MS        the World time to animate to, in ms (default 0)\n"
    "  -f, --frames START:END:STEP\n"
    "                       render the times START, START+STEP, ... up to END (ms,\n"
    "                       STEP > 0, at most 10000 frames): OUT.png gives the\n"
    "                       numbered files OUT-0000.png, OUT-0001.png, ...; OUT.gif\n"
    "                       one animated GIF, each frame shown STEP ms (rounded to\n"
    "                       1/100 s), looping\n"
    "      --backend osmesa|egl\n"
    "                       the renderer (default: the library's default backend)\n"
    "      --camera active|auto\n"
    "                       active (default): the World's active camera, an error\n"
    "                       when it has none; auto: that camera, or when the World\n"
    "                       has none a new one that frames everything drawn at the\n"
    "                       first time (m3g_world_add_framing_camera)\n",
    long_options, "s:t:f:"};

typedef struct render_options {
    int w, h;
    int start, end, step; /* the times: start, start + step, ... <= end */
    int frames_given, time_given;
    int auto_camera;
    m3g_backend backend;
    tool_format format;
} render_options;

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

static int write_png(const char *path, const uint32_t *argb, int w, int h, char *err,
                     size_t err_size)
{
    png_image img;
    unsigned char *rgba = malloc((size_t)w * (size_t)h * 4);
    int ok;
    size_t i;
    if (!rgba) {
        snprintf(err, err_size, "out of memory");
        return 0;
    }
    for (i = 0; i < (size_t)w * (size_t)h; i++) {
        rgba[4 * i + 0] = (unsigned char)(argb[i] >> 16);
        rgba[4 * i + 1] = (unsigned char)(argb[i] >> 8);
        rgba[4 * i + 2] = (unsigned char)argb[i];
        rgba[4 * i + 3] = (unsigned char)(argb[i] >> 24);
    }
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    img.width = (png_uint_32)w;
    img.height = (png_uint_32)h;
    img.format = PNG_FORMAT_RGBA;
    ok = png_image_write_to_file(&img, path, 0, rgba, 0, NULL);
    if (!ok)
        snprintf(err, err_size, "%s", img.message);
    free(rgba);
    return ok;
}

/* START:END:STEP into o (a usage error when it is not one). */
static int parse_frames(const char *text, render_options *o)
{
    char part[3][32];
    const char *at = text;
    int i;
    long count;
    for (i = 0; i < 3; i++) {
        size_t n = strcspn(at, ":");
        if (n >= sizeof part[i] || (i < 2 && at[n] != ':') || (i == 2 && at[n])) {
            tool_usage_error(&cli, "--frames: \"%s\" is not START:END:STEP (e.g. 0:1000:40)",
                             text);
            return 0;
        }
        memcpy(part[i], at, n);
        part[i][n] = 0;
        at += n + (at[n] == ':');
    }
    if (!tool_parse_int(&cli, "--frames START", part[0], INT_MIN, INT_MAX, &o->start) ||
        !tool_parse_int(&cli, "--frames END", part[1], INT_MIN, INT_MAX, &o->end) ||
        !tool_parse_int(&cli, "--frames STEP", part[2], 1, INT_MAX, &o->step))
        return 0;
    if (o->end < o->start) {
        tool_usage_error(&cli, "--frames: END %d is before START %d", o->end, o->start);
        return 0;
    }
    count = (long)(((long long)o->end - o->start) / o->step + 1);
    if (count > MAX_FRAMES) {
        tool_usage_error(&cli, "--frames: %s makes %ld frames, more than %d", text, count,
                         MAX_FRAMES);
        return 0;
    }
    return 1;
}

/* The command line into o and the two file names; TOOL_EXIT_OK to go on,
 * else the status to exit with. */
static int parse_command_line(int argc, char **argv, render_options *o, const char **in,
                              const char **out)
{
    int c, rc = TOOL_EXIT_OK;
    memset(o, 0, sizeof *o);
    o->w = o->h = 256;
    o->step = 1;
    o->backend = M3G_BACKEND_DEFAULT;
    while ((c = tool_next_option(&cli, argc, argv, &rc)) != -1) {
        switch (c) {
        case TOOL_OPT_EXIT:
            return rc;
        case OPT_SIZE:
            if (!tool_parse_size(&cli, "--size", optarg, M3G_MAX_VIEWPORT_DIMENSION, &o->w, &o->h))
                return TOOL_EXIT_USAGE;
            break;
        case OPT_TIME:
            if (!tool_parse_int(&cli, "--time", optarg, INT_MIN, INT_MAX, &o->start))
                return TOOL_EXIT_USAGE;
            o->end = o->start;
            o->time_given = 1;
            break;
        case OPT_FRAMES:
            if (!parse_frames(optarg, o))
                return TOOL_EXIT_USAGE;
            o->frames_given = 1;
            break;
        case OPT_BACKEND:
            if (strcmp(optarg, "osmesa") == 0)
                o->backend = M3G_BACKEND_OSMESA;
            else if (strcmp(optarg, "egl") == 0)
                o->backend = M3G_BACKEND_EGL;
            else
                return tool_usage_error(&cli, "--backend: \"%s\" is neither osmesa nor egl",
                                        optarg);
            break;
        case OPT_CAMERA:
            if (strcmp(optarg, "auto") == 0 || strcmp(optarg, "active") == 0)
                o->auto_camera = optarg[1] == 'u';
            else
                return tool_usage_error(&cli, "--camera: \"%s\" is neither active nor auto",
                                        optarg);
            break;
        }
    }
    if (argc - optind != 2)
        return tool_usage_error(&cli, argc - optind < 2 ? "an input and an output file are needed"
                                                        : "too many file names");
    *in = argv[optind];
    *out = argv[optind + 1];
    if (o->time_given && o->frames_given)
        return tool_usage_error(&cli, "--time and --frames exclude each other");
    o->format = tool_format_of(*out);
    if (o->format != TOOL_FORMAT_PNG && o->format != TOOL_FORMAT_GIF)
        return tool_usage_error(&cli, "%s: cannot tell the output format: the name must end "
                                      "in .png or .gif", *out);
#ifndef M3G_TOOLS_WITH_GIF
    if (o->format == TOOL_FORMAT_GIF)
        return tool_usage_error(&cli, "%s: GIF output is not built in (giflib was not found "
                                      "when the tools were built)", *out);
#endif
    return TOOL_EXIT_OK;
}

/* Where the frames go: one PNG, numbered PNGs or a GIF. */
typedef struct frame_sink {
    const char *out;
    int numbered; /* a PNG per frame */
    char path[4096];
#ifdef M3G_TOOLS_WITH_GIF
    tool_gif *gif;
#endif
} frame_sink;

/* Frame `index`'s file: OUT, or OUT without ".png" then -NNNN.png. */
static const char *frame_path(frame_sink *s, int index)
{
    if (!s->numbered)
        return s->out;
    snprintf(s->path, sizeof s->path, "%.*s-%04d.png", (int)(strlen(s->out) - 4), s->out, index);
    return s->path;
}

static int sink_open(frame_sink *s, const char *out, const render_options *o, char *err,
                     size_t err_size)
{
    memset(s, 0, sizeof *s);
    s->out = out;
    s->numbered = o->format == TOOL_FORMAT_PNG && o->frames_given;
#ifdef M3G_TOOLS_WITH_GIF
    if (o->format == TOOL_FORMAT_GIF) {
        /* GIF delays are in 1/100 s; 1 is the shortest */
        int delay = o->step / 10 + (o->step % 10 >= 5);
        s->gif = tool_gif_open(out, o->w, o->h, delay > 0 ? delay : 1, err, err_size);
        return s->gif != NULL;
    }
#else
    (void)err;
    (void)err_size;
#endif
    return 1;
}

static int sink_put(frame_sink *s, int index, const uint32_t *pixels, int w, int h, char *err,
                    size_t err_size)
{
#ifdef M3G_TOOLS_WITH_GIF
    if (s->gif)
        return tool_gif_add_frame(s->gif, pixels, err, err_size);
#endif
    return write_png(frame_path(s, index), pixels, w, h, err, err_size);
}

static int sink_close(frame_sink *s, char *err, size_t err_size)
{
#ifdef M3G_TOOLS_WITH_GIF
    int ok = tool_gif_close(s->gif, err, err_size);
    s->gif = NULL;
    return ok;
#else
    (void)s;
    (void)err;
    (void)err_size;
    return 1;
#endif
}

static const char *backend_name(m3g_backend b)
{
    return b == M3G_BACKEND_OSMESA ? "osmesa" : "egl";
}

/* Animates world to t and renders it into pixels (w x h); the times in ms
 * into *animate_ms, *render_ms. 1 done; 0 failed, said on stderr
 * (tool_input_error returns 1, hence the !). */
static int render_frame(m3g_graphics3d *g, m3g_world *world, int t, uint32_t *pixels,
                        const render_options *o, const char *in, double *animate_ms,
                        double *render_ms)
{
    m3g_reason why = M3G_REASON_NONE;
    m3g_status st, released;
    int validity = 0;
    double t0 = now_ms();
    st = m3g_object_animate(M3G_OBJECT(world), t, &validity);
    if (st != M3G_OK)
        return !tool_input_error(&cli, "%s: cannot animate to t=%d ms: %s", in, t,
                                 m3g_status_string(st));
    *animate_ms = now_ms() - t0;
    st = m3g_graphics3d_bind_pixels(g, pixels, o->w, o->h, o->w, 0, 0, o->w, o->h, 1,
                                    M3G_OVERWRITE);
    if (st != M3G_OK)
        return !tool_input_error(&cli, "cannot bind a %dx%d target: %s", o->w, o->h,
                                 m3g_status_string(st));
    t0 = now_ms();
    st = m3g_graphics3d_render_world_ex(g, world, &why);
    /* released either way, so the context stays usable; a failed write-back
     * is the frame's failure when the render itself went well */
    released = m3g_graphics3d_release_target(g);
    if (st == M3G_OK && released != M3G_OK) {
        st = released;
        why = m3g_reason_of_status(released);
    }
    *render_ms = now_ms() - t0;
    if (st != M3G_OK) {
        tool_input_error(&cli, "%s: cannot render the World at t=%d ms: %s%s", in, t,
                         m3g_reason_string(why),
                         why == M3G_REASON_WORLD_NO_CAMERA
                             ? " (--camera auto frames the scene with a camera of its own)"
                             : "");
        return 0;
    }
    return 1;
}

/* Renders every frame of o from world into the sink: TOOL_EXIT_*. */
static int render_all(m3g_world *world, const render_options *o, const char *in,
                      const char *out, int framed)
{
    m3g_graphics3d *g = NULL;
    uint32_t *pixels;
    frame_sink sink;
    char err[512];
    int index, rc = TOOL_EXIT_OK;
    long long t;
    m3g_status st = m3g_graphics3d_create(o->backend, &g);
    if (st != M3G_OK)
        return tool_input_error(&cli, "cannot start the %s renderer: %s", backend_name(o->backend),
                                m3g_status_string(st));
    pixels = calloc((size_t)o->w * (size_t)o->h, sizeof *pixels);
    if (!pixels) {
        m3g_graphics3d_destroy(g);
        return tool_input_error(&cli, "out of memory for a %dx%d image", o->w, o->h);
    }
    if (!sink_open(&sink, out, o, err, sizeof err)) {
        free(pixels);
        m3g_graphics3d_destroy(g);
        return tool_input_error(&cli, "%s: %s", out, err);
    }
    for (t = o->start, index = 0; rc == TOOL_EXIT_OK && t <= o->end; t += o->step, index++) {
        double animate_ms = 0, render_ms = 0;
        uint32_t first;
        int i, drawn = 0;
        if (!render_frame(g, world, (int)t, pixels, o, in, &animate_ms, &render_ms)) {
            rc = TOOL_EXIT_INPUT;
            break;
        }
        /* pixels that differ from the top-left one: a rough "something drawn" */
        first = pixels[0];
        for (i = 0; i < o->w * o->h; i++)
            drawn += pixels[i] != first;
        printf("%s: World at t=%d ms (animate %.3f ms), %dx%d on %s%s, render %.2f ms, "
               "%d of %d pixels differ from the corner -> %s\n",
               in, (int)t, animate_ms, o->w, o->h, backend_name(m3g_graphics3d_get_backend(g)),
               framed ? ", framing camera" : "", render_ms, drawn, o->w * o->h,
               frame_path(&sink, index));
        if (!sink_put(&sink, index, pixels, o->w, o->h, err, sizeof err))
            rc = tool_input_error(&cli, "%s: %s", frame_path(&sink, index), err);
    }
    if (!sink_close(&sink, err, sizeof err) && rc == TOOL_EXIT_OK)
        rc = tool_input_error(&cli, "%s: %s", out, err);
    /* a GIF cut short is no animation: not left behind (numbered PNGs
     * written before the failure are whole files, and stay) */
    if (rc != TOOL_EXIT_OK && o->format == TOOL_FORMAT_GIF)
        remove(out);
    free(pixels);
    m3g_graphics3d_destroy(g);
    return rc;
}

int main(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    tool_input_options io = {0, 0, -1, "m3g-render"};
    render_options o;
    m3g_object **roots = NULL;
    m3g_world *world = NULL;
    int i, root_count = 0, is_gltf = 0, framed = 0, rc, validity = 0;
    char error[512];
    m3g_status st;

    rc = parse_command_line(argc, argv, &o, &in, &out);
    if (rc != TOOL_EXIT_OK || !in)
        return rc;
    st = tool_load(in, &io, &roots, &root_count, &is_gltf, NULL, error, sizeof error);
    if (st != M3G_OK)
        return tool_input_error(&cli, "%s: %s", in, error);
    for (i = 0; i < root_count && !world; i++)
        world = m3g_as_world(roots[i]);
    if (!world) {
        m3g_loader_free_roots(roots, root_count);
        return tool_input_error(&cli, "%s has no World to render (%d root object%s, none a World)",
                                in, root_count, root_count == 1 ? "" : "s");
    }
    if (o.auto_camera && !m3g_world_get_active_camera(world)) {
        /* framed as the scene is at the first time */
        st = m3g_object_animate(M3G_OBJECT(world), o.start, &validity);
        if (st == M3G_OK)
            st = m3g_world_add_framing_camera(world, (float)o.w / (float)o.h, NULL);
        if (st != M3G_OK) {
            m3g_loader_free_roots(roots, root_count);
            return tool_input_error(&cli, "%s: cannot frame the scene: %s", in,
                                    m3g_status_string(st));
        }
        framed = 1;
    }
    rc = render_all(world, &o, in, out, framed);
    m3g_loader_free_roots(roots, root_count);
    return rc;
}
