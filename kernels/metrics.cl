/* hfr compare: per-pixel error of a technique's hit buffer against the reference's. */
#include "shared/hfr_metrics.h"

__kernel void hfr_metrics(HfrMetricsParams p, __global const HfrHit *ref,
                          __global const HfrHit *test, __global HfrPixelError *out)
{
    int x = (int)get_global_id(0), y = (int)get_global_id(1);
    if (x >= p.width || y >= p.height)
        return;
    int idx = y * p.width + x;
    out[idx] = hfr_metrics_pixel(ref[idx], test[idx], p);
}
