/* m3g_convert.c - m3g-convert IN.m3g OUT.m3g [--zlib[=LEVEL]|--raw]: loads IN
 * with the library's loader (external references resolved beside IN) and
 * writes its root objects to OUT with the writer, zlib-compressed (the
 * default, level 9 unless given) or raw. External images are written inline,
 * so OUT stands alone. Exit status: 0 done, 1 load or write failed, 2 bad
 * command line. */
#include <m3g/m3g.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int usage(const char *msg)
{
    if (msg)
        fprintf(stderr, "m3g-convert: %s\n", msg);
    fprintf(stderr, "usage: m3g-convert IN.m3g OUT.m3g [--zlib[=LEVEL]|--raw]\n"
                    "  --zlib[=LEVEL]  compress the sections with zlib, LEVEL 0..9 (default 9)\n"
                    "  --raw           store the sections uncompressed\n");
    return 2;
}

int main(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    m3g_writer_options wo;
    m3g_object **roots = NULL;
    int count = 0, i;
    char err[512];
    m3g_status st;

    m3g_writer_options_init(&wo);
    wo.compression = M3G_WRITER_ZLIB;
    wo.zlib_level = 9;
    wo.authoring_field = "m3g-convert";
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

    st = m3g_loader_load_file(in, NULL, &roots, &count, err, sizeof err);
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
    return 0;
}
