/* m3g_convert.c - m3g-convert IN OUT.m3g [--zlib[=LEVEL]|--raw] [--clip N]
 * [--loop] [--progress]: loads IN, a .m3g file with the library's loader
 * (external references resolved beside IN) or a glTF 2.0 asset (.gltf,
 * .glb, or the GLB magic) with the importer, and writes its root objects to
 * OUT with the writer, zlib-compressed (the default, level 9 unless given)
 * or raw. External images are written inline, so OUT stands alone; user
 * parameters (a glTF's names) are written as they were read. A glTF import
 * prints its summary (nodes, meshes, vertices, keys, skin ranges, largest
 * quantisation errors, warnings, bytes written) and a progress line on large
 * files. Exit status: 0 done, 1 load or write failed, 2 bad command line (an
 * OUT not named .m3g included). */
#define _POSIX_C_SOURCE 200809L /* stat */
#include "tool_input.h"
#include "tool_options.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

enum { OPT_ZLIB = 'z', OPT_RAW = 'r', OPT_CLIP = 'c', OPT_LOOP = 'l', OPT_PROGRESS = 'p' };

static const struct option long_options[] = {
    {"zlib", optional_argument, NULL, OPT_ZLIB},   {"raw", no_argument, NULL, OPT_RAW},
    {"clip", required_argument, NULL, OPT_CLIP},   {"loop", no_argument, NULL, OPT_LOOP},
    {"progress", no_argument, NULL, OPT_PROGRESS}, {NULL, 0, NULL, 0}};

static const tool_cli cli = {
    "m3g-convert", "IN.m3g|IN.gltf|IN.glb OUT.m3g [options]",
    "Loads IN (a .m3g file, or a glTF 2.0 asset through the importer) and writes its\n"
    "root objects to OUT, a .m3g file that stands alone (external images inline).",
    "  -z, --zlib[=LEVEL]   compress the sections with zlib, LEVEL 0..9 (default 9)\n"
    "  -r, --raw            store the sections uncompressed\n"
    "  -c, --clip N         glTF: animation N is active (weight 1), the others weight 0\n"
    "                       (default 0; -1: none active)\n"
    "  -l, --loop           glTF: the animations repeat instead of holding their end\n"
    "  -p, --progress       glTF: show the progress line even for small files\n",
    long_options, "z::rc:lp"};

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
    const char *in, *out;
    m3g_writer_options wo;
    tool_input_options io = {0, 0, -1, "m3g-convert"};
    m3g_gltf_summary summary;
    m3g_object **roots = NULL;
    int count = 0, is_gltf = 0, gltf_only = 0, c, rc = TOOL_EXIT_OK, n;
    char err[512];
    m3g_status st;
    struct stat sb;

    m3g_writer_options_init(&wo);
    wo.compression = M3G_WRITER_ZLIB;
    wo.zlib_level = 9;
    wo.authoring_field = "m3g-convert";
    wo.user_parameters = tool_writer_params;
    while ((c = tool_next_option(&cli, argc, argv, &rc)) != -1) {
        switch (c) {
        case TOOL_OPT_EXIT:
            return rc;
        case OPT_RAW:
            wo.compression = M3G_WRITER_RAW;
            break;
        case OPT_ZLIB:
            wo.compression = M3G_WRITER_ZLIB;
            if (optarg && !tool_parse_int(&cli, "--zlib", optarg, 0, 9, &wo.zlib_level))
                return TOOL_EXIT_USAGE;
            break;
        case OPT_CLIP:
            /* -1 is "none active": the importer takes any index out of range as that */
            if (!tool_parse_int(&cli, "--clip", optarg, -1, 0x7fffffffL, &n))
                return TOOL_EXIT_USAGE;
            io.active_animation = n;
            gltf_only = 1;
            break;
        case OPT_LOOP:
            io.loop = 1;
            gltf_only = 1;
            break;
        case OPT_PROGRESS:
            io.progress = 1;
            break;
        }
    }
    if (argc - optind != 2)
        return tool_usage_error(&cli, argc - optind < 2 ? "an input and an output file are needed"
                                                        : "too many file names");
    in = argv[optind];
    out = argv[optind + 1];
    if (tool_format_of(out) != TOOL_FORMAT_M3G)
        return tool_usage_error(&cli, "%s: the output is written as .m3g: its name must end in "
                                      ".m3g", out);
    if (gltf_only && !tool_is_gltf(in))
        return tool_usage_error(&cli, "--clip and --loop apply to glTF input only");

    st = tool_load(in, &io, &roots, &count, &is_gltf, &summary, err, sizeof err);
    if (st != M3G_OK)
        return tool_input_error(&cli, "cannot load %s: %s (%s)", in, err, m3g_status_string(st));
    st = m3g_writer_write_file(out, roots, count, &wo, err, sizeof err);
    m3g_loader_free_roots(roots, count);
    if (st != M3G_OK)
        return tool_input_error(&cli, "cannot write %s: %s (%s)", out, err, m3g_status_string(st));
    if (is_gltf)
        print_summary(&summary, stat(out, &sb) == 0 ? (long)sb.st_size : -1L);
    return TOOL_EXIT_OK;
}
