/* Per-pixel relief: turns each base-quad hit into the technique's hit on the height field. */
#include "shared/hfr_pixel.h"

__kernel void hfr_march(HfrCameraParams cam, HfrSurfaceParams surf, HfrMaterialParams mat,
                        HfrTechniqueParams tech, HfrPyramidParams pyramid_params,
                        __global HfrHit *hits, __global const float *height_map,
                        __global const float *pyramid)
{
    int x = (int)get_global_id(0), y = (int)get_global_id(1);
    if (x >= cam.width || y >= cam.height)
        return;
    HfrPixelScene s;
    s.cam = cam;
    s.surf = surf;
    s.mat = mat;
    s.tech = tech;
    s.pyramid = pyramid_params;
    HfrPixelMaps m = {height_map, 0, 0, pyramid};
    int idx = y * cam.width + x;
    hits[idx] = hfr_pixel_march(&s, &m, hits[idx], x, y);
}
