/* Primary rays: one work-item per pixel writes the base-quad hit into the hit buffer. */
#include "shared/hfr_primary.h"

__kernel void hfr_primary(HfrCameraParams cam, HfrSurfaceParams surf, float reference_plane,
                          __global HfrHit *hits)
{
    int x = (int)get_global_id(0), y = (int)get_global_id(1);
    if (x >= cam.width || y >= cam.height)
        return;
    hits[y * cam.width + x] = hfr_primary_hit(&cam, &surf, reference_plane, x, y);
}
