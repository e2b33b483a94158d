/* The max-mipmap pyramid of a height map, built on the host (kernels/shared/hfr_pyramid.h has
 * the layout and the meaning of every level; kernels/shared/hfr_exact.h traverses it). */
#ifndef HFR_HEIGHT_PYRAMID_H
#define HFR_HEIGHT_PYRAMID_H

#include "base/error.h"
#include "shared/hfr_pyramid.h"

typedef struct HfrHeightPyramid {
    HfrPyramidParams params;
    float *values; /* params.total floats: max ELEVATION per node, level 0 first */
} HfrHeightPyramid;

/* Builds the pyramid of a width x height single-channel map (`texels` as stored, rows top to
 * bottom) for HFR_ADDRESS_WRAP_MODE or HFR_ADDRESS_CLAMP_MODE and HFR_CONVENTION_HEIGHT or
 * HFR_CONVENTION_DEPTH (a depth map stores 1 - elevation). Fails with HFR_ERR_INPUT on bad
 * arguments, a map larger than HFR_PYRAMID_MAX_SIZE, a non-finite texel or when out of memory
 * (too big for this host); `out` is then zeroed. */
HfrStatus hfr_height_pyramid_build(const float *texels, int width, int height, int address,
                                   int convention, HfrHeightPyramid *out, HfrError *err);
/* The same into values, which holds hfr_pyramid_layout(width, height)'s total floats (the
 * derived-map registry allocates it, host/render/derived_maps.c). Same errors; values then undefined. */
HfrStatus hfr_height_pyramid_fill(const float *texels, int width, int height, int address,
                                  int convention, float *values, HfrError *err);
/* Releases the values; safe on a zeroed or already freed pyramid. */
void hfr_height_pyramid_free(HfrHeightPyramid *pyramid);

#endif
