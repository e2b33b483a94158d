/* Per-pixel relief: turns each base-quad hit into the technique's hit on the height field. */
#include "shared/hfr_primary.h"
#include "shared/hfr_technique.h"

__kernel void hfr_march(HfrCameraParams cam, HfrSurfaceParams surf, HfrMaterialParams mat,
                        HfrTechniqueParams tech, HfrPyramidParams pyramid_params,
                        __global HfrHit *hits, __global const float *height_map,
                        __global const float *pyramid)
{
    int x = (int)get_global_id(0), y = (int)get_global_id(1);
    if (x >= cam.width || y >= cam.height)
        return;
    int idx = y * cam.width + x;
    HfrHit base = hits[idx];
    if (!(base.flags & HFR_HIT_FLAG_HIT))
        return;
    HfrHeightField hf = {height_map, mat.height_width, mat.height_height, surf.address,
                         mat.convention};
    HfrReliefRay ray = hfr_relief_ray(&surf, &mat, &cam, hfr_primary_direction(&cam, x, y),
                                      base.u, base.v, base.depth, tech.reference_plane);
    HfrMarchResult res = hfr_technique_march(&hf, pyramid, &pyramid_params, &ray, &tech);
    hits[idx] = hfr_technique_hit(&ray, &res, &surf, &tech);
}
