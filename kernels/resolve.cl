/* Resolve: the visibility buffer into the common hit buffer, so the same shading, shadows, AOVs
 * and metrics apply to the tessellated surface. Each pixel whose nearest micro-triangle belongs
 * to the chunk just rasterized casts its primary ray (hfr_primary.h) against that triangle:
 * the ray's barycentrics are the perspective-correct ones at the pixel centre, and uv,
 * elevation and position are interpolated with them (kernels/shared/hfr_tess_resolve.h). */
#pragma OPENCL FP_CONTRACT OFF

#include "shared/hfr_primary.h"
#include "shared/hfr_tess_resolve.h"

#define HFR_VIS_EMPTY 0xFFFFFFFFFFFFFFFFUL

/* Every pixel a miss and its visibility empty, once per frame. */
__kernel void hfr_resolve_clear(HfrCameraParams cam, __global HfrHit *hits, __global ulong *vis)
{
    int x = (int)get_global_id(0), y = (int)get_global_id(1);
    if (x >= cam.width || y >= cam.height)
        return;
    int idx = y * cam.width + x;
    hits[idx] = hfr_tess_resolve_miss();
    vis[idx] = HFR_VIS_EMPTY;
}

__kernel void hfr_resolve(HfrCameraParams cam, HfrTessChunk chunk, __global const ulong *vis,
                          __global const HfrTessVertex *vertices, __global const uint *indices,
                          __global HfrHit *hits)
{
    int x = (int)get_global_id(0), y = (int)get_global_id(1);
    if (x >= cam.width || y >= cam.height)
        return;
    int idx = y * cam.width + x;
    ulong key = vis[idx];
    uint id = (uint)(key & 0xFFFFFFFFUL);
    if (key == HFR_VIS_EMPTY || id < chunk.first_triangle || id - chunk.first_triangle >= chunk.triangle_count)
        return;
    uint t = id - chunk.first_triangle;
    hits[idx] = hfr_tess_resolve_hit(&cam, hfr_primary_direction(&cam, x, y), vertices[indices[3u * t]],
                                     vertices[indices[3u * t + 1u]], vertices[indices[3u * t + 2u]]);
}

/* Covered pixels, for the per-pixel share of the tessellation's fetches. */
__kernel void hfr_resolve_count(HfrCameraParams cam, __global const ulong *vis, volatile __global uint *covered)
{
    int x = (int)get_global_id(0), y = (int)get_global_id(1);
    if (x >= cam.width || y >= cam.height)
        return;
    if (vis[y * cam.width + x] != HFR_VIS_EMPTY)
        atomic_inc(covered);
}

__kernel void hfr_resolve_fetches(HfrCameraParams cam, uint fetches, __global HfrHit *hits)
{
    int x = (int)get_global_id(0), y = (int)get_global_id(1);
    if (x >= cam.width || y >= cam.height)
        return;
    int idx = y * cam.width + x;
    if (hits[idx].flags & HFR_HIT_FLAG_HIT)
        hits[idx].fetches = fetches;
}
