/*
 * bench_render.c - Graphics3D frame cost on each backend that starts here
 * (OSMesa, EGL): render_world on real files at two sizes, the parts of a
 * frame that can be timed from outside (animate, the core's vertex data,
 * bind + release, clear), the per-draw overhead on a World of N unlit
 * quads, and clear() with a Background image. Figures only; exits non-zero
 * on a core error, a blank frame or a leak of our own blocks.
 */
#include "bench_util.h"

#include <m3g/m3g.h>

#include "gl_counters.h" /* native/render: the GL calls a frame makes */

#ifndef M3G_BENCH_DATA_DIR
#error "M3G_BENCH_DATA_DIR names tests/data/m3g"
#endif

#define MAX_RUNS 101
#define TIME_STEP_MS 33 /* world time advance per frame (30 Hz playback) */
#define CHECK_TIME_MS 1000

static const char *const files[] = {
    "kitune-miko.m3g", /* skinned, textured */
    "test.m3g",        /* skinned */
    "scene.m3g",       /* lit, several meshes */
    "m3x_teapot.m3g",  /* one small mesh */
    "robot.m3g"        /* textured, many meshes */
};
#define FILE_COUNT ((int)(sizeof files / sizeof files[0]))

static const int sizes[][2] = {{256, 256}, {640, 480}};
#define SIZE_COUNT ((int)(sizeof sizes / sizeof sizes[0]))

static const struct {
    m3g_backend id;
    const char *name;
} backends[] = {{M3G_BACKEND_OSMESA, "osmesa"}, {M3G_BACKEND_EGL, "egl"}};
#define BACKEND_COUNT ((int)(sizeof backends / sizeof backends[0]))

static int fail_status = 0;

static int check(m3g_status st, const char *what)
{
    if (st != M3G_OK) {
        printf("  ERROR: %s: %s\n", what, m3g_status_string(st));
        fail_status = 1;
        return 0;
    }
    return 1;
}

/* --- what render_world draws, walked through the public API ------------------ */

/* Mirrors the render queue's gather: a disabled node hides its subtree, a
 * Mesh draws each submesh that has an Appearance when its scope meets the
 * camera's, a SkinnedMesh's skeleton is visited below it. */
typedef struct drawn_list {
    m3g_mesh **mesh; /* one entry per submesh drawn (a mesh's submeshes in a row) */
    int count, cap;
    int meshes; /* distinct meshes among them */
    int64_t triangles;
    int sprites;
} drawn_list;

static int drawn_push(drawn_list *d, m3g_mesh *m)
{
    if (d->count == d->cap) {
        int cap = d->cap ? 2 * d->cap : 64;
        m3g_mesh **p = realloc(d->mesh, (size_t)cap * sizeof *p);
        if (!p)
            return 0;
        d->mesh = p;
        d->cap = cap;
    }
    if (d->count == 0 || d->mesh[d->count - 1] != m)
        d->meshes++;
    d->mesh[d->count++] = m;
    return 1;
}

static void walk(m3g_node *n, int32_t camera_scope, drawn_list *d)
{
    m3g_object *o = M3G_OBJECT(n);
    int i;
    if (!m3g_node_is_rendering_enabled(n))
        return;
    if (m3g_object_is_instance(o, M3G_CLASS_GROUP)) {
        m3g_group *g = m3g_as_group(o);
        for (i = 0; i < m3g_group_get_child_count(g); i++) {
            m3g_node *c = NULL;
            if (m3g_group_get_child(g, i, &c) == M3G_OK && c)
                walk(c, camera_scope, d);
        }
    } else if (m3g_object_is_instance(o, M3G_CLASS_MESH)) {
        m3g_mesh *m = m3g_as_mesh(o);
        if (m3g_node_get_scope(n) & camera_scope) {
            for (i = 0; i < m3g_mesh_get_submesh_count(m); i++) {
                m3g_appearance *ap = NULL;
                m3g_index_buffer *ib = NULL;
                if (m3g_mesh_get_appearance(m, i, &ap) != M3G_OK || !ap ||
                    m3g_mesh_get_index_buffer(m, i, &ib) != M3G_OK || !ib)
                    continue;
                if (drawn_push(d, m))
                    d->triangles += m3g_index_buffer_get_index_count(ib) / 3;
            }
        }
        if (m3g_object_is_instance(o, M3G_CLASS_SKINNED_MESH)) {
            m3g_group *skel = m3g_skinned_mesh_get_skeleton(m3g_as_skinned_mesh(o));
            if (skel)
                walk(M3G_NODE(skel), camera_scope, d);
        }
    } else if (m3g_object_is_instance(o, M3G_CLASS_SPRITE3D)) {
        if (m3g_node_get_scope(n) & camera_scope)
            d->sprites++;
    }
}

/* --- the timed calls ----------------------------------------------------------- */

enum { SEG_ANIMATE, SEG_BIND, SEG_RENDER, SEG_RELEASE, SEG_COUNT };

typedef struct frame_ctx {
    m3g_graphics3d *g;
    m3g_world *world;
    uint32_t *pixels;
    int w, h;
    int32_t time; /* world time of the next animate */
    int animate;  /* frames animate the World first */
    drawn_list *drawn;
    int64_t seg[SEG_COUNT]; /* ns per segment, summed over the calls of a run */
} frame_ctx;

typedef m3g_status (*cell_fn)(frame_ctx *c);

static m3g_status do_animate(frame_ctx *c)
{
    int32_t validity = 0;
    m3g_status st = m3g_object_animate(M3G_OBJECT(c->world), c->time, &validity);
    c->time += TIME_STEP_MS;
    return st;
}

/* One whole frame, each part timed. */
static m3g_status do_frame(frame_ctx *c)
{
    m3g_status st = M3G_OK, rst;
    int64_t t0 = bench_now_ns(), t1, t2, t3, t4;
    if (c->animate)
        st = do_animate(c);
    t1 = bench_now_ns();
    if (st == M3G_OK)
        st = m3g_graphics3d_bind_pixels(c->g, c->pixels, c->w, c->h, c->w, 0, 0, c->w, c->h, 1,
                                        M3G_OVERWRITE);
    if (st != M3G_OK)
        return st;
    t2 = bench_now_ns();
    st = m3g_graphics3d_render_world(c->g, c->world);
    t3 = bench_now_ns();
    rst = m3g_graphics3d_release_target(c->g);
    t4 = bench_now_ns();
    c->seg[SEG_ANIMATE] += t1 - t0;
    c->seg[SEG_BIND] += t2 - t1;
    c->seg[SEG_RENDER] += t3 - t2;
    c->seg[SEG_RELEASE] += t4 - t3;
    return st != M3G_OK ? st : rst;
}

/* The core's vertex data for every submesh drawn, as the emitter asks for it
 * (once per submesh: a SkinnedMesh is skinned again for each of its
 * submeshes). */
static m3g_status do_vertices(frame_ctx *c)
{
    m3g_mesh_vertices v;
    m3g_status st = M3G_OK;
    int i;
    for (i = 0; st == M3G_OK && i < c->drawn->count; i++)
        st = m3g_mesh_get_vertices(c->drawn->mesh[i], M3G_MESH_ALL_VERTEX_DATA, &v);
    return st;
}

/* The same once per distinct mesh: what the render queue does (one
 * m3g_mesh_get_vertices per mesh per frame, whatever its submesh count). */
static m3g_status do_vertices_per_mesh(frame_ctx *c)
{
    m3g_mesh_vertices v;
    m3g_status st = M3G_OK;
    int i;
    for (i = 0; st == M3G_OK && i < c->drawn->count; i++)
        if (i == 0 || c->drawn->mesh[i] != c->drawn->mesh[i - 1])
            st = m3g_mesh_get_vertices(c->drawn->mesh[i], M3G_MESH_ALL_VERTEX_DATA, &v);
    return st;
}

static m3g_status do_bind_release(frame_ctx *c)
{
    m3g_status st = m3g_graphics3d_bind_pixels(c->g, c->pixels, c->w, c->h, c->w, 0, 0, c->w,
                                               c->h, 1, M3G_OVERWRITE);
    return st == M3G_OK ? m3g_graphics3d_release_target(c->g) : st;
}

/* bind, clear with the World's background (what render_world clears with), release */
static m3g_status do_bind_clear_release(frame_ctx *c)
{
    m3g_status st = m3g_graphics3d_bind_pixels(c->g, c->pixels, c->w, c->h, c->w, 0, 0, c->w,
                                               c->h, 1, M3G_OVERWRITE), rst;
    if (st != M3G_OK)
        return st;
    st = m3g_graphics3d_clear(c->g, m3g_world_get_background(c->world));
    rst = m3g_graphics3d_release_target(c->g);
    return st != M3G_OK ? st : rst;
}

typedef struct cell_result {
    double median_ns, best_ns;
    double seg_ns[SEG_COUNT]; /* median over the runs of the per-call mean */
    int calls;
    m3g_status status;
} cell_result;

/* Warm-up (up to 15 % of the cell, at least 2 calls; 1 with --quick), then
 * o->runs runs of consecutive calls, each about cell_ms / runs long (at least
 * one call). --quick: one run of one call. */
static cell_result time_cell(const bench_options *o, cell_fn fn, frame_ctx *c)
{
    cell_result r;
    double runs[MAX_RUNS], segs[SEG_COUNT][MAX_RUNS];
    double run_ns = o->cell_ms * 1e6 / o->runs;
    int64_t t0;
    int k, s, n;
    memset(&r, 0, sizeof r);
    t0 = bench_now_ns();
    for (n = 0; n < (o->quick ? 1 : 2) || (!o->quick && (double)(bench_now_ns() - t0) <
                                                            0.15 * o->cell_ms * 1e6);
         n++) {
        r.status = fn(c);
        if (r.status != M3G_OK)
            return r;
    }
    for (k = 0; k < o->runs; k++) {
        int64_t start = bench_now_ns(), now;
        memset(c->seg, 0, sizeof c->seg);
        n = 0;
        do {
            r.status = fn(c);
            if (r.status != M3G_OK)
                return r;
            n++;
            now = bench_now_ns();
        } while (!o->quick && (double)(now - start) < run_ns);
        runs[k] = (double)(now - start) / n;
        for (s = 0; s < SEG_COUNT; s++)
            segs[s][k] = (double)c->seg[s] / n;
        r.calls += n;
    }
    for (s = 0; s < SEG_COUNT; s++)
        r.seg_ns[s] = bench_median(segs[s], o->runs);
    r.median_ns = bench_median(runs, o->runs);
    r.best_ns = runs[0]; /* sorted */
    return r;
}

/* --- GL calls ---------------------------------------------------------------------------- */

/* The GL draw and state calls of one call of fn. */
static m3g_status count_gl(cell_fn fn, frame_ctx *c, m3g_gl_counters *out)
{
    m3g_gl_counters before, after;
    m3g_status st;
    m3g_graphics3d_get_gl_counters(c->g, &before);
    st = fn(c);
    m3g_graphics3d_get_gl_counters(c->g, &after);
    out->draw_calls = after.draw_calls - before.draw_calls;
    out->state_calls = after.state_calls - before.state_calls;
    return st;
}

/* --- frame check -------------------------------------------------------------------- */

/* Pixels that differ from the top-left one (a rough "something was drawn"). */
static int drawn_pixels(const uint32_t *p, int n)
{
    int i, d = 0;
    for (i = 0; i < n; i++)
        d += p[i] != p[0];
    return d;
}

static int differing_pixels(const uint32_t *a, const uint32_t *b, int n)
{
    int i, d = 0;
    for (i = 0; i < n; i++)
        d += a[i] != b[i];
    return d;
}

/* The check frame of the first backend that ran, per file and size, to
 * compare the others with. */
static uint32_t *reference[FILE_COUNT + 1][SIZE_COUNT];
static const char *reference_backend[FILE_COUNT + 1][SIZE_COUNT];

/* Renders the frame at CHECK_TIME_MS and reports it; 0 when it is blank. */
static int check_frame(frame_ctx *c, int file, int size, const char *backend, char *note,
                       size_t note_size)
{
    int n = c->w * c->h, px;
    int32_t saved = c->time;
    int64_t seg[SEG_COUNT];
    memcpy(seg, c->seg, sizeof seg);
    c->time = CHECK_TIME_MS;
    if (!check(do_frame(c), "check frame"))
        return 0;
    c->time = saved;
    memcpy(c->seg, seg, sizeof seg);
    px = drawn_pixels(c->pixels, n);
    if (!reference[file][size]) {
        reference[file][size] = malloc((size_t)n * sizeof(uint32_t));
        if (reference[file][size])
            memcpy(reference[file][size], c->pixels, (size_t)n * sizeof(uint32_t));
        reference_backend[file][size] = backend;
        snprintf(note, note_size, "%5.1f%% drawn", 100.0 * px / n);
    } else {
        int d = differing_pixels(reference[file][size], c->pixels, n);
        snprintf(note, note_size, "%5.1f%% drawn, %d px != %s", 100.0 * px / n, d,
                 reference_backend[file][size]);
    }
    if (px == 0) {
        printf("  ERROR: the frame at t=%d ms is blank\n", CHECK_TIME_MS);
        fail_status = 1;
        return 0;
    }
    return 1;
}

/* --- real files ----------------------------------------------------------------------- */

static void bench_files(const bench_options *o, m3g_graphics3d *g, const char *backend,
                        m3g_world **worlds, drawn_list *drawn)
{
    int f, s;
    printf("\n[%s] render_world on tests/data/m3g, frame = animate(t += %d ms) + bind_pixels"
           "(OVERWRITE) + render_world + release_target\n",
           backend, TIME_STEP_MS);
    printf("%-15s %7s %6s %6s | %8s %8s %6s %6s | %-24s | %-42s | %-11s | %s\n", "", "", "", "",
           "", "", "", "", "in the frame, ms:", "alone, ms:", "GL calls:", "");
    printf("%-15s %7s %6s %6s | %8s %8s %6s %6s | %7s %8s %7s | %7s %8s %8s %8s %7s |"
           " %4s %6s | %s\n",
           "file", "size", "draws", "tris", "ms/frame", "best", "fps", "Mtri/s", "bind",
           "render", "release", "animate", "vertices", "vtx/mesh", "bind+rel", "clear", "draw",
           "state", "check frame");
    for (f = 0; f < FILE_COUNT; f++) {
        if (!worlds[f])
            continue;
        for (s = 0; s < SIZE_COUNT; s++) {
            frame_ctx c;
            cell_result fr, an, vx, vm, br, bcr;
            m3g_gl_counters calls;
            char draws[16];
            char size_s[16], note[96];
            double frame_ms;
            memset(&c, 0, sizeof c);
            c.g = g;
            c.world = worlds[f];
            c.w = sizes[s][0];
            c.h = sizes[s][1];
            c.animate = 1;
            c.drawn = &drawn[f];
            c.pixels = calloc((size_t)c.w * (size_t)c.h, sizeof *c.pixels);
            if (!c.pixels) {
                check(M3G_NO_MEMORY, "pixels");
                return;
            }
            snprintf(size_s, sizeof size_s, "%dx%d", c.w, c.h);
            fr = time_cell(o, do_frame, &c);
            if (!check(fr.status, "frame") || !check_frame(&c, f, s, backend, note, sizeof note)) {
                free(c.pixels);
                continue;
            }
            if (!check(count_gl(do_frame, &c, &calls), "frame")) {
                free(c.pixels);
                continue;
            }
            an = time_cell(o, do_animate, &c);
            vx = time_cell(o, do_vertices, &c);
            vm = time_cell(o, do_vertices_per_mesh, &c);
            br = time_cell(o, do_bind_release, &c);
            bcr = time_cell(o, do_bind_clear_release, &c);
            free(c.pixels);
            if (!check(an.status, "animate") || !check(vx.status, "m3g_mesh_get_vertices") ||
                !check(vm.status, "m3g_mesh_get_vertices") ||
                !check(br.status, "bind + release") || !check(bcr.status, "bind + clear + release"))
                continue;
            frame_ms = fr.median_ns / 1e6;
            snprintf(draws, sizeof draws, "%d/%d", drawn[f].count + drawn[f].sprites,
                     drawn[f].meshes);
            printf("%-15s %7s %6s %6lld | %8.2f %8.2f %6.0f %6.2f | %7.3f %8.3f %7.3f |"
                   " %7.3f %8.3f %8.3f %8.3f %7.3f | %4u %6u | %s\n",
                   files[f], size_s, draws, (long long)drawn[f].triangles, frame_ms,
                   fr.best_ns / 1e6, 1e3 / frame_ms,
                   (double)drawn[f].triangles / (fr.median_ns * 1e-9) / 1e6,
                   fr.seg_ns[SEG_BIND] / 1e6, fr.seg_ns[SEG_RENDER] / 1e6,
                   fr.seg_ns[SEG_RELEASE] / 1e6, an.median_ns / 1e6, vx.median_ns / 1e6,
                   vm.median_ns / 1e6, br.median_ns / 1e6,
                   (bcr.median_ns - br.median_ns) / 1e6, (unsigned)calls.draw_calls,
                   (unsigned)calls.state_calls, note);
        }
    }
}

/* --- synthetic: N unlit quads ------------------------------------------------------------ */

#define QUAD_PX 2 /* each quad covers about 2 x 2 pixels at 256 x 256 */

/* A World with a parallel camera over [-1, 1]^2 and n unlit quads on a grid,
 * all sharing one VertexBuffer, one TriangleStripArray and one Appearance
 * (no Material: lighting off). */
static m3g_status build_quads(int n, m3g_world **out)
{
    static const int16_t quad[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
    const int32_t strip[1] = {4};
    const float side = 2.0f * QUAD_PX / 256.0f;
    m3g_world *w = NULL;
    m3g_camera *cam = NULL;
    m3g_vertex_array *va = NULL;
    m3g_vertex_buffer *vb = NULL;
    m3g_triangle_strip_array *tsa = NULL;
    m3g_appearance *ap = NULL;
    int grid = 1, i;
    m3g_status st;
    *out = NULL;
    while (grid * grid < n)
        grid++;
    st = m3g_world_create(&w);
    if (st == M3G_OK)
        st = m3g_camera_create(&cam);
    if (st == M3G_OK)
        st = m3g_camera_set_parallel(cam, 2.0f, 1.0f, -10.0f, 10.0f);
    if (st == M3G_OK)
        st = m3g_group_add_child(m3g_as_group(M3G_OBJECT(w)), M3G_NODE(cam));
    if (st == M3G_OK)
        st = m3g_world_set_active_camera(w, cam);
    if (st == M3G_OK)
        st = m3g_vertex_array_create(4, 3, 2, &va);
    if (st == M3G_OK)
        st = m3g_vertex_array_set_shorts(va, 0, 4, quad, 12);
    if (st == M3G_OK)
        st = m3g_vertex_buffer_create(&vb);
    if (st == M3G_OK)
        st = m3g_vertex_buffer_set_positions(vb, va, side, NULL, 0);
    if (st == M3G_OK) {
        m3g_vertex_buffer_set_default_color(vb, 0xFFFFC040u);
        st = m3g_triangle_strip_array_create_implicit(0, strip, 1, &tsa);
    }
    if (st == M3G_OK)
        st = m3g_appearance_create(&ap);
    for (i = 0; st == M3G_OK && i < n; i++) {
        m3g_index_buffer *ib = m3g_as_index_buffer(M3G_OBJECT(tsa));
        m3g_mesh *m = NULL;
        float x = -1.0f + 2.0f * ((float)(i % grid) + 0.25f) / (float)grid;
        float y = -1.0f + 2.0f * ((float)(i / grid) + 0.25f) / (float)grid;
        st = m3g_mesh_create(vb, &ib, 1, &ap, 1, &m);
        if (st == M3G_OK) {
            m3g_transformable_set_translation(m3g_as_transformable(M3G_OBJECT(m)), x, y, 0.0f);
            st = m3g_group_add_child(m3g_as_group(M3G_OBJECT(w)), M3G_NODE(m));
            m3g_object_unref(M3G_OBJECT(m));
        }
    }
    m3g_object_unref(M3G_OBJECT(ap));
    m3g_object_unref(M3G_OBJECT(tsa));
    m3g_object_unref(M3G_OBJECT(vb));
    m3g_object_unref(M3G_OBJECT(va));
    m3g_object_unref(M3G_OBJECT(cam));
    if (st != M3G_OK) {
        m3g_object_unref(M3G_OBJECT(w));
        return st;
    }
    *out = w;
    return M3G_OK;
}

static const int quad_counts[] = {0, 100, 1000};
#define QUAD_CASES ((int)(sizeof quad_counts / sizeof quad_counts[0]))

static void bench_quads(const bench_options *o, m3g_graphics3d *g, const char *backend,
                        m3g_world **worlds)
{
    cell_result r[QUAD_CASES];
    m3g_gl_counters calls[QUAD_CASES];
    uint32_t *pixels = calloc(256 * 256, sizeof *pixels);
    int q;
    if (!pixels) {
        check(M3G_NO_MEMORY, "pixels");
        return;
    }
    printf("\n[%s] N unlit quads (one submesh each, ~%dx%d px, shared VertexBuffer and "
           "Appearance), 256x256, frame = bind + render_world + release\n",
           backend, QUAD_PX, QUAD_PX);
    printf("%-6s %9s %11s %11s %12s %14s %14s %6s %7s %8s\n", "N", "ms/frame", "render us",
           "release us", "us/frame/N", "ns/submesh", "render ns/sub", "draws", "state",
           "state/N");
    for (q = 0; q < QUAD_CASES; q++) {
        frame_ctx c;
        drawn_list d;
        memset(&c, 0, sizeof c);
        memset(&d, 0, sizeof d);
        c.g = g;
        c.world = worlds[q];
        c.w = c.h = 256;
        c.pixels = pixels;
        c.drawn = &d;
        r[q] = time_cell(o, do_frame, &c);
        if (!check(r[q].status, "quads frame") ||
            !check(count_gl(do_frame, &c, &calls[q]), "quads frame"))
            break;
        if (quad_counts[q] > 0 && drawn_pixels(pixels, 256 * 256) == 0) {
            printf("  ERROR: the quads frame is blank\n");
            fail_status = 1;
        }
        printf("%-6d %9.3f %11.1f %11.1f", quad_counts[q], r[q].median_ns / 1e6,
               r[q].seg_ns[SEG_RENDER] / 1e3, r[q].seg_ns[SEG_RELEASE] / 1e3);
        if (q > 0) {
            /* slopes against the empty World: fixed costs (bind, clear,
             * read-back) cancel out */
            int dn = quad_counts[q] - quad_counts[0];
            printf(" %12.2f %14.0f %14.0f %6u %7u %8.2f\n", r[q].median_ns / 1e3 / quad_counts[q],
                   (r[q].median_ns - r[0].median_ns) / dn,
                   (r[q].seg_ns[SEG_RENDER] - r[0].seg_ns[SEG_RENDER]) / dn,
                   (unsigned)calls[q].draw_calls, (unsigned)calls[q].state_calls,
                   (double)(calls[q].state_calls - calls[0].state_calls) / dn);
        } else {
            printf(" %12s %14s %14s %6u %7u %8s\n", "-", "-", "-", (unsigned)calls[q].draw_calls,
                   (unsigned)calls[q].state_calls, "-");
        }
    }
    free(pixels);
}

/* --- synthetic: a Background image ------------------------------------------------------- */

typedef struct background_ctx {
    frame_ctx frame;
    m3g_background *background;
} background_ctx;

static m3g_status do_bind_image_clear_release(frame_ctx *c)
{
    const background_ctx *bc = (const background_ctx *)c;
    m3g_status st = m3g_graphics3d_bind_pixels(c->g, c->pixels, c->w, c->h, c->w, 0, 0, c->w,
                                               c->h, 1, M3G_OVERWRITE), rst;
    if (st != M3G_OK)
        return st;
    st = m3g_graphics3d_clear(c->g, bc->background);
    rst = m3g_graphics3d_release_target(c->g);
    return st != M3G_OK ? st : rst;
}

/* clear() with a still 128x128 RGB Background image scaled over the whole
 * target, less bind + release: the cost of the image per frame. */
static void bench_background(const bench_options *o, m3g_graphics3d *g, const char *backend)
{
    enum { IMG = 128 };
    uint8_t *rgb = malloc(IMG * IMG * 3);
    m3g_image2d *img = NULL;
    background_ctx bc;
    int s, i;
    memset(&bc, 0, sizeof bc);
    if (!rgb) {
        check(M3G_NO_MEMORY, "image pixels");
        return;
    }
    for (i = 0; i < IMG * IMG * 3; i++)
        rgb[i] = (uint8_t)(i * 7);
    if (!check(m3g_image2d_create_from_pixels(M3G_RGB, IMG, IMG, rgb, IMG * IMG * 3, &img),
               "background image") ||
        !check(m3g_background_create(&bc.background), "background") ||
        !check(m3g_background_set_image(bc.background, img), "set_image"))
        goto done;
    printf("\n[%s] Background with a still %dx%d RGB image, clear = (bind + clear + release) - "
           "(bind + release)\n", backend, IMG, IMG);
    printf("%-8s %10s %10s\n", "size", "clear ms", "best ms");
    for (s = 0; s < SIZE_COUNT; s++) {
        cell_result with, without;
        bc.frame.g = g;
        bc.frame.w = sizes[s][0];
        bc.frame.h = sizes[s][1];
        bc.frame.pixels = calloc((size_t)bc.frame.w * (size_t)bc.frame.h, sizeof(uint32_t));
        if (!bc.frame.pixels) {
            check(M3G_NO_MEMORY, "pixels");
            break;
        }
        without = time_cell(o, do_bind_release, &bc.frame);
        with = time_cell(o, do_bind_image_clear_release, &bc.frame);
        free(bc.frame.pixels);
        if (!check(without.status, "bind + release") ||
            !check(with.status, "bind + clear + release"))
            break;
        printf("%4dx%-3d %10.3f %10.3f\n", sizes[s][0], sizes[s][1],
               (with.median_ns - without.median_ns) / 1e6, (with.best_ns - without.best_ns) / 1e6);
    }
done:
    m3g_object_unref(M3G_OBJECT(bc.background));
    m3g_object_unref(M3G_OBJECT(img));
    free(rgb);
}

/* --- main ------------------------------------------------------------------------------------- */

int main(int argc, char **argv)
{
    bench_options o;
    m3g_object **roots[FILE_COUNT];
    int root_count[FILE_COUNT];
    m3g_world *worlds[FILE_COUNT], *quad_worlds[QUAD_CASES];
    drawn_list drawn[FILE_COUNT];
    int f, b, q, i, started = 0;
    int rc = bench_parse(argc, argv, &o, NULL, NULL);
    if (rc) {
        bench_usage(argv[0], NULL);
        return rc > 0 ? 0 : 2;
    }
    bench_install_allocator();
    printf("Graphics3D frame cost, median of %d runs after warm-up%s\n", o.runs,
           o.quick ? "  [--quick: figures are NOT meaningful]" : "");

    memset(drawn, 0, sizeof drawn);
    for (f = 0; f < FILE_COUNT; f++) {
        char path[1024], err[256];
        m3g_camera *cam;
        snprintf(path, sizeof path, "%s/%s", M3G_BENCH_DATA_DIR, files[f]);
        roots[f] = NULL;
        root_count[f] = 0;
        worlds[f] = NULL;
        if (m3g_loader_load_file(path, NULL, &roots[f], &root_count[f], err, sizeof err) !=
            M3G_OK) {
            printf("%s: load failed: %s\n", files[f], err);
            fail_status = 1;
            continue;
        }
        for (i = 0; i < root_count[f] && !worlds[f]; i++)
            worlds[f] = m3g_as_world(roots[f][i]);
        cam = worlds[f] ? m3g_world_get_active_camera(worlds[f]) : NULL;
        if (!cam) {
            printf("%s: no World with an active camera\n", files[f]);
            fail_status = 1;
            worlds[f] = NULL;
            continue;
        }
        walk(M3G_NODE(worlds[f]), m3g_node_get_scope(M3G_NODE(cam)), &drawn[f]);
    }
    for (q = 0; q < QUAD_CASES; q++)
        if (!check(build_quads(quad_counts[q], &quad_worlds[q]), "quads World"))
            quad_worlds[q] = NULL;

    for (b = 0; b < BACKEND_COUNT; b++) {
        m3g_graphics3d *g = NULL;
        m3g_status st;
        if (!m3g_backend_is_built(backends[b].id)) {
            printf("\n[%s] skipped: not built into this library\n", backends[b].name);
            continue;
        }
        st = m3g_graphics3d_create(backends[b].id, &g);
        if (st != M3G_OK) {
            printf("\n[%s] skipped: m3g_graphics3d_create failed: %s\n", backends[b].name,
                   m3g_status_string(st));
            continue;
        }
        started++;
        bench_files(&o, g, backends[b].name, worlds, drawn);
        if (quad_worlds[0] && quad_worlds[1] && quad_worlds[QUAD_CASES - 1])
            bench_quads(&o, g, backends[b].name, quad_worlds);
        bench_background(&o, g, backends[b].name);
        m3g_graphics3d_destroy(g);
    }

    printf("\n"
           "draws/meshes  submeshes drawn / distinct meshes; tris = their index buffers'"
           " triangles (before culling)\n"
           "ms/frame      whole frame, median of the runs; best = fastest run; fps = 1000 /"
           " ms/frame; Mtri/s = tris / frame\n"
           "in the frame  its bind_pixels, render_world and release_target calls; the backend"
           " may defer rasterisation,\n"
           "              so release also waits for what render queued before reading back\n"
           "animate       m3g_object_animate alone\n"
           "vertices      m3g_mesh_get_vertices once per submesh drawn (conversion, skinning);"
           " vtx/mesh = once per\n"
           "              distinct mesh, what the renderer does (the core's CPU share of render)\n"
           "bind+rel      bind_pixels + release_target with nothing drawn (pixel transfer, w*h)\n"
           "clear         (bind + clear + release) - bind+rel, with the World's Background\n"
           "GL calls      draw = glDrawArrays/glDrawElements, state = GL calls that set state"
           " (the emitter's counters), in one frame\n"
           "check frame   the frame at t=%d ms: pixels unlike the corner one, and pixels"
           " unlike the first backend's\n"
           "quads         ns/submesh = (frame(N) - frame(0)) / N; render ns/sub = the same for"
           " the render_world call;\n"
           "              state/N = (state(N) - state(0)) / N, the GL state calls per submesh\n",
           CHECK_TIME_MS);
    if (!started)
        printf("no backend started: nothing measured\n");

    for (q = 0; q < QUAD_CASES; q++)
        if (quad_worlds[q])
            m3g_object_unref(M3G_OBJECT(quad_worlds[q]));
    for (f = 0; f < FILE_COUNT; f++) {
        m3g_loader_free_roots(roots[f], root_count[f]);
        free(drawn[f].mesh);
    }
    for (f = 0; f <= FILE_COUNT; f++)
        for (i = 0; i < SIZE_COUNT; i++)
            free(reference[f][i]);
    fail_status |= bench_report_allocator();
    return fail_status;
}
