/* The packet march's paths, one per kind of technique (march_simd.cl dispatches to them): the
 * quad's base frames computed in lanes, each technique's march in lanes, and the hits stored as
 * the per-pixel kernel (march.cl) stores them. A technique with no packet code yet runs through
 * packet_fallback, its scalar march per lane: the same hits, without the speed. OpenCL C only. */
#ifndef HFR_MARCH_PACKET_H
#define HFR_MARCH_PACKET_H

#include "packet/hfr_exact_simd.h"
#include "packet/hfr_march_simd_ray.h"
#include "shared/hfr_pixel.h"

/* A block's hits kept in lanes as packet_store writes them, for render_simd.cl's shading of the
 * same block: reading them back from the hit buffer right after the stores costs the shade a
 * gather stalled on each store (gathers take no store forwarding). Lanes without a hit hold
 * uv and depth 0, as the shade's load gives them. kept 0: the path stored to memory only. */
typedef struct SimdBlockHits {
    hfr_vf u, v, depth;
    hfr_vi hit; /* -1 where the lane's pixel has a hit */
    int kept;
} SimdBlockHits;

/* The kernel's parameters by reference: copying them into an HfrPixelScene per work-item
 * costs PoCL a 600-byte copy per packet, a large part of a packet that misses the quad.
 * keep: where packet_store also leaves the block's hits (NULL: nowhere). */
typedef struct SimdScene {
    const HfrCameraParams *cam;
    const HfrSurfaceParams *surf; /* the base frames' producer (fused primary stage) */
    const HfrMaterialParams *mat;
    const HfrTechniqueParams *tech;
    SimdBlockHits *keep;
} SimdScene;

/* The packet's rays from its base frames (hfr_simd_primary_frame: lanes past the launch's edge
 * get no point); inactive lanes get a harmless ray (uv 0), so their taps stay inside the map.
 * Of the frames only the points are kept (flat and normal mapping's hits): kept whole, the
 * frame's 13 vectors went through the stack with every packet (parallax's march +6 %). */
typedef struct SimdPacket {
    hfr_vf base_u, base_v, base_depth;
    HfrSimdRays rays;
    hfr_vi active;
    int index[HFR_SIMD_LANES]; /* the lane's pixel, -1 past the launch's edge */
} SimdPacket;

/* The packet's block [x0, x0 + columns) x [y0, y0 + rows), clipped to [.., x_end) x [.., y_end). */
typedef struct SimdBlock {
    int x0, y0, x_end, y_end;
} SimdBlock;

/* A work-item's lane counts over its packets (HFR_COUNT_LANES builds add to it; otherwise it
 * stays 0 and the kernel never writes it out). */
typedef struct SimdTally {
    uint issued, useful; /* lane-iterations of the march loops (HfrSimdLaneCount) */
    uint setups;         /* packets of rays computed: blocks loaded, or refills */
} SimdTally;

#ifdef HFR_COUNT_LANES
#define SIMD_TALLY_ADD(t, c) ((t)->issued += (c).issued, (t)->useful += (c).useful)
#define SIMD_TALLY_SETUP(t) ((t)->setups += 1u)
#else
#define SIMD_TALLY_ADD(t, c) ((void)(t))
#define SIMD_TALLY_SETUP(t) ((void)(t))
#endif

/* The miss record hfr_primary_hit writes. */
static HfrHit simd_miss(void)
{
    HfrHit h = {0.0f, 0.0f, 0.0f, INFINITY, 0u, 0u, 0u, 0u};
    return h;
}

/* Writes the miss record to the packet's pixels with no base-quad hit. */
static void packet_store_misses(const SimdPacket *p, __global HfrHit *hits, SimdBlockHits *keep)
{
    if (keep) {
        keep->u = keep->v = keep->depth = (hfr_vf)0.0f;
        keep->hit = (hfr_vi)0;
        keep->kept = 1;
    }
    int act[HFR_SIMD_LANES];
    hfr_vstore(p->active, 0, act);
    for (int k = 0; k < HFR_SIMD_LANES; k++)
        if (p->index[k] >= 0 && !act[k])
            hits[p->index[k]] = simd_miss();
}

/* 0: no lane meets the quad (most of a frame's sky); the misses are written then. With
 * rays 0, only the base frames (flat and normal mapping). */
static int packet_load(const SimdScene *s, const SimdBlock *b, SimdPacket *p, __global HfrHit *hits,
                       int rays)
{
    hfr_vi lane = HFR_SIMD_LANE_IDS;
    hfr_vi x = b->x0 + lane % HFR_SIMD_COLUMNS, y = b->y0 + lane / HFR_SIMD_COLUMNS;
    hfr_vi inside = (x < b->x_end) & (y < b->y_end);
    hfr_vstore(select((hfr_vi)(-1), y * s->cam->width + x, inside), 0, p->index);
    HfrSimdVec3 dir = hfr_simd_primary_direction(s->cam, x, y);
    HfrSimdFrame frame = hfr_simd_primary_frame(s->cam, s->surf, dir);
    p->active = frame.hit & inside;
    if (!hfr_simd_any(p->active)) {
        packet_store_misses(p, hits, s->keep);
        return 0;
    }
    if (!rays) {
        p->base_u = frame.u, p->base_v = frame.v, p->base_depth = frame.depth;
        return 1;
    }
    hfr_vf zero = (hfr_vf)0.0f;
    p->rays = hfr_simd_relief_ray(&frame, s->mat, s->cam, dir, s->tech->reference_plane);
    p->rays.r.u0 = select(zero, p->rays.r.u0, p->active);
    p->rays.r.v0 = select(zero, p->rays.r.v0, p->active);
    p->rays.r.du = select(zero, p->rays.r.du, p->active);
    p->rays.r.dv = select(zero, p->rays.r.dv, p->active);
    return 1;
}

/* hfr_technique_no_path's miss in every pixel of the block: the id has no packet path. */
static void packet_store_no_path(const SimdBlock *b, int width, __global HfrHit *hits)
{
    HfrHit h = simd_miss();
    h.iterations = HFR_HIT_NO_PATH;
    for (int y = b->y0; y < min(b->y0 + HFR_SIMD_ROWS, b->y_end); y++)
        for (int x = b->x0; x < min(b->x0 + HFR_SIMD_COLUMNS, b->x_end); x++)
            hits[y * width + x] = h;
}

/* Writes the active lanes' hits as hfr_march would, and the others' misses. */
static void packet_store(const SimdPacket *p, const HfrSimdHit *h, const HfrSimdSearch *search,
                         __global HfrHit *hits, SimdBlockHits *keep)
{
    if (keep) {
        hfr_vi hit = h->hit & p->active;
        keep->u = select((hfr_vf)0.0f, h->u, hit);
        keep->v = select((hfr_vf)0.0f, h->v, hit);
        keep->depth = select((hfr_vf)0.0f, h->depth, hit);
        keep->hit = hit;
        keep->kept = 1;
    }
    float u[HFR_SIMD_LANES], v[HFR_SIMD_LANES], height[HFR_SIMD_LANES], depth[HFR_SIMD_LANES];
    int fetches[HFR_SIMD_LANES], steps[HFR_SIMD_LANES], hit[HFR_SIMD_LANES], act[HFR_SIMD_LANES];
    hfr_vstore(h->u, 0, u);
    hfr_vstore(h->v, 0, v);
    hfr_vstore(h->height, 0, height);
    hfr_vstore(h->depth, 0, depth);
    hfr_vstore(search->fetches, 0, fetches);
    hfr_vstore(search->steps, 0, steps);
    hfr_vstore(h->hit, 0, hit);
    hfr_vstore(p->active, 0, act);
    for (int k = 0; k < HFR_SIMD_LANES; k++) {
        if (p->index[k] < 0)
            continue;
        HfrHit o = {u[k], v[k], height[k], depth[k], (hfr_uint)fetches[k],
                    hit[k] ? HFR_HIT_FLAG_HIT : 0u, (hfr_uint)steps[k], 0u};
        hits[p->index[k]] = act[k] ? o : simd_miss();
    }
}

/* steep, pom, relief: the search in lanes. */
static void packet_search(const SimdScene *s, const HfrHeightField *hf, const SimdBlock *b,
                          __global HfrHit *hits, SimdTally *tally)
{
    const HfrTechniqueParams *t = s->tech;
    SimdPacket p;
    if (!packet_load(s, b, &p, hits, 1))
        return;
    hfr_vi n = hfr_simd_step_count(t->min_steps, t->max_steps, p.rays.r.cos_view);
    HfrSimdSearch search = hfr_simd_linear(hf, &p.rays.r, n, p.active);
    hfr_vf d = hfr_simd_refine(hf, &p.rays.r, &search, t->refine_kind, t->refine_steps, p.active);
    HfrSimdHit h = hfr_simd_technique_hit(&p.rays, d, s->mat, t);
    packet_store(&p, &h, &search, hits, s->keep);
    SIMD_TALLY_ADD(tally, search.lanes);
    SIMD_TALLY_SETUP(tally);
}

/* exact: the max-mipmap walk as a per-lane state machine (hfr_exact_simd.h). */
static void packet_exact(const SimdScene *s, const HfrHeightField *hf, const HFR_GLOBAL float *pyramid,
                         const HfrPyramidParams *pp, const SimdBlock *b, __global HfrHit *hits,
                         SimdTally *tally)
{
    SimdPacket p;
    if (!packet_load(s, b, &p, hits, 1))
        return;
    HfrSimdExact e = hfr_simd_exact_intersect(hf, pyramid, pp, &p.rays.r, p.active);
    SIMD_TALLY_ADD(tally, e.lanes);
    SIMD_TALLY_SETUP(tally);
    HfrSimdHit h = hfr_simd_technique_hit(&p.rays, e.d, s->mat, s->tech);
    h.hit &= e.found; /* hfr_technique_hit: no hit where the walk found none */
    h.depth = select((hfr_vf)INFINITY, h.depth, h.hit);
    HfrSimdSearch counts;
    counts.fetches = e.fetches;
    counts.steps = e.visits; /* hfr_technique_exact: visits count as steps */
    packet_store(&p, &h, &counts, hits, s->keep);
}

/* parallax, parallax-limited (hfr_march_parallax_offset per lane): one fetch at the reference
 * plane's depth, scaled by k (1, or N.V / min_cos past the grazing clamp; N.V for offset
 * limiting). */
static void packet_parallax(const SimdScene *s, const HfrHeightField *hf, const SimdBlock *b,
                            __global HfrHit *hits)
{
    const HfrTechniqueParams *t = s->tech;
    SimdPacket p;
    if (!packet_load(s, b, &p, hits, 1))
        return;
    hfr_vf cos_view = p.rays.r.cos_view;
    hfr_vf k = t->id == HFR_TECHNIQUE_PARALLAX_LIMITED
                   ? cos_view
                   : select((hfr_vf)1.0f, cos_view / t->parallax_min_cos, cos_view < t->parallax_min_cos);
    float d_ref = 1.0f - t->reference_plane;
    hfr_vf depth = hfr_simd_relief_depth(hf, p.rays.r.u0 + d_ref * p.rays.r.du, p.rays.r.v0 + d_ref * p.rays.r.dv);
    HfrSimdHit h = hfr_simd_technique_hit(&p.rays, d_ref + (depth - d_ref) * k, s->mat, t);
    HfrSimdSearch counts; /* one fetch, one step (packet_store writes only the active lanes) */
    counts.fetches = counts.steps = (hfr_vi)1;
    packet_store(&p, &h, &counts, hits, s->keep);
}

/* flat, normal: the base points themselves (hfr_primary_hit per lane). */
static void packet_base(const SimdScene *s, const SimdBlock *b, __global HfrHit *hits)
{
    SimdPacket p;
    if (!packet_load(s, b, &p, hits, 0))
        return;
    HfrSimdHit h;
    h.u = p.base_u;
    h.v = p.base_v;
    h.height = (hfr_vf)s->tech->reference_plane;
    h.depth = p.base_depth;
    h.hit = p.active; /* packet_store writes misses where a lane is not active */
    HfrSimdSearch counts; /* no fetch, no step */
    counts.fetches = counts.steps = (hfr_vi)0;
    packet_store(&p, &h, &counts, hits, s->keep);
}


/* Any per-pixel technique, lane by lane through the scalar march (hfr_pixel_march) from the
 * packet's fused base frames: the path of a technique that has no packet code yet, bit for bit
 * the per-pixel kernel's hits (tests/opencl/test_march_simd.c forces a technique through it). */
static void packet_fallback(const SimdScene *s, const HfrPixelMaps *m, const HfrPyramidParams *pp,
                            const SimdBlock *b, __global HfrHit *hits)
{
    hfr_vi lane = HFR_SIMD_LANE_IDS;
    hfr_vi x = b->x0 + lane % HFR_SIMD_COLUMNS, y = b->y0 + lane / HFR_SIMD_COLUMNS;
    HfrSimdFrame frame = hfr_simd_primary_frame(s->cam, s->surf, hfr_simd_primary_direction(s->cam, x, y));
    HfrBaseFrame f[HFR_SIMD_LANES];
    hfr_simd_frame_store(&frame, f);
    HfrPixelScene ps;
    ps.cam = *s->cam;
    ps.mat = *s->mat;
    ps.tech = *s->tech;
    ps.pyramid = *pp;
    for (int k = 0; k < HFR_SIMD_LANES; k++) {
        int px = b->x0 + k % HFR_SIMD_COLUMNS, py = b->y0 + k / HFR_SIMD_COLUMNS;
        if (px < b->x_end && py < b->y_end)
            hits[py * s->cam->width + px] = hfr_pixel_march(&ps, m, &f[k], px, py);
    }
}

#endif
