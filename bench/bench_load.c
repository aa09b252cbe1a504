/*
 * bench_load.c - .m3g load speed: MB/s and objects/s for the largest real
 * files (zlib and raw sections), and peak heap per MB of file, through
 * m3g_loader_load from memory (no file I/O in the timing). Figures only.
 */
#include "bench_util.h"

#include <m3g/m3g.h>

#ifndef M3G_BENCH_DATA_DIR
#error "M3G_BENCH_DATA_DIR names tests/data/m3g"
#endif

static const char *const files[] = {
    "kitune-miko.m3g", /* zlib, 235 KiB */
    "test.m3g",        /* zlib, 132 KiB */
    "scene.m3g",       /* raw, 75 KiB */
    "monkey_step1.m3g" /* raw, 28 KiB */
};

static uint8_t *read_file(const char *name, size_t *size)
{
    char path[1024];
    FILE *f;
    long n;
    uint8_t *data = NULL;
    snprintf(path, sizeof path, "%s/%s", M3G_BENCH_DATA_DIR, name);
    f = fopen(path, "rb");
    if (!f)
        return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) > 0 && fseek(f, 0, SEEK_SET) == 0 &&
        (data = malloc((size_t)n)) != NULL && fread(data, 1, (size_t)n, f) != (size_t)n) {
        free(data);
        data = NULL;
    }
    *size = data ? (size_t)n : 0;
    fclose(f);
    return data;
}

/* Distinct objects reachable from the roots (small scenes: a linear seen-list). */
static int count_objects(m3g_object **roots, int n)
{
    m3g_object **seen = NULL, **stack = NULL;
    int seen_n = 0, cap = 0, top = 0, stack_cap = 0, i;
    for (i = 0; i < n; i++) {
        if (top == stack_cap) {
            stack_cap = stack_cap ? 2 * stack_cap : 64;
            stack = realloc(stack, (size_t)stack_cap * sizeof *stack);
        }
        stack[top++] = roots[i];
    }
    while (top > 0) {
        m3g_object *o = stack[--top];
        int k, refs = 0, dup = 0;
        for (k = 0; k < seen_n && !dup; k++)
            dup = seen[k] == o;
        if (dup)
            continue;
        if (seen_n == cap) {
            cap = cap ? 2 * cap : 64;
            seen = realloc(seen, (size_t)cap * sizeof *seen);
        }
        seen[seen_n++] = o;
        m3g_object_get_references(o, NULL, 0, &refs);
        while (top + refs > stack_cap) {
            stack_cap = stack_cap ? 2 * stack_cap : 64;
            stack = realloc(stack, (size_t)stack_cap * sizeof *stack);
        }
        m3g_object_get_references(o, stack + top, refs, &refs);
        top += refs;
    }
    free(seen);
    free(stack);
    return seen_n;
}

/* --file=NAME: only that file (for profiling one load). */
static int parse_file_only(const char *arg, void *ctx)
{
    if (strncmp(arg, "--file=", 7) != 0)
        return 1;
    *(const char **)ctx = arg + 7;
    return 0;
}

int main(int argc, char **argv)
{
    bench_options o;
    int f, status = 0;
    const char *only = NULL;
    int rc = bench_parse(argc, argv, &o, parse_file_only, &only);
    if (rc) {
        bench_usage(argv[0], " [--file=NAME]\n  --file=NAME  only that file of the list");
        return rc > 0 ? 0 : 2;
    }
    bench_install_allocator();
    printf("m3g_loader_load from memory, median of %d runs%s\n", o.runs,
           o.quick ? "  [--quick: figures are NOT meaningful]" : "");
    printf("%-18s %9s %8s %10s %10s %10s %12s %9s %9s %9s\n", "file", "bytes", "objects",
           "us/load", "MB/s", "best MB/s", "objects/s", "peak/MB", "kept/MB", "extra/MB");
    for (f = 0; f < (int)(sizeof files / sizeof files[0]); f++) {
        size_t size;
        uint8_t *data = read_file(files[f], &size);
        double runs[101];
        int r, objects = 0, calls = 0;
        int64_t peak = 0, kept = 0;
        char err[256];
        if (only && strcmp(only, files[f]) != 0) {
            free(data);
            continue;
        }
        if (!data) {
            printf("%-18s missing\n", files[f]);
            status = 1;
            continue;
        }
        for (r = 0; r < o.runs; r++) {
            int64_t t0 = bench_now_ns(), t1;
            int n = 0;
            do {
                m3g_object **roots = NULL;
                int count = 0;
                int64_t base = bench_alloc.live_bytes;
                bench_alloc.peak_bytes = base;
                if (m3g_loader_load(data, size, NULL, &roots, &count, err, sizeof err) != M3G_OK) {
                    printf("%-18s load failed: %s\n", files[f], err);
                    status = 1;
                    break;
                }
                if (bench_alloc.peak_bytes - base > peak)
                    peak = bench_alloc.peak_bytes - base;
                kept = bench_alloc.live_bytes - base;
                if (!objects)
                    objects = count_objects(roots, count);
                m3g_loader_free_roots(roots, count);
                n++;
                t1 = bench_now_ns();
            } while (!o.quick && (double)(t1 - t0) < o.cell_ms * 1e6);
            if (status)
                break;
            runs[r] = (double)(bench_now_ns() - t0) / (n ? n : 1);
            calls += n;
        }
        if (!status && calls > 0) {
            double ns = bench_median(runs, o.runs), best = runs[0];
            double mb = (double)size / (1024.0 * 1024.0), per = 1024.0 * 1024.0 * mb;
            for (r = 1; r < o.runs; r++)
                if (runs[r] < best)
                    best = runs[r];
            printf("%-18s %9zu %8d %10.1f %10.1f %10.1f %12.0f %9.2f %9.2f %9.2f\n", files[f],
                   size, objects, ns / 1e3, mb / (ns * 1e-9), mb / (best * 1e-9),
                   objects / (ns * 1e-9), (double)peak / per, (double)kept / per,
                   (double)(peak - kept) / per);
        }
        free(data);
    }
    printf("peak/MB = the most allocated at once during one load, in MB per MB of file; kept/MB =\n"
           "what the loaded objects hold afterwards; extra/MB = peak - kept, the loader's own\n"
           "working memory at its peak\n");
    status |= bench_report_allocator();
    return status;
}
