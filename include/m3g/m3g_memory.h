/*
 * m3g_memory.h - allocator hooks.
 *
 * The only process-wide state of the library: set them once, before any
 * object is created, and never while objects allocated with the previous
 * hooks are alive.
 */
#ifndef M3G_MEMORY_H
#define M3G_MEMORY_H

#include "m3g_types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct m3g_allocator {
    /* Returns a block of at least `size` bytes aligned for any type, or NULL. */
    void *(*alloc)(void *ctx, size_t size);
    /* Releases a block from alloc (never called with NULL). `size` is the size
     * that was asked for. */
    void (*release)(void *ctx, void *block, size_t size);
    void *ctx;
} m3g_allocator;

/* Installs `allocator` (copied), or the C library's malloc/free when NULL. */
M3G_API void m3g_set_allocator(const m3g_allocator *allocator);

#ifdef __cplusplus
}
#endif
#endif
