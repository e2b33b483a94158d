/* Self-shadowing of a hit by the relief, toward the light. The shadow ray is taken as the
 * ray that comes down from the light through the top plane to the hit point (as relief
 * mapping does, Policarpo et al. 2005, sec. 3.3): the point is lit when that ray meets no
 * surface before it. */
#ifndef HFR_SHADOW_H
#define HFR_SHADOW_H

#include "hfr_exact.h"
#include "hfr_limits.h"
#include "hfr_relief.h"

/* The descending light ray ending at (u, v, d_hit); cos_view holds L.N. to_light is in world
 * space. Returns 0 for a light at or below the top plane's horizon. */
HFR_INLINE int hfr_shadow_ray(const HfrBaseFrame *f, const HfrMaterialParams *mat,
                              hfr_float4 to_light, float u, float v, float d_hit, HfrReliefRay *r)
{
    float lx = hfr_dot(to_light, hfr_base_frame_tangent(f));
    float ly = hfr_dot(to_light, hfr_base_frame_bitangent(f));
    float lz = hfr_dot(to_light, hfr_base_frame_normal(f));
    r->u0 = u;
    r->v0 = v;
    r->du = r->dv = r->dist_per_depth = r->z_per_dist = r->z0 = 0.0f;
    r->cos_view = lz;
    if (!(lz > 1e-6f))
        return 0;
    float k = mat->depth_scale / lz; /* world distance per unit of depth */
    r->du = hfr_base_frame_du(f, -lx * k, -ly * k);
    r->dv = hfr_base_frame_dv(f, -ly * k);
    r->u0 = u - d_hit * r->du;
    r->v0 = v - d_hit * r->dv;
    r->dist_per_depth = k;
    return 1;
}

/* Hard shadow: 0 if any of n samples on the light ray above the hit lies under the surface
 * (by more than a bias against self-occlusion by the hit's own texel), else 1. */
HFR_INLINE float hfr_shadow_hard(const HfrHeightField *hf, const HfrReliefRay *r, float d_hit, int n,
                                 hfr_uint *fetches)
{
    n = n < 1 ? 1 : (n > HFR_MAX_SHADOW_STEPS ? HFR_MAX_SHADOW_STEPS : n);
    float bias = 1e-3f;
    for (int j = 0; j < n; j++) {
        float d = d_hit * (float)j / (float)n;
        if (hfr_relief_gap(hf, r, d, fetches) > bias)
            return 0.0f;
    }
    return 1.0f;
}

/* Exact hard shadow: the light ray's first intersection with the bilinear surface lies before
 * the hit point (by more than float noise). Used with the exact technique. */
HFR_INLINE float hfr_shadow_exact(const HfrHeightField *hf, const HFR_GLOBAL float *pyramid,
                                  const HfrPyramidParams *pp, const HfrReliefRay *r, float d_hit,
                                  hfr_uint *fetches)
{
    HfrExactResult e = hfr_exact_intersect(hf, pyramid, pp, r);
    *fetches += e.fetches;
    return (e.found && e.d < d_hit - 1e-4f) ? 0.0f : 1.0f;
}

/* Approximate soft shadow after Tatarchuk 2006 (sec. 3.4): the surface's height above the light
 * ray at each sample, weighted so that blockers near the point count most
 * (w = d / d_hit, 1 at the point, 0 at the top plane); visibility = 1 - clamp(gain * max). */
HFR_INLINE float hfr_shadow_soft(const HfrHeightField *hf, const HfrReliefRay *r, float d_hit, int n,
                                 float gain, hfr_uint *fetches)
{
    n = n < 1 ? 1 : (n > HFR_MAX_SHADOW_STEPS ? HFR_MAX_SHADOW_STEPS : n);
    float occlusion = 0.0f;
    for (int j = 0; j < n; j++) {
        float d = d_hit * (float)j / (float)n;
        float w = d_hit > 0.0f ? d / d_hit : 0.0f;
        occlusion = hfr_max(occlusion, hfr_relief_gap(hf, r, d, fetches) * w);
    }
    return 1.0f - hfr_clamp(gain * occlusion, 0.0f, 1.0f);
}

#endif
