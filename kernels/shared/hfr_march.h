/* Per-pixel height-field techniques on the relief ray of hfr_relief.h: parallax mapping,
 * offset limiting, and linear search followed by secant or binary refinement. Each returns
 * the depth d of its hit along the ray (uv = uv0 + d * delta) and counts its fetches. */
#ifndef HFR_MARCH_H
#define HFR_MARCH_H

#include "hfr_limits.h"
#include "hfr_relief.h"

typedef struct HfrMarchResult {
    float d;           /* depth of the hit along the ray */
    hfr_uint fetches;  /* height fetches spent */
    hfr_uint steps;    /* linear samples + refinement estimates (exact: nodes visited) */
    hfr_uint found;    /* 0: no hit could be given (exact stopped at its visit limit) */
} HfrMarchResult;

/* Parallax mapping, Kaneko et al. 2001, and offset limiting, Welsh 2004 (his eqs. 4-1, 4-2):
 *   T_n = T_o + h_sb V_xy / V_z      (parallax)
 *   T_n = T_o + h_sb V_xy            (offset limiting: no division by V_z)
 * with T_o the uv where the view ray meets the base quad and h_sb = h s + b the scaled and
 * biased height. In our terms (hfr_relief.h) the quad lies at depth d_ref = 1 - reference_plane,
 * h_sb V_xy / V_z = (depth(T_o) - d_ref) * delta (s = -depth_scale, b = depth_scale * d_ref,
 * signs as the ray goes down), and offset limiting multiplies that by N.V = -V_z. Both are
 * returned as the depth d on the view ray whose uv is T_n: d = d_ref + (depth(T_o) - d_ref) k.
 * At grazing angles V_z -> 0 and parallax's offset explodes: it is clamped to its value at
 * N.V = min_cos (k = N.V / min_cos below that). */
HFR_INLINE HfrMarchResult hfr_march_parallax_offset(const HfrHeightField *hf, const HfrReliefRay *ray,
                                                    float reference_plane, float k)
{
    HfrMarchResult r;
    r.fetches = 0u;
    r.steps = 1u;
    r.found = 1u;
    float d_ref = 1.0f - reference_plane;
    float depth = hfr_relief_depth(hf, hfr_relief_u(ray, d_ref), hfr_relief_v(ray, d_ref), &r.fetches);
    r.d = d_ref + (depth - d_ref) * k;
    return r;
}

HFR_INLINE HfrMarchResult hfr_march_parallax(const HfrHeightField *hf, const HfrReliefRay *ray,
                                             float reference_plane, float min_cos)
{
    float k = ray->cos_view < min_cos ? ray->cos_view / min_cos : 1.0f;
    return hfr_march_parallax_offset(hf, ray, reference_plane, k);
}

HFR_INLINE HfrMarchResult hfr_march_parallax_limited(const HfrHeightField *hf, const HfrReliefRay *ray,
                                                     float reference_plane)
{
    return hfr_march_parallax_offset(hf, ray, reference_plane, ray->cos_view);
}

/* Linear search step count, Tatarchuk 2006 (sec. 3.2): n = lerp(max, min, N.V), more samples
 * at grazing angles where the ray crosses more texels. */
HFR_INLINE int hfr_march_step_count(int min_steps, int max_steps, float cos_view)
{
    float n = hfr_mix((float)max_steps, (float)min_steps, hfr_clamp(cos_view, 0.0f, 1.0f));
    int steps = (int)(n + 0.5f);
    return steps < 1 ? 1 : (steps > HFR_MAX_LINEAR_STEPS ? HFR_MAX_LINEAR_STEPS : steps);
}

/* The bracket a linear search leaves: the last sample above the surface and the first at or
 * below it, with their gaps (hfr_relief_gap). */
typedef struct HfrBracket {
    float d_above, gap_above;
    float d_below, gap_below;
} HfrBracket;

/* Linear search, McGuire & McGuire 2005 (steep parallax) and Policarpo et al. 2005: samples
 * at d = i / n, i = 0..n, stopping at the first one at or below the surface. d = 1 is always
 * at or below it (depth <= 1), so a bracket is always found. */
HFR_INLINE HfrBracket hfr_march_linear(const HfrHeightField *hf, const HfrReliefRay *ray, int n,
                                       HfrMarchResult *res)
{
    HfrBracket b;
    b.d_above = 0.0f;
    b.gap_above = hfr_relief_gap(hf, ray, 0.0f, &res->fetches);
    b.d_below = 0.0f;
    b.gap_below = b.gap_above;
    res->steps += 1u;
    if (b.gap_above >= 0.0f)
        return b; /* the ray enters at a peak of elevation 1 */
    float step = 1.0f / (float)n;
    for (int i = 1; i <= n; i++) {
        float d = i == n ? 1.0f : (float)i * step;
        float gap = hfr_relief_gap(hf, ray, d, &res->fetches);
        res->steps += 1u;
        if (gap >= 0.0f) {
            b.d_below = d;
            b.gap_below = gap;
            return b;
        }
        b.d_above = d;
        b.gap_above = gap;
    }
    b.d_below = 1.0f; /* not reached: gap(1) >= 0 */
    b.gap_below = 0.0f;
    return b;
}

/* Where the chord between the bracket's ends crosses zero (the secant estimate). */
HFR_INLINE float hfr_march_secant_point(const HfrBracket *b)
{
    float denom = b->gap_below - b->gap_above; /* > 0: gap_above < 0 <= gap_below */
    if (!(denom > 0.0f))
        return b->d_below;
    return b->d_above + (b->d_below - b->d_above) * (-b->gap_above / denom);
}

/* Refinement of a bracket with `estimates` estimates (>= 1): each but the last is fetched
 * and replaces the bracket end of the same sign, so the root stays bracketed.
 *  secant: false position, Brawley & Tatarchuk 2004 / Tatarchuk 2006 use one estimate (POM);
 *  binary: bisection, Policarpo et al. 2005 (relief mapping), error <= width / 2^estimates. */
HFR_INLINE float hfr_march_refine(const HfrHeightField *hf, const HfrReliefRay *ray, HfrBracket b,
                                  int kind, int estimates, HfrMarchResult *res)
{
    if (kind == HFR_REFINE_NONE || b.d_below <= b.d_above || b.gap_below == 0.0f)
        return b.d_below; /* nothing to refine, or the sample lies on the surface */
    int n = estimates < 1 ? 1 : (estimates > HFR_MAX_REFINE_STEPS ? HFR_MAX_REFINE_STEPS : estimates);
    float d = b.d_below;
    for (int k = 0; k < n; k++) {
        d = kind == HFR_REFINE_SECANT ? hfr_march_secant_point(&b) : 0.5f * (b.d_above + b.d_below);
        res->steps += 1u;
        if (k == n - 1)
            break;
        float gap = hfr_relief_gap(hf, ray, d, &res->fetches);
        if (gap == 0.0f)
            break;
        if (gap > 0.0f) {
            b.d_below = d;
            b.gap_below = gap;
        } else {
            b.d_above = d;
            b.gap_above = gap;
        }
    }
    return d;
}

/* Linear search + refinement: steep (none), POM (secant), relief (binary). */
HFR_INLINE HfrMarchResult hfr_march_search(const HfrHeightField *hf, const HfrReliefRay *ray,
                                           int min_steps, int max_steps, int refine_kind,
                                           int refine_estimates)
{
    HfrMarchResult res;
    res.fetches = 0u;
    res.steps = 0u;
    res.found = 1u;
    int n = hfr_march_step_count(min_steps, max_steps, ray->cos_view);
    HfrBracket b = hfr_march_linear(hf, ray, n, &res);
    res.d = hfr_march_refine(hf, ray, b, refine_kind, refine_estimates, &res);
    return res;
}

#endif
