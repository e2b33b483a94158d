/* The exact intersector against an independent brute force on the same surface: the ray is
 * marched with hfr_sample1 in steps of 1/64 texel (plus a sample on every texel-centre line
 * it crosses, where the bilinear surface has its creases), and the first sign change of the
 * gap is bisected to 1e-7 texel. This uses nothing of hfr_exact.h or the pyramid.
 *
 * Maps: closed-form patterns (sums of sines, terraces, spikes, white noise, checker steps; odd
 * and non-square sizes; both conventions; a 4096-wide map with long rays) and every
 * assets/textures/NAME_height.png and .exr present at run time. Rays: random starts,
 * elevations 5..85 degrees, all azimuths, 4..24 texels of relief depth, so they cross up to
 * ~275 cells and several wrap tiles; plus rays along the texel lattice (through cell corners
 * and along cell borders). Every ray's hit uv must agree to 1e-3 texel (|du| w, |dv| h).
 *
 * A ray the sampler march disagrees on is judged again on the same bilinear surface evaluated
 * in double precision, marched at 1/64 and then 1/2048 texel: hfr_sample1 works at float uv,
 * whose own position noise (ulp(u) w) a grazing ray amplifies, and a sliver thinner than a
 * step can hide from a march. Rays that only touch the surface (never more than 1e-5 below
 * it near the contested hit: hit or miss is then decided by rounding) are counted as grazes;
 * at most 1 + rays/5000 per map are allowed. HFR_EXACT_RAYS=N runs N rays per map (stress). */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdlib.h>
#include <time.h>

#include "render/height_pyramid.h"
#include "io/image_io.h"
#include "shared/hfr_exact.h"
#include "test_util.h"

#ifdef NDEBUG
static int rays_per_map = 4000;
#else
static int rays_per_map = 1000; /* keeps a Debug run near 2 s */
#endif
#define TOLERANCE_TEXELS 1e-3
#define PI 3.14159265358979323846

static unsigned rng_state = 2024u;
static double rnd(void)
{
    rng_state = rng_state * 1664525u + 1013904223u;
    return (double)(rng_state >> 8) / 16777216.0;
}

/* ---- the brute force -------------------------------------------------------------------- */

/* The surface is evaluated two ways: through hfr_sample1 at float uv, as the renderer samples
 * it, and as the same bilinear interpolation of the same texels in double precision. The
 * first carries the float sampler's own position noise (ulp(u) w: 2.4e-4 texel on a 4096
 * map), which a grazing ray turns into a larger shift of its first crossing; the second is the
 * surface free of that noise, for the rays where the two disagree. */
typedef enum Eval { EVAL_SAMPLER, EVAL_DOUBLE } Eval;

static double elevation_double(const HfrHeightField *hf, double x, double y)
{
    double fx = floor(x), fy = floor(y), s = x - fx, t = y - fy;
    int i = (int)fx, j = (int)fy, w = hf->width, h = hf->height;
    int i0 = hfr_texel_index(i, w, hf->address), i1 = hfr_texel_index(i + 1, w, hf->address);
    int j0 = hfr_texel_index(j, h, hf->address), j1 = hfr_texel_index(j + 1, h, hf->address);
    double a = hf->texels[j0 * w + i0], b = hf->texels[j0 * w + i1];
    double c = hf->texels[j1 * w + i0], e = hf->texels[j1 * w + i1];
    double stored = (a * (1 - s) + b * s) * (1 - t) + (c * (1 - s) + e * s) * t;
    return hf->convention == HFR_CONVENTION_DEPTH ? 1.0 - stored : stored;
}

/* Ray depth minus surface depth at depth d: < 0 above, >= 0 at or below. */
static double gap_at(const HfrHeightField *hf, const HfrReliefRay *r, double d, Eval how)
{
    if (how == EVAL_DOUBLE) {
        double x = r->u0 * (double)hf->width - 0.5 + d * r->du * (double)hf->width;
        double y = r->v0 * (double)hf->height - 0.5 + d * r->dv * (double)hf->height;
        return d - (1.0 - elevation_double(hf, x, y));
    }
    float u = (float)(r->u0 + d * r->du), v = (float)(r->v0 + d * r->dv);
    float s = hfr_sample1(hf->texels, hf->width, hf->height, u, v, hf->address);
    return d - (1.0 - hfr_elevation(s, hf->convention));
}

/* Depth after d where the ray next crosses a texel-centre line on one axis (x0 + d dx
 * integer), or 2 when it does not move on that axis. */
static double next_line(double x0, double dx, double d)
{
    if (dx == 0.0)
        return 2.0;
    double x = x0 + d * dx;
    double k = dx > 0 ? floor(x) + 1.0 : ceil(x) - 1.0;
    double dn = (k - x0) / dx;
    if (dn <= d) /* rounding left us on the line */
        dn = (k + (dx > 0 ? 1.0 : -1.0) - x0) / dx;
    return dn;
}

static double texels_per_depth(const HfrHeightField *hf, const HfrReliefRay *r)
{
    return fmax(fabs(r->du) * hf->width, fabs(r->dv) * hf->height);
}

/* First depth with gap >= 0: march in steps of step_texels along the map (and onto every
 * texel-centre line, where the surface has its creases), then bisect the first sign change to
 * 1e-7 texel. *found = 0 when there is none up to d = 1. */
static double brute_force(const HfrHeightField *hf, const HfrReliefRay *r, double step_texels,
                          Eval how, int *found)
{
    double x0 = r->u0 * (double)hf->width - 0.5, y0 = r->v0 * (double)hf->height - 0.5;
    double dx = r->du * (double)hf->width, dy = r->dv * (double)hf->height;
    double speed = texels_per_depth(hf, r);
    double step = fmin(speed > 0 ? step_texels / speed : 1.0, 1.0 / 1024);
    *found = 1;
    if (gap_at(hf, r, 0.0, how) >= 0)
        return 0.0;
    double lo = 0.0;
    while (lo < 1.0) {
        double hi = fmin(fmin(lo + step, 1.0), fmin(next_line(x0, dx, lo), next_line(y0, dy, lo)));
        if (gap_at(hf, r, hi, how) >= 0) {
            for (int it = 0; it < 100 && (hi - lo) * fmax(speed, 1.0) > 1e-7; it++) {
                double mid = 0.5 * (lo + hi);
                if (gap_at(hf, r, mid, how) >= 0)
                    hi = mid;
                else
                    lo = mid;
            }
            return hi;
        }
        lo = hi;
    }
    *found = 0;
    return 1.0;
}

/* A graze: the ray only touches the surface near depth d, never going more than
 * GRAZE_DEPTH below it within a texel either side. Whether a touch counts as a hit is decided
 * by rounding (the intersector's floats against the reference's), so such rays are counted,
 * not judged. */
#define GRAZE_DEPTH 1e-5
static int is_graze(const HfrHeightField *hf, const HfrReliefRay *r, double d)
{
    double half = 1.0 / fmax(texels_per_depth(hf, r), 1.0);
    double peak = -1.0;
    for (int k = -4096; k <= 4096; k++) {
        double dk = d + half * k / 4096.0;
        if (dk >= 0.0 && dk <= 1.0)
            peak = fmax(peak, gap_at(hf, r, dk, EVAL_DOUBLE));
    }
    return peak <= GRAZE_DEPTH;
}

/* ---- maps ------------------------------------------------------------------------------- */

typedef struct Map {
    char name[320];
    int w, h, convention;
    float *texels;
} Map;

static float clamp01(double x) { return (float)(x < 0 ? 0 : (x > 1 ? 1 : x)); }

static Map map_new(const char *name, int w, int h, int convention)
{
    Map m;
    snprintf(m.name, sizeof m.name, "%s", name);
    m.w = w;
    m.h = h;
    m.convention = convention;
    m.texels = malloc(sizeof(float) * (size_t)w * (size_t)h);
    return m;
}

/* Periodic (integer frequencies) so wrap addressing joins the tiles smoothly. Stored as depth. */
static Map map_sines(void)
{
    Map m = map_new("sines 96x80 (depth convention)", 96, 80, HFR_CONVENTION_DEPTH);
    for (int j = 0; j < m.h; j++)
        for (int i = 0; i < m.w; i++) {
            double x = 2 * PI * i / m.w, y = 2 * PI * j / m.h;
            double e = 0.5 + 0.25 * sin(3 * x) * cos(2 * y) + 0.15 * sin(5 * x + 7 * y) +
                       0.08 * cos(11 * x - 4 * y);
            m.texels[j * m.w + i] = 1.0f - clamp01(e);
        }
    return m;
}

static Map map_terraces(void)
{
    Map m = map_new("terraces 64x64", 64, 64, HFR_CONVENTION_HEIGHT);
    for (int j = 0; j < m.h; j++)
        for (int i = 0; i < m.w; i++) {
            double x = 2 * PI * i / m.w, y = 2 * PI * j / m.h;
            double e = 0.5 + 0.3 * sin(x) * sin(2 * y) + 0.15 * cos(3 * x + y);
            m.texels[j * m.w + i] = clamp01(floor(e * 6) / 6);
        }
    return m;
}

static Map map_spikes(void)
{
    Map m = map_new("spikes 50x50", 50, 50, HFR_CONVENTION_HEIGHT);
    for (int n = 0; n < m.w * m.h; n++)
        m.texels[n] = 0.15f;
    for (int k = 0; k < 60; k++)
        m.texels[(int)(rnd() * m.w * m.h)] = (float)(0.6 + 0.4 * rnd());
    return m;
}

static Map map_noise(void)
{
    Map m = map_new("white noise 40x56", 40, 56, HFR_CONVENTION_HEIGHT);
    for (int n = 0; n < m.w * m.h; n++)
        m.texels[n] = (float)rnd();
    return m;
}

/* A big map and long rays (relief 24..200 texels deep, up to ~2300 texels long): positions
 * far from the ray's start must keep their precision. */
static Map map_big_sines(void)
{
    Map m = map_new("big sines 4096x1024", 4096, 1024, HFR_CONVENTION_HEIGHT);
    for (int j = 0; j < m.h; j++)
        for (int i = 0; i < m.w; i++) {
            double x = 2 * PI * i / m.w, y = 2 * PI * j / m.h;
            double e = 0.5 + 0.2 * sin(40 * x) * cos(30 * y) + 0.15 * sin(300 * x + 170 * y) +
                       0.1 * cos(1500 * x - 700 * y);
            m.texels[j * m.w + i] = clamp01(e);
        }
    return m;
}

static Map map_checker(void)
{
    Map m = map_new("checker steps 61x37", 61, 37, HFR_CONVENTION_HEIGHT);
    for (int j = 0; j < m.h; j++)
        for (int i = 0; i < m.w; i++)
            m.texels[j * m.w + i] = ((i / 6 + j / 5) % 2) ? 0.9f : 0.1f;
    return m;
}

/* ---- the comparison --------------------------------------------------------------------- */

typedef struct Stats {
    int rays, bad, on_double, grazes;
    double max_err, max_err_sampler, visits, fetches;
    hfr_uint max_visits;
    double exact_s, brute_s;
} Stats;

static double seconds(void)
{
    struct timespec ts;
    timespec_get(&ts, TIME_UTC);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static HfrReliefRay random_ray(const Map *m, double min_depth, double max_depth)
{
    double el = (5 + 80 * rnd()) * PI / 180, az = 2 * PI * rnd();
    double depth_texels = min_depth + (max_depth - min_depth) * rnd(); /* in texel widths */
    double len = depth_texels / tan(el);  /* texels travelled per unit depth */
    HfrReliefRay r;
    memset(&r, 0, sizeof r);
    r.u0 = (float)rnd();
    r.v0 = (float)rnd();
    r.du = (float)(len * cos(az) / m->w);
    r.dv = (float)(len * sin(az) / m->h);
    return r;
}

/* Hit uv difference in texels: uv is linear in d, so it is |d_a - d_b| (|du| w, |dv| h). */
static double uv_error(const HfrHeightField *hf, const HfrReliefRay *r, double da, double db)
{
    return fabs(da - db) * texels_per_depth(hf, r);
}

/* The reference for one ray: the sampler march at 1/64 texel; where it disagrees, the
 * double-precision surface at 1/64 and then 1/2048 texel (a sliver thinner than a step can
 * hide from a march). Returns the error left; *graze when that is a graze. */
static double judge_ray(const HfrHeightField *hf, const HfrReliefRay *r, double d, Stats *st,
                        int *found, int *graze)
{
    double want = brute_force(hf, r, 1.0 / 64, EVAL_SAMPLER, found);
    double err = uv_error(hf, r, d, want);
    st->max_err_sampler = fmax(st->max_err_sampler, err);
    *graze = 0;
    if (err <= TOLERANCE_TEXELS && *found)
        return err;
    st->on_double++;
    want = brute_force(hf, r, 1.0 / 64, EVAL_DOUBLE, found);
    err = uv_error(hf, r, d, want);
    if (err > TOLERANCE_TEXELS) {
        want = brute_force(hf, r, 1.0 / 2048, EVAL_DOUBLE, found);
        err = uv_error(hf, r, d, want);
    }
    /* the earlier of the two answers is the contested touch */
    if (err > TOLERANCE_TEXELS && *found && is_graze(hf, r, fmin(d, want)))
        *graze = 1;
    return err;
}

static void compare_ray(const HfrHeightField *hf, const HfrHeightPyramid *pyr, const Map *m,
                        const HfrReliefRay *r, Stats *st)
{
    double t0 = seconds();
    HfrExactResult res = hfr_exact_intersect(hf, pyr->values, &pyr->params, r);
    double t1 = seconds();
    int found = 0, graze = 0;
    double err = judge_ray(hf, r, res.d, st, &found, &graze);
    st->exact_s += t1 - t0;
    st->brute_s += seconds() - t1;
    st->rays++;
    st->visits += res.visits;
    st->fetches += res.fetches;
    st->max_visits = res.visits > st->max_visits ? res.visits : st->max_visits;
    st->grazes += graze;
    if (!graze)
        st->max_err = fmax(st->max_err, err);
    if (!res.found || !found || (err > TOLERANCE_TEXELS && !graze)) {
        if (st->bad++ < 5)
            fprintf(stderr,
                    "  MISMATCH %s: uv0 (%.9g, %.9g) duv (%.9g, %.9g): exact d %.9g (found %u, "
                    "flags %u), brute force found %d: %.3g texel\n",
                    m->name, r->u0, r->v0, r->du, r->dv, res.d, res.found, res.flags, found,
                    err);
    }
}

/* Rays along the texel lattice: from texel centres, diagonally through cell corners, exactly
 * along texel-centre lines (the border of two cells), or straight down. */
static HfrReliefRay lattice_ray(const Map *m)
{
    int kind = (int)(4 * rnd());
    double x0 = (int)(m->w * rnd()), y0 = (int)(m->h * rnd()), k = 1 + (int)(40 * rnd());
    double sx = rnd() < 0.5 ? -1 : 1, sy = rnd() < 0.5 ? -1 : 1;
    double dx = kind == 3 ? 0 : k * sx, dy = kind == 3 ? 0 : (kind == 2 ? 0 : k * sy);
    if (kind == 1) /* along a line half-way: off the corners, through the edge midpoints */
        x0 += 0.5;
    HfrReliefRay r;
    memset(&r, 0, sizeof r);
    r.u0 = (float)((x0 + 0.5) / m->w);
    r.v0 = (float)((y0 + 0.5) / m->h);
    r.du = (float)(dx / m->w);
    r.dv = (float)(dy / m->h);
    return r;
}

/* Rays depend on the map's name only, not on the order maps are found in. */
static void seed_from(const char *name, int address)
{
    rng_state = 2166136261u + (unsigned)address;
    for (const char *c = name; *c; c++)
        rng_state = (rng_state ^ (unsigned char)*c) * 16777619u;
}

static void compare_map(const Map *m, int address, int rays, double min_depth, double max_depth,
                        int lattice)
{
    seed_from(m->name, address);
    HfrHeightField hf = {m->texels, m->w, m->h, address, m->convention};
    HfrHeightPyramid pyr;
    HfrError err;
    hfr_error_clear(&err);
    if (hfr_height_pyramid_build(m->texels, m->w, m->h, address, m->convention, &pyr, &err) !=
        HFR_OK) {
        fprintf(stderr, "%s: %s\n", m->name, err.message);
        CHECK(0);
        return;
    }
    Stats st;
    memset(&st, 0, sizeof st);
    for (int i = 0; i < rays; i++) {
        HfrReliefRay r = lattice ? lattice_ray(m) : random_ray(m, min_depth, max_depth);
        compare_ray(&hf, &pyr, m, &r, &st);
    }
    fprintf(stderr,
            "%-34s %s%s: %5d rays, max error %.2e texel (sampler-only reference %.2e, %d on "
            "the double surface, %d grazes), visits mean %.1f max %u, fetches mean %.1f, "
            "exact %.2f us/ray, brute force %.0f us/ray\n",
            m->name, address ? "clamp" : "wrap", lattice ? " lattice" : "", st.rays, st.max_err,
            st.max_err_sampler, st.on_double, st.grazes, st.visits / st.rays, st.max_visits,
            st.fetches / st.rays, 1e6 * st.exact_s / st.rays, 1e6 * st.brute_s / st.rays);
    CHECK(st.bad == 0);
    CHECK(st.max_err <= TOLERANCE_TEXELS);
    CHECK(st.grazes <= 1 + rays / 5000); /* a touch within 1e-5 is rare on random rays */
    CHECK(st.visits / st.rays < HFR_EXACT_MAX_VISITS / 64);
    hfr_height_pyramid_free(&pyr);
}

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix);
    return n >= k && strcmp(s + n - k, suffix) == 0;
}

/* Every shipped height map present now: loaded as data, first channel, height convention. */
static int compare_shipped_maps(void)
{
    const char *src = getenv("HFR_TEST_SOURCE");
    char dir[4096];
    snprintf(dir, sizeof dir, "%s/../assets/textures", src ? src : "tests");
    DIR *dp = opendir(dir);
    if (!dp) {
        fprintf(stderr, "cannot open %s: no shipped height maps to compare\n", dir);
        CHECK(src == NULL); /* under ctest the assets folder must be there */
        return 0;
    }
    int count = 0;
    struct dirent *e;
    while ((e = readdir(dp)) != NULL) {
        if (!ends_with(e->d_name, "_height.png") && !ends_with(e->d_name, "_height.exr"))
            continue;
        char path[8192];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        HfrImage img;
        HfrError err;
        hfr_error_clear(&err);
        if (hfr_image_load(path, HFR_IMAGE_DATA, &img, &err) != HFR_OK) {
            fprintf(stderr, "%s\n", err.message);
            CHECK(0);
            continue;
        }
        Map m = map_new("", img.width, img.height, HFR_CONVENTION_HEIGHT);
        snprintf(m.name, sizeof m.name, "%s %dx%d", e->d_name, img.width, img.height);
        for (long n = 0; n < (long)img.width * img.height; n++)
            m.texels[n] = img.pixels[n * img.channels];
        hfr_image_free(&img);
        compare_map(&m, HFR_ADDRESS_WRAP_MODE, rays_per_map, 4, 24, 0);
        free(m.texels);
        count++;
    }
    closedir(dp);
    return count;
}

int main(void)
{
    const char *rays_env = getenv("HFR_EXACT_RAYS"); /* more rays for a stress run */
    if (rays_env && atoi(rays_env) > 0)
        rays_per_map = atoi(rays_env);
    Map maps[] = {map_sines(), map_terraces(), map_spikes(), map_noise(), map_checker()};
    for (size_t k = 0; k < sizeof maps / sizeof maps[0]; k++) {
        compare_map(&maps[k], HFR_ADDRESS_WRAP_MODE, rays_per_map, 4, 24, 0);
        compare_map(&maps[k], HFR_ADDRESS_CLAMP_MODE, rays_per_map / 4, 4, 24, 0);
        free(maps[k].texels);
    }
    Map grid = map_new("lattice noise 64x32", 64, 32, HFR_CONVENTION_HEIGHT);
    for (int n = 0; n < grid.w * grid.h; n++)
        grid.texels[n] = (float)(rnd() < 0.3 ? 1.0 : rnd());
    compare_map(&grid, HFR_ADDRESS_WRAP_MODE, rays_per_map / 3, 0, 0, 1);
    compare_map(&grid, HFR_ADDRESS_CLAMP_MODE, rays_per_map / 3, 0, 0, 1);
    free(grid.texels);
    Map big = map_big_sines();
    compare_map(&big, HFR_ADDRESS_WRAP_MODE, rays_per_map / 5, 24, 200, 0);
    free(big.texels);
    int shipped = compare_shipped_maps();
    fprintf(stderr, "%d shipped height maps compared\n", shipped);
    return test_report("test_exact_brute");
}
