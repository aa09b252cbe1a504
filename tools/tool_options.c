/* tool_options.c - see tool_options.h. */
#include "tool_options.h"

#include <m3g/m3g_version.h>

#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Codes of the two options every tool has (above any short letter). */
enum { OPT_HELP = 'h', OPT_VERSION = 0x7f00 };

#define MAX_OPTIONS 32

static void print_help(const tool_cli *cli)
{
    printf("usage: %s %s\n%s\n\noptions:\n%s"
           "  -h, --help           show this help and exit\n"
           "      --version        show the version (the library's) and exit\n"
           "\nexit status: 0 done, 1 bad input (a file that cannot be read, rendered or\n"
           "written), 2 bad usage (an unknown option, a missing or bad value)\n",
           cli->name, cli->synopsis, cli->about, cli->options);
}

int tool_next_option(const tool_cli *cli, int argc, char **argv, int *rc)
{
    struct option all[MAX_OPTIONS + 3];
    char shortopts[2 * MAX_OPTIONS + 4];
    int n = 0, c;
    /* ':' first: a missing value is told apart from an unknown option */
    snprintf(shortopts, sizeof shortopts, ":h%s", cli->shortopts ? cli->shortopts : "");
    while (cli->longopts && cli->longopts[n].name && n < MAX_OPTIONS) {
        all[n] = cli->longopts[n];
        n++;
    }
    all[n++] = (struct option){"help", no_argument, NULL, OPT_HELP};
    all[n++] = (struct option){"version", no_argument, NULL, OPT_VERSION};
    all[n] = (struct option){NULL, 0, NULL, 0};
    opterr = 0; /* the messages are ours */
    c = getopt_long(argc, argv, shortopts, all, NULL);
    switch (c) {
    case OPT_HELP:
        print_help(cli);
        *rc = TOOL_EXIT_OK;
        return TOOL_OPT_EXIT;
    case OPT_VERSION:
        printf("%s (openm3g) %s\n", cli->name, m3g_library_version_string());
        *rc = TOOL_EXIT_OK;
        return TOOL_OPT_EXIT;
    case ':':
        /* argv[optind - 1] is the option as written (long or short) */
        *rc = tool_usage_error(cli, "option %s needs a value", argv[optind - 1]);
        return TOOL_OPT_EXIT;
    case '?':
        /* a known long option given a value it does not take: "--json=x" */
        if (optind > 0 && strncmp(argv[optind - 1], "--", 2) == 0 && strchr(argv[optind - 1], '=') &&
            optopt) {
            *rc = tool_usage_error(cli, "option %.*s takes no value",
                                   (int)(strchr(argv[optind - 1], '=') - argv[optind - 1]),
                                   argv[optind - 1]);
            return TOOL_OPT_EXIT;
        }
        if (optopt && optopt < 256 && !(optind > 0 && strncmp(argv[optind - 1], "--", 2) == 0))
            *rc = tool_usage_error(cli, "unknown option -%c", optopt);
        else
            *rc = tool_usage_error(cli, "unknown option %s", argv[optind - 1]);
        return TOOL_OPT_EXIT;
    default:
        return c;
    }
}

static void vsay(const tool_cli *cli, const char *fmt, va_list ap)
{
    fprintf(stderr, "%s: ", cli->name);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
}

int tool_usage_error(const tool_cli *cli, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsay(cli, fmt, ap);
    va_end(ap);
    fprintf(stderr, "Try '%s --help'.\n", cli->name);
    return TOOL_EXIT_USAGE;
}

int tool_input_error(const tool_cli *cli, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsay(cli, fmt, ap);
    va_end(ap);
    return TOOL_EXIT_INPUT;
}

/* *out <- the whole number at the start of text (sign, digits), *end after
 * it: 1; 0 when there is none, -1 when it does not fit a long (*out and
 * *end unchanged then). */
static int scan_long(const char *text, long *out, const char **end)
{
    char *e;
    long v;
    /* strtol also takes leading blanks and "0x"; a tool's numbers are plain */
    if (!(isdigit((unsigned char)text[0]) ||
          ((text[0] == '-' || text[0] == '+') && isdigit((unsigned char)text[1]))))
        return 0;
    errno = 0;
    v = strtol(text, &e, 10);
    if (errno == ERANGE)
        return -1;
    *out = v;
    *end = e;
    return 1;
}

int tool_parse_int(const tool_cli *cli, const char *opt, const char *text, long lo, long hi,
                   int *out)
{
    const char *end = text;
    long v = 0;
    int got = scan_long(text, &v, &end);
    if (got == 0 || (got > 0 && *end)) {
        tool_usage_error(cli, "%s: \"%s\" is not a whole number", opt, text);
        return 0;
    }
    if (got < 0 || v < lo || v > hi) {
        tool_usage_error(cli, "%s: %s is outside %ld..%ld", opt, text, lo, hi);
        return 0;
    }
    *out = (int)v;
    return 1;
}

int tool_parse_size(const tool_cli *cli, const char *opt, const char *text, int max, int *w,
                    int *h)
{
    const char *end = text, *x;
    long a = 0, b = 0;
    if (scan_long(text, &a, &end) != 1 || (*end != 'x' && *end != 'X') ||
        (x = end + 1, scan_long(x, &b, &end) != 1) || *end) {
        tool_usage_error(cli, "%s: \"%s\" is not a size WIDTHxHEIGHT (e.g. 320x240)", opt, text);
        return 0;
    }
    if (a < 1 || b < 1 || a > max || b > max) {
        tool_usage_error(cli, "%s: %s: the width and height must be 1..%d", opt, text, max);
        return 0;
    }
    *w = (int)a;
    *h = (int)b;
    return 1;
}

int tool_ends_with_ci(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix), i;
    if (n < k)
        return 0;
    for (i = 0; i < k; i++)
        if (tolower((unsigned char)s[n - k + i]) != suffix[i])
            return 0;
    return 1;
}

tool_format tool_format_of(const char *path)
{
    if (tool_ends_with_ci(path, ".m3g"))
        return TOOL_FORMAT_M3G;
    if (tool_ends_with_ci(path, ".png"))
        return TOOL_FORMAT_PNG;
    if (tool_ends_with_ci(path, ".gif"))
        return TOOL_FORMAT_GIF;
    return TOOL_FORMAT_UNKNOWN;
}
