/* Host tier: each `hfr gen` pattern's documented invariants (docs/gen.md), checked on maps
 * computed by the host build of kernels/shared/hfr_patterns.h (the kernel runs the same code;
 * test_gen_kernel compares the two). */
#include <stdlib.h>

#include "gen/gen_patterns.h"
#include "test_util.h"

typedef struct Map {
    int n;
    float *h;    /* heights */
    float *rgb4; /* albedo xyz + height, per texel */
} Map;

static Map make_map(const HfrGenParams *p)
{
    Map m = {p->size, malloc(sizeof(float) * (size_t)(p->size * p->size)),
             malloc(4 * sizeof(float) * (size_t)(p->size * p->size))};
    for (int j = 0; j < p->size; j++)
        for (int i = 0; i < p->size; i++) {
            hfr_float4 t = hfr_patterns_texel(p, i, j);
            int k = j * p->size + i;
            m.h[k] = t.w;
            float *c = m.rgb4 + 4 * k;
            c[0] = t.x, c[1] = t.y, c[2] = t.z, c[3] = t.w;
        }
    return m;
}

static void free_map(Map *m)
{
    free(m->h);
    free(m->rgb4);
}

static float at(const Map *m, int i, int j) { return m->h[hfr_gen_noise_wrap(j, m->n) * m->n + hfr_gen_noise_wrap(i, m->n)]; }

static HfrGenParams params(int pattern, int size, unsigned seed)
{
    HfrGenParams p;
    hfr_gen_patterns_defaults(pattern, size, seed, &p);
    return p;
}

/* Heights finite and in [0, 1]; albedo in [0, 1]. */
static void check_ranges(const Map *m, const char *name)
{
    int bad = 0;
    for (int k = 0; k < m->n * m->n; k++)
        for (int c = 0; c < 4; c++) {
            float v = m->rgb4[4 * k + c];
            bad += !(v >= 0.0f && v <= 1.0f);
        }
    if (bad)
        fprintf(stderr, "%s at %d: %d values outside [0, 1]\n", name, m->n, bad);
    CHECK(bad == 0);
}

/* Tiling: the jump across the wrap seam is no larger than the largest jump inside the map
 * (a pattern that did not tile would show a step at the seam that exists nowhere else). */
static void check_seamless(const Map *m, const char *name)
{
    float inner = 0.0f, seam = 0.0f;
    for (int j = 0; j < m->n; j++)
        for (int i = 0; i < m->n; i++) {
            float dx = fabsf(at(m, i + 1, j) - at(m, i, j)), dy = fabsf(at(m, i, j + 1) - at(m, i, j));
            int on_seam_x = i == m->n - 1, on_seam_y = j == m->n - 1;
            seam = fmaxf(seam, fmaxf(on_seam_x ? dx : 0.0f, on_seam_y ? dy : 0.0f));
            inner = fmaxf(inner, fmaxf(on_seam_x ? 0.0f : dx, on_seam_y ? 0.0f : dy));
        }
    if (!(seam <= inner + 1e-6f))
        fprintf(stderr, "%s at %d: seam jump %g > inner %g\n", name, m->n, seam, inner);
    CHECK(seam <= inner + 1e-6f);
}

static void test_all_patterns_ranges_and_tiling(void)
{
    static const int sizes[] = {64, 100, 128};
    for (int q = 0; q < HFR_PATTERN_COUNT; q++)
        for (int s = 0; s < 3; s++)
            for (unsigned seed = 1; seed <= 7; seed += 6) {
                HfrGenParams p = params(q, sizes[s], seed);
                HfrError err;
                hfr_error_clear(&err);
                if (hfr_gen_patterns_check(&p, &err) != HFR_OK)
                    continue; /* e.g. sine's Nyquist bound at a tiny size */
                Map m = make_map(&p);
                check_ranges(&m, hfr_gen_patterns_get(q)->name);
                check_seamless(&m, hfr_gen_patterns_get(q)->name);
                free_map(&m);
            }
}

static void test_flat_is_constant(void)
{
    HfrGenParams p = params(HFR_PATTERN_FLAT, 64, 5);
    p.param[HFR_FLAT_LEVEL] = 0.25f;
    Map m = make_map(&p);
    int off = 0;
    for (int k = 0; k < 64 * 64; k++)
        off += m.h[k] != 0.25f;
    CHECK(off == 0);
    /* and its normal map is exactly "straight up" */
    hfr_float4 n = hfr_patterns_normal(m.h, &p, 17, 33);
    CHECK(n.x == 0.5f && n.y == 0.5f && n.z == 1.0f);
    free_map(&m);
}

/* Runs of grout texels along row (or column) `line`: each exactly grout_width long, one per tile. */
static void check_grout_runs(const Map *m, int line, int horizontal, float grout, int gw, int count)
{
    int runs = 0, bad = 0, len = 0;
    for (int k = 0; k <= m->n; k++) {
        int in = k < m->n && (horizontal ? at(m, k, line) : at(m, line, k)) == grout;
        if (in)
            len++;
        else if (len) {
            runs++;
            bad += len != gw;
            len = 0;
        }
    }
    CHECK(runs == count);
    CHECK(bad == 0);
}

static void test_tiles_grout(void)
{
    static const int sizes[] = {128, 100};
    for (int s = 0; s < 2; s++) {
        HfrGenParams p = params(HFR_PATTERN_TILES, sizes[s], 1);
        p.param[HFR_TILES_GROUT_WIDTH] = 3;
        p.param[HFR_TILES_GROUT_DEPTH] = 0.7f;
        Map m = make_map(&p);
        float grout = 1.0f - 0.7f, lo = 1.0f, hi = 0.0f;
        for (int k = 0; k < m.n * m.n; k++) {
            lo = fminf(lo, m.h[k]);
            hi = fmaxf(hi, m.h[k]);
            CHECK(m.h[k] == 1.0f || m.h[k] == grout); /* sharp steps: only two heights */
        }
        CHECK(hi == 1.0f);
        CHECK(lo == grout);
        CHECK_NEAR(hi - lo, 0.7, 1e-6);
        /* a row and a column through the middle of the first tiles (texel 8 is past the grout) */
        check_grout_runs(&m, 8, 1, grout, 3, 8);
        check_grout_runs(&m, 8, 0, grout, 3, 8);
        free_map(&m);
    }
}

/* Longest run of texels above the ground along any row and any column. */
static int widest_needle(const Map *m, float ground)
{
    int widest = 0;
    for (int axis = 0; axis < 2; axis++)
        for (int line = 0; line < m->n; line++)
            for (int k = 0, len = 0; k < m->n; k++) {
                float h = axis ? at(m, line, k) : at(m, k, line);
                len = h > ground ? len + 1 : 0;
                widest = len > widest ? len : widest;
            }
    return widest;
}

/* Needle tips: texels above the ground and above their 8 neighbours. */
static int count_tips(const Map *m, float ground)
{
    int tips = 0;
    for (int j = 0; j < m->n; j++)
        for (int i = 0; i < m->n; i++) {
            float h = at(m, i, j);
            int peak = h > ground;
            for (int dj = -1; dj <= 1 && peak; dj++)
                for (int di = -1; di <= 1; di++)
                    if ((di || dj) && at(m, i + di, j + dj) >= h)
                        peak = 0;
            tips += peak;
        }
    return tips;
}

static void test_spikes_are_thin(void)
{
    static const float radii[] = {1.5f, 2.5f, 0.5f};
    for (int r = 0; r < 3; r++) {
        HfrGenParams p = params(HFR_PATTERN_SPIKES, 128, 3);
        p.param[HFR_SPIKES_RADIUS] = radii[r];
        p.param[HFR_SPIKES_GROUND] = 0.1f;
        Map m = make_map(&p);
        int bound = 2 * (int)ceilf(radii[r]) - 1;
        int widest = widest_needle(&m, 0.1f);
        if (widest > bound)
            fprintf(stderr, "spikes radius %g: a needle %d texels wide > %d\n", radii[r], widest, bound);
        CHECK(widest <= bound);
        CHECK(widest >= 1);
        CHECK(count_tips(&m, 0.1f) == 8 * 8);
        /* the rest is flat ground */
        int ground = 0;
        for (int k = 0; k < 128 * 128; k++)
            ground += m.h[k] == 0.1f;
        CHECK(ground >= 128 * 128 - 64 * bound * bound);
        free_map(&m);
    }
}

/* h = 0.5 + 0.5 (amp_u sin(2 pi freq_u u) + amp_v sin(2 pi freq_v v)), u = (i + .5) / N. */
static void test_sine_formula(void)
{
    HfrGenParams p = params(HFR_PATTERN_SINE, 200, 1);
    p.param[HFR_SINE_FREQ_U] = 5;
    p.param[HFR_SINE_FREQ_V] = 2;
    p.param[HFR_SINE_AMP_U] = 0.3f;
    p.param[HFR_SINE_AMP_V] = 0.6f;
    double worst = 0.0;
    for (int j = 0; j < 200; j += 7)
        for (int i = 0; i < 200; i += 3) {
            double u = (i + 0.5) / 200.0, v = (j + 0.5) / 200.0, pi2 = 2.0 * acos(-1.0);
            double want = 0.5 + 0.5 * (0.3 * sin(pi2 * 5 * u) + 0.6 * sin(pi2 * 2 * v));
            worst = fmax(worst, fabs(hfr_patterns_texel(&p, i, j).w - want));
        }
    CHECK_NEAR(worst, 0.0, 2e-6);
    /* the arithmetic sine on its own, over a full turn */
    double sin_err = 0.0;
    for (int k = 0; k <= 1000; k++)
        sin_err = fmax(sin_err, fabs(hfr_gen_noise_sin_turns(k / 1000.0f) - sin(2.0 * acos(-1.0) * k / 1000.0)));
    CHECK_NEAR(sin_err, 0.0, 1e-6);
}

static void test_terraces_levels(void)
{
    HfrGenParams p = params(HFR_PATTERN_TERRACES, 128, 2);
    Map m = make_map(&p);
    int levels = (int)p.param[HFR_TERRACES_LEVELS], used[64] = {0}, off = 0, steps = 0;
    for (int j = 0; j < 128; j++)
        for (int i = 0; i < 128; i++) {
            float k = m.h[j * 128 + i] * (float)(levels - 1);
            off += fabsf(k - roundf(k)) > 1e-5f;
            used[(int)roundf(k)] = 1;
            steps += fabsf(at(&m, i + 1, j) - m.h[j * 128 + i]) > 0.0f;
        }
    int distinct = 0;
    for (int k = 0; k < levels; k++)
        distinct += used[k];
    CHECK(off == 0);        /* every height is a level k / (levels - 1) */
    CHECK(distinct >= 4);   /* most levels appear */
    CHECK(steps > 0);       /* and there are steps between them */
    free_map(&m);
}

static void test_rings(void)
{
    HfrGenParams p = params(HFR_PATTERN_RINGS, 128, 1);
    p.param[HFR_RINGS_RADIUS] = 0.4f;
    Map m = make_map(&p);
    int outside_off = 0;
    float lo = 1.0f;
    for (int j = 0; j < 128; j++)
        for (int i = 0; i < 128; i++) {
            double dx = (i + 0.5) / 128 - 0.5, dy = (j + 0.5) / 128 - 0.5;
            float h = m.h[j * 128 + i];
            if (dx * dx + dy * dy > 0.4 * 0.4 * 1.0001)
                outside_off += h != 1.0f;
            lo = fminf(lo, h);
        }
    CHECK(outside_off == 0);
    CHECK(lo < 0.02f);
    free_map(&m);
}

static void test_bricks(void)
{
    HfrGenParams p = params(HFR_PATTERN_BRICKS, 128, 9);
    Map m = make_map(&p);
    float lo = 1.0f, hi = 0.0f;
    for (int k = 0; k < 128 * 128; k++) {
        lo = fminf(lo, m.h[k]);
        hi = fmaxf(hi, m.h[k]);
    }
    CHECK(lo == p.param[HFR_BRICKS_MORTAR_HEIGHT]);
    CHECK(hi <= 1.0f && hi >= 1.0f - p.param[HFR_BRICKS_JITTER]);
    /* brick centres (rows of 16 texels, bricks 32 wide, odd rows shifted 16) sit in [1 - jitter, 1] */
    for (int r = 0; r < 8; r++) {
        float c = at(&m, (r & 1) ? 0 : 16, 16 * r + 8);
        CHECK(c >= 1.0f - p.param[HFR_BRICKS_JITTER] && c <= 1.0f);
    }
    free_map(&m);
}

static void test_noise_and_cobbles(void)
{
    HfrGenParams p = params(HFR_PATTERN_NOISE, 128, 4);
    Map m = make_map(&p);
    double sum = 0.0, sum2 = 0.0, rough = 0.0;
    for (int k = 0; k < 128 * 128; k++) {
        sum += m.h[k];
        sum2 += (double)m.h[k] * m.h[k];
        rough += fabs(at(&m, k % 128 + 1, k / 128) - m.h[k]);
    }
    double mean = sum / (128 * 128), sd = sqrt(sum2 / (128 * 128) - mean * mean);
    CHECK(mean > 0.35 && mean < 0.65);
    CHECK(sd > 0.05);
    CHECK(rough / (128 * 128) > 0.005); /* high frequency: neighbours differ */
    free_map(&m);

    HfrGenParams q = params(HFR_PATTERN_NOISE, 128, 5);
    Map m2 = make_map(&q), m1 = make_map(&p);
    CHECK(memcmp(m1.h, m2.h, sizeof(float) * 128 * 128) != 0); /* the seed matters */
    free_map(&m1);
    free_map(&m2);

    HfrGenParams c = params(HFR_PATTERN_COBBLES, 128, 1);
    Map mc = make_map(&c);
    float lo = 1.0f, hi = 0.0f;
    for (int k = 0; k < 128 * 128; k++) {
        lo = fminf(lo, mc.h[k]);
        hi = fmaxf(hi, mc.h[k]);
    }
    CHECK(lo == HFR_COBBLES_GAP_HEIGHT);
    CHECK(hi > 1.0f - c.param[HFR_COBBLES_HEIGHT_JITTER]);
    free_map(&mc);
}

/* The normal map against central differences written out here, independently of the
 * renderer's code: n ~ (-s N (h[i+1] - h[i-1]) / 2, -s N (h[j+1] - h[j-1]) / 2, 1), s the
 * normal scale (depth over texture width), so one texel is 1 / N texture widths. */
static void test_normals_are_central_differences(void)
{
    for (int q = 0; q < HFR_PATTERN_COUNT; q++) {
        HfrGenParams p = params(q, 64, 2);
        p.normal_scale = 0.08f;
        HfrError err;
        hfr_error_clear(&err);
        if (hfr_gen_patterns_check(&p, &err) != HFR_OK)
            p = params(HFR_PATTERN_FLAT, 64, 2);
        Map m = make_map(&p);
        double worst = 0.0;
        for (int j = 0; j < 64; j++)
            for (int i = 0; i < 64; i++) {
                double gx = 0.08 * 64 * (at(&m, i + 1, j) - at(&m, i - 1, j)) / 2.0;
                double gy = 0.08 * 64 * (at(&m, i, j + 1) - at(&m, i, j - 1)) / 2.0;
                double len = sqrt(gx * gx + gy * gy + 1.0);
                hfr_float4 n = hfr_patterns_normal(m.h, &p, i, j);
                worst = fmax(worst, fabs(n.x - (0.5 - 0.5 * gx / len)));
                worst = fmax(worst, fabs(n.y - (0.5 - 0.5 * gy / len)));
                worst = fmax(worst, fabs(n.z - (0.5 + 0.5 / len)));
            }
        if (worst > 1e-5)
            fprintf(stderr, "%s: normal off by %g\n", hfr_gen_patterns_get(q)->name, worst);
        CHECK(worst <= 1e-5);
        free_map(&m);
    }
}

/* ledges: the formula against libm's sine; a step of exactly `step` (up to the waves' change
 * over one texel) at every checker border, along rows and columns and across the seam, and
 * nowhere else a jump above the waves' slope. */
static void test_ledges(void)
{
    HfrGenParams p = params(HFR_PATTERN_LEDGES, 128, 1);
    Map m = make_map(&p);
    int n = 128, count = (int)p.param[HFR_LEDGES_COUNT], freq = (int)p.param[HFR_LEDGES_FREQ];
    double step = p.param[HFR_LEDGES_STEP], pi2 = 2.0 * acos(-1.0), worst = 0.0;
    /* the waves change by at most (1 - step) 0.25 2 pi freq / n between neighbours */
    double slope = (1.0 - step) * 0.25 * pi2 * freq / n + 1e-5;
    int bad_steps = 0, borders = 0, bad_inner = 0;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            double u = (i + 0.5) / n, v = (j + 0.5) / n;
            int raised = ((i * count / n) + (j * count / n)) & 1;
            double want = raised * step + (1.0 - step) * (0.5 + 0.25 * (sin(pi2 * freq * u) + sin(pi2 * freq * v)));
            worst = fmax(worst, fabs(at(&m, i, j) - want));
            int border = (i * count / n) != (((i + n - 1) % n) * count / n);
            double jump = fabs(at(&m, i, j) - at(&m, i - 1, j));
            if (border) {
                borders++;
                bad_steps += fabs(jump - step) > slope;
            } else {
                bad_inner += jump > slope;
            }
        }
    CHECK_NEAR(worst, 0.0, 2e-6);
    CHECK(borders == count * n); /* one border per square along every row, the seam's included */
    CHECK(bad_steps == 0);
    CHECK(bad_inner == 0);
    free_map(&m);
    HfrError err;
    hfr_error_clear(&err);
    p.param[HFR_LEDGES_COUNT] = 5; /* an odd checker would not alternate across the seam */
    CHECK(hfr_gen_patterns_check(&p, &err) == HFR_ERR_INPUT);
}

int main(void)
{
    test_all_patterns_ranges_and_tiling();
    test_flat_is_constant();
    test_tiles_grout();
    test_spikes_are_thin();
    test_sine_formula();
    test_terraces_levels();
    test_rings();
    test_bricks();
    test_noise_and_cobbles();
    test_normals_are_central_differences();
    test_ledges();
    return test_report("test_gen_patterns");
}
