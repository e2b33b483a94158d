/* The frames' large arrays (hit and colour buffers), recycled within the process: a freed
 * frame's arrays are kept for the next frame of the same size. A 1080p frame's 100 MB of fresh
 * memory are 24 k page faults at first touch, which cost the first stage that writes them (the
 * packet march, the primary loop natively) ~20 ms and most of its run-to-run noise; `hfr compare`,
 * `grid` and `bench` render many frames of one size. Kernels and the native loops write every
 * pixel, so what a recycled array held never shows. Single-threaded, like the host code that
 * makes frames. */
#ifndef HFR_FRAME_POOL_H
#define HFR_FRAME_POOL_H

#include <stddef.h>

/* An array of `bytes` aligned to `align` (a power of two): a kept one if its size matches,
 * else a new one. NULL when out of memory. */
void *hfr_frame_pool_take(size_t bytes, size_t align);
/* Keeps the array (from hfr_frame_pool_take) for a later frame; NULL is ignored. */
void hfr_frame_pool_give(void *array, size_t bytes);
/* Frees the kept arrays (also done at exit). */
void hfr_frame_pool_drain(void);

#endif
