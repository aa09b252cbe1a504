/* fuzz_loader.c - libFuzzer target: any input must load or fail with one
 * status, never crash, and leak nothing (a counting allocator checks). The
 * resolver serves the input itself for every URI (nested files, loops).
 * What loads is animated, written back with the writer and loaded again:
 * a file the writer produced must load (else abort: a writer or loader bug).
 * The inputs come from m3g_mutator.c (structure-aware); the fuzz build's
 * loader takes a wrong checksum or TotalFileSize, so byte mutations reach
 * the object parsers too. */
#include <m3g/m3g.h>

#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    m3g_loader_options opts;
    m3g_object **roots = NULL;
    int count = 0;
    char err[256];
    fuzz_input in = {data, size};
    fuzz_install_allocator();
    m3g_loader_options_init(&opts);
    opts.resolve = fuzz_resolve;
    opts.resolve_ctx = &in;
    opts.allocation_limit = 16 * 1024 * 1024;
    if (m3g_loader_load(data, size, &opts, &roots, &count, err, sizeof err) == M3G_OK) {
        /* external references were inlined by the load: what is written
         * stands alone */
        fuzz_animate_write_reload(roots, count);
    }
    fuzz_check_no_leak();
    return 0;
}
