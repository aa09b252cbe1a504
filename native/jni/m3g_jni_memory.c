/*
 * m3g_jni_memory.c - the core's allocator as the JNI library installs it:
 * malloc/free plus a count of the native bytes in use, which the Java
 * Reclaimer reads to decide when collected peers are worth looking for (the
 * Java collector sees only the tiny peers, never the native objects behind
 * them), and the same for the glue's own blocks (m3gjni_malloc).
 *
 * The counters are plain integers, not atomics: the core only allocates
 * inside a JNI entry, and every entry holds the one Native lock (64-bit
 * atomics would need libatomic on ARMv5TE).
 */
#include "m3g_jni_peer.h"

#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static uint64_t g_live;      /* footprint of the blocks not yet released */
static uint64_t g_allocated; /* footprint of every block ever handed out */

/* What a block costs the C library's heap, not just what was asked for: a
 * size word in front, rounded up to two words (glibc's chunk layout; other
 * mallocs are close). Counting only `size` would undercount the many small
 * blocks of a scene by up to half. Needs only the size, so release (which
 * is given the asked-for size) subtracts exactly what alloc added. */
static uint64_t footprint(size_t size)
{
    const size_t word = sizeof(size_t);
    size_t unit = 2 * word;
    size_t need = size + word;
    if (need < size) { /* overflow: malloc refuses such a size anyway */
        return (uint64_t)size;
    }
    need = (need + unit - 1) / unit * unit;
    return (uint64_t)(need < 2 * unit ? 2 * unit : need);
}

static void *counting_alloc(void *ctx, size_t size)
{
    (void)ctx;
    void *p = malloc(size);
    if (p != NULL) {
        uint64_t f = footprint(size);
        g_live += f;
        g_allocated += f;
    }
    return p;
}

static void counting_release(void *ctx, void *block, size_t size)
{
    (void)ctx;
    uint64_t f = footprint(size);
    /* The core releases with the size it asked for (the C suite checks), so
     * this never clamps; if it did, a wrapped count would make the Reclaimer
     * hint a collection at every peer. */
    g_live -= f <= g_live ? f : g_live;
    free(block);
}

/* In front of each glue block: its size, padded so the block keeps the
 * alignment malloc gives. */
typedef union glue_header {
    size_t size;
    max_align_t align;
} glue_header;

void *m3gjni_malloc(size_t size)
{
    if (size > SIZE_MAX - sizeof(glue_header)) {
        return NULL;
    }
    glue_header *h = counting_alloc(NULL, sizeof *h + size);
    if (h == NULL) {
        return NULL;
    }
    h->size = sizeof *h + size;
    return h + 1;
}

void *m3gjni_calloc(size_t count, size_t size)
{
    if (size != 0 && count > SIZE_MAX / size) {
        return NULL;
    }
    void *p = m3gjni_malloc(count * size);
    if (p != NULL) {
        memset(p, 0, count * size);
    }
    return p;
}

void m3gjni_free(void *block)
{
    if (block != NULL) {
        glue_header *h = (glue_header *)block - 1;
        counting_release(NULL, h, h->size);
    }
}

void m3gjni_install_allocator(void)
{
    static const m3g_allocator counting = {counting_alloc, counting_release, NULL};
    m3g_set_allocator(&counting);
}

JNIEXPORT jlong JNICALL M3GJNI_FN(nativeBytesLive)(JNIEnv *env, jclass cls)
{
    (void)env;
    (void)cls;
    return (jlong)g_live;
}

JNIEXPORT jlong JNICALL M3GJNI_FN(nativeBytesAllocated)(JNIEnv *env, jclass cls)
{
    (void)env;
    (void)cls;
    return (jlong)g_allocated;
}
