/* fuzz_gltf.c - libFuzzer target for the glTF importer (include/m3g/gltf.h):
 * any input, JSON or GLB, must import or fail with one status, never crash,
 * and leak nothing of the core's allocator (a counting allocator checks;
 * LeakSanitizer sees the C++ heap). The resolver serves the input itself for
 * every external buffer or image URI, so those paths get fuzzed bytes too.
 * What imports is animated, written with the writer and loaded again: what
 * the writer produced from an import must load (else abort: an importer,
 * writer or loader bug). Seeds: the .gltf test files and GLBs packed from
 * them (scripts/fuzz.sh); dictionary tests/fuzz/gltf.dict. */
#include <m3g/m3g.h>
#include <m3g/gltf.h>

#include <stdint.h>
#include <stdlib.h>

static long live_blocks;

static void *count_alloc(void *ctx, size_t size)
{
    void *p = calloc(1, size ? size : 1);
    (void)ctx;
    if (p)
        live_blocks++;
    return p;
}

static void count_release(void *ctx, void *block, size_t size)
{
    (void)ctx;
    (void)size;
    live_blocks--;
    free(block);
}

typedef struct input {
    const uint8_t *data;
    size_t size;
} input;

static m3g_status resolve(void *ctx, const char *uri, m3g_loader_blob *out)
{
    input *in = (input *)ctx;
    (void)uri;
    out->data = in->data;
    out->size = in->size;
    out->release = NULL;
    out->release_ctx = NULL;
    return M3G_OK;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static int init;
    m3g_gltf_options opts;
    m3g_gltf_summary summary;
    m3g_object **roots = NULL;
    int count = 0, i;
    char err[512];
    input in = {data, size};
    if (!init) {
        m3g_allocator a = {count_alloc, count_release, NULL};
        m3g_set_allocator(&a);
        init = 1;
    }
    m3g_gltf_options_init(&opts);
    opts.loader.resolve = resolve;
    opts.loader.resolve_ctx = &in;
    opts.loader.allocation_limit = 16 * 1024 * 1024;
    /* the second animation active, when there is one: both paths */
    opts.active_animation = (int)(size & 1);
    opts.loop = (int)((size >> 1) & 1);
    if (m3g_gltf_import(data, size, &opts, &roots, &count, &summary, err, sizeof err) == M3G_OK) {
        uint8_t *out = NULL;
        size_t out_size = 0;
        for (i = 0; i < count; i++) {
            int32_t validity;
            m3g_object_animate(roots[i], 0, &validity);
            m3g_object_animate(roots[i], 1000, &validity);
        }
        /* the writer may refuse what the format cannot hold (M3G_INVALID_VALUE);
         * what it writes must load */
        if (m3g_writer_write(roots, count, NULL, &out, &out_size, err, sizeof err) == M3G_OK) {
            m3g_object **again = NULL;
            int again_count = 0;
            m3g_loader_options plain;
            m3g_loader_options_init(&plain);
            plain.allocation_limit = 64 * 1024 * 1024;
            if (m3g_loader_load(out, out_size, &plain, &again, &again_count, err, sizeof err) !=
                M3G_OK)
                abort(); /* the writer wrote a file the loader refuses */
            m3g_loader_free_roots(again, again_count);
            m3g_writer_free(out, out_size);
        }
        m3g_loader_free_roots(roots, count);
    }
    if (live_blocks != 0)
        abort(); /* leak */
    return 0;
}
