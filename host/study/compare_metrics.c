#include "study/compare_metrics.h"

#include <stdlib.h>
#include <string.h>

#include "cl/cl_build.h"
#include "cl/cl_errors.h"
#include "cl/cl_launch.h"

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

double hfr_compare_metrics_percentile(const double *sorted, size_t n, double q)
{
    if (n == 0)
        return 0.0;
    double rank = q * (double)n; /* nearest rank: the smallest value with >= q of the data at or below */
    size_t k = (size_t)rank;
    if ((double)k < rank)
        k++;
    return sorted[k > 0 ? k - 1 : 0];
}

typedef struct Sums {
    double uv2, uv2_no_layer, depth;
    long layer, one, no_layer;
} Sums;

static void accumulate(const HfrPixelError *e, Sums *sum, HfrCompareStats *s)
{
    if (e->flags & HFR_METRICS_REF_HIT)
        s->ref_pixels++;
    if (e->flags & (HFR_METRICS_REF_HIT | HFR_METRICS_TEST_HIT))
        s->either_pixels++;
    if (e->flags & HFR_METRICS_ONE_HIT)
        sum->one++;
    if (!(e->flags & HFR_METRICS_BOTH_HIT))
        return;
    double uv = (double)e->uv_texels, depth = (double)e->depth_err;
    s->both_pixels++;
    sum->uv2 += uv * uv;
    sum->depth += depth;
    s->max_uv = uv > s->max_uv ? uv : s->max_uv;
    s->max_depth = depth > s->max_depth ? depth : s->max_depth;
    if (e->flags & HFR_METRICS_LAYER) {
        sum->layer++;
    } else {
        sum->no_layer++;
        sum->uv2_no_layer += uv * uv;
    }
}

static double ratio(double num, long den) { return den > 0 ? num / (double)den : 0.0; }

/* Fetches over the reference's pixels; uv errors over the pixels where both hit. */
static HfrStatus percentiles(const HfrPixelError *px, size_t count, HfrCompareStats *s, HfrError *err)
{
    double *fetches = malloc((count ? count : 1) * sizeof *fetches);
    double *uv = malloc((count ? count : 1) * sizeof *uv);
    size_t nf = 0, nu = 0;
    double fetch_sum = 0.0;
    if (!fetches || !uv) {
        free(fetches);
        free(uv);
        return hfr_error_set(err, HFR_ERR_INTERNAL, "compare: out of host memory");
    }
    for (size_t i = 0; i < count; i++) {
        if (px[i].flags & HFR_METRICS_REF_HIT) {
            fetches[nf++] = (double)px[i].fetches;
            fetch_sum += (double)px[i].fetches;
        }
        if (px[i].flags & HFR_METRICS_BOTH_HIT)
            uv[nu++] = (double)px[i].uv_texels;
    }
    qsort(fetches, nf, sizeof *fetches, compare_doubles);
    qsort(uv, nu, sizeof *uv, compare_doubles);
    s->fetches_mean = nf ? fetch_sum / (double)nf : 0.0;
    s->fetches_p99 = hfr_compare_metrics_percentile(fetches, nf, 0.99);
    s->fetches_max = nf ? fetches[nf - 1] : 0.0;
    s->p99_uv = hfr_compare_metrics_percentile(uv, nu, 0.99);
    free(fetches);
    free(uv);
    return HFR_OK;
}

HfrStatus hfr_compare_metrics_reduce(const HfrPixelError *px, size_t count, double depth_scale,
                                     HfrCompareStats *s, HfrError *err)
{
    Sums sum;
    memset(&sum, 0, sizeof sum);
    memset(s, 0, sizeof *s);
    for (size_t i = 0; i < count; i++)
        accumulate(&px[i], &sum, s);
    s->rms_uv = sqrt(ratio(sum.uv2, s->both_pixels));
    s->rms_uv_no_layer = sqrt(ratio(sum.uv2_no_layer, sum.no_layer));
    s->mean_depth = ratio(sum.depth, s->both_pixels);
    s->mean_depth_pct = depth_scale > 0.0 ? 100.0 * s->mean_depth / depth_scale : 0.0;
    s->max_depth_pct = depth_scale > 0.0 ? 100.0 * s->max_depth / depth_scale : 0.0;
    s->layer_pct = 100.0 * ratio((double)sum.layer, s->ref_pixels);
    s->silhouette_pct = 100.0 * ratio((double)sum.one, s->either_pixels);
    return percentiles(px, count, s, err);
}

HfrStatus hfr_compare_metrics_open(HfrClContext *ctx, int use_cache, HfrCompareMetrics *m,
                                   HfrError *err)
{
    static const char *const files[] = {"metrics.cl"};
    HfrBuildInfo info;
    memset(m, 0, sizeof *m);
    if (hfr_cl_build_program(ctx, files, 1, NULL, use_cache, &m->program, &info, err) != HFR_OK)
        return err->status;
    return hfr_cl_build_kernel(m->program, "hfr_metrics", &m->kernel, err);
}

static HfrStatus launch(const HfrCompareMetrics *m, HfrClContext *ctx, const HfrMetricsParams *p,
                        cl_mem ref, cl_mem test, cl_mem out, HfrError *err)
{
    const char *name = "hfr_metrics";
    size_t origin[2] = {0, 0}, size[2] = {(size_t)p->width, (size_t)p->height};
    if (hfr_cl_launch_arg(m->kernel, name, 0, sizeof *p, p, err) ||
        hfr_cl_launch_arg(m->kernel, name, 1, sizeof ref, &ref, err) ||
        hfr_cl_launch_arg(m->kernel, name, 2, sizeof test, &test, err) ||
        hfr_cl_launch_arg(m->kernel, name, 3, sizeof out, &out, err) ||
        hfr_cl_launch_2d(ctx->queue, m->kernel, name, origin, size, NULL, err))
        return err->status;
    return HFR_OK;
}

HfrStatus hfr_compare_metrics_run(const HfrCompareMetrics *m, HfrClContext *ctx,
                                  const HfrMetricsParams *p, const HfrHit *ref,
                                  const HfrHit *test, HfrPixelError *out, HfrError *err)
{
    size_t n = (size_t)p->width * (size_t)p->height;
    cl_mem bufs[3] = {NULL, NULL, NULL};
    cl_mem_flags in = CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR;
    if (hfr_cl_launch_buffer(ctx->context, in, n * sizeof *ref, (void *)ref, "reference hits", &bufs[0], err) == HFR_OK &&
        hfr_cl_launch_buffer(ctx->context, in, n * sizeof *test, (void *)test, "technique hits", &bufs[1], err) == HFR_OK &&
        hfr_cl_launch_buffer(ctx->context, CL_MEM_WRITE_ONLY, n * sizeof *out, NULL, "pixel errors", &bufs[2], err) == HFR_OK &&
        launch(m, ctx, p, bufs[0], bufs[1], bufs[2], err) == HFR_OK) {
        cl_int rc = clEnqueueReadBuffer(ctx->queue, bufs[2], CL_TRUE, 0, n * sizeof *out, out, 0, NULL, NULL);
        if (rc != CL_SUCCESS)
            hfr_cl_errors_fail(err, "clEnqueueReadBuffer(pixel errors)", rc);
    }
    for (int i = 2; i >= 0; i--)
        if (bufs[i])
            clReleaseMemObject(bufs[i]);
    return err->status;
}

void hfr_compare_metrics_close(HfrCompareMetrics *m)
{
    if (m->kernel)
        clReleaseKernel(m->kernel);
    if (m->program)
        clReleaseProgram(m->program);
    memset(m, 0, sizeof *m);
}
