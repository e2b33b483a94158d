/* hfr_exact_intersect (hfr_exact.h) on a packet of HFR_SIMD_LANES rays at once: the exact
 * intersector of the CPU march (march_simd.cl).
 *
 * Why: the walk is irregular (each ray descends and climbs the max-mipmap its own way), so
 * PoCL runs it one pixel at a time, ~10x the time of a 32-step pom search in lanes. Here it is
 * a per-lane state machine: each lane holds its own level, cell and depth, and every iteration
 * of the loop makes one traversal step (one visit: a node test followed by a descent, a cell
 * solve or a step to the next node; two where a descent needs no advance) in every lane still
 * walking, with masks for what each lane does. Lanes that are done idle until the packet's
 * last lane finishes; the rays of a 4x4 block descend similar paths, so few iterations are
 * wasted (78 % of the lane slots busy at 1080p). The expensive cell solve (4 texel gathers, a
 * square root, divisions) runs only when some lane is at level 0.
 *
 * Every lane performs the scalar walk's operations in the scalar order, with the same float
 * expressions (so the same rounding and contractions): d, the fetch and the visit counts equal
 * hfr_exact_intersect's bit for bit (tests/opencl/test_march_simd.c). Integer divisions (node
 * tiles, texel wrap) are done without a divide instruction, exactly; a level's size is in
 * closed form. The loop stays bounded: every walking lane counts a visit per iteration and
 * stops at HFR_EXACT_MAX_VISITS.
 *
 * OpenCL C only (vector types, select). */
#ifndef HFR_EXACT_SIMD_H
#define HFR_EXACT_SIMD_H

#include "shared/hfr_exact.h"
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
    HfrSimdExactAxis a = {n, (n & (n - 1)) == 0 ? 31 - (int)clz(n) : -1, 1.0f / (float)n};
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
    HFR_SIMD_COUNT_FIELD /* the walk's lane counts (HFR_COUNT_LANES builds only) */
} HfrSimdExact;

/* A packet's walk: each lane's cell, level, pyramid offset (pp->offset[level], kept up to date
 * as the level moves by one: the layout's running sum of level sizes, so the same integers as
 * the table) and depth; `live` marks the lanes still walking, whose result is not yet known.
 *
 * Why lanes that are done keep a state that moves: the cell, level and depth are updated in
 * every lane by masks that do not depend on `live` (only the result does, and the tests of
 * whether a branch has any work), so the next node's read does not wait on this visit's cell
 * solve (gathers, a square root, divisions), and the two overlap. A finished lane's state stays
 * a valid node of the pyramid (levels in [0, top], cells where the texel index is defined), so
 * its reads stay inside the map; its result no longer changes. */
typedef struct HfrSimdExactWalk {
    HfrSimdExactRay r;
    hfr_vi cx, cy, level, offset, live;
    hfr_vf d;
    HfrSimdExact res;
} HfrSimdExactWalk;

/* What one visit reads of the lane's node: its footprint, exit depth and minimum depth, and the
 * minimum depth of its child under the cell (read with it, as the next visit of a lane that
 * descends without moving needs it: the two reads do not wait on each other). */
typedef struct HfrSimdExactVisit {
    hfr_vi xlo, xhi, ylo, yhi, lw, lh, child_offset;
    hfr_vf ex, ey, d_out, min_depth, child_min_depth;
} HfrSimdExactVisit;

/* The node of `level` holding cell (cx, cy): its index in the pyramid; lw, lh: the level's size. */
HFR_SIMD_INLINE hfr_vi hfr_simd_exact_node_index(const HfrHeightField *hf, const HfrSimdExactAxis *ax,
                                                 const HfrSimdExactAxis *ay, hfr_vi cx, hfr_vi cy,
                                                 hfr_vi level, hfr_vi offset, hfr_vi lw, hfr_vi lh)
{
    hfr_vi lo, hi;
    hfr_vi kx = hfr_simd_exact_node_axis(cx, ax, level, lw, hf->address, &lo, &hi);
    hfr_vi ky = hfr_simd_exact_node_axis(cy, ay, level, lh, hf->address, &lo, &hi);
    return offset + ky * lw + kx;
}

HFR_SIMD_INLINE HfrSimdExactVisit hfr_simd_exact_visit(const HfrHeightField *hf, const HFR_GLOBAL float *pyramid,
                                                       const HfrSimdExactAxis *ax, const HfrSimdExactAxis *ay,
                                                       const HfrSimdExactWalk *k)
{
    HfrSimdExactVisit v;
    const HfrSimdExactRay *r = &k->r;
    v.lw = hfr_simd_level_size(hf->width, k->level);
    v.lh = hfr_simd_level_size(hf->height, k->level);
    hfr_vi kx = hfr_simd_exact_node_axis(k->cx, ax, k->level, v.lw, hf->address, &v.xlo, &v.xhi);
    hfr_vi ky = hfr_simd_exact_node_axis(k->cy, ay, k->level, v.lh, hf->address, &v.ylo, &v.yhi);
    hfr_vi index = k->offset + ky * v.lw + kx;
    v.ex = hfr_simd_exact_exit(v.xlo, v.xhi, r->ox, r->fx, r->dx);
    v.ey = hfr_simd_exact_exit(v.ylo, v.yhi, r->oy, r->fy, r->dy);
    v.d_out = fmax(fmin(fmin(v.ex, v.ey), 1.0f), k->d);
    hfr_vi below = max(k->level - 1, (hfr_vi)0);
    hfr_vi clw = hfr_simd_level_size(hf->width, below), clh = hfr_simd_level_size(hf->height, below);
    v.child_offset = k->offset - clw * clh;
    hfr_vi child = hfr_simd_exact_node_index(hf, ax, ay, k->cx, k->cy, below, v.child_offset, clw, clh);
    child = select(index, child, k->level > 0); /* level 0 has no child: its own node again */
    v.min_depth = 1.0f - HFR_SIMD_GATHER(pyramid, index);
    v.child_min_depth = 1.0f - HFR_SIMD_GATHER(pyramid, child);
    return v;
}

/* The lanes in `descend` pass their node: they advance to its minimum depth when above it and
 * go down a level. A lane that did not move and lies no higher than its child's minimum depth
 * passes the child too (d_out >= d >= min_depth) and, above level 0, descends again without
 * advancing: the scalar walk's next visit, made here from the child's read. */
HFR_SIMD_INLINE void hfr_simd_exact_descend(const HfrSimdExactVisit *v, hfr_vi descend, int w, int h,
                                            HfrSimdExactWalk *k)
{
    const HfrSimdExactRay *r = &k->r;
    hfr_vi advance = descend & (k->d < v->min_depth);
    if (hfr_simd_any(advance & k->live)) {
        k->d = select(k->d, v->min_depth, advance);
        k->cx = select(k->cx, hfr_simd_exact_follow(k->cx, v->xlo, v->xhi, r->ox, r->fx, r->dx, k->d), advance);
        k->cy = select(k->cy, hfr_simd_exact_follow(k->cy, v->ylo, v->yhi, r->oy, r->fy, r->dy, k->d), advance);
    }
    k->level += descend; /* -1 per descending lane */
    k->offset = select(k->offset, v->child_offset, descend);
    hfr_vi again = descend & ~advance & (k->level > 0) & (v->child_min_depth <= k->d);
    hfr_vi counted = again & k->live & (k->res.visits < HFR_EXACT_MAX_VISITS);
    k->res.visits -= counted;
    k->res.fetches -= counted;
    k->level += again;
    k->offset -= select((hfr_vi)0, hfr_simd_level_size(w, k->level) * hfr_simd_level_size(h, k->level), again);
}

/* hfr_exact_step for the lanes in `move`: into the next node through the face(s) crossed at
 * d_out, the crossed axis by an integer step, the other re-located; up a level when the parent
 * is left too. */
HFR_SIMD_INLINE void hfr_simd_exact_move(const HfrSimdExactVisit *v, const HfrSimdExactAxis *ax,
                                         const HfrSimdExactAxis *ay, int top, hfr_vi move,
                                         HfrSimdExactWalk *k)
{
    const HfrSimdExactRay *r = &k->r;
    hfr_vi nx = select(hfr_simd_exact_follow(k->cx, v->xlo, v->xhi, r->ox, r->fx, r->dx, v->d_out),
                       select(v->xlo - 1, v->xhi, r->dx > 0.0f), v->ex <= v->ey);
    hfr_vi ny = select(hfr_simd_exact_follow(k->cy, v->ylo, v->yhi, r->oy, r->fy, r->dy, v->d_out),
                       select(v->ylo - 1, v->yhi, r->dy > 0.0f), v->ey <= v->ex);
    hfr_vi up = k->level + 1;
    hfr_vi same = (hfr_simd_exact_node_start(k->cx, ax, up) == hfr_simd_exact_node_start(nx, ax, up)) &
                  (hfr_simd_exact_node_start(k->cy, ay, up) == hfr_simd_exact_node_start(ny, ay, up));
    k->cx = select(k->cx, nx, move);
    k->cy = select(k->cy, ny, move);
    k->d = select(k->d, v->d_out, move);
    hfr_vi climb = move & (k->level < top) & ~same;
    k->offset += select((hfr_vi)0, v->lw * v->lh, climb);
    k->level -= climb;
}

/* One visit in every live lane (two where a descent is chained), as hfr_exact_intersect's loop
 * body: the node test, then by mask a descent, a step to the next node, or at level 0 the
 * cell solve, which ends the walk on a root; a walk also ends past d = 1 or at the visit limit. */
HFR_SIMD_INLINE void hfr_simd_exact_iterate(const HfrHeightField *hf, const HFR_GLOBAL float *pyramid,
                                            const HfrSimdExactAxis *ax, const HfrSimdExactAxis *ay,
                                            int top, HfrSimdExactWalk *k)
{
    HFR_SIMD_COUNT(k->res.lanes, k->live);
    k->res.visits -= k->live; /* live is -1 per walking lane */
    k->res.fetches -= k->live;
    HfrSimdExactVisit v = hfr_simd_exact_visit(hf, pyramid, ax, ay, k);
    hfr_vi pass = v.d_out >= v.min_depth;
    hfr_vi descend = pass & (k->level > 0), solve = pass & ~descend;
    hfr_vi leave = ~descend & (v.d_out >= 1.0f), move = ~descend & ~leave;
    hfr_vf d_in = k->d; /* the cell solve's entry, before the state moves on */
    hfr_vi cx_in = k->cx, cy_in = k->cy;
    hfr_simd_exact_descend(&v, descend, hf->width, hf->height, k);
    if (hfr_simd_any(move & k->live))
        hfr_simd_exact_move(&v, ax, ay, top, move, k);
    if (hfr_simd_any(solve & k->live)) {
        hfr_vf tau = hfr_simd_exact_cell_root(hf, &k->r, cx_in, cy_in, d_in, v.d_out, solve);
        k->res.fetches += select((hfr_vi)0, (hfr_vi)4, solve & k->live);
        hfr_vi hit = solve & k->live & (tau >= 0.0f);
        k->res.d = select(k->res.d, fmin(d_in + tau, v.d_out), hit);
        k->res.found |= hit;
        k->live &= ~hit;
    }
    hfr_vi miss = k->live & leave; /* HFR_EXACT_FLAG_MISS */
    k->res.d = select(k->res.d, (hfr_vf)1.0f, miss);
    k->live &= ~miss;
    hfr_vi limit = k->live & (k->res.visits >= HFR_EXACT_MAX_VISITS); /* HFR_EXACT_FLAG_LIMIT */
    k->res.d = select(k->res.d, k->d, limit);
    k->live &= ~limit;
}

/* hfr_exact_intersect for the lanes in `active` (the others must hold a harmless ray). */
HFR_SIMD_INLINE HfrSimdExact hfr_simd_exact_intersect(const HfrHeightField *hf,
                                                      const HFR_GLOBAL float *pyramid,
                                                      const HfrPyramidParams *pp,
                                                      const HfrSimdRay *ray, hfr_vi active)
{
    int w = hf->width, h = hf->height, top = pp->level_count - 1;
    HfrSimdExactAxis ax = hfr_simd_exact_axis(w), ay = hfr_simd_exact_axis(h);
    HfrSimdExactWalk k;
    k.r = hfr_simd_exact_ray_setup(ray, w, h);
    k.cx = hfr_simd_exact_cell_at(k.r.ox, k.r.fx, k.r.dx, (hfr_vf)0.0f);
    k.cy = hfr_simd_exact_cell_at(k.r.oy, k.r.fy, k.r.dy, (hfr_vf)0.0f);
    k.level = (hfr_vi)top;
    k.offset = (hfr_vi)pp->offset[top];
    k.live = active;
    k.d = (hfr_vf)0.0f;
    k.res.d = (hfr_vf)0.0f;
    k.res.found = k.res.fetches = k.res.visits = (hfr_vi)0;
    HFR_SIMD_COUNT_ZERO(k.res.lanes);
    /* every iteration adds a visit to each live lane, which stops at the limit: bounded */
    while (hfr_simd_any(k.live))
        hfr_simd_exact_iterate(hf, pyramid, &ax, &ay, top, &k);
    return k.res;
}

#endif
