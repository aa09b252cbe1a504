/* fuzz_util.h - what the libFuzzer targets share: a counting allocator (a
 * leak aborts), a resolver that serves the input itself for every URI, and
 * the check that whatever was imported animates, writes and loads again. */
#ifndef M3G_FUZZ_UTIL_H
#define M3G_FUZZ_UTIL_H

#include <m3g/m3g.h>

#include <stdint.h>
#include <stdlib.h>

static long fuzz_live_blocks;

static void *fuzz_count_alloc(void *ctx, size_t size)
{
    void *p = calloc(1, size ? size : 1);
    (void)ctx;
    if (p)
        fuzz_live_blocks++;
    return p;
}

static void fuzz_count_release(void *ctx, void *block, size_t size)
{
    (void)ctx;
    (void)size;
    fuzz_live_blocks--;
    free(block);
}

/* Installs the counting allocator once per process. */
static void fuzz_install_allocator(void)
{
    static int done;
    if (!done) {
        m3g_allocator a = {fuzz_count_alloc, fuzz_count_release, NULL};
        m3g_set_allocator(&a);
        done = 1;
    }
}

typedef struct fuzz_input {
    const uint8_t *data;
    size_t size;
} fuzz_input;

/* m3g_loader_resolve_fn: every URI gets the input's bytes (nested files,
 * loops, fuzzed buffers and images). */
static m3g_status fuzz_resolve(void *ctx, const char *uri, m3g_loader_blob *out)
{
    const fuzz_input *in = (const fuzz_input *)ctx;
    (void)uri;
    out->data = in->data;
    out->size = in->size;
    out->release = NULL;
    out->release_ctx = NULL;
    return M3G_OK;
}

/* Animates the roots at 0 and 1000 ms, writes them and loads what was
 * written (aborts if the loader refuses the writer's file: a writer or
 * loader bug), then frees the roots. The writer may refuse what the
 * format cannot hold (M3G_INVALID_VALUE). */
static void fuzz_animate_write_reload(m3g_object **roots, int count)
{
    uint8_t *out = NULL;
    size_t out_size = 0;
    char err[256];
    int i;
    for (i = 0; i < count; i++) {
        int32_t validity;
        m3g_object_animate(roots[i], 0, &validity);
        m3g_object_animate(roots[i], 1000, &validity);
    }
    if (m3g_writer_write(roots, count, NULL, &out, &out_size, err, sizeof err) == M3G_OK) {
        m3g_object **again = NULL;
        int again_count = 0;
        m3g_loader_options plain;
        m3g_loader_options_init(&plain);
        plain.allocation_limit = 64 * 1024 * 1024;
        if (m3g_loader_load(out, out_size, &plain, &again, &again_count, err, sizeof err) !=
            M3G_OK)
            abort();
        m3g_loader_free_roots(again, again_count);
        m3g_writer_free(out, out_size);
    }
    m3g_loader_free_roots(roots, count);
}

/* After each input: nothing of the core's allocator may be left. */
static void fuzz_check_no_leak(void)
{
    if (fuzz_live_blocks != 0)
        abort();
}

#endif
