/* m3g_convert.c - m3g-convert IN OUT.m3g [--zlib[=LEVEL]|--raw] [--clip N]
 * [--loop] [--progress]: loads IN, a .m3g file with the library's loader
 * (external references resolved beside IN) or a glTF 2.0 asset (.gltf,
 * .glb, or the GLB magic) with the importer, and writes its root objects to
 * OUT with the writer, zlib-compressed (the default, level 9 unless given)
 * or raw. External images are written inline, so OUT stands alone; user
 * parameters (a glTF's names) are written as they were read. A glTF import
 * prints its summary (nodes, meshes, vertices, keys, skin ranges, largest
 * quantisation errors, warnings, bytes written) and a progress line on large
 * files. Exit status: 0 done, 1 load or write failed, 2 bad command line. */
#define _POSIX_C_SOURCE 200809L /* stat */
#include "tool_input.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static int usage(const char *msg)
{
    if (msg)
        fprintf(stderr, "m3g-convert: %s\n", msg);
    fprintf(stderr,
            "usage: m3g-convert IN.m3g|IN.gltf|IN.glb OUT.m3g [--zlib[=LEVEL]|--raw] [--clip N]\n"
            "                   [--loop] [--progress]\n"
            "  --zlib[=LEVEL]  compress the sections with zlib, LEVEL 0..9 (default 9)\n"
            "  --raw           store the sections uncompressed\n"
            "  --clip N        glTF: animation N is active (weight 1), the others weight 0\n"
            "                  (default 0; -1: none active)\n"
            "  --loop          glTF: the animations repeat instead of holding their end\n"
            "  --progress      glTF: show the progress line even for small files\n");
    return 2;
}

static void print_summary(const m3g_gltf_summary *s, long bytes)
{
    printf("nodes %d, meshes %d (%d submeshes), vertices %d, keyframes %d in %d animation%s, "
           "skin ranges %d\n",
           s->nodes, s->meshes, s->submeshes, s->vertices, s->keyframes, s->animations,
           s->animations == 1 ? "" : "s", s->skin_ranges);
    printf("largest quantisation error: position %g, texcoord %g, skin weight %g\n",
           (double)s->max_position_error, (double)s->max_texcoord_error,
           (double)s->max_weight_error);
    if (s->warnings)
        printf("warnings %d (first: %s)\n", s->warnings, s->warning);
    printf("bytes written %ld\n", bytes);
}

int main(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    m3g_writer_options wo;
    tool_input_options io = {0, 0, -1, "m3g-convert"};
    m3g_gltf_summary summary;
    m3g_object **roots = NULL;
    int count = 0, i, is_gltf = 0, gltf_only = 0;
    char err[512];
    m3g_status st;
    struct stat sb;

    m3g_writer_options_init(&wo);
    wo.compression = M3G_WRITER_ZLIB;
    wo.zlib_level = 9;
    wo.authoring_field = "m3g-convert";
    wo.user_parameters = tool_writer_params;
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "--raw") == 0) {
            wo.compression = M3G_WRITER_RAW;
        } else if (strcmp(a, "--zlib") == 0) {
            wo.compression = M3G_WRITER_ZLIB;
        } else if (strncmp(a, "--zlib=", 7) == 0) {
            char *end;
            long level = strtol(a + 7, &end, 10);
            if (a[7] == 0 || *end != 0 || level < 0 || level > 9)
                return usage("the zlib level must be a number 0..9");
            wo.compression = M3G_WRITER_ZLIB;
            wo.zlib_level = (int)level;
        } else if (strcmp(a, "--clip") == 0) {
            char *end;
            long n;
            if (i + 1 >= argc)
                return usage("--clip needs an animation number");
            n = strtol(argv[++i], &end, 10);
            if (argv[i][0] == 0 || *end != 0 || n < -1 || n > 0x7fffffffL)
                return usage("the clip must be an animation number (0, 1, ...) or -1");
            io.active_animation = (int)n;
            gltf_only = 1;
        } else if (strcmp(a, "--loop") == 0) {
            io.loop = 1;
            gltf_only = 1;
        } else if (strcmp(a, "--progress") == 0) {
            io.progress = 1;
        } else if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            usage(NULL);
            return 0;
        } else if (a[0] == '-' && a[1] != 0) {
            fprintf(stderr, "m3g-convert: unknown option %s\n", a);
            return usage(NULL);
        } else if (!in) {
            in = a;
        } else if (!out) {
            out = a;
        } else {
            return usage("too many file names");
        }
    }
    if (!in || !out)
        return usage("an input and an output file are needed");
    /* -1 in the options is "none active": the importer takes any index out
     * of range as that */
    if (gltf_only && !tool_is_gltf(in))
        return usage("--clip and --loop apply to glTF input only");

    st = tool_load(in, &io, &roots, &count, &is_gltf, &summary, err, sizeof err);
    if (st != M3G_OK) {
        fprintf(stderr, "m3g-convert: cannot load %s: %s (%s)\n", in, err,
                m3g_status_string(st));
        return 1;
    }
    st = m3g_writer_write_file(out, roots, count, &wo, err, sizeof err);
    m3g_loader_free_roots(roots, count);
    if (st != M3G_OK) {
        fprintf(stderr, "m3g-convert: cannot write %s: %s (%s)\n", out, err,
                m3g_status_string(st));
        return 1;
    }
    if (is_gltf)
        print_summary(&summary, stat(out, &sb) == 0 ? (long)sb.st_size : -1L);
    return 0;
}
