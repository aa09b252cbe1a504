/*
 * bench_util.h - small helpers shared by the C benchmarks: a monotonic
 * clock, a median, command-line options and a counting allocator (installed
 * through m3g_set_allocator) that shows both leaks and allocations in the
 * hot path. Header-only; bench-internal.
 */
#ifndef M3G_BENCH_UTIL_H
#define M3G_BENCH_UTIL_H

#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif
#include <m3g/m3g.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static inline int64_t bench_now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

static int bench_cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Median of v[0..n-1] (sorts v). */
static inline double bench_median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, bench_cmp_double);
    return (n % 2) ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Options common to both benchmarks. */
typedef struct bench_options {
    int quick;      /* --quick: a handful of calls per cell (sanitizer/CI check) */
    double cell_ms; /* --cell-ms=X: measuring time per cell (default 250) */
    int runs;       /* --runs=N: timed runs per cell, median reported (default 11) */
} bench_options;

static inline void bench_usage(const char *prog, const char *extra)
{
    fprintf(stderr,
            "usage: %s [--quick] [--cell-ms=MS] [--runs=N]%s\n"
            "  --quick      run every cell a few calls only (checks, not figures)\n"
            "  --cell-ms=MS time spent measuring each cell (default 250)\n"
            "  --runs=N     timed runs per cell; the median is printed (default 11)\n",
            prog, extra ? extra : "");
}

/* Parses the common options; returns 0 on success, 1 for --help, -1 on error.
 * Unknown arguments are left to `other` (may be NULL), which returns 0 when
 * it accepted the argument. */
static inline int bench_parse(int argc, char **argv, bench_options *o,
                              int (*other)(const char *arg, void *ctx), void *ctx)
{
    o->quick = 0;
    o->cell_ms = 250.0;
    o->runs = 11;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--quick"))
            o->quick = 1;
        else if (!strncmp(a, "--cell-ms=", 10))
            o->cell_ms = atof(a + 10);
        else if (!strncmp(a, "--runs=", 7))
            o->runs = atoi(a + 7);
        else if (!strcmp(a, "--help") || !strcmp(a, "-h"))
            return 1;
        else if (!other || other(a, ctx) != 0) {
            fprintf(stderr, "unknown argument: %s\n", a);
            return -1;
        }
    }
    if (o->cell_ms <= 0.0 || o->runs < 1 || o->runs > 101) {
        fprintf(stderr, "bad --cell-ms or --runs\n");
        return -1;
    }
    if (o->quick)
        o->runs = 1;
    return 0;
}

/* Counting allocator ------------------------------------------------------ */

typedef struct bench_alloc_stats {
    int64_t allocs, releases, live_bytes, peak_bytes;
} bench_alloc_stats;

static bench_alloc_stats bench_alloc;

static void *bench_alloc_fn(void *ctx, size_t size)
{
    bench_alloc_stats *s = (bench_alloc_stats *)ctx;
    void *p = malloc(size ? size : 1);
    if (p) {
        s->allocs++;
        s->live_bytes += (int64_t)size;
        if (s->live_bytes > s->peak_bytes)
            s->peak_bytes = s->live_bytes;
    }
    return p;
}

static void bench_release_fn(void *ctx, void *block, size_t size)
{
    bench_alloc_stats *s = (bench_alloc_stats *)ctx;
    s->releases++;
    s->live_bytes -= (int64_t)size;
    free(block);
}

/* Installs the counting allocator; call first thing in main. */
static inline void bench_install_allocator(void)
{
    m3g_allocator a;
    a.alloc = bench_alloc_fn;
    a.release = bench_release_fn;
    a.ctx = &bench_alloc;
    m3g_set_allocator(&a);
}

/* Prints the balance; returns 0 when every block came back. */
static inline int bench_report_allocator(void)
{
    int64_t live = bench_alloc.allocs - bench_alloc.releases;
    printf("allocator: %lld blocks allocated, %lld released, %lld live (%lld bytes), peak %.1f KiB%s\n",
           (long long)bench_alloc.allocs, (long long)bench_alloc.releases, (long long)live,
           (long long)bench_alloc.live_bytes, (double)bench_alloc.peak_bytes / 1024.0,
           live || bench_alloc.live_bytes ? "  <-- LEAK" : "  (all released)");
    return live || bench_alloc.live_bytes ? 1 : 0;
}

/* Defeats dead-code elimination of sampled values. */
static volatile double bench_sink;

#endif
