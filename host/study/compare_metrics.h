/* hfr compare's metrics: the per-pixel error kernel (kernels/metrics.cl) and the host
 * reduction of its output into one results row. */
#ifndef HFR_COMPARE_METRICS_H
#define HFR_COMPARE_METRICS_H

#include <stddef.h>

#include "cl/cl_runtime.h"
#include "base/error.h"
#include "shared/hfr_metrics.h"

/* A configuration's metrics (docs/compare.md, "Results"). Each mean, RMS and percentage is 0
 * when its population is empty. */
typedef struct HfrCompareStats {
    long ref_pixels;    /* the reference hits: the population of the fetch statistics and
                           of layer_error_pct */
    long both_pixels;   /* both hit: the population of the uv and depth errors */
    long either_pixels; /* either hits: the population of silhouette_pct */
    double rms_uv, max_uv, p99_uv;  /* texels; p99_uv scales the --images heat map */
    double mean_depth, max_depth;   /* world units */
    double mean_depth_pct, max_depth_pct;
    double layer_pct, rms_uv_no_layer, silhouette_pct;
    double fetches_mean, fetches_p99, fetches_max;
} HfrCompareStats;

/* Sums in double in pixel order, percentiles by sorting (nearest rank): deterministic.
 * depth_scale 0 gives 0 % depth errors. */
HfrStatus hfr_compare_metrics_reduce(const HfrPixelError *px, size_t count, double depth_scale,
                                     HfrCompareStats *s, HfrError *err);
/* The nearest-rank percentile (q in (0, 1]) of sorted[0..n-1]; 0 for n = 0. */
double hfr_compare_metrics_percentile(const double *sorted, size_t n, double q);

typedef struct HfrCompareMetrics {
    cl_program program;
    cl_kernel kernel;
} HfrCompareMetrics;

HfrStatus hfr_compare_metrics_open(HfrClContext *ctx, int use_cache, HfrCompareMetrics *m,
                                   HfrError *err);
/* Runs the kernel over p->width x p->height pixels of the two hit buffers; out has one record
 * a pixel. */
HfrStatus hfr_compare_metrics_run(const HfrCompareMetrics *m, HfrClContext *ctx,
                                  const HfrMetricsParams *p, const HfrHit *ref,
                                  const HfrHit *test, HfrPixelError *out, HfrError *err);
void hfr_compare_metrics_close(HfrCompareMetrics *m);

#endif
