/* The procedural patterns of `hfr gen`, compiled by the host (unit tests of each pattern's
 * invariants) and by OpenCL C (kernels/generate.cl). Each pattern is a pure function of
 * (pattern, size, seed, parameters) and one texel (i, j): no state, no floating-point sums
 * whose order depends on the launch, randomness from integer hashes only.
 *
 * Conventions (the renderer's, kernels/shared/hfr_sample.h): texel (i, j) has its centre at
 * uv = ((i + 0.5) / N, (j + 0.5) / N); j = 0 is the first row of the file; height in [0, 1],
 * 1 = highest. Every pattern is periodic over the texture, so it tiles with wrap addressing.
 * The parameter meanings, ranges and defaults are documented in docs/gen.md and in the
 * host table (host/gen/gen_patterns.c), which owns validation. */
#ifndef HFR_PATTERNS_H
#define HFR_PATTERNS_H

#include "hfr_gen_noise.h"
#include "hfr_shading.h"

#define HFR_GEN_MAX_PARAMS 8

/* What the generate kernels receive. param[] holds the pattern's parameters in the order of
 * the HFR_<PATTERN>_* indices below (integer parameters stored as exact floats). */
typedef struct HfrGenParams {
    hfr_int pattern; /* HFR_PATTERN_* */
    hfr_int size;    /* N: the maps are N x N texels */
    hfr_uint seed;
    hfr_int pad0;
    float normal_scale; /* relief depth as a fraction of the texture's width (normal maps) */
    float pad1, pad2, pad3;
    float param[HFR_GEN_MAX_PARAMS];
} HfrGenParams;

HFR_STATIC_ASSERT(sizeof(HfrGenParams) == 64, "HfrGenParams layout");

#define HFR_PATTERN_BRICKS 0
#define HFR_PATTERN_TILES 1
#define HFR_PATTERN_COBBLES 2
#define HFR_PATTERN_SINE 3
#define HFR_PATTERN_NOISE 4
#define HFR_PATTERN_SPIKES 5
#define HFR_PATTERN_TERRACES 6
#define HFR_PATTERN_RINGS 7
#define HFR_PATTERN_FLAT 8
#define HFR_PATTERN_LEDGES 9
#define HFR_PATTERN_COUNT 10

#define HFR_BRICKS_ROWS 0
#define HFR_BRICKS_COLS 1
#define HFR_BRICKS_MORTAR 2
#define HFR_BRICKS_BEVEL 3
#define HFR_BRICKS_JITTER 4
#define HFR_BRICKS_MORTAR_HEIGHT 5

#define HFR_TILES_COUNT 0
#define HFR_TILES_GROUT_WIDTH 1
#define HFR_TILES_GROUT_DEPTH 2

#define HFR_COBBLES_CELLS 0
#define HFR_COBBLES_JITTER 1
#define HFR_COBBLES_GAP 2
#define HFR_COBBLES_ROUND 3
#define HFR_COBBLES_HEIGHT_JITTER 4

#define HFR_SINE_FREQ_U 0
#define HFR_SINE_FREQ_V 1
#define HFR_SINE_AMP_U 2
#define HFR_SINE_AMP_V 3

#define HFR_NOISE_FREQ 0
#define HFR_NOISE_OCTAVES 1
#define HFR_NOISE_GAIN 2

#define HFR_SPIKES_COUNT 0
#define HFR_SPIKES_RADIUS 1
#define HFR_SPIKES_JITTER 2
#define HFR_SPIKES_HEIGHT 3
#define HFR_SPIKES_GROUND 4
#define HFR_SPIKES_HEIGHT_JITTER 5

#define HFR_TERRACES_LEVELS 0
#define HFR_TERRACES_FREQ 1
#define HFR_TERRACES_OCTAVES 2

#define HFR_RINGS_RINGS 0
#define HFR_RINGS_RADIUS 1
#define HFR_RINGS_DEPTH 2

#define HFR_FLAT_LEVEL 0

#define HFR_LEDGES_FREQ 0
#define HFR_LEDGES_COUNT 1
#define HFR_LEDGES_STEP 2

/* Cobbles' gaps sit at this height (documented in docs/gen.md). */
#define HFR_COBBLES_GAP_HEIGHT 0.1f
/* Terraces: the underlying fBm (about +-0.3 in practice) is stretched by this so that every
 * level is used; the result is clamped to [0, 1). */
#define HFR_TERRACES_SPREAD 1.6f

/* A texel's result: linear albedo in x, y, z and the height in w. */
HFR_INLINE hfr_float4 hfr_patterns_result(hfr_float4 albedo, float height)
{
    albedo.w = height;
    return albedo;
}

HFR_INLINE float hfr_patterns_coord(int i, int n) { return ((float)i + 0.5f) / (float)n; }

/* Component-wise mix of two colours. */
HFR_INLINE hfr_float4 hfr_patterns_mix(hfr_float4 a, hfr_float4 b, float t)
{
    return hfr_vec3(hfr_mix(a.x, b.x, t), hfr_mix(a.y, b.y, t), hfr_mix(a.z, b.z, t));
}

/* First texel of cell c when n texels are split into `cells` cells by cell(i) = floor(i cells / n):
 * ceil(c n / cells). Integer arithmetic keeps cell borders exact at every size. */
HFR_INLINE int hfr_patterns_cell_start(int c, int n, int cells) { return (c * n + cells - 1) / cells; }

/* ---- bricks: running bond, mortar grooves, bevelled edges, per-brick height jitter ---- */

/* Distance from (fu, fv) in a brick to the brick's nearest edge, in brick heights. */
HFR_INLINE float hfr_patterns_brick_edge(float fu, float fv, int rows, int cols)
{
    float du = hfr_min(fu, 1.0f - fu) * (float)rows / (float)cols; /* brick widths -> heights */
    float dv = hfr_min(fv, 1.0f - fv);
    return hfr_min(du, dv);
}

HFR_INLINE hfr_float4 hfr_patterns_bricks(const HfrGenParams *p, int i, int j)
{
    int rows = (int)p->param[HFR_BRICKS_ROWS], cols = (int)p->param[HFR_BRICKS_COLS];
    float mortar = p->param[HFR_BRICKS_MORTAR], bevel = p->param[HFR_BRICKS_BEVEL];
    float u = hfr_patterns_coord(i, p->size), v = hfr_patterns_coord(j, p->size);
    float y = v * (float)rows, row = hfr_floor(y);
    /* running bond: odd rows shift by half a brick (rows is even, so the shift tiles) */
    float x = u * (float)cols + 0.5f * (float)((int)row & 1), col = hfr_floor(x);
    float edge = hfr_patterns_brick_edge(x - col, y - row, rows, cols);
    int brick_col = hfr_gen_noise_wrap((int)col, cols);
    /* bevel ramp t: 0 at the mortar's edge, 1 a bevel width further in; bevel 0 is a step */
    float t = bevel > 0.0f ? hfr_clamp((edge - mortar) / bevel, 0.0f, 1.0f) : (edge > mortar ? 1.0f : 0.0f);
    float profile = 1.0f - (1.0f - t) * (1.0f - t); /* quadratic ease-out: a rounded arris */
    float top = 1.0f - p->param[HFR_BRICKS_JITTER] *
                           hfr_gen_noise_unit(hfr_gen_noise_hash(p->seed, brick_col, (int)row, 0u));
    float base = p->param[HFR_BRICKS_MORTAR_HEIGHT];
    float tint = hfr_gen_noise_unit(hfr_gen_noise_hash(p->seed, brick_col, (int)row, 1u));
    float grain = hfr_gen_noise_value(u * 64.0f, v * 64.0f, 64, p->seed, 2u);
    hfr_float4 brick = hfr_scale(hfr_vec3(0.30f + 0.12f * tint, 0.085f + 0.03f * tint, 0.05f),
                                 0.85f + 0.3f * grain);
    hfr_float4 mortar_col = hfr_scale(hfr_vec3(0.42f, 0.40f, 0.36f), 0.9f + 0.2f * grain);
    /* colour edge blended over one texel (rows / N brick heights) so close-ups do not stair-step */
    float cover = hfr_clamp((edge - mortar) * (float)p->size / (float)rows + 0.5f, 0.0f, 1.0f);
    return hfr_patterns_result(hfr_patterns_mix(mortar_col, brick, cover), base + (top - base) * profile);
}

/* ---- tiles: square tiles, deep narrow grout with sharp steps ---- */

/* Grout covers the first grout_width texels of every cell along each axis, so its width is
 * exactly grout_width texels whatever the size. */
HFR_INLINE int hfr_patterns_in_grout(int i, int n, int count, int grout_width)
{
    int c = i * count / n;
    return i - hfr_patterns_cell_start(c, n, count) < grout_width;
}

HFR_INLINE hfr_float4 hfr_patterns_tiles(const HfrGenParams *p, int i, int j)
{
    int n = p->size, count = (int)p->param[HFR_TILES_COUNT];
    int gw = (int)p->param[HFR_TILES_GROUT_WIDTH];
    int grout = hfr_patterns_in_grout(i, n, count, gw) || hfr_patterns_in_grout(j, n, count, gw);
    float tint = hfr_gen_noise_unit(hfr_gen_noise_hash(p->seed, i * count / n, j * count / n, 0u));
    hfr_float4 glaze = tint < 0.5f ? hfr_vec3(0.55f, 0.56f, 0.58f) : hfr_vec3(0.10f, 0.20f, 0.40f);
    glaze = hfr_scale(glaze, 0.85f + 0.3f * tint);
    if (grout)
        return hfr_patterns_result(hfr_vec3(0.05f, 0.05f, 0.05f), 1.0f - p->param[HFR_TILES_GROUT_DEPTH]);
    return hfr_patterns_result(glaze, 1.0f);
}

/* ---- cobbles: rounded stones on a periodic Voronoi layout ---- */

/* Feature point of lattice cell (ci, cj) (unwrapped, so neighbours across the border sit at
 * their true positions); its random offset is hashed from the wrapped cell. */
HFR_INLINE void hfr_patterns_cobble_point(const HfrGenParams *p, int ci, int cj, float *x, float *y)
{
    int cells = (int)p->param[HFR_COBBLES_CELLS];
    int wi = hfr_gen_noise_wrap(ci, cells), wj = hfr_gen_noise_wrap(cj, cells);
    float jitter = p->param[HFR_COBBLES_JITTER];
    *x = (float)ci + 0.5f + jitter * (hfr_gen_noise_unit(hfr_gen_noise_hash(p->seed, wi, wj, 0u)) - 0.5f);
    *y = (float)cj + 0.5f + jitter * (hfr_gen_noise_unit(hfr_gen_noise_hash(p->seed, wi, wj, 1u)) - 0.5f);
}

/* Nearest feature point to (px, py) over the 5 x 5 cells around it (enough for any jitter in
 * [0, 1]); returns its cell in *ni, *nj. */
HFR_INLINE void hfr_patterns_cobble_nearest(const HfrGenParams *p, float px, float py, int *ni, int *nj)
{
    int cx = (int)hfr_floor(px), cy = (int)hfr_floor(py);
    float best = INFINITY;
    for (int dj = -2; dj <= 2; dj++)
        for (int di = -2; di <= 2; di++) {
            float fx, fy;
            hfr_patterns_cobble_point(p, cx + di, cy + dj, &fx, &fy);
            float d2 = (fx - px) * (fx - px) + (fy - py) * (fy - py);
            if (d2 < best) { /* strict: ties keep the first cell in scan order */
                best = d2;
                *ni = cx + di;
                *nj = cy + dj;
            }
        }
}

/* Distance from (px, py) to the border of the Voronoi cell of (ni, nj): the smallest distance
 * to the bisector of the seed a and any other seed b, dot(p - (a + b) / 2, (b - a) / |b - a|). */
HFR_INLINE float hfr_patterns_cobble_border(const HfrGenParams *p, float px, float py, int ni, int nj)
{
    float ax, ay, best = INFINITY;
    hfr_patterns_cobble_point(p, ni, nj, &ax, &ay);
    for (int dj = -2; dj <= 2; dj++)
        for (int di = -2; di <= 2; di++) {
            if (di == 0 && dj == 0)
                continue;
            float bx, by;
            hfr_patterns_cobble_point(p, ni + di, nj + dj, &bx, &by);
            float ex = bx - ax, ey = by - ay, len = hfr_sqrt(ex * ex + ey * ey);
            float d = ((px - 0.5f * (ax + bx)) * ex + (py - 0.5f * (ay + by)) * ey) / len;
            best = hfr_min(best, -d);
        }
    return best;
}

HFR_INLINE hfr_float4 hfr_patterns_cobbles(const HfrGenParams *p, int i, int j)
{
    int cells = (int)p->param[HFR_COBBLES_CELLS];
    float px = hfr_patterns_coord(i, p->size) * (float)cells;
    float py = hfr_patterns_coord(j, p->size) * (float)cells;
    int ni = 0, nj = 0;
    hfr_patterns_cobble_nearest(p, px, py, &ni, &nj);
    float border = hfr_patterns_cobble_border(p, px, py, ni, nj);
    int wi = hfr_gen_noise_wrap(ni, cells), wj = hfr_gen_noise_wrap(nj, cells);
    float gap = p->param[HFR_COBBLES_GAP], dome = p->param[HFR_COBBLES_ROUND];
    float t = dome > 0.0f ? hfr_clamp((border - gap) / dome, 0.0f, 1.0f) : (border > gap ? 1.0f : 0.0f);
    /* 1 - (1 - t)^2: a rounded rim of finite slope (a quarter circle's vertical edge would
     * alias in the normal map), flat on top */
    float profile = t * (2.0f - t);
    float top = 1.0f - p->param[HFR_COBBLES_HEIGHT_JITTER] *
                           hfr_gen_noise_unit(hfr_gen_noise_hash(p->seed, wi, wj, 2u));
    float tint = hfr_gen_noise_unit(hfr_gen_noise_hash(p->seed, wi, wj, 3u));
    float grain = hfr_gen_noise_value(px * 8.0f, py * 8.0f, 8 * cells, p->seed, 4u);
    hfr_float4 stone = hfr_scale(hfr_vec3(0.20f + 0.06f * tint, 0.18f + 0.03f * tint, 0.15f),
                                 (0.6f + 0.8f * tint) * (0.85f + 0.3f * grain));
    hfr_float4 soil = hfr_vec3(0.10f, 0.075f, 0.05f);
    float h = HFR_COBBLES_GAP_HEIGHT + (top - HFR_COBBLES_GAP_HEIGHT) * profile;
    /* colour edge blended over one texel (cells / N cell widths) */
    float cover = hfr_clamp((border - gap) * (float)p->size / (float)cells + 0.5f, 0.0f, 1.0f);
    return hfr_patterns_result(hfr_patterns_mix(soil, stone, cover), h);
}

/* ---- sine: h = 0.5 + 0.5 (amp_u sin(2 pi freq_u u) + amp_v sin(2 pi freq_v v)) ---- */

/* sin(2 pi f (i + 0.5) / n) with the phase reduced exactly in integers first:
 * f (2i + 1) mod 2n over 2n is the phase's fraction of a turn, so the wave is exactly periodic. */
HFR_INLINE float hfr_patterns_sine_wave(int i, int n, int freq)
{
    int turns = (freq * (2 * i + 1)) % (2 * n);
    return hfr_gen_noise_sin_turns((float)turns / (float)(2 * n));
}

HFR_INLINE hfr_float4 hfr_patterns_sine(const HfrGenParams *p, int i, int j)
{
    float su = hfr_patterns_sine_wave(i, p->size, (int)p->param[HFR_SINE_FREQ_U]);
    float sv = hfr_patterns_sine_wave(j, p->size, (int)p->param[HFR_SINE_FREQ_V]);
    float h = 0.5f + 0.5f * (p->param[HFR_SINE_AMP_U] * su + p->param[HFR_SINE_AMP_V] * sv);
    h = hfr_clamp(h, 0.0f, 1.0f);
    return hfr_patterns_result(hfr_patterns_mix(hfr_vec3(0.04f, 0.10f, 0.25f), hfr_vec3(0.65f, 0.75f, 0.85f), h), h);
}

/* ---- noise: fBm of gradient noise, rough and high-frequency ---- */

HFR_INLINE hfr_float4 hfr_patterns_noise(const HfrGenParams *p, int i, int j)
{
    float u = hfr_patterns_coord(i, p->size), v = hfr_patterns_coord(j, p->size);
    float n = hfr_gen_noise_fbm(u, v, (int)p->param[HFR_NOISE_FREQ], (int)p->param[HFR_NOISE_OCTAVES],
                                p->param[HFR_NOISE_GAIN], p->seed);
    /* |fbm| <= 1/sqrt(2) (the bound of 2-D gradient noise), so this maps into [0, 1] */
    float h = hfr_clamp(0.5f + 0.70710678f * n, 0.0f, 1.0f);
    return hfr_patterns_result(hfr_patterns_mix(hfr_vec3(0.08f, 0.055f, 0.035f), hfr_vec3(0.55f, 0.45f, 0.32f), h), h);
}

/* ---- spikes: thin cones on flat ground, one per grid cell ---- */

/* Column (or row) of the needle tip in cell c: a texel at least ceil(radius) from the cell's
 * first texel and ceil(radius) - 1 from its last, so the needle never leaves its cell and the
 * first texel of every cell stays ground (needles never touch). */
HFR_INLINE int hfr_patterns_spike_tip(const HfrGenParams *p, int c, int other, hfr_uint salt)
{
    int n = p->size, count = (int)p->param[HFR_SPIKES_COUNT];
    int reach = (int)-hfr_floor(-p->param[HFR_SPIKES_RADIUS]) - 1; /* ceil(radius) - 1: texels it covers beyond the tip */
    int lo = hfr_patterns_cell_start(c, n, count) + reach + 1;
    int hi = hfr_patterns_cell_start(c + 1, n, count) - 1 - reach;
    float jitter = p->param[HFR_SPIKES_JITTER];
    float r = hfr_gen_noise_unit(hfr_gen_noise_hash(p->seed, salt ? other : c, salt ? c : other, salt));
    /* jitter 0: the middle of [lo, hi]; jitter 1: anywhere in it */
    return lo + (int)hfr_floor(((1.0f - jitter) * 0.5f + jitter * r) * (float)(hi - lo) + 0.5f);
}

HFR_INLINE hfr_float4 hfr_patterns_spikes(const HfrGenParams *p, int i, int j)
{
    int n = p->size, count = (int)p->param[HFR_SPIKES_COUNT];
    int ci = i * count / n, cj = j * count / n;
    int ti = hfr_patterns_spike_tip(p, ci, cj, 0u), tj = hfr_patterns_spike_tip(p, cj, ci, 1u);
    float dx = (float)(i - ti), dy = (float)(j - tj);
    float radius = p->param[HFR_SPIKES_RADIUS], ground = p->param[HFR_SPIKES_GROUND];
    float t = hfr_max(0.0f, 1.0f - hfr_sqrt(dx * dx + dy * dy) / radius); /* a cone */
    float peak = p->param[HFR_SPIKES_HEIGHT];
    float top = ground + (peak - ground) * (1.0f - p->param[HFR_SPIKES_HEIGHT_JITTER] *
                                                       hfr_gen_noise_unit(hfr_gen_noise_hash(p->seed, ci, cj, 2u)));
    float h = ground + (top - ground) * t;
    int checker = ((i * 16 / n) + (j * 16 / n)) & 1;
    hfr_float4 floor_col = checker ? hfr_vec3(0.30f, 0.30f, 0.32f) : hfr_vec3(0.22f, 0.22f, 0.24f);
    return hfr_patterns_result(t > 0.0f ? hfr_vec3(0.85f, 0.25f, 0.04f) : floor_col, h);
}

/* ---- terraces: smooth fBm quantised into flat plateaus with vertical steps ---- */

HFR_INLINE hfr_float4 hfr_patterns_terraces(const HfrGenParams *p, int i, int j)
{
    int levels = (int)p->param[HFR_TERRACES_LEVELS];
    float u = hfr_patterns_coord(i, p->size), v = hfr_patterns_coord(j, p->size);
    float f = 0.5f + HFR_TERRACES_SPREAD * hfr_gen_noise_fbm(u, v, (int)p->param[HFR_TERRACES_FREQ],
                                                          (int)p->param[HFR_TERRACES_OCTAVES], 0.5f,
                                                          p->seed);
    int k = (int)hfr_floor(hfr_clamp(f, 0.0f, 1.0f) * (float)levels);
    k = k < levels ? k : levels - 1;
    float h = (float)k / (float)(levels - 1); /* level k of 0 .. levels - 1, evenly spaced */
    hfr_float4 low = hfr_vec3(0.08f, 0.18f, 0.05f), mid = hfr_vec3(0.35f, 0.24f, 0.12f);
    hfr_float4 high = hfr_vec3(0.80f, 0.80f, 0.78f);
    hfr_float4 c = h < 0.5f ? hfr_patterns_mix(low, mid, 2.0f * h) : hfr_patterns_mix(mid, high, 2.0f * h - 1.0f);
    return hfr_patterns_result(c, h);
}

/* ---- rings: concentric grooves, frequency rising toward the rim ---- */

/* Phase phi = rings (r / R)^2 cycles: its frequency d phi / d r = 2 rings r / R^2 rises linearly
 * to 2 rings / R at the rim (a chirp). phi is an integer (a crest) at r = R and the surface is
 * flat at 1 outside the disc, so with R <= 0.5 the texture's borders are flat and it tiles. */
HFR_INLINE hfr_float4 hfr_patterns_rings(const HfrGenParams *p, int i, int j)
{
    float dx = hfr_patterns_coord(i, p->size) - 0.5f, dy = hfr_patterns_coord(j, p->size) - 0.5f;
    float radius = p->param[HFR_RINGS_RADIUS];
    float r2 = (dx * dx + dy * dy) / (radius * radius);
    float h = 1.0f;
    if (r2 < 1.0f) {
        float phi = p->param[HFR_RINGS_RINGS] * r2;
        /* 0 at a crest, 1 in a trough: (1 - cos(2 pi phi)) / 2, cos(x) = sin(x + pi / 2) */
        float groove = 0.5f - 0.5f * hfr_gen_noise_sin_turns(phi - hfr_floor(phi) + 0.25f);
        h = 1.0f - p->param[HFR_RINGS_DEPTH] * groove;
    }
    return hfr_patterns_result(hfr_patterns_mix(hfr_vec3(0.05f, 0.05f, 0.06f), hfr_vec3(0.62f, 0.60f, 0.55f), h), h);
}

/* ---- flat: constant height (zero parallax everywhere); a checker albedo shows any shift ---- */

HFR_INLINE hfr_float4 hfr_patterns_flat(const HfrGenParams *p, int i, int j)
{
    int checker = ((i * 8 / p->size) + (j * 8 / p->size)) & 1;
    return hfr_patterns_result(checker ? hfr_vec3(0.5f, 0.5f, 0.5f) : hfr_vec3(0.2f, 0.2f, 0.2f),
                               p->param[HFR_FLAT_LEVEL]);
}

/* ---- ledges: smooth waves cut by a checker of raised squares (the bench's deep relief) ---- */

/* h = step c + (1 - step) w: the waves w = 0.5 + 0.25 (sin 2 pi f u + sin 2 pi f v) in [0, 1]
 * (exactly periodic, hfr_patterns_sine_wave), and c = 1 on the raised squares of a count x
 * count checker, 0 on the others, so every square's border is a vertical step of exactly
 * `step` on a smooth slope: seen through a deep slab, rays cross long stretches of gentle
 * relief and then meet walls, so neighbouring pixels' searches end at very different steps. */
HFR_INLINE hfr_float4 hfr_patterns_ledges(const HfrGenParams *p, int i, int j)
{
    int n = p->size, count = (int)p->param[HFR_LEDGES_COUNT], freq = (int)p->param[HFR_LEDGES_FREQ];
    float step = p->param[HFR_LEDGES_STEP];
    float w = 0.5f + 0.25f * (hfr_patterns_sine_wave(i, n, freq) + hfr_patterns_sine_wave(j, n, freq));
    int raised = ((i * count / n) + (j * count / n)) & 1;
    float h = hfr_clamp((raised ? step : 0.0f) + (1.0f - step) * w, 0.0f, 1.0f);
    hfr_float4 low = hfr_vec3(0.10f, 0.16f, 0.22f), high = hfr_vec3(0.70f, 0.62f, 0.45f);
    hfr_float4 c = hfr_patterns_mix(low, high, w);
    return hfr_patterns_result(raised ? c : hfr_scale(c, 0.7f), h);
}

/* Albedo (linear, xyz) and height (w) of texel (i, j) of the pattern p->pattern. */
HFR_INLINE hfr_float4 hfr_patterns_texel(const HfrGenParams *p, int i, int j)
{
    switch (p->pattern) {
    case HFR_PATTERN_BRICKS: return hfr_patterns_bricks(p, i, j);
    case HFR_PATTERN_TILES: return hfr_patterns_tiles(p, i, j);
    case HFR_PATTERN_COBBLES: return hfr_patterns_cobbles(p, i, j);
    case HFR_PATTERN_SINE: return hfr_patterns_sine(p, i, j);
    case HFR_PATTERN_NOISE: return hfr_patterns_noise(p, i, j);
    case HFR_PATTERN_SPIKES: return hfr_patterns_spikes(p, i, j);
    case HFR_PATTERN_TERRACES: return hfr_patterns_terraces(p, i, j);
    case HFR_PATTERN_RINGS: return hfr_patterns_rings(p, i, j);
    case HFR_PATTERN_LEDGES: return hfr_patterns_ledges(p, i, j);
    default: return hfr_patterns_flat(p, i, j);
    }
}

/* The renderer's own derivation (hfr_normal_from_height: central differences one texel apart,
 * wrap addressing) on a unit square with depth_scale = normal_scale, so a normal map made here
 * matches what `render` derives for a surface whose depth_scale / (size / uv_tiling) equals
 * normal_scale. Returns the stored encoding (n + 1) / 2. */
HFR_INLINE hfr_float4 hfr_patterns_normal(const HFR_GLOBAL float *height, const HfrGenParams *p, int i, int j)
{
    HfrMaterialParams mat;
    HfrBaseFrame unit; /* one world unit per uv unit, u and v orthogonal */
    mat.height_width = mat.height_height = p->size;
    mat.depth_scale = p->normal_scale;
    mat.convention = HFR_CONVENTION_HEIGHT;
    mat.address = HFR_ADDRESS_WRAP_MODE;
    unit.du_dt = unit.dv_db = 1.0f;
    unit.du_db = 0.0f;
    hfr_float4 n = hfr_normal_from_height(height, &mat, &unit, hfr_patterns_coord(i, p->size),
                                          hfr_patterns_coord(j, p->size));
    return hfr_vec3(0.5f * n.x + 0.5f, 0.5f * n.y + 0.5f, 0.5f * n.z + 0.5f);
}

#endif
