/* tool_options.h - the command line the three tools share: one getopt_long
 * loop that adds --help and --version, the exit statuses, checked numbers
 * and sizes, and the output format told by a file name. Tools only. */
#ifndef M3G_TOOL_OPTIONS_H
#define M3G_TOOL_OPTIONS_H

#include <getopt.h>

/* Every tool's exit status. */
enum {
    TOOL_EXIT_OK = 0,    /* done (also --help, --version) */
    TOOL_EXIT_INPUT = 1, /* a file could not be read, imported, rendered or written */
    TOOL_EXIT_USAGE = 2  /* a bad command line: nothing was read or written */
};

typedef struct tool_cli {
    const char *name;     /* "m3g-render", the prefix of every message */
    const char *synopsis; /* the arguments after the name */
    const char *about;    /* what the tool does, a few lines */
    const char *options;  /* the tool's options, one a line, for --help */
    /* the tool's own options ({0} ended; --help and --version are added),
     * each val a distinct code > 255 or its short letter */
    const struct option *longopts;
    const char *shortopts; /* the short letters of longopts (getopt syntax) */
} tool_cli;

/* tool_next_option's answer when the tool must now exit. */
#define TOOL_OPT_EXIT (-2)

/* The next option of argv through getopt_long (options and file names may
 * be mixed; "--" ends the options): its val, with its value in optarg; -1
 * when no option is left (the file names are then argv[optind..argc-1]);
 * TOOL_OPT_EXIT with *rc set when the tool must exit: --help and --version
 * print on stdout (*rc 0); an unknown option or one without its value is
 * said on stderr (*rc 2). */
int tool_next_option(const tool_cli *cli, int argc, char **argv, int *rc);

/* "NAME: MESSAGE" and "Try 'NAME --help'." on stderr; returns 2. */
int tool_usage_error(const tool_cli *cli, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* "NAME: MESSAGE" on stderr; returns 1. */
int tool_input_error(const tool_cli *cli, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* *out <- text as a whole decimal number in lo..hi: 1; else a usage error
 * naming opt and the text ("not a whole number", "outside lo..hi"): 0. */
int tool_parse_int(const tool_cli *cli, const char *opt, const char *text, long lo, long hi,
                   int *out);

/* *w, *h <- text "WxH", each a whole number in 1..max: 1; else a usage
 * error naming opt: 0. */
int tool_parse_size(const tool_cli *cli, const char *opt, const char *text, int max, int *w,
                    int *h);

/* What a file name's extension says (any case). */
typedef enum tool_format {
    TOOL_FORMAT_UNKNOWN = 0,
    TOOL_FORMAT_M3G, /* .m3g */
    TOOL_FORMAT_PNG, /* .png */
    TOOL_FORMAT_GIF  /* .gif */
} tool_format;

tool_format tool_format_of(const char *path);

/* 1 when s ends in suffix, a lower-case ASCII string, in any case; else 0. */
int tool_ends_with_ci(const char *s, const char *suffix);

#endif
