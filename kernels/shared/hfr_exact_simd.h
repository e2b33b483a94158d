/* hfr_exact_intersect (hfr_exact.h) on a packet of HFR_SIMD_LANES rays at once: the exact
 * intersector of the CPU march (march_simd.cl).
 *
 * Why: the walk is irregular (each ray descends and climbs the max-mipmap its own way), so
 * PoCL runs it one pixel at a time, ~10x the time of a 32-step pom search in lanes. Here it is
 * a per-lane state machine: each lane holds its own level, cell and depth, and every iteration
 * of the loop makes one traversal step (one visit: a node test followed by a descent, a cell
 * solve or a step to the next node) in every lane still walking, with masks for what each
 * lane does. Lanes that are done idle until the packet's last lane finishes; the rays of a 4x4
 * block descend similar paths, so few iterations are wasted. The expensive cell solve (4
 * texel gathers, a square root, divisions) runs only when some lane is at level 0.
 *
 * Every lane performs the scalar walk's operations in the scalar order, with the same float
 * expressions (so the same rounding and contractions): d, the fetch and the visit counts equal
 * hfr_exact_intersect's bit for bit (tests/opencl/test_march_simd.c). Integer divisions (node
 * tiles, texel wrap) are done without a divide instruction, exactly; per-level constants of
 * the pyramid come from a shuffle of the level arrays, one permute per lane vector.
 * The loop stays bounded: every walking lane counts one visit per iteration and stops at
 * HFR_EXACT_MAX_VISITS.
 *
 * OpenCL C only (vector types, select, shuffle). */
#ifndef HFR_EXACT_SIMD_H
#define HFR_EXACT_SIMD_H

#include "hfr_exact.h"
#include "hfr_march_simd.h"

/* Nodes per row (or rows) of a level, ceil(n / 2^level): hfr_pyramid_layout's sizes in closed
 * form, so no per-lane table lookup (PoCL turns shuffle and private-array reads into 16
 * scalar loads per vector). */
HFR_SIMD_INLINE hfr_vi hfr_simd_level_size(int n, hfr_vi level)
{
    return ((hfr_vi)(n - 1) >> level) + 1;
}

/* hfr_exact_ray_setup per lane. */
typedef struct HfrSimdExactRay {
    hfr_vi ox, oy;
    hfr_vf fx, fy, dx, dy;
} HfrSimdExactRay;

/* One axis of the map, for floor divisions by its size: a power of two is a shift. */
typedef struct HfrSimdExactAxis {
    int n, shift; /* shift: log2(n), or -1 when n is no power of two */
    float inv;
} HfrSimdExactAxis;

HFR_SIMD_INLINE HfrSimdExactAxis hfr_simd_exact_axis(int n)
{
    HfrSimdExactAxis a = {n, -1, 1.0f / (float)n};
    if ((n & (n - 1)) == 0)
        for (a.shift = 0; (1 << a.shift) < n; a.shift++)
            ;
    return a;
}

/* hfr_exact_floor_div(c, n) per lane. Power of two: an arithmetic shift (floor division).
 * Otherwise a float estimate of the quotient corrected exactly in integers: for |c| < 2^30
 * the first estimate is off by at most ~64, the second by one, the selects fix that. */
HFR_SIMD_INLINE hfr_vi hfr_simd_floor_div(hfr_vi c, const HfrSimdExactAxis *a)
{
    if (a->shift >= 0)
        return c >> a->shift;
    hfr_vi q = hfr_vi_from_f(hfr_simd_floor(hfr_vf_from_i(c) * a->inv));
    hfr_vi r = c - q * a->n;
    hfr_vi q2 = hfr_vi_from_f(hfr_simd_floor(hfr_vf_from_i(r) * a->inv));
    q += q2;
    r -= q2 * a->n;
    q = select(q, q - 1, r < 0);
    return select(q, q + 1, r >= a->n);
}

/* tile * n (a shift for a power of two: vpmulld is slow). */
HFR_SIMD_INLINE hfr_vi hfr_simd_tile_base(hfr_vi tile, const HfrSimdExactAxis *a)
{
    return a->shift >= 0 ? tile << a->shift : tile * a->n;
}

HFR_SIMD_INLINE HfrSimdExactRay hfr_simd_exact_ray_setup(const HfrSimdRay *ray, int w, int h)
{
    HfrSimdExactRay r;
    hfr_vf x0 = ray->u0 * (float)w - 0.5f, y0 = ray->v0 * (float)h - 0.5f;
    hfr_vf fx = hfr_simd_floor(x0), fy = hfr_simd_floor(y0);
    r.ox = hfr_vi_from_f(fx);
    r.oy = hfr_vi_from_f(fy);
    r.fx = x0 - fx;
    r.fy = y0 - fy;
    r.dx = ray->du * (float)w;
    r.dy = ray->dv * (float)h;
    r.dx = select(r.dx, (hfr_vf)0.0f, fabs(r.dx) < 1e-20f);
    r.dy = select(r.dy, (hfr_vf)0.0f, fabs(r.dy) < 1e-20f);
    return r;
}

/* hfr_exact_cell_at per lane. */
HFR_SIMD_INLINE hfr_vi hfr_simd_exact_cell_at(hfr_vi o, hfr_vf f, hfr_vf dir, hfr_vf d)
{
    hfr_vf x = f + d * dir;
    hfr_vf c = hfr_simd_floor(x);
    c = select(c, c - 1.0f, (dir < 0.0f) & (x == c));
    return o + hfr_vi_from_f(clamp(c, -536870912.0f, 536870912.0f));
}

/* hfr_exact_follow per lane. */
HFR_SIMD_INLINE hfr_vi hfr_simd_exact_follow(hfr_vi old, hfr_vi lo, hfr_vi hi, hfr_vi o, hfr_vf f,
                                             hfr_vf dir, hfr_vf d)
{
    hfr_vi c = clamp(hfr_simd_exact_cell_at(o, f, dir, d), lo, hi - 1);
    c = select(c, old, (dir > 0.0f) & (c < old));
    return select(c, old, (dir < 0.0f) & (c > old));
}

/* hfr_exact_node_start per lane (level per lane). */
HFR_SIMD_INLINE hfr_vi hfr_simd_exact_node_start(hfr_vi c, const HfrSimdExactAxis *a, hfr_vi level)
{
    hfr_vi base = hfr_simd_tile_base(hfr_simd_floor_div(c, a), a);
    return base + (((c - base) >> level) << level);
}

/* hfr_exact_node_axis per lane: footprint [*lo, *hi) and the node's index in its level. */
HFR_SIMD_INLINE hfr_vi hfr_simd_exact_node_axis(hfr_vi c, const HfrSimdExactAxis *a, hfr_vi level,
                                                hfr_vi level_size, int address, hfr_vi *lo,
                                                hfr_vi *hi)
{
    hfr_vi tile = hfr_simd_floor_div(c, a);
    hfr_vi base = hfr_simd_tile_base(tile, a);
    hfr_vi k = (c - base) >> level;
    *lo = base + (k << level);
    hfr_vi end = *lo + ((hfr_vi)1 << level), edge = base + a->n;
    *hi = select(edge, end, end < edge);
    if (address == HFR_ADDRESS_CLAMP_MODE)
        k = select(k, select(level_size - 1, (hfr_vi)0, tile < 0), tile != 0);
    return k;
}

/* hfr_exact_exit per lane: the bound is chosen before the one division (a vector divide is
 * the slowest instruction of the step). */
HFR_SIMD_INLINE hfr_vf hfr_simd_exact_exit(hfr_vi lo, hfr_vi hi, hfr_vi o, hfr_vf f, hfr_vf dir)
{
    hfr_vf t = (hfr_vf_from_i(select(lo, hi, dir > 0.0f) - o) - f) / dir;
    return select(t, (hfr_vf)2.0f, dir == 0.0f);
}

/* hfr_exact_first_root per lane: both branches computed, the scalar one's result selected. */
HFR_SIMD_INLINE hfr_vf hfr_simd_exact_first_root(hfr_vf g0, hfr_vf g1, hfr_vf g2, hfr_vf tau_max)
{
    hfr_vf root = (hfr_vf)-1.0f;
    hfr_vf disc = g1 * g1 - 4.0f * g2 * g0;
    hfr_vi real = disc >= 0.0f;
    hfr_vf sq = sqrt(disc);
    hfr_vi rising = g1 >= 0.0f;
    root = select(root, -2.0f * g0 / (g1 + sq), real & rising & (g1 + sq > 0.0f));
    hfr_vf q = 0.5f * (sq - g1);
    root = select(root, q / g2, real & ~rising & (g2 > 0.0f) & (q <= 2.0f * g2 * tau_max));
    hfr_vf g_end = g0 + tau_max * (g1 + tau_max * g2);
    hfr_vf res = select((hfr_vf)-1.0f, tau_max, g_end >= 0.0f);
    res = select(res, root, (root >= 0.0f) & (root <= tau_max));
    return select(res, (hfr_vf)0.0f, g0 >= 0.0f);
}

/* hfr_exact_lerp per lane. */
HFR_SIMD_INLINE hfr_vf hfr_simd_exact_lerp(hfr_vf a, hfr_vf b, hfr_vf t)
{
    return select(b - (b - a) * (1.0f - t), a + (b - a) * t, t < 0.5f);
}

/* hfr_exact_cell_root per lane for the lanes in `solve` (the others read texel 0). */
HFR_SIMD_INLINE hfr_vf hfr_simd_exact_cell_root(const HfrHeightField *hf, const HfrSimdExactRay *r,
                                                hfr_vi cx, hfr_vi cy, hfr_vf d_in, hfr_vf d_out,
                                                hfr_vi solve)
{
    int w = hf->width;
    hfr_vi i0, i1, j0, j1;
    hfr_simd_axis(cx, w, hf->address, &i0, &i1);
    hfr_simd_axis(cy, hf->height, hf->address, &j0, &j1);
    hfr_vi r0 = j0 * w;
    hfr_vi r1 = select(select(r0 + w, (hfr_vi)0, j1 == 0), r0, j1 == j0); /* j1 * w */
    hfr_vi ia = select((hfr_vi)0, r0 + i0, solve), ib = select((hfr_vi)0, r0 + i1, solve);
    hfr_vi ic = select((hfr_vi)0, r1 + i0, solve), ie = select((hfr_vi)0, r1 + i1, solve);
    const HFR_GLOBAL float *t_ = hf->texels;
    hfr_vf a = HFR_SIMD_GATHER(t_, ia), b = HFR_SIMD_GATHER(t_, ib);
    hfr_vf c = HFR_SIMD_GATHER(t_, ic), e = HFR_SIMD_GATHER(t_, ie);
    if (hf->convention == HFR_CONVENTION_DEPTH) {
        a = 1.0f - a;
        b = 1.0f - b;
        c = 1.0f - c;
        e = 1.0f - e;
    }
    hfr_vf bb = b - a, cc = c - a, dd = (a - b) + (e - c);
    hfr_vf s = (r->fx + d_in * r->dx) - hfr_vf_from_i(cx - r->ox);
    hfr_vf t = (r->fy + d_in * r->dy) - hfr_vf_from_i(cy - r->oy);
    hfr_vf e_in = hfr_simd_exact_lerp(hfr_simd_exact_lerp(a, b, s), hfr_simd_exact_lerp(c, e, s), t);
    hfr_vf g0 = (d_in - 1.0f) + e_in;
    hfr_vf g1 = 1.0f + r->dx * (bb + dd * t) + r->dy * (cc + dd * s);
    hfr_vf g2 = dd * r->dx * r->dy;
    return hfr_simd_exact_first_root(g0, g1, g2, d_out - d_in);
}

/* hfr_exact_intersect's d, found, fetches and visits per lane. */
typedef struct HfrSimdExact {
    hfr_vf d;
    hfr_vi found; /* -1: d is the first intersection */
    hfr_vi fetches, visits;
} HfrSimdExact;

/* hfr_exact_intersect for the lanes in `active` (the others must hold a harmless ray). */
HFR_SIMD_INLINE HfrSimdExact hfr_simd_exact_intersect(const HfrHeightField *hf,
                                                      const HFR_GLOBAL float *pyramid,
                                                      const HfrPyramidParams *pp,
                                                      const HfrSimdRay *ray, hfr_vi active)
{
    int w = hf->width, h = hf->height, top = pp->level_count - 1;
    HfrSimdExactAxis ax = hfr_simd_exact_axis(w), ay = hfr_simd_exact_axis(h);
    HfrSimdExactRay r = hfr_simd_exact_ray_setup(ray, w, h);
    hfr_vi cx = hfr_simd_exact_cell_at(r.ox, r.fx, r.dx, (hfr_vf)0.0f);
    hfr_vi cy = hfr_simd_exact_cell_at(r.oy, r.fy, r.dy, (hfr_vf)0.0f);
    hfr_vi level = (hfr_vi)top, live = active;
    /* pp->offset[level] per lane, kept up to date as the lane's level moves by one: the
     * layout's running sum of level sizes, so the same integers as the table */
    hfr_vi offset = (hfr_vi)pp->offset[top];
    hfr_vf d = (hfr_vf)0.0f;
    HfrSimdExact res;
    res.d = (hfr_vf)0.0f;
    res.found = res.fetches = res.visits = (hfr_vi)0;
    /* every iteration adds a visit to each live lane, which stops at the limit: bounded */
    while (hfr_simd_any(live)) {
        res.visits -= live; /* live is -1 per walking lane */
        hfr_vi xlo, xhi, ylo, yhi;
        hfr_vi lw = hfr_simd_level_size(w, level), lh = hfr_simd_level_size(h, level);
        hfr_vi kx = hfr_simd_exact_node_axis(cx, &ax, level, lw, hf->address, &xlo, &xhi);
        hfr_vi ky = hfr_simd_exact_node_axis(cy, &ay, level, lh, hf->address, &ylo, &yhi);
        hfr_vi index = offset + ky * lw + kx;
        hfr_vf ex = hfr_simd_exact_exit(xlo, xhi, r.ox, r.fx, r.dx);
        hfr_vf ey = hfr_simd_exact_exit(ylo, yhi, r.oy, r.fy, r.dy);
        hfr_vf d_out = fmax(fmin(fmin(ex, ey), 1.0f), d);
        index = select((hfr_vi)0, index, live);
        hfr_vf min_depth = 1.0f - HFR_SIMD_GATHER(pyramid, index);
        res.fetches -= live;
        hfr_vi pass = live & (d_out >= min_depth);
        hfr_vi descend = pass & (level > 0), solve = pass & ~descend;
        /* descent: nothing to hit above the node's highest point, advance to it */
        hfr_vi advance = descend & (d < min_depth);
        if (hfr_simd_any(advance)) {
            d = select(d, min_depth, advance);
            cx = select(cx, hfr_simd_exact_follow(cx, xlo, xhi, r.ox, r.fx, r.dx, d), advance);
            cy = select(cy, hfr_simd_exact_follow(cy, ylo, yhi, r.oy, r.fy, r.dy, d), advance);
        }
        level += descend; /* -1 per descending lane */
        if (hfr_simd_any(descend))
            offset -= select((hfr_vi)0, hfr_simd_level_size(w, level) * hfr_simd_level_size(h, level), descend);
        if (hfr_simd_any(solve)) {
            hfr_vf tau = hfr_simd_exact_cell_root(hf, &r, cx, cy, d, d_out, solve);
            res.fetches += select((hfr_vi)0, (hfr_vi)4, solve);
            hfr_vi hit = solve & (tau >= 0.0f);
            res.d = select(res.d, fmin(d + tau, d_out), hit);
            res.found |= hit;
            live &= ~hit;
        }
        hfr_vi stepping = live & ~descend;
        hfr_vi miss = stepping & (d_out >= 1.0f); /* HFR_EXACT_FLAG_MISS */
        res.d = select(res.d, (hfr_vf)1.0f, miss);
        live &= ~miss;
        stepping &= ~miss;
        if (hfr_simd_any(stepping)) {
            /* hfr_exact_step: the crossed axis by an integer step, the other re-located */
            hfr_vi nx = select(hfr_simd_exact_follow(cx, xlo, xhi, r.ox, r.fx, r.dx, d_out),
                               select(xlo - 1, xhi, r.dx > 0.0f), ex <= ey);
            hfr_vi ny = select(hfr_simd_exact_follow(cy, ylo, yhi, r.oy, r.fy, r.dy, d_out),
                               select(ylo - 1, yhi, r.dy > 0.0f), ey <= ex);
            hfr_vi up = level + 1;
            hfr_vi same = (hfr_simd_exact_node_start(cx, &ax, up) == hfr_simd_exact_node_start(nx, &ax, up)) &
                          (hfr_simd_exact_node_start(cy, &ay, up) == hfr_simd_exact_node_start(ny, &ay, up));
            cx = select(cx, nx, stepping);
            cy = select(cy, ny, stepping);
            d = select(d, d_out, stepping);
            hfr_vi climb = stepping & (level < top) & ~same;
            offset += select((hfr_vi)0, lw * lh, climb);
            level -= climb;
        }
        hfr_vi limit = live & (res.visits >= HFR_EXACT_MAX_VISITS); /* HFR_EXACT_FLAG_LIMIT */
        res.d = select(res.d, d, limit);
        live &= ~limit;
    }
    return res;
}

#endif
