/* hfr compare's metrics on synthetic hit buffers with known errors: the per-pixel maths of
 * kernels/shared/hfr_metrics.h (compiled as C) and the host reduction. */
#include <stdlib.h>

#include "study/compare_metrics.h"
#include "test_util.h"

#define W 16
#define H 8
#define TEX 64 /* texels across the map: uv 1/64 = one texel */

static HfrHit hit(float u, float v, float depth, unsigned fetches)
{
    HfrHit h = {u, v, 0.5f, depth, fetches, HFR_HIT_FLAG_HIT, 0, 0};
    return h;
}

static HfrHit miss(void)
{
    HfrHit h = {0, 0, 0, INFINITY, 3, 0, 0, 0};
    return h;
}

static const HfrMetricsParams params = {W, H, TEX, TEX, 0, 0, 0, 0};

static void test_pixel(void)
{
    HfrHit ref = hit(0.5f, 0.25f, 2.0f, 10);
    HfrPixelError e = hfr_metrics_pixel(ref, hit(0.5f + 3.0f / TEX, 0.25f + 4.0f / TEX, 2.5f, 7), params);
    CHECK_NEAR(e.uv_texels, 5.0, 1e-4); /* 3-4-5 */
    CHECK_NEAR(e.depth_err, 0.5, 1e-6);
    CHECK(e.fetches == 7);
    CHECK(e.flags == (HFR_METRICS_REF_HIT | HFR_METRICS_TEST_HIT | HFR_METRICS_BOTH_HIT | HFR_METRICS_LAYER));
    e = hfr_metrics_pixel(ref, hit(0.5f + 0.5f / TEX, 0.25f, 2.0f, 7), params);
    CHECK_NEAR(e.uv_texels, 0.5, 1e-4);
    CHECK(!(e.flags & HFR_METRICS_LAYER));
    e = hfr_metrics_pixel(ref, miss(), params);
    CHECK(e.flags == (HFR_METRICS_REF_HIT | HFR_METRICS_ONE_HIT) && e.uv_texels == 0.0f);
    e = hfr_metrics_pixel(miss(), ref, params);
    CHECK(e.flags == (HFR_METRICS_TEST_HIT | HFR_METRICS_ONE_HIT));
    e = hfr_metrics_pixel(miss(), miss(), params);
    CHECK(e.flags == 0u);
    /* exactly 1 texel is refinement error, not a skipped layer */
    e = hfr_metrics_pixel(ref, hit(0.5f + 1.0f / TEX, 0.25f, 2.0f, 7), params);
    CHECK(e.uv_texels == 1.0f && !(e.flags & HFR_METRICS_LAYER));
    /* tiled uv beyond 1 (uv_tiling 2): plain distances, no wrap folding */
    e = hfr_metrics_pixel(hit(1.9f, 0.0f, 1, 1), hit(1.9f + 2.0f / TEX, 0.0f, 1, 1), params);
    CHECK_NEAR(e.uv_texels, 2.0, 1e-3);
}

static HfrStatus reduce(const HfrHit *ref, const HfrHit *test, double depth_scale, HfrCompareStats *s)
{
    HfrPixelError px[W * H];
    HfrError err;
    hfr_error_clear(&err);
    for (int i = 0; i < W * H; i++)
        px[i] = hfr_metrics_pixel(ref[i], test[i], params);
    return hfr_compare_metrics_reduce(px, W * H, depth_scale, s, &err);
}

/* Every pixel shifted by k texels along u: RMS = max = k, no layers below 1 texel. */
static void test_shift(float k)
{
    HfrHit ref[W * H], test[W * H];
    HfrCompareStats s;
    for (int i = 0; i < W * H; i++) {
        ref[i] = hit(0.25f + 0.001f * (float)i, 0.5f, 1.0f, 4);
        test[i] = hit(ref[i].u + k / TEX, 0.5f, 1.0f + 0.01f, 4);
    }
    CHECK(reduce(ref, test, 0.1, &s) == HFR_OK);
    CHECK(s.ref_pixels == W * H && s.both_pixels == W * H);
    CHECK_NEAR(s.rms_uv, k, 1e-3);
    CHECK_NEAR(s.max_uv, k, 1e-3);
    CHECK_NEAR(s.mean_depth, 0.01, 1e-6);
    CHECK_NEAR(s.mean_depth_pct, 10.0, 1e-3); /* 0.01 of depth scale 0.1 */
    CHECK_NEAR(s.layer_pct, k > 1.0f ? 100.0 : 0.0, 1e-9);
    CHECK_NEAR(s.rms_uv_no_layer, k > 1.0f ? 0.0 : k, 1e-3);
    CHECK_NEAR(s.silhouette_pct, 0.0, 1e-12);
}

/* A quarter of the pixels skip a layer (5 texels), the rest are 0.5 off; 8 pixels miss in the
 * test only, 8 in the reference only, 16 in both. */
static void test_mixed(void)
{
    HfrHit ref[W * H], test[W * H];
    HfrCompareStats s;
    int n = W * H;
    for (int i = 0; i < n; i++) {
        ref[i] = hit(0.5f, 0.5f, 1.0f, 0);
        test[i] = hit(0.5f + ((i % 4 == 0) ? 5.0f : 0.5f) / TEX, 0.5f, 1.0f, (unsigned)i);
    }
    for (int i = n - 32; i < n - 24; i++)
        test[i] = miss();
    for (int i = n - 24; i < n - 16; i++)
        ref[i] = miss();
    for (int i = n - 16; i < n; i++)
        ref[i] = test[i] = miss();
    CHECK(reduce(ref, test, 0.0, &s) == HFR_OK);
    int both = n - 32, refs = n - 24;     /* 96 both hit, 104 reference hits */
    CHECK(s.ref_pixels == refs && s.both_pixels == both && s.either_pixels == n - 16);
    CHECK_NEAR(s.layer_pct, 100.0 * 24.0 / refs, 1e-9); /* i % 4 == 0 among i < 96 */
    CHECK_NEAR(s.rms_uv_no_layer, 0.5, 1e-3);
    CHECK_NEAR(s.rms_uv, sqrt((24 * 25.0 + 72 * 0.25) / both), 1e-3);
    CHECK_NEAR(s.max_uv, 5.0, 1e-3);
    CHECK_NEAR(s.silhouette_pct, 100.0 * 16.0 / (n - 16), 1e-9);
    CHECK_NEAR(s.mean_depth_pct, 0.0, 1e-12); /* depth scale 0 */
    /* fetches over the reference's pixels: 0..95 and 96..103 (test misses keep their 3) */
    double sum = 0;
    for (int i = 0; i < 96; i++)
        sum += i;
    CHECK_NEAR(s.fetches_mean, (sum + 8 * 3) / refs, 1e-9);
    CHECK_NEAR(s.fetches_max, 95.0, 0);
    CHECK_NEAR(s.fetches_p99, 94.0, 0); /* rank ceil(0.99 * 104) = 103 of 104: the second largest */
}

static void test_percentile(void)
{
    double v[100];
    for (int i = 0; i < 100; i++)
        v[i] = i + 1;
    CHECK_NEAR(hfr_compare_metrics_percentile(v, 100, 0.99), 99.0, 0);
    CHECK_NEAR(hfr_compare_metrics_percentile(v, 100, 1.0), 100.0, 0);
    CHECK_NEAR(hfr_compare_metrics_percentile(v, 1, 0.99), 1.0, 0);
    CHECK_NEAR(hfr_compare_metrics_percentile(v, 0, 0.99), 0.0, 0);
}

static void test_empty(void)
{
    HfrHit ref[W * H], test[W * H];
    HfrCompareStats s;
    for (int i = 0; i < W * H; i++)
        ref[i] = test[i] = miss();
    CHECK(reduce(ref, test, 0.1, &s) == HFR_OK);
    CHECK(s.ref_pixels == 0 && s.rms_uv == 0.0 && s.layer_pct == 0.0 && s.silhouette_pct == 0.0 &&
          s.fetches_mean == 0.0 && s.fetches_p99 == 0.0);
}

int main(void)
{
    test_pixel();
    test_shift(0.25f);
    test_shift(0.75f);
    test_shift(2.0f);
    test_mixed();
    test_percentile();
    test_empty();
    return test_report("test_compare_metrics");
}
