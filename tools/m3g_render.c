/* m3g_render.c - m3g-render IN OUT.png [--size WxH] [--time MS]
 * [--backend osmesa|egl]: loads a .m3g file (external references beside
 * it) or imports a glTF 2.0 asset (.gltf, .glb or the GLB magic; its first
 * animation active), animates its first World to the given time, renders it with its
 * active camera and writes the frame as a PNG (libpng). Prints what it drew
 * and how long it took. Exit status 1 on any failure, with the reason. */
#define _POSIX_C_SOURCE 199309L /* clock_gettime under -std=c11 */
#include "tool_input.h"

#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

static int write_png(const char *path, const uint32_t *argb, int w, int h)
{
    png_image img;
    unsigned char *rgba = malloc((size_t)w * (size_t)h * 4);
    int ok;
    size_t i;
    if (!rgba)
        return 0;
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
        fprintf(stderr, "m3g-render: %s: %s\n", path, img.message);
    free(rgba);
    return ok;
}

static int usage(void)
{
    fprintf(stderr, "usage: m3g-render IN.m3g|IN.gltf|IN.glb OUT.png [--size WxH] [--time MS] "
                    "[--backend osmesa|egl]\n");
    return 1;
}

static int fail(const char *what, m3g_status st)
{
    fprintf(stderr, "m3g-render: %s: %s\n", what, m3g_status_string(st));
    return 1;
}

int main(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    int w = 256, h = 256, time_ms = 0, i, root_count = 0, drawn = 0, validity = 0, is_gltf = 0;
    tool_input_options io = {0, 0, -1, "m3g-render"};
    m3g_backend backend = M3G_BACKEND_DEFAULT;
    m3g_object **roots = NULL;
    m3g_world *world = NULL;
    m3g_graphics3d *g = NULL;
    uint32_t *pixels, first;
    char error[512];
    double t0, t1, t2;
    m3g_status st;

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--size") == 0 && i + 1 < argc) {
            if (sscanf(argv[++i], "%dx%d", &w, &h) != 2 || w < 1 || h < 1 ||
                w > M3G_MAX_VIEWPORT_DIMENSION || h > M3G_MAX_VIEWPORT_DIMENSION)
                return usage();
        } else if (strcmp(argv[i], "--time") == 0 && i + 1 < argc) {
            time_ms = atoi(argv[++i]);
        } else if (strcmp(argv[i], "--backend") == 0 && i + 1 < argc) {
            i++;
            if (strcmp(argv[i], "osmesa") == 0)
                backend = M3G_BACKEND_OSMESA;
            else if (strcmp(argv[i], "egl") == 0)
                backend = M3G_BACKEND_EGL;
            else
                return usage();
        } else if (!in) {
            in = argv[i];
        } else if (!out) {
            out = argv[i];
        } else {
            return usage();
        }
    }
    if (!in || !out)
        return usage();

    st = tool_load(in, &io, &roots, &root_count, &is_gltf, NULL, error, sizeof error);
    if (st != M3G_OK) {
        fprintf(stderr, "m3g-render: %s: %s\n", in, error);
        return 1;
    }
    for (i = 0; i < root_count && !world; i++)
        world = m3g_as_world(roots[i]);
    if (!world) {
        fprintf(stderr, "m3g-render: %s has no World to render\n", in);
        m3g_loader_free_roots(roots, root_count);
        return 1;
    }
    pixels = calloc((size_t)w * (size_t)h, sizeof *pixels);
    if (!pixels) {
        m3g_loader_free_roots(roots, root_count);
        return fail("pixels", M3G_NO_MEMORY);
    }
    t0 = now_ms();
    st = m3g_object_animate(M3G_OBJECT(world), time_ms, &validity);
    if (st != M3G_OK) {
        free(pixels);
        m3g_loader_free_roots(roots, root_count);
        return fail("animate", st);
    }
    t1 = now_ms();
    st = m3g_graphics3d_create(backend, &g);
    if (st == M3G_OK)
        st = m3g_graphics3d_bind_pixels(g, pixels, w, h, w, 0, 0, w, h, 1, M3G_OVERWRITE);
    if (st == M3G_OK) {
        t2 = now_ms();
        st = m3g_graphics3d_render_world(g, world);
        if (st == M3G_OK)
            st = m3g_graphics3d_release_target(g);
        else
            m3g_graphics3d_release_target(g);
        t2 = now_ms() - t2;
    }
    if (st != M3G_OK) {
        m3g_graphics3d_destroy(g);
        free(pixels);
        m3g_loader_free_roots(roots, root_count);
        return fail(g ? "render" : "graphics3d (backend)", st);
    }
    /* pixels that differ from the top-left one: a rough "something drawn" */
    first = pixels[0];
    for (i = 0; i < w * h; i++)
        drawn += pixels[i] != first;
    printf("%s: World at t=%d ms (animate %.3f ms), %dx%d on %s, render %.2f ms, "
           "%d of %d pixels differ from the corner -> %s\n",
           in, time_ms, t1 - t0, w, h,
           m3g_graphics3d_get_backend(g) == M3G_BACKEND_OSMESA ? "osmesa" : "egl", t2, drawn,
           w * h, out);
    m3g_graphics3d_destroy(g);
    st = write_png(out, pixels, w, h) ? M3G_OK : M3G_IO;
    free(pixels);
    m3g_loader_free_roots(roots, root_count);
    return st == M3G_OK ? 0 : 1;
}
