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

#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    m3g_gltf_options opts;
    m3g_gltf_summary summary;
    m3g_object **roots = NULL;
    int count = 0;
    char err[512];
    fuzz_input in = {data, size};
    fuzz_install_allocator();
    m3g_gltf_options_init(&opts);
    opts.loader.resolve = fuzz_resolve;
    opts.loader.resolve_ctx = &in;
    opts.loader.allocation_limit = 16 * 1024 * 1024;
    /* the second animation active, when there is one: both paths */
    opts.active_animation = (int)(size & 1);
    opts.loop = (int)((size >> 1) & 1);
    if (m3g_gltf_import(data, size, &opts, &roots, &count, &summary, err, sizeof err) == M3G_OK) {
        fuzz_animate_write_reload(roots, count);
    }
    fuzz_check_no_leak();
    return 0;
}
