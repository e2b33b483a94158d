/* Per-pixel error of a technique's hit against the reference hit (hfr compare). Compiled by the
 * host (unit tests) and by OpenCL C (kernels/metrics.cl); the host reduces the per-pixel records
 * into a results row (host/study/compare_metrics.c). */
#ifndef HFR_METRICS_H
#define HFR_METRICS_H

#include "hfr_types.h"

/* A hit-uv error above this many texels means the linear search skipped a feature (a layer)
 * rather than refining the right one imprecisely. */
#define HFR_METRICS_LAYER_TEXELS 1.0f

#define HFR_METRICS_REF_HIT 1u   /* the reference hits */
#define HFR_METRICS_TEST_HIT 2u  /* the technique hits */
#define HFR_METRICS_BOTH_HIT 4u  /* both hit: uv_texels and depth_err are defined */
#define HFR_METRICS_ONE_HIT 8u   /* exactly one hits: a silhouette disagreement */
#define HFR_METRICS_LAYER 16u    /* both hit and uv_texels > HFR_METRICS_LAYER_TEXELS */

typedef struct HfrMetricsParams {
    hfr_int width, height;       /* image size (pixels) */
    hfr_int texels_u, texels_v;  /* height map size: uv errors are in its texels */
    hfr_int pad0, pad1, pad2, pad3;
} HfrMetricsParams;

/* One pixel's errors; zero where not both hit. fetches is the technique's (for the host's
 * fetch statistics, so the host reads one buffer). */
typedef struct HfrPixelError {
    float uv_texels; /* |test uv - ref uv| in texels (tiled uv: no wrap folding, same ray) */
    float depth_err; /* |test depth - ref depth|, camera depth in world units */
    hfr_uint flags;  /* HFR_METRICS_* */
    hfr_uint fetches;
} HfrPixelError;

HFR_STATIC_ASSERT(sizeof(HfrMetricsParams) == 32, "HfrMetricsParams layout");
HFR_STATIC_ASSERT(sizeof(HfrPixelError) == 16, "HfrPixelError layout");

HFR_INLINE HfrPixelError hfr_metrics_pixel(HfrHit ref, HfrHit test, HfrMetricsParams p)
{
    HfrPixelError e;
    hfr_uint r = (ref.flags & HFR_HIT_FLAG_HIT) ? HFR_METRICS_REF_HIT : 0u;
    hfr_uint t = (test.flags & HFR_HIT_FLAG_HIT) ? HFR_METRICS_TEST_HIT : 0u;
    e.uv_texels = 0.0f;
    e.depth_err = 0.0f;
    e.fetches = test.fetches;
    e.flags = r | t;
    if (r && t) {
        float du = (test.u - ref.u) * (float)p.texels_u;
        float dv = (test.v - ref.v) * (float)p.texels_v;
        e.uv_texels = hfr_sqrt(du * du + dv * dv);
        e.depth_err = hfr_fabs(test.depth - ref.depth);
        e.flags |= HFR_METRICS_BOTH_HIT;
        if (e.uv_texels > HFR_METRICS_LAYER_TEXELS)
            e.flags |= HFR_METRICS_LAYER;
    } else if (r || t) {
        e.flags |= HFR_METRICS_ONE_HIT;
    }
    return e;
}

#endif
