/* Dispatch from a pixel's base frame to its technique, and the hit record it produces. */
#ifndef HFR_TECHNIQUE_H
#define HFR_TECHNIQUE_H

#include "hfr_exact.h"
#include "hfr_march.h"

/* The exact reference as a technique: its visits count as steps. */
HFR_INLINE HfrMarchResult hfr_technique_exact(const HfrHeightField *hf, const HFR_GLOBAL float *pyramid,
                                              const HfrPyramidParams *pp, const HfrReliefRay *ray)
{
    HfrExactResult e = hfr_exact_intersect(hf, pyramid, pp, ray);
    HfrMarchResult r;
    r.d = e.d;
    r.fetches = e.fetches;
    r.steps = e.visits;
    r.found = e.found;
    return r;
}

/* No algorithm for the id: a miss whose steps (the hit's iterations) say so. */
HFR_INLINE HfrMarchResult hfr_technique_no_path(void)
{
    HfrMarchResult r;
    r.d = 0.0f;
    r.fetches = 0u;
    r.steps = HFR_HIT_NO_PATH;
    r.found = 0u;
    return r;
}

/* pyramid / pp: the height map's max-mipmap, used by `exact` only (may be NULL otherwise).
 * Every id has its case and there is no default, so the compilers' -Wswitch names an id of
 * hfr_technique_table.h left out; one that does not march reaches no algorithm. */
HFR_INLINE HfrMarchResult hfr_technique_march(const HfrHeightField *hf, const HFR_GLOBAL float *pyramid,
                                              const HfrPyramidParams *pp, const HfrReliefRay *ray,
                                              const HfrTechniqueParams *t)
{
    switch ((HfrTechniqueId)t->id) {
    case HFR_TECHNIQUE_EXACT:
        return hfr_technique_exact(hf, pyramid, pp, ray);
    case HFR_TECHNIQUE_PARALLAX:
        return hfr_march_parallax(hf, ray, t->reference_plane, t->parallax_min_cos);
    case HFR_TECHNIQUE_PARALLAX_LIMITED:
        return hfr_march_parallax_limited(hf, ray, t->reference_plane);
    case HFR_TECHNIQUE_STEEP: /* steep, pom, relief: presets of the same search */
    case HFR_TECHNIQUE_POM:
    case HFR_TECHNIQUE_RELIEF:
        return hfr_march_search(hf, ray, t->min_steps, t->max_steps, t->refine_kind,
                                t->refine_steps);
    case HFR_TECHNIQUE_FLAT: /* no relief: their hit is the base point (hfr_pixel_march) */
    case HFR_TECHNIQUE_NORMAL:
    case HFR_TECHNIQUE_TESSELLATION: /* rasterized */
    case HFR_TECHNIQUE_COUNT:
        break;
    }
    return hfr_technique_no_path();
}

/* 1 when uv lies on the surface's chart itself: [0, uv_extent] in each axis. */
HFR_INLINE int hfr_technique_on_chart(const HfrMaterialParams *mat, float u, float v)
{
    return u >= 0.0f && u <= mat->uv_extent_u && v >= 0.0f && v <= mat->uv_extent_v;
}

/* The hit at depth d of the ray: uv, elevation (1 - d) and the true camera depth of the
 * displaced point. With silhouettes, a hit off the chart (the ray left it first: the quad's
 * chart is convex, so a ray starting on it leaves it once) is a miss. */
HFR_INLINE HfrHit hfr_technique_hit(const HfrReliefRay *ray, const HfrMarchResult *res,
                                    const HfrMaterialParams *mat, const HfrTechniqueParams *t)
{
    HfrHit hit;
    hit.u = hfr_relief_u(ray, res->d);
    hit.v = hfr_relief_v(ray, res->d);
    hit.height = 1.0f - res->d;
    hit.depth = ray->z0 + res->d * ray->dist_per_depth * ray->z_per_dist;
    hit.fetches = res->fetches;
    hit.iterations = res->steps;
    hit.flags = HFR_HIT_FLAG_HIT;
    hit.pad0 = 0u;
    if (!res->found || (t->silhouettes && !hfr_technique_on_chart(mat, hit.u, hit.v))) {
        hit.flags = 0u;
        hit.depth = INFINITY;
    }
    return hit;
}

#endif
