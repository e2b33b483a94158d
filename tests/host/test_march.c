/* The per-pixel techniques (kernels/shared/hfr_march.h) compiled as host C, against
 * closed-form answers: flat maps, the parallax equations, ramps, steps, the sine map's
 * analytic root, refinement convergence rates, layer skipping on a thin spike. */
#define _DEFAULT_SOURCE /* M_PI */
#include <stdlib.h>

#include "render/height_pyramid.h"
#include "shared/hfr_technique.h"
#include "test_util.h"

enum { N = 64 };
static float texels[N * N];

static HfrHeightField field(void)
{
    HfrHeightField hf = {texels, N, N, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT};
    return hf;
}

static void fill_constant(float e)
{
    for (int i = 0; i < N * N; i++)
        texels[i] = e;
}

/* A ray entering the top plane at (u0, v0) moving (du, dv) per unit depth. */
static HfrReliefRay ray_of(float u0, float v0, float du, float dv, float cos_view)
{
    HfrReliefRay r = {u0, v0, du, dv, 1.0f, cos_view, 1.0f, 0.0f};
    return r;
}

static HfrTechniqueParams technique(int id)
{
    HfrTechniqueParams t = {0};
    t.id = id;
    t.min_steps = 8;
    t.max_steps = 32;
    t.refine_kind = id == HFR_TECHNIQUE_POM ? HFR_REFINE_SECANT
                  : id == HFR_TECHNIQUE_RELIEF ? HFR_REFINE_BINARY : HFR_REFINE_NONE;
    t.refine_steps = id == HFR_TECHNIQUE_RELIEF ? 6 : 1;
    t.reference_plane = 1.0f;
    t.parallax_min_cos = 0.1f;
    return t;
}

static const int all_ids[] = {HFR_TECHNIQUE_PARALLAX, HFR_TECHNIQUE_PARALLAX_LIMITED,
                              HFR_TECHNIQUE_STEEP, HFR_TECHNIQUE_POM, HFR_TECHNIQUE_RELIEF};

/* A flat map at the reference plane: no technique offsets the hit, at any angle. (Below the
 * top, only techniques that are exact on a plane are: steep and binary land within a step.) */
static void test_flat_zero_offset(float elevation, const int *ids, int id_count)
{
    fill_constant(elevation);
    HfrHeightField hf = field();
    float d_ref = 1.0f - elevation;
    for (int a = 1; a <= 89; a += 8) {
        float cos_view = cosf((float)(90 - a) * 3.14159265f / 180.0f); /* a: elevation angle */
        float slope = sqrtf(1.0f - cos_view * cos_view) / cos_view;
        for (int k = 0; k < id_count; k++) {
            HfrTechniqueParams t = technique(ids[k]);
            t.reference_plane = elevation;
            /* base uv (0.3, 0.6): the top-plane crossing lies d_ref * delta before it */
            float du = 0.02f * slope, dv = -0.01f * slope;
            HfrReliefRay r = ray_of(0.3f - d_ref * du, 0.6f - d_ref * dv, du, dv, cos_view);
            HfrMarchResult res = hfr_technique_march(&hf, NULL, NULL, &r, &t);
            CHECK_NEAR(hfr_relief_u(&r, res.d), 0.3, 2e-6);
            CHECK_NEAR(hfr_relief_v(&r, res.d), 0.6, 2e-6);
        }
    }
}

/* Welsh 2004 eqs. 4-1 / 4-2 by hand: V = (0.6, 0, -0.8), depth scale 0.1 on a 1x1 quad,
 * height 0.25 under T_o = (0.5, 0.5), reference plane at the top: the point lies
 * 0.1 * (1 - 0.25) = 0.075 below the quad, so the offset is 0.075 * V_xy / |V_z| = (0.05625, 0)
 * for parallax and 0.075 * V_xy = (0.045, 0) for offset limiting. */
static void test_parallax_equations(void)
{
    fill_constant(0.25f);
    HfrHeightField hf = field();
    HfrBaseFrame f = {0}; /* a 1x1 quad in the xy plane: T = x, B = N x T = y, N = z */
    f.tx = 1, f.nz = 1;
    f.du_dt = f.dv_db = 1.0f;
    f.u = f.v = 0.5f, f.depth = 1.0f;
    HfrMaterialParams mat = {0};
    mat.depth_scale = 0.1f;
    mat.uv_extent_u = mat.uv_extent_v = 1.0f;
    HfrCameraParams cam = {0};
    cam.forward = hfr_vec3(0.6f, 0, -0.8f);
    HfrReliefRay r = hfr_relief_ray(&f, &mat, &cam, hfr_vec3(0.6f, 0, -0.8f), 1.0f);
    HfrTechniqueParams t = technique(HFR_TECHNIQUE_PARALLAX);
    HfrMarchResult res = hfr_technique_march(&hf, NULL, NULL, &r, &t);
    CHECK_NEAR(hfr_relief_u(&r, res.d), 0.5 + 0.05625, 1e-6);
    CHECK_NEAR(hfr_relief_v(&r, res.d), 0.5, 1e-7);
    CHECK(res.fetches == 1);
    t = technique(HFR_TECHNIQUE_PARALLAX_LIMITED);
    res = hfr_technique_march(&hf, NULL, NULL, &r, &t);
    CHECK_NEAR(hfr_relief_u(&r, res.d), 0.5 + 0.045, 1e-6);
    /* Z of the chosen point: on the view ray, 0.75 * 0.1 / 0.8 (parallax) beyond the quad */
    t = technique(HFR_TECHNIQUE_PARALLAX);
    res = hfr_technique_march(&hf, NULL, NULL, &r, &t);
    HfrHit hit = hfr_technique_hit(&r, &res, &mat, &t);
    CHECK_NEAR(hit.depth, 1.0 + 0.075 / 0.8, 1e-6); /* forward = view: depth = distance */
    /* a skewed frame (u also grows along B: du/dB = 0.5) turns the same world offset into
     * du = 0.6 k du/dT + 0 k du/dB: V has no B component, so u moves as before */
    f.du_db = 0.5f;
    HfrReliefRay skew = hfr_relief_ray(&f, &mat, &cam, hfr_vec3(0.6f, 0, -0.8f), 1.0f);
    CHECK(skew.du == r.du && skew.dv == r.dv);
    /* V along B: v moves by dv/dB and u by du/dB per world unit */
    HfrReliefRay along_b = hfr_relief_ray(&f, &mat, &cam, hfr_vec3(0, 0.6f, -0.8f), 1.0f);
    CHECK_NEAR(along_b.dv, 0.6 * 0.1 / 0.8, 1e-6);
    CHECK_NEAR(along_b.du, 0.5 * 0.6 * 0.1 / 0.8, 1e-6);
}

/* Grazing: N.V = 1e-4 would offset by 1e4 depth units; the clamp keeps it at N.V = 0.1. */
static void test_parallax_grazing_clamp(void)
{
    fill_constant(0.0f);
    HfrHeightField hf = field();
    float cos_view = 1e-4f, slope = sqrtf(1 - cos_view * cos_view) / cos_view;
    HfrReliefRay r = ray_of(0.5f, 0.5f, 0.01f * slope, 0.0f, cos_view);
    HfrTechniqueParams t = technique(HFR_TECHNIQUE_PARALLAX);
    HfrMarchResult res = hfr_technique_march(&hf, NULL, NULL, &r, &t);
    float u = hfr_relief_u(&r, res.d);
    CHECK(isfinite(u) && isfinite(res.d));
    CHECK_NEAR(u - 0.5f, 0.01 * slope * (cos_view / 0.1), 1e-3);
    CHECK(fabsf(u - 0.5f) < 0.01f * 10.0f + 1e-3f); /* |offset| <= depth * tan / (N.V = 0.1) */
}

/* A linear ramp e(x) = x / (N - 1) over texel centres, seen along +u: the bilinear surface is
 * the plane depth = 1 - (u N - 0.5) / (N - 1) between the first and last centres, so a ray
 * u(d) = u0 + d du meets it where d = 1 - (u(d) N - 0.5) / (N - 1), i.e.
 * d* = (1 - (u0 N - 0.5) / (N - 1)) / (1 + du N / (N - 1)). */
static void fill_ramp(void)
{
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++)
            texels[j * N + i] = (float)i / (float)(N - 1);
}

static double ramp_root(float u0, float du)
{
    return (1.0 - (u0 * N - 0.5) / (N - 1)) / (1.0 + (double)du * N / (N - 1));
}

static void test_ramp(void)
{
    fill_ramp();
    HfrHeightField hf = field();
    hf.address = HFR_ADDRESS_CLAMP_MODE;
    float u0 = 0.3f, du = 0.2f;
    double want = ramp_root(u0, du);
    HfrReliefRay r = ray_of(u0, 0.5f, du, 0.0f, 0.5f);
    /* one secant estimate is exact on a linear segment */
    HfrMarchResult pom = hfr_march_search(&hf, &r, 8, 8, HFR_REFINE_SECANT, 1);
    CHECK_NEAR(pom.d, want, 1e-5);
    /* the linear search alone lands on the first sample at or below the plane */
    HfrMarchResult steep = hfr_march_search(&hf, &r, 8, 8, HFR_REFINE_NONE, 1);
    CHECK_NEAR(steep.d, ceil(want * 8) / 8, 1e-6);
    CHECK(steep.fetches == (unsigned)ceil(want * 8) + 1u); /* samples 0 .. k */
}

/* Binary refinement halves its error per estimate: log2(error) falls with slope -1. */
static void test_binary_rate(void)
{
    fill_ramp();
    HfrHeightField hf = field();
    hf.address = HFR_ADDRESS_CLAMP_MODE;
    float u0 = 0.31f, du = 0.17f;
    double want = ramp_root(u0, du);
    HfrReliefRay r = ray_of(u0, 0.5f, du, 0.0f, 0.5f);
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (int k = 1; k <= 12; k++) {
        HfrMarchResult res = hfr_march_search(&hf, &r, 4, 4, HFR_REFINE_BINARY, k);
        double e = fabs(res.d - want);
        CHECK(e <= 0.25 / pow(2, k) + 1e-6); /* bracket of 1/4, halved k - 1 times, midpoint */
        double y = log2(e > 1e-9 ? e : 1e-9);
        sx += k, sy += y, sxx += k * k, sxy += k * y, n++;
        CHECK(res.fetches == 4u + (unsigned)(k - 1)); /* root near 0.59: samples 0 .. 0.75 */
    }
    double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    fprintf(stderr, "binary refinement: log2(error) slope per estimate = %.3f\n", slope);
    CHECK(slope < -0.8 && slope > -1.2);
}

/* A step edge: elevation 1 for texels i >= 40, 0 below. A ray starting over the low part at
 * u0 = 0.25 and moving +u meets the wall of the bilinear ramp between texel centres 39 and
 * 40: depth = 1 - (x - 39) for x = u N - 0.5 in [39, 40]. */
static void test_step_edge(void)
{
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++)
            texels[j * N + i] = i >= 40 ? 1.0f : 0.0f;
    HfrHeightField hf = field();
    hf.address = HFR_ADDRESS_CLAMP_MODE;
    float u0 = 0.25f, du = 0.5f; /* reaches x = 39 at d = (39.5/64 - 0.25)/0.5 */
    /* the root of d = 1 - ((u0 + d du) N - 0.5 - 39) */
    double want = (1.0 - (u0 * N - 0.5 - 39)) / (1.0 + du * N);
    HfrReliefRay r = ray_of(u0, 0.5f, du, 0.0f, 0.5f);
    HfrMarchResult relief = hfr_march_search(&hf, &r, 64, 64, HFR_REFINE_BINARY, 16);
    CHECK_NEAR(relief.d, want, 1e-5);
    HfrMarchResult pom = hfr_march_search(&hf, &r, 64, 64, HFR_REFINE_SECANT, 8);
    CHECK_NEAR(pom.d, want, 1e-4);
}

/* sine: e(x, y) = 0.5 + 0.25 sin(2 pi x / N) + 0.25 sin(4 pi y / N) at texel centres. The ray's
 * root of d = 1 - e_bilinear(u(d), v(d)) is found here by bisecting the formula on a fine
 * grid of d; the techniques must converge to it. */
static double sine_texel(int i, int j)
{
    return 0.5 + 0.25 * sin(2 * M_PI * i / N) + 0.25 * sin(4 * M_PI * j / N);
}

static double sine_gap(double u, double v, double d)
{
    double x = u * N - 0.5, y = v * N - 0.5, x0 = floor(x), y0 = floor(y), fx = x - x0, fy = y - y0;
    int i0 = ((int)x0 % N + N) % N, i1 = (i0 + 1) % N, j0 = ((int)y0 % N + N) % N, j1 = (j0 + 1) % N;
    double e = (1 - fy) * ((1 - fx) * sine_texel(i0, j0) + fx * sine_texel(i1, j0)) +
               fy * ((1 - fx) * sine_texel(i0, j1) + fx * sine_texel(i1, j1));
    return d - (1 - e);
}

static double sine_root(double u0, double v0, double du, double dv)
{
    double lo = 0, hi = 0;
    for (int k = 1; k <= 100000; k++) {
        hi = k / 100000.0;
        if (sine_gap(u0 + hi * du, v0 + hi * dv, hi) >= 0)
            break;
        lo = hi;
    }
    for (int k = 0; k < 60; k++) {
        double mid = 0.5 * (lo + hi);
        if (sine_gap(u0 + mid * du, v0 + mid * dv, mid) >= 0)
            hi = mid;
        else
            lo = mid;
    }
    return 0.5 * (lo + hi);
}

static void test_sine_convergence(void)
{
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++)
            texels[j * N + i] = (float)sine_texel(i, j);
    HfrHeightField hf = field();
    float u0 = 0.13f, v0 = 0.71f, du = 0.09f, dv = 0.05f;
    double want = sine_root(u0, v0, du, dv);
    HfrReliefRay r = ray_of(u0, v0, du, dv, 0.5f);
    double prev_steep = 1, prev_pom = 1;
    for (int steps = 4; steps <= 256; steps *= 4) {
        double e_steep = fabs(hfr_march_search(&hf, &r, steps, steps, HFR_REFINE_NONE, 1).d - want);
        double e_pom = fabs(hfr_march_search(&hf, &r, steps, steps, HFR_REFINE_SECANT, 1).d - want);
        double e_relief = fabs(hfr_march_search(&hf, &r, steps, steps, HFR_REFINE_BINARY, 8).d - want);
        CHECK(e_steep <= 1.0 / steps + 1e-6);
        CHECK(e_relief <= 1.0 / steps / 256 + 1e-5);
        CHECK(e_steep <= prev_steep + 1e-9);
        CHECK(e_pom <= prev_pom + 1e-6);
        prev_steep = e_steep;
        prev_pom = e_pom;
    }
    CHECK(prev_pom < 1e-4);
    CHECK_NEAR(hfr_march_search(&hf, &r, 64, 64, HFR_REFINE_SECANT, 6).d, want, 1e-5);
}

/* A one-texel spike (elevation 1 at texel 40, 0 elsewhere) on the ray's path: 8 linear
 * steps, each 0.5 * 64 / 8 = 4 texels long, sample x = 37.5 and 41.5 and step over it;
 * 256 steps find it. */
static void test_spike_skipped(void)
{
    fill_constant(0.0f);
    for (int j = 0; j < N; j++)
        texels[j * N + 40] = 1.0f;
    HfrHeightField hf = field();
    hf.address = HFR_ADDRESS_CLAMP_MODE;
    float u0 = 0.21875f, du = 0.5f; /* x(d) = 13.5 + 32 d */
    /* first contact: the rising side of the spike, x in [39, 40], where d = 1 - (x - 39) */
    double want = (1.0 - (u0 * N - 0.5 - 39)) / (1.0 + du * N);
    HfrReliefRay r = ray_of(u0, 0.5f, du, 0.0f, 0.5f);
    double coarse = hfr_march_search(&hf, &r, 8, 8, HFR_REFINE_BINARY, 8).d;
    double fine = hfr_march_search(&hf, &r, 256, 256, HFR_REFINE_BINARY, 8).d;
    CHECK(fabs(coarse - want) > 0.05); /* layer skipped: it lands on the ground beyond */
    CHECK_NEAR(fine, want, 1e-4);
    /* the exact intersector finds the spike whatever the step count */
    HfrHeightPyramid pyr;
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_height_pyramid_build(texels, N, N, HFR_ADDRESS_CLAMP_MODE, HFR_CONVENTION_HEIGHT, &pyr, &err) == HFR_OK);
    HfrTechniqueParams t = technique(HFR_TECHNIQUE_EXACT);
    HfrMarchResult exact = hfr_technique_march(&hf, pyr.values, &pyr.params, &r, &t);
    CHECK(exact.found);
    CHECK_NEAR(exact.d, want, 1e-5);
    hfr_height_pyramid_free(&pyr);
}

/* steep, pom and relief converge to exact as the step count grows, on a rough map (sum of
 * sines of several frequencies plus steps) over many rays: the mean uv error falls, and at
 * 256 steps is below 1e-3 texel for the refined searches. */
static void test_convergence_to_exact(void)
{
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++)
            texels[j * N + i] = (float)(0.5 + 0.2 * sin(2 * M_PI * 3 * i / N) * sin(2 * M_PI * 5 * j / N) +
                                        0.1 * sin(2 * M_PI * 11 * (i + j) / N) + ((i / 16) % 2 ? 0.15 : -0.15));
    HfrHeightField hf = field();
    HfrHeightPyramid pyr;
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_height_pyramid_build(texels, N, N, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT, &pyr, &err) == HFR_OK);
    HfrTechniqueParams exact_t = technique(HFR_TECHNIQUE_EXACT);
    const int kinds[3] = {HFR_REFINE_NONE, HFR_REFINE_SECANT, HFR_REFINE_BINARY};
    double prev[3] = {1e9, 1e9, 1e9};
    for (int steps = 4; steps <= 512; steps *= 4) {
        double sum[3] = {0, 0, 0};
        for (int k = 0; k < 200; k++) {
            float az = 0.7f * (float)k, len = 0.05f + 0.002f * (float)(k % 50);
            HfrReliefRay r = ray_of(0.013f * (float)k, 0.007f * (float)k, len * cosf(az), len * sinf(az), 0.5f);
            HfrMarchResult e = hfr_technique_march(&hf, pyr.values, &pyr.params, &r, &exact_t);
            for (int m = 0; m < 3; m++) {
                HfrMarchResult s = hfr_march_search(&hf, &r, steps, steps, kinds[m], 4);
                sum[m] += fabs((double)s.d - e.d) * len * N; /* depth error x texels per depth */
            }
        }
        for (int m = 0; m < 3; m++) {
            CHECK(sum[m] / 200 <= prev[m] * 1.05 + 1e-6);
            prev[m] = sum[m] / 200;
        }
    }
    fprintf(stderr, "at 256 steps, mean error vs exact: steep %.2e, secant %.2e, binary %.2e texel\n",
            prev[0], prev[1], prev[2]);
    CHECK(prev[1] < 1e-3 && prev[2] < 1e-3);
    CHECK(prev[0] < 0.1);
    hfr_height_pyramid_free(&pyr);
}

/* Silhouettes: a ray leaving the quad before its hit is a miss; one that hits on it is not. */
static void test_silhouette(void)
{
    fill_constant(0.0f);
    HfrMaterialParams mat = {0};
    mat.uv_extent_u = mat.uv_extent_v = 1.0f;
    HfrTechniqueParams t = technique(HFR_TECHNIQUE_RELIEF);
    t.silhouettes = 1;
    HfrHeightField hf = field();
    HfrReliefRay leaves = ray_of(0.95f, 0.5f, 0.1f, 0.0f, 0.5f); /* hits at u = 1.05 */
    HfrMarchResult res = hfr_technique_march(&hf, NULL, NULL, &leaves, &t);
    CHECK(!(hfr_technique_hit(&leaves, &res, &mat, &t).flags & HFR_HIT_FLAG_HIT));
    HfrReliefRay stays = ray_of(0.5f, 0.5f, 0.1f, 0.0f, 0.5f);
    res = hfr_technique_march(&hf, NULL, NULL, &stays, &t);
    HfrHit hit = hfr_technique_hit(&stays, &res, &mat, &t);
    CHECK(hit.flags & HFR_HIT_FLAG_HIT);
    CHECK_NEAR(hit.u, 0.6, 1e-6);
    t.silhouettes = 0;
    res = hfr_technique_march(&hf, NULL, NULL, &leaves, &t);
    CHECK(hfr_technique_hit(&leaves, &res, &mat, &t).flags & HFR_HIT_FLAG_HIT);
}

int main(void)
{
    test_flat_zero_offset(1.0f, all_ids, 5);
    const int exact_on_planes[] = {HFR_TECHNIQUE_PARALLAX, HFR_TECHNIQUE_PARALLAX_LIMITED,
                                   HFR_TECHNIQUE_POM};
    test_flat_zero_offset(0.5f, exact_on_planes, 3);
    test_parallax_equations();
    test_parallax_grazing_clamp();
    test_ramp();
    test_binary_rate();
    test_step_edge();
    test_sine_convergence();
    test_spike_skipped();
    test_convergence_to_exact();
    test_silhouette();
    return test_report("test_march");
}
