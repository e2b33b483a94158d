/* Primary rays: one work-item per pixel writes the base frame its ray meets on the quad. */
#include "shared/hfr_primary.h"

__kernel void hfr_primary(HfrCameraParams cam, HfrSurfaceParams surf, __global HfrBaseFrame *frames)
{
    int x = (int)get_global_id(0), y = (int)get_global_id(1);
    if (x >= cam.width || y >= cam.height)
        return;
    frames[y * cam.width + x] = hfr_primary_frame(&cam, &surf, x, y);
}
