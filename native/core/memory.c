/* memory.c - allocator hooks (the only process-wide state of the core). */
#include "m3g_internal.h"
#include <stdlib.h>

static void *default_alloc(void *ctx, size_t size)
{
    (void)ctx;
    return malloc(size);
}
static void default_release(void *ctx, void *block, size_t size)
{
    (void)ctx;
    (void)size;
    free(block);
}

static m3g_allocator g_allocator = {default_alloc, default_release, NULL};

void m3g_set_allocator(const m3g_allocator *allocator)
{
    if (allocator && allocator->alloc && allocator->release) {
        g_allocator = *allocator;
    } else {
        g_allocator.alloc = default_alloc;
        g_allocator.release = default_release;
        g_allocator.ctx = NULL;
    }
}

void *m3g_alloc(size_t size)
{
    void *p;
    if (size == 0)
        size = 1;
    p = g_allocator.alloc(g_allocator.ctx, size);
    if (p)
        memset(p, 0, size);
    return p;
}

void m3g_free(void *block, size_t size)
{
    if (block)
        g_allocator.release(g_allocator.ctx, block, size == 0 ? 1 : size);
}

void *m3g_alloc_array(size_t n, size_t elem)
{
    if (elem != 0 && n > ((size_t)-1) / elem)
        return NULL;
    return m3g_alloc(n * elem);
}

void m3g_free_array(void *block, size_t n, size_t elem)
{
    m3g_free(block, n * elem);
}
