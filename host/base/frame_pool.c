#define _POSIX_C_SOURCE 200809L
#include "base/frame_pool.h"

#include <stdint.h>
#include <stdlib.h>

/* One frame's two arrays, and a second frame's (`hfr compare` holds the exact reference). */
#define POOL_SLOTS 4
#define POOL_ALIGN ((size_t)4096) /* every array page-aligned: fits any request up to a page */

typedef struct Kept {
    void *array;
    size_t bytes;
} Kept;

static Kept pool[POOL_SLOTS];
static int drain_registered;

void hfr_frame_pool_drain(void)
{
    for (int i = 0; i < POOL_SLOTS; i++) {
        free(pool[i].array);
        pool[i].array = NULL;
        pool[i].bytes = 0;
    }
}

void *hfr_frame_pool_take(size_t bytes, size_t align)
{
    for (int i = 0; i < POOL_SLOTS; i++) /* given arrays may come from malloc: check */
        if (pool[i].array && pool[i].bytes == bytes && (uintptr_t)pool[i].array % align == 0) {
            void *p = pool[i].array;
            pool[i].array = NULL;
            return p;
        }
    void *p = NULL;
    return posix_memalign(&p, align > POOL_ALIGN ? align : POOL_ALIGN, bytes) == 0 ? p : NULL;
}

void hfr_frame_pool_give(void *array, size_t bytes)
{
    if (!array)
        return;
    if (!drain_registered)
        drain_registered = atexit(hfr_frame_pool_drain) == 0;
    int slot = 0; /* a free slot, else the first kept array makes room */
    for (int i = 0; i < POOL_SLOTS; i++)
        if (!pool[i].array) {
            slot = i;
            break;
        }
    free(pool[slot].array);
    pool[slot].array = array;
    pool[slot].bytes = bytes;
}
