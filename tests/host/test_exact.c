/* The exact intersector (kernels/shared/hfr_exact.h) and its max-mipmap (host/render/height_pyramid.c)
 * against closed-form answers: the pyramid against brute-force maxima, flat maps, planes, a
 * step edge and a single-texel bump (a known quadratic root), error handling, and the bounds on
 * traversal work. The comparison with an independent brute force on many maps is in
 * test_exact_brute.c. */
#include <stdlib.h>

#include "render/height_pyramid.h"
#include "shared/hfr_exact.h"
#include "test_util.h"

typedef struct Field {
    HfrHeightField hf;
    HfrHeightPyramid pyr;
} Field;

static int field_make(Field *f, const float *texels, int w, int h, int address, int convention)
{
    f->hf.texels = texels;
    f->hf.width = w;
    f->hf.height = h;
    f->hf.address = address;
    f->hf.convention = convention;
    HfrError err;
    hfr_error_clear(&err);
    if (hfr_height_pyramid_build(texels, w, h, address, convention, &f->pyr, &err) != HFR_OK) {
        fprintf(stderr, "pyramid: %s\n", err.message);
        return 0;
    }
    return 1;
}

static HfrReliefRay ray_make(double u0, double v0, double du, double dv)
{
    HfrReliefRay r;
    memset(&r, 0, sizeof r);
    r.u0 = (float)u0;
    r.v0 = (float)v0;
    r.du = (float)du;
    r.dv = (float)dv;
    return r;
}

/* A ray given in texel coordinates: start (x0, y0), texels per unit depth (dx, dy). */
static HfrReliefRay ray_texels(const Field *f, double x0, double y0, double dx, double dy)
{
    int w = f->hf.width, h = f->hf.height;
    return ray_make((x0 + 0.5) / w, (y0 + 0.5) / h, dx / w, dy / h);
}

static HfrExactResult intersect(const Field *f, const HfrReliefRay *r)
{
    return hfr_exact_intersect(&f->hf, f->pyr.values, &f->pyr.params, r);
}

static unsigned rng_state = 12345u;
static double rnd(void)
{
    rng_state = rng_state * 1664525u + 1013904223u;
    return (double)(rng_state >> 8) / 16777216.0;
}

/* ---- pyramid ---------------------------------------------------------------------------- */

static float corner_max(const float *t, int w, int h, int i, int j, int address, int convention)
{
    float m = -1e30f;
    for (int b = 0; b < 2; b++)
        for (int a = 0; a < 2; a++) {
            int x = hfr_texel_index(i + a, w, address), y = hfr_texel_index(j + b, h, address);
            float e = convention == HFR_CONVENTION_DEPTH ? 1.0f - t[y * w + x] : t[y * w + x];
            m = e > m ? e : m;
        }
    return m;
}

static void check_pyramid(int w, int h, int address, int convention)
{
    float *t = malloc(sizeof(float) * (size_t)(w * h));
    for (int n = 0; n < w * h; n++)
        t[n] = (float)rnd();
    Field f;
    CHECK(field_make(&f, t, w, h, address, convention));
    const HfrPyramidParams *pp = &f.pyr.params;
    int levels = 1, side = w > h ? w : h;
    while ((1 << (levels - 1)) < side)
        levels++;
    CHECK(pp->level_count == levels);
    CHECK(pp->width[0] == w && pp->height[0] == h);
    CHECK(pp->width[levels - 1] == 1 && pp->height[levels - 1] == 1);
    int mismatches = 0, total = 0;
    for (int k = 0; k < pp->level_count; k++) {
        CHECK(pp->width[k] == (w + (1 << k) - 1) >> k);
        CHECK(pp->height[k] == (h + (1 << k) - 1) >> k);
        CHECK(pp->offset[k] == total);
        total += pp->width[k] * pp->height[k];
        for (int y = 0; y < pp->height[k]; y++)
            for (int x = 0; x < pp->width[k]; x++) {
                float want = -1e30f;
                for (int j = y << k; j < ((y + 1) << k) && j < h; j++)
                    for (int i = x << k; i < ((x + 1) << k) && i < w; i++) {
                        float m = corner_max(t, w, h, i, j, address, convention);
                        want = m > want ? m : want;
                    }
                mismatches += f.pyr.values[hfr_pyramid_index(pp, k, x, y)] != want;
            }
    }
    CHECK(pp->total == total);
    CHECK(mismatches == 0);
    hfr_height_pyramid_free(&f.pyr);
    CHECK(f.pyr.values == NULL);
    free(t);
}

static void test_pyramid(void)
{
    const int sizes[][2] = {{13, 7}, {1, 1}, {1, 5}, {6, 1}, {8, 8}, {16, 3}, {33, 17}};
    for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++)
        for (int address = 0; address < 2; address++)
            for (int convention = 0; convention < 2; convention++)
                check_pyramid(sizes[s][0], sizes[s][1], address, convention);
}

static void expect_error(const float *t, int w, int h, int address, int convention,
                         const char *needle)
{
    HfrHeightPyramid p;
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_height_pyramid_build(t, w, h, address, convention, &p, &err) == HFR_ERR_INPUT);
    CHECK(err.status == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, needle);
    CHECK(p.values == NULL && p.params.level_count == 0);
    hfr_height_pyramid_free(&p); /* harmless on a failed build */
}

static void test_pyramid_errors(void)
{
    float t[6] = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};
    expect_error(NULL, 3, 2, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT, "no height texels");
    expect_error(t, 0, 2, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT, "0x2");
    expect_error(t, 3, 40000, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT, "1..32768");
    expect_error(t, 3, 2, 7, HFR_CONVENTION_HEIGHT, "address mode 7");
    expect_error(t, 3, 2, HFR_ADDRESS_CLAMP_MODE, 5, "convention 5");
    t[5] = NAN;
    expect_error(t, 3, 2, HFR_ADDRESS_CLAMP_MODE, HFR_CONVENTION_HEIGHT, "texel (2, 1)");
}

/* ---- closed forms ----------------------------------------------------------------------- */

/* Flat map of elevation e: every ray hits at depth 1 - e (the stored value for a depth map). */
static void test_flat(void)
{
    const float elev[] = {0.0f, 0.25f, 0.6f, 1.0f};
    float t[7 * 5];
    for (int k = 0; k < 4; k++)
        for (int address = 0; address < 2; address++)
            for (int convention = 0; convention < 2; convention++) {
                for (int n = 0; n < 35; n++)
                    t[n] = convention == HFR_CONVENTION_DEPTH ? 1.0f - elev[k] : elev[k];
                Field f;
                CHECK(field_make(&f, t, 7, 5, address, convention));
                for (int i = 0; i < 20; i++) {
                    double az = 6.2831853 * rnd(), len = i < 10 ? 3.0 * rnd() : 300.0 * rnd();
                    HfrReliefRay r = ray_make(rnd(), rnd(), len * cos(az) / 7, len * sin(az) / 5);
                    HfrExactResult res = intersect(&f, &r);
                    CHECK(res.found == 1u && res.flags == 0u);
                    CHECK_NEAR(res.d, 1.0 - elev[k], 1e-6);
                }
                hfr_height_pyramid_free(&f.pyr);
            }
}

/* Texel (i, j) = p + qx i + qy j: the bilinear surface is that plane between texel centres
 * (clamp beyond), so a ray from (x0, y0) with slope (dx, dy) meets depth
 * d = 1 - (p + qx (x0 + d dx) + qy (y0 + d dy)), i.e. d = (1 - p - qx x0 - qy y0) /
 * (1 + qx dx + qy dy). */
static void test_plane(void)
{
    enum { N = 16 };
    const double p = 0.1, qx = 0.03, qy = 0.02;
    float t[N * N];
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++)
            t[j * N + i] = (float)(p + qx * i + qy * j);
    Field f;
    CHECK(field_make(&f, t, N, N, HFR_ADDRESS_CLAMP_MODE, HFR_CONVENTION_HEIGHT));
    int tested = 0;
    double max_err = 0;
    while (tested < 300) {
        double x0 = 15 * rnd(), y0 = 15 * rnd(), az = 6.2831853 * rnd(), len = 40 * rnd();
        double dx = len * cos(az), dy = len * sin(az);
        double d = (1 - p - qx * x0 - qy * y0) / (1 + qx * dx + qy * dy);
        double xh = x0 + d * dx, yh = y0 + d * dy;
        if (d < 0 || d > 1 || xh < 0 || xh > 15 || yh < 0 || yh > 15)
            continue; /* the path must stay on the plane part */
        tested++;
        HfrReliefRay r = ray_texels(&f, x0, y0, dx, dy);
        HfrExactResult res = intersect(&f, &r);
        CHECK(res.found == 1u);
        /* the ray is rounded to floats: compare against its own float start */
        double fx0 = r.u0 * (double)N - 0.5, fy0 = r.v0 * (double)N - 0.5;
        double fdx = r.du * (double)N, fdy = r.dv * (double)N;
        double want = (1 - p - qx * fx0 - qy * fy0) / (1 + qx * fdx + qy * fdy);
        double err = fabs(res.d - want) * fmax(fmax(fabs(fdx), fabs(fdy)), 1.0);
        max_err = fmax(max_err, err);
        CHECK(err < 1e-4);
    }
    fprintf(stderr, "plane: max error %.3g texel\n", max_err);
    hfr_height_pyramid_free(&f.pyr);
}

/* Step edge: texels 0 for i <= 3, 1 for i >= 4. Between texel centres 3 and 4 the bilinear
 * surface is the ramp E = x - 3 (the "wall"). A ray from x0 < 3 moving +x reaches the wall
 * above the floor (depth 1) and meets it where d = 1 - (x0 + d dx - 3): d = (4 - x0)/(1 + dx).
 * Coming from the high side (-x) it hits the top (elevation 1) at d = 0. */
static void test_step_edge(void)
{
    enum { W = 8, H = 3 };
    float t[W * H];
    for (int j = 0; j < H; j++)
        for (int i = 0; i < W; i++)
            t[j * W + i] = i <= 3 ? 0.0f : 1.0f;
    Field f;
    CHECK(field_make(&f, t, W, H, HFR_ADDRESS_CLAMP_MODE, HFR_CONVENTION_HEIGHT));
    const double cases[][3] = {{0.5, 4.0, 0.0}, {2.0, 1.5, 0.3}, {1.0, 10.0, -2.0},
                               {2.75, 0.5, 0.0}, {0.0, 3.5, 1.0}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        double x0 = cases[k][0], dx = cases[k][1], dy = cases[k][2];
        HfrReliefRay r = ray_texels(&f, x0, 1.0, dx, dy);
        HfrExactResult res = intersect(&f, &r);
        double want = (4.0 - x0) / (1.0 + dx);
        CHECK(res.found == 1u);
        CHECK_NEAR(res.d, want, 1e-6);
        double xh = x0 + want * dx;
        CHECK(xh >= 3.0 && xh <= 4.0); /* on the wall, as intended */
    }
    HfrReliefRay back = ray_texels(&f, 5.0, 1.0, -4.0, 0.0);
    HfrExactResult res = intersect(&f, &back);
    CHECK(res.found == 1u && res.d == 0.0f);
    hfr_height_pyramid_free(&f.pyr);
}

/* A single texel of elevation 1 at (4, 4) on a floor of 0: in cell [4,5]^2 the surface is
 * E = (1 - s)(1 - t). A ray from (x0, y0) beyond the cell moving towards the peak with slope
 * (-mx, -my) has s = x0 - 4 - mx d, t = y0 - 4 - my d and meets the bump where
 *   d - 1 + (1 - s)(1 - t) = 0, with 1 - s = mx d - A, 1 - t = my d - B (A = x0 - 5, B = y0 - 5):
 *   mx my d^2 + (1 - mx B - my A) d + (A B - 1) = 0.
 * On the diagonal (mx = my = 2, A = B = 0.5): 4 d^2 - d - 0.75 = 0, d = (1 + sqrt 13) / 8. */
static void test_bump(void)
{
    enum { N = 9 };
    float t[N * N];
    for (int n = 0; n < N * N; n++)
        t[n] = 0.0f;
    t[4 * N + 4] = 1.0f;
    for (int address = 0; address < 2; address++) {
        Field f;
        CHECK(field_make(&f, t, N, N, address, HFR_CONVENTION_HEIGHT));
        HfrReliefRay r = ray_texels(&f, 5.5, 5.5, -2.0, -2.0);
        HfrExactResult res = intersect(&f, &r);
        CHECK(res.found == 1u);
        CHECK_NEAR(res.d, (1.0 + sqrt(13.0)) / 8.0, 1e-6);
        for (int i = 0; i < 50; i++) {
            double a = 0.8 * rnd(), b = 0.8 * rnd(), mx = 1.2 + 3 * rnd(), my = 1.2 + 3 * rnd();
            HfrReliefRay q = ray_texels(&f, 5 + a, 5 + b, -mx, -my);
            /* the float ray, in texels */
            double A = q.u0 * (double)N - 0.5 - 5, B = q.v0 * (double)N - 0.5 - 5;
            double fmx = -q.du * (double)N, fmy = -q.dv * (double)N;
            double qa = fmx * fmy, qb = 1 - fmx * B - fmy * A, qc = A * B - 1;
            double want = (-qb + sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
            double s = 1 - (fmx * want - A), tt = 1 - (fmy * want - B);
            if (s < 0 || s > 1 || tt < 0 || tt > 1)
                continue; /* the root must lie in the bump's cell */
            res = intersect(&f, &q);
            CHECK(res.found == 1u);
            CHECK_NEAR(res.d * fmax(fmx, fmy), want * fmax(fmx, fmy), 1e-4);
        }
        hfr_height_pyramid_free(&f.pyr);
    }
}

/* Start at/below the surface: a texel of elevation 1 right under the ray's start hits at 0. */
static void test_start_below(void)
{
    float t[4 * 4];
    for (int n = 0; n < 16; n++)
        t[n] = 0.3f;
    t[1 * 4 + 2] = 1.0f;
    Field f;
    /* corners for which a + B + C + D (the patch expanded at s = t = 1) rounds to 0.99999994 */
    t[0 * 4 + 1] = 0.915f;
    t[0 * 4 + 2] = 0.793f;
    t[1 * 4 + 1] = 0.335f;
    t[2 * 4 + 3] = 0.05f;
    CHECK(field_make(&f, t, 4, 4, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT));
    /* whichever of the 4 cells around the texel the ray enters, and along the cell borders */
    const double dirs[][2] = {{3, -1}, {-3, -1}, {-3, 1}, {3, 1}, {-2, 0}, {2, 0}, {0, -2},
                              {0, 2}, {-5, -5}, {0, 0}};
    for (size_t k = 0; k < sizeof dirs / sizeof dirs[0]; k++) {
        HfrReliefRay r = ray_texels(&f, 2.0, 1.0, dirs[k][0], dirs[k][1]);
        HfrExactResult res = intersect(&f, &r);
        CHECK(res.found == 1u && res.d == 0.0f);
    }
    hfr_height_pyramid_free(&f.pyr);
}

/* Elevations below 0 (a bad float map) leave nothing to hit: d = 1, flagged, no hang. */
static void test_miss(void)
{
    float t[3 * 3];
    for (int n = 0; n < 9; n++)
        t[n] = -0.2f;
    Field f;
    CHECK(field_make(&f, t, 3, 3, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT));
    HfrReliefRay r = ray_texels(&f, 0.3, 1.2, 50.0, 20.0);
    HfrExactResult res = intersect(&f, &r);
    CHECK(res.found == 0u && res.flags == HFR_EXACT_FLAG_MISS && res.d == 1.0f);
    hfr_height_pyramid_free(&f.pyr);
}

/* ---- traversal work --------------------------------------------------------------------- */

/* Typical rays stay far below the visit limit; a flat map is skipped a tile at a time. */
static void test_visits(void)
{
    enum { N = 64 };
    float *t = malloc(sizeof(float) * N * N);
    for (int n = 0; n < N * N; n++)
        t[n] = (float)(0.5 + 0.5 * rnd());
    Field f;
    CHECK(field_make(&f, t, N, N, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT));
    double sum = 0;
    hfr_uint worst = 0;
    for (int i = 0; i < 500; i++) {
        double el = (5 + 80 * rnd()) * 3.14159265 / 180, az = 6.2831853 * rnd();
        double len = 16 / tan(el);
        HfrReliefRay r = ray_texels(&f, N * rnd(), N * rnd(), len * cos(az), len * sin(az));
        HfrExactResult res = intersect(&f, &r);
        CHECK(res.found == 1u);
        sum += res.visits;
        worst = res.visits > worst ? res.visits : worst;
    }
    fprintf(stderr, "visits on 64x64 noise: mean %.1f, max %u (limit %d)\n", sum / 500, worst,
            HFR_EXACT_MAX_VISITS);
    CHECK(worst < HFR_EXACT_MAX_VISITS / 16);
    for (int n = 0; n < N * N; n++)
        t[n] = 0.5f;
    hfr_height_pyramid_free(&f.pyr);
    CHECK(field_make(&f, t, N, N, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT));
    HfrReliefRay r = ray_texels(&f, 10.2, 20.7, 30000.0, 11000.0); /* ~500 tiles */
    HfrExactResult res = intersect(&f, &r);
    CHECK(res.found == 1u);
    CHECK_NEAR(res.d, 0.5, 1e-6);
    fprintf(stderr, "flat map, ray over ~500 tiles: %u visits\n", res.visits);
    CHECK(res.visits < 4000);
    hfr_height_pyramid_free(&f.pyr);
    free(t);
}

/* A near-horizontal ray a million texels long along row 20.3 of a plateau of 0.5 with one
 * needle of 1 at (9, 7) per tile: the needle keeps every tile (and the quadrant holding it)
 * from being skipped whole, the row never meets the needle's cells, and the plateau lies
 * 500000 texels away (d = 0.5). The walk must stop at the limit, flagged, having made
 * progress, with d a hit-free depth (< 0.5). Clamp repeats the edge texels beyond the map, so
 * it must behave the same. */
static void test_pathological(void)
{
    enum { N = 32 };
    float t[N * N];
    for (int n = 0; n < N * N; n++)
        t[n] = 0.5f;
    t[7 * N + 9] = 1.0f;
    for (int address = 0; address < 2; address++) {
        Field f;
        CHECK(field_make(&f, t, N, N, address, HFR_CONVENTION_HEIGHT));
        HfrReliefRay r = ray_texels(&f, 3.3, 20.3, 1e6, 0.0);
        HfrExactResult res = intersect(&f, &r);
        CHECK(res.visits == HFR_EXACT_MAX_VISITS);
        CHECK(res.found == 0u && res.flags == HFR_EXACT_FLAG_LIMIT);
        CHECK(res.d > 0.01f && res.d < 0.5f);
        fprintf(stderr, "pathological (%s): stopped at d = %g after %u visits\n",
                address ? "clamp" : "wrap", res.d, res.visits);
        /* absurdly long (a billion texels per unit depth, as a clamped cos_view could give):
         * still bounded and well defined */
        HfrReliefRay far = ray_texels(&f, 3.3, 20.3, 1e9, -3e8);
        res = intersect(&f, &far);
        CHECK(res.visits <= HFR_EXACT_MAX_VISITS);
        CHECK(res.found == 1u || res.flags == HFR_EXACT_FLAG_LIMIT);
        CHECK(res.d >= 0.0f && res.d <= 1.0f);
        hfr_height_pyramid_free(&f.pyr);
    }
}

int main(void)
{
    test_pyramid();
    test_pyramid_errors();
    test_flat();
    test_plane();
    test_step_edge();
    test_bump();
    test_start_below();
    test_miss();
    test_visits();
    test_pathological();
    return test_report("test_exact");
}
