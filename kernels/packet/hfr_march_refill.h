/* The linear search with lane refill (persistent lanes): a work-item's packet marches a queue
 * of HFR_SIMD_QUEUE_BLOCKS blocks, block after block, pixel k of a block at (k % HFR_SIMD_COLUMNS,
 * k / HFR_SIMD_COLUMNS): an idle lane takes the queue's next pixel, so the lanes share one
 * queue (with a queue per lane, each lane's share of the work varied and the packet waited on
 * the lane with the most at the end). Each lane is a small state machine:
 * searching (the linear search), refining (each iteration samples the lane's estimate, so the
 * refinement shares the search's fetches instead of running as a loop of its own after it),
 * then done. Done lanes wait; once HFR_SIMD_REFILL_LANES of them wait (or none has work), their
 * hits are stored together and they take their next pixels. In packet_search a packet ran
 * until its slowest lane was done, the others idle (bench/simd_notes.md, "Lane refill": the
 * utilisation before and after).
 *
 * Scheduling only: each lane does its pixel's scalar operations in the scalar order (the
 * sample at d = 0 is the lane's first iteration, i = 0, with the scalar code's bracket; its
 * later samples at d = i / n, as hfr_simd_linear's; its estimates as hfr_simd_refine's), so
 * every hit equals hfr_march's bit for bit (tests/opencl/test_march_simd.c). A lane's samples
 * do not depend on which lane or iteration of the packet it runs in: vector operations round
 * each lane alone. OpenCL C only. */
#ifndef HFR_MARCH_REFILL_H
#define HFR_MARCH_REFILL_H

#include "packet/hfr_march_packet.h"

/* A work-item's queue: HFR_SIMD_QUEUE_BLOCKS blocks from (x0, y0) along the row, clipped to
 * [.., x_end) x [.., y_end). */
typedef struct SimdStrip {
    int x0, y0, x_end, y_end;
} SimdStrip;

/* The packet's lanes, each on its own pixel. Lanes never loaded hold a harmless ray (uv 0); a
 * lane that is done keeps its last ray and sample, so its taps stay inside the map. */
typedef struct RefillLanes {
    HfrSimdRays rays;
    HfrSimdSearch s;
    hfr_vi n;         /* the lane's step count (hfr_simd_step_count) */
    hfr_vf step;      /* 1 / n */
    hfr_vi i;         /* the lane's next sample */
    hfr_vi searching; /* -1: in the linear search */
    hfr_vi refining;  /* -1: sampling its estimate d (refinement estimate k) */
    hfr_vi pending;   /* -1: its hit is at d, not yet stored */
    hfr_vi k;         /* the refinement's estimate */
    hfr_vf d;         /* the lane's result (hfr_simd_refine's d) */
    hfr_vi index;     /* the lane's pixel */
    int next;         /* the queue's next pixel */
} RefillLanes;

HFR_SIMD_INLINE void refill_init(RefillLanes *l)
{
    hfr_vf zero = (hfr_vf)0.0f;
    hfr_vi none = (hfr_vi)0;
    l->rays.r.u0 = l->rays.r.v0 = l->rays.r.du = l->rays.r.dv = zero;
    l->rays.r.cos_view = (hfr_vf)1.0f;
    l->rays.dist_per_depth = l->rays.z_per_dist = l->rays.z0 = zero;
    l->s.d_above = l->s.gap_above = l->s.d_below = l->s.gap_below = zero;
    l->s.fetches = l->s.steps = none;
    HFR_SIMD_COUNT_ZERO(l->s.lanes);
    l->n = (hfr_vi)1;
    l->step = (hfr_vf)1.0f;
    l->i = l->searching = l->refining = l->pending = l->k = l->index = none;
    l->next = 0;
    l->d = zero;
}

/* The queue's pixels in order, one to each lane of `want` while they last: a pixel off the quad
 * gets its miss record now, one past the launch's edge nothing; the others start searching at
 * i = 0. Returns whether any did (the packet's rays were computed). */
HFR_SIMD_INLINE int refill_load(const SimdScene *s, const SimdStrip *st, hfr_vi want, RefillLanes *l,
                                 __global HfrHit *hits)
{
    int wants[HFR_SIMD_LANES], position[HFR_SIMD_LANES];
    hfr_vstore(want, 0, wants);
    for (int k = 0; k < HFR_SIMD_LANES; k++) { /* -1: the lane takes nothing */
        int take = wants[k] && l->next < HFR_SIMD_QUEUE_BLOCKS * HFR_SIMD_LANES;
        position[k] = take ? l->next : -1;
        l->next += take;
    }
    hfr_vi p = hfr_vload(0, position);
    want = p >= 0;
    hfr_vi j = p & (HFR_SIMD_LANES - 1); /* the pixel's place in its block */
    hfr_vi x = st->x0 + (p / HFR_SIMD_LANES) * HFR_SIMD_COLUMNS + j % HFR_SIMD_COLUMNS;
    hfr_vi y = st->y0 + j / HFR_SIMD_COLUMNS;
    hfr_vi inside = want & (x < st->x_end) & (y < st->y_end);
    HfrSimdVec3 dir = hfr_simd_primary_direction(s->cam, x, y);
    HfrSimdFrame frame = hfr_simd_primary_frame(s->cam, s->surf, dir);
    hfr_vi start = inside & frame.hit, index = y * s->cam->width + x;
    int miss[HFR_SIMD_LANES], at[HFR_SIMD_LANES];
    hfr_vstore(inside & ~frame.hit, 0, miss);
    hfr_vstore(index, 0, at);
    for (int k = 0; k < HFR_SIMD_LANES; k++)
        if (miss[k])
            hits[at[k]] = simd_miss();
    if (!hfr_simd_any(start))
        return 0;
    HfrSimdRays r = hfr_simd_relief_ray(&frame, s->mat, s->cam, dir, s->tech->reference_plane);
    l->rays.r.u0 = select(l->rays.r.u0, r.r.u0, start);
    l->rays.r.v0 = select(l->rays.r.v0, r.r.v0, start);
    l->rays.r.du = select(l->rays.r.du, r.r.du, start);
    l->rays.r.dv = select(l->rays.r.dv, r.r.dv, start);
    l->rays.r.cos_view = select(l->rays.r.cos_view, r.r.cos_view, start);
    l->rays.dist_per_depth = select(l->rays.dist_per_depth, r.dist_per_depth, start);
    l->rays.z_per_dist = select(l->rays.z_per_dist, r.z_per_dist, start);
    l->rays.z0 = select(l->rays.z0, r.z0, start);
    hfr_vi n = hfr_simd_step_count(s->tech->min_steps, s->tech->max_steps, r.r.cos_view);
    l->n = select(l->n, n, start);
    l->step = select(l->step, 1.0f / hfr_vf_from_i(n), start);
    l->i = select(l->i, (hfr_vi)0, start);
    l->s.fetches = select(l->s.fetches, (hfr_vi)0, start);
    l->s.steps = select(l->s.steps, (hfr_vi)0, start);
    l->index = select(l->index, index, start);
    l->searching |= start;
    return 1;
}

/* hfr_simd_refine's estimate k of the lanes in `m`: the result becomes the estimate; the last
 * estimate (or one of a refinement of none) is not sampled, and the lane is done. */
HFR_SIMD_INLINE void refill_estimate(const HfrTechniqueParams *t, RefillLanes *l, hfr_vi m)
{
    int n = t->refine_steps < 1 ? 1 : (t->refine_steps > HFR_MAX_REFINE_STEPS ? HFR_MAX_REFINE_STEPS
                                                                               : t->refine_steps);
    hfr_vf est = t->refine_kind == HFR_REFINE_SECANT ? hfr_simd_secant_point(&l->s)
                                                     : 0.5f * (l->s.d_above + l->s.d_below);
    l->d = select(l->d, est, m);
    l->s.steps -= m;
    hfr_vi last = m & (l->k == n - 1);
    l->pending |= last;
    l->refining = (l->refining | m) & ~last;
}

/* The lanes in `found` have their bracket: as hfr_simd_refine's start, done at d_below where
 * it needs no refinement, else at their first estimate. */
HFR_SIMD_INLINE void refill_bracketed(const HfrTechniqueParams *t, RefillLanes *l, hfr_vi found)
{
    l->d = select(l->d, l->s.d_below, found);
    hfr_vi refine = t->refine_kind == HFR_REFINE_NONE
                        ? (hfr_vi)0
                        : found & ~(l->s.d_below <= l->s.d_above) & ~(l->s.gap_below == 0.0f);
    l->pending |= found & ~refine;
    l->k = select(l->k, (hfr_vi)0, refine);
    if (hfr_simd_any(refine))
        refill_estimate(t, l, refine);
}

/* One fetch in every lane with work, at its own depth: a searching lane's sample i
 * (hfr_march_linear's loop body, and at i = 0 its first sample: both bracket ends at d = 0, a
 * gap >= 0 there is a peak), a refining lane's estimate (hfr_simd_refine's loop body). */
HFR_SIMD_INLINE void refill_step(const HfrHeightField *hf, const HfrTechniqueParams *t, RefillLanes *l)
{
    HfrSimdSearch *s = &l->s;
    hfr_vi first = l->i == 0, last = l->i == l->n, live = l->searching | l->refining;
    hfr_vf d = select(hfr_vf_from_i(l->i) * l->step, (hfr_vf)1.0f, last); /* 0 at i = 0 */
    d = select(d, l->d, l->refining);
    hfr_vf gap = hfr_simd_gap(hf, &l->rays.r, d, live, &s->fetches);
    s->steps -= l->searching;
    HFR_SIMD_COUNT(s->lanes, live);
    /* the search: hfr_simd_linear's updates */
    hfr_vi below = l->searching & (gap >= 0.0f), above = l->searching & ~below;
    hfr_vi set_below = below | (above & first), set_above = above | (below & first);
    /* the refinement: hfr_simd_refine's (a gap of 0 ends it at the estimate) */
    hfr_vi moving = l->refining & (gap != 0.0f);
    hfr_vi r_below = moving & (gap > 0.0f), r_above = moving & ~r_below;
    set_below |= r_below, set_above |= r_above;
    s->d_below = select(s->d_below, d, set_below);
    s->gap_below = select(s->gap_below, gap, set_below);
    s->d_above = select(s->d_above, d, set_above);
    s->gap_above = select(s->gap_above, gap, set_above);
    hfr_vi unreached = above & last; /* not reached: gap(1) >= 0 (n >= 1, so never at i = 0) */
    s->d_below = select(s->d_below, (hfr_vf)1.0f, unreached);
    s->gap_below = select(s->gap_below, (hfr_vf)0.0f, unreached);
    l->pending |= l->refining & ~moving;
    l->refining = moving;
    l->k -= moving;
    if (hfr_simd_any(moving))
        refill_estimate(t, l, moving);
    /* i >= the cap: n is clamped to it, so this never ends a search early; it bounds the loop
     * even where a driver got n wrong (as hfr_simd_linear's) */
    hfr_vi found = l->searching & (below | last | (l->i >= HFR_MAX_LINEAR_STEPS));
    l->searching &= ~found;
    l->i -= l->searching;
    if (hfr_simd_any(found))
        refill_bracketed(t, l, found);
}

/* The waiting lanes' hit records and stores (packet_store's, per lane). */
HFR_SIMD_INLINE void refill_store(const SimdScene *s, RefillLanes *l, __global HfrHit *hits)
{
    HfrSimdHit h = hfr_simd_technique_hit(&l->rays, l->d, s->mat, s->tech);
    float u[HFR_SIMD_LANES], v[HFR_SIMD_LANES], height[HFR_SIMD_LANES], depth[HFR_SIMD_LANES];
    int fetches[HFR_SIMD_LANES], steps[HFR_SIMD_LANES], hit[HFR_SIMD_LANES], store[HFR_SIMD_LANES];
    int index[HFR_SIMD_LANES];
    hfr_vstore(h.u, 0, u);
    hfr_vstore(h.v, 0, v);
    hfr_vstore(h.height, 0, height);
    hfr_vstore(h.depth, 0, depth);
    hfr_vstore(l->s.fetches, 0, fetches);
    hfr_vstore(l->s.steps, 0, steps);
    hfr_vstore(h.hit, 0, hit);
    hfr_vstore(l->pending, 0, store);
    hfr_vstore(l->index, 0, index);
    for (int k = 0; k < HFR_SIMD_LANES; k++)
        if (store[k]) {
            HfrHit o = {u[k], v[k], height[k], depth[k], (hfr_uint)fetches[k],
                        hit[k] ? HFR_HIT_FLAG_HIT : 0u, (hfr_uint)steps[k], 0u};
            hits[index[k]] = o;
        }
    l->pending = (hfr_vi)0;
}

/* steep, pom, relief over a work-item's queue, with refill. */
static void packet_search_queue(const SimdScene *s, const HfrHeightField *hf, const SimdStrip *st,
                                __global HfrHit *hits, SimdTally *tally)
{
    RefillLanes l;
    refill_init(&l);
    for (;;) {
        hfr_vi busy = l.searching | l.refining;
        hfr_vi want = l.next < HFR_SIMD_QUEUE_BLOCKS * HFR_SIMD_LANES ? ~busy : (hfr_vi)0;
        int working = hfr_simd_any(busy);
        if (!working || hfr_simd_count(want) >= HFR_SIMD_REFILL_LANES) {
            if (hfr_simd_any(l.pending))
                refill_store(s, &l, hits);
            if (!hfr_simd_any(want)) {
                if (!working)
                    break; /* the queue is done */
            } else if (refill_load(s, st, want, &l, hits)) {
                SIMD_TALLY_SETUP(tally);
            } else if (!working) {
                continue; /* the lanes' pixels were all off the quad: the next ones */
            }
        }
        refill_step(hf, s->tech, &l);
    }
    SIMD_TALLY_ADD(tally, l.s.lanes);
}

#endif
