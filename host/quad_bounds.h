/* Where the base quad can appear on screen: a pixel box that holds every pixel whose primary
 * ray may meet the quad, so the packet march can write a block of sky without casting its 16
 * rays (78 % of the default scene's 1080p frame misses the quad). */
#ifndef HFR_QUAD_BOUNDS_H
#define HFR_QUAD_BOUNDS_H

#include <CL/cl.h>

#include "shared/hfr_types.h"

/* {x_min, x_max, y_min, y_max} in pixels, inclusive, with a 2-pixel margin against rounding;
 * the whole range of int when the quad reaches behind the camera's plane (no box then). */
void hfr_quad_bounds(const HfrCameraParams *cam, const HfrSurfaceParams *surf, cl_int bounds[4]);

#endif
