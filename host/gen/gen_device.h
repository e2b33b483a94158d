/* Runs the generate kernels (kernels/generate.cl) for one resolved pattern. */
#ifndef HFR_GEN_DEVICE_H
#define HFR_GEN_DEVICE_H

#include <stddef.h>

#include "cl/cl_runtime.h"
#include "base/error.h"
#include "shared/hfr_patterns.h"

/* The maps of one pattern, size x size texels, rows top to bottom. */
typedef struct HfrGenMaps {
    int size;
    float *height; /* 1 value per texel, [0, 1] */
    float *albedo; /* linear RGBA, A = 1 */
    float *normal; /* encoded (n + 1) / 2 in RGB, A = 1 */
} HfrGenMaps;

typedef struct HfrGenDevice {
    cl_program program;
    cl_kernel surface, normal;
    double build_seconds;
    int build_from_cache;
} HfrGenDevice;

HfrStatus hfr_gen_device_open(HfrClContext *ctx, int use_cache, HfrGenDevice *dev, HfrError *err);
void hfr_gen_device_close(HfrGenDevice *dev);
/* Fills *maps (malloc'd; free with hfr_gen_device_free_maps). local is the 2-D local work
 * size, or NULL to let the driver choose; the output does not depend on it. */
HfrStatus hfr_gen_device_run(HfrClContext *ctx, const HfrGenDevice *dev, const HfrGenParams *p,
                             const size_t *local, HfrGenMaps *maps, HfrError *err);
void hfr_gen_device_free_maps(HfrGenMaps *maps);

#endif
