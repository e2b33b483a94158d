/* hfr compare on the device: the metrics kernel agrees with the shared per-pixel maths run
 * on the host, and the reference is self-consistent: `exact` at W x H and at 3W x 3H gives
 * the same hit where pixel (x, y) and pixel (3x+1, 3y+1) share a ray centre. */
#include <stdlib.h>

#include "cl_fixture.h"
#include "study/compare_metrics.h"
#include "render/render.h"
#include "scene/scene.h"
#include "test_util.h"

#define W 37 /* odd sizes: no work-group size divides them */
#define H 23

static unsigned lcg(unsigned *s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s >> 8;
}

static float unit(unsigned *s) { return (float)(lcg(s) & 0xFFFF) / 65536.0f; }

static HfrHit random_hit(unsigned *s)
{
    HfrHit h = {2.0f * unit(s), 2.0f * unit(s), unit(s), 1.0f + unit(s), lcg(s) % 100, 0, 0, 0};
    h.flags = (lcg(s) % 8) ? HFR_HIT_FLAG_HIT : 0u;
    return h;
}

static void test_kernel_matches_host(ClFixture *fx)
{
    static HfrHit ref[W * H], test[W * H];
    static HfrPixelError dev[W * H];
    unsigned seed = 12345;
    for (int i = 0; i < W * H; i++) {
        ref[i] = random_hit(&seed);
        test[i] = random_hit(&seed);
        if (i % 3 == 0) /* small errors as well as large ones */
            test[i].u = ref[i].u + 0.001f * unit(&seed), test[i].v = ref[i].v;
    }
    HfrMetricsParams p = {W, H, 256, 128, 0, 0, 0, 0};
    HfrCompareMetrics m;
    CHECK(hfr_compare_metrics_open(&fx->ctx, 1, &m, &fx->err) == HFR_OK);
    CHECK(hfr_compare_metrics_run(&m, &fx->ctx, &p, ref, test, dev, &fx->err) == HFR_OK);
    if (fx->err.status != HFR_OK)
        fprintf(stderr, "metrics: %s\n", fx->err.message);
    int flags_differ = 0, fetches_differ = 0;
    double worst = 0.0;
    for (int i = 0; i < W * H; i++) {
        HfrPixelError e = hfr_metrics_pixel(ref[i], test[i], p);
        flags_differ += e.flags != dev[i].flags;
        fetches_differ += e.fetches != dev[i].fetches;
        double d = fabs((double)e.uv_texels - (double)dev[i].uv_texels) / (1.0 + e.uv_texels);
        d = fmax(d, fabs((double)e.depth_err - (double)dev[i].depth_err));
        worst = d > worst ? d : worst;
    }
    CHECK(flags_differ == 0);
    CHECK(fetches_differ == 0);
    CHECK(worst < 1e-6); /* OpenCL's sqrt may be a few ulp off the host's */
    hfr_compare_metrics_close(&m);
}

static int render_exact(ClFixture *fx, int w, int h, HfrFrame *frame)
{
    static HfrScene scene;
    char path[4200], sw[64], sh[64];
    const char *data = getenv("HFR_TEST_DATA");
    snprintf(path, sizeof path, "%s/reference/default_scene.json", data ? data : "tests/data");
    snprintf(sw, sizeof sw, "camera.width=%d", w);
    snprintf(sh, sizeof sh, "camera.height=%d", h);
    const char *sets[] = {"technique.name=exact", "technique.shadows=off", sw, sh};
    HfrRenderOptions opt = {.quiet = 1};
    if (hfr_scene_load(path, sets, 4, &scene, &fx->err) != HFR_OK ||
        hfr_render_frame(&fx->ctx, &scene, &opt, frame, &fx->err) != HFR_OK) {
        fprintf(stderr, "render: %s\n", fx->err.message);
        return 0;
    }
    return 1;
}

/* Pixel x of a W-wide image and pixel 3x+1 of a 3W-wide one have the same NDC centre
 * (2(x+1/2)/W - 1 = 2(3x+1+1/2)/(3W) - 1), so the exact reference must hit the same point. */
static void test_reference_self_consistent(ClFixture *fx)
{
    enum { SW = 64, SH = 48, TEXELS = 512 }; /* default_height.png is 512 x 512 */
    HfrFrame small, big;
    if (!render_exact(fx, SW, SH, &small) || !render_exact(fx, 3 * SW, 3 * SH, &big)) {
        CHECK(0);
        return;
    }
    int hits = 0, disagree = 0;
    double worst = 0.0;
    for (int y = 0; y < SH; y++)
        for (int x = 0; x < SW; x++) {
            const HfrHit *a = &small.hits[y * SW + x], *b = &big.hits[(3 * y + 1) * 3 * SW + 3 * x + 1];
            int ha = (a->flags & HFR_HIT_FLAG_HIT) != 0, hb = (b->flags & HFR_HIT_FLAG_HIT) != 0;
            disagree += ha != hb;
            if (!ha || !hb)
                continue;
            hits++;
            double du = (double)(a->u - b->u) * TEXELS, dv = (double)(a->v - b->v) * TEXELS;
            double e = sqrt(du * du + dv * dv);
            worst = e > worst ? e : worst;
        }
    fprintf(stderr, "exact self-consistency: %d pixels hit, %d disagree, worst %.3g texels\n", hits,
            disagree, worst);
    CHECK(hits > SW * SH / 10);
    CHECK(disagree == 0);
    CHECK(worst <= 1e-3);
    hfr_render_frame_free(&small);
    hfr_render_frame_free(&big);
}

int main(void)
{
    ClFixture fx;
    if (!cl_fixture_open(&fx))
        return 1;
    test_kernel_matches_host(&fx);
    test_reference_self_consistent(&fx);
    cl_fixture_close(&fx);
    return test_report("test_compare_kernel");
}
