/* A bench baseline, not part of any render: parallax occlusion mapping as the textbook writes
 * it, one work-item per pixel, no packets and none of hfr's march code (bench/README.md,
 * "Baselines"). hfr's own pom 32 + secant:1 must beat this to claim a speed-up.
 *
 * The loop is the one of Brawley & Tatarchuk 2004 ("Parallax Occlusion Mapping: Self-Shadowing,
 * Perspective-Correct Bump Mapping Using Reverse Height Map Tracing", ShaderX3) and Tatarchuk
 * 2006 ("Dynamic Parallax Occlusion Mapping with Approximate Soft Shadows", I3D, sec. 3 and its
 * listing): the parallax offset vector P = V_xy / -V_z * scale is the uv shift from the top of
 * the height range to its bottom; n = lerp(n_max, n_min, N.V) samples step the ray's height
 * (the "bound") down by 1/n and its uv along P by P/n; the first sample whose height-map value
 * reaches the bound ends the search, and the hit is where the segment between the last two
 * samples (bound, height) crosses the height profile between them, the secant of their listing:
 *   t = (b1 * (b2 - h2) - b2 * (b1 - h1)) / ((b2 - h2) - (b1 - h1)).
 * Two choices make it compute what hfr's pom computes, with the same fetches: the height at the
 * ray's entry is fetched (the listing assumes 1 there), and a sample AT the bound ends the
 * search (the listing's test is strict). Heights come from the same float buffer through the
 * same bilinear filter as hfr (shared/hfr_sample.h), so both see one surface. */
#include "shared/hfr_limits.h"
#include "shared/hfr_sample.h"

/* Elevation in [0, 1] at uv: one bilinear fetch. */
static float pom_height(__global const float *map, const HfrMaterialParams *mat, float2 uv)
{
    float h = hfr_sample1(map, mat->height_width, mat->height_height, uv.x, uv.y, mat->address);
    return mat->convention == HFR_CONVENTION_DEPTH ? 1.0f - h : h;
}

/* Tatarchuk 2006: n = lerp(n_max, n_min, N.V), rounded. */
static int pom_steps(const HfrTechniqueParams *tech, float cos_view)
{
    float n = mix((float)tech->max_steps, (float)tech->min_steps, clamp(cos_view, 0.0f, 1.0f));
    return clamp((int)(n + 0.5f), 1, HFR_MAX_LINEAR_STEPS);
}

static HfrHit pom_miss(void)
{
    HfrHit hit = {0.0f, 0.0f, 0.0f, INFINITY, 0u, 0u, 0u, 0u};
    return hit;
}

__kernel void hfr_pom_naive(HfrCameraParams cam, HfrSurfaceParams surf, HfrMaterialParams mat,
                            HfrTechniqueParams tech, __global const float *height_map,
                            __global HfrHit *hits)
{
    int x = (int)get_global_id(0), y = (int)get_global_id(1);
    if (x >= cam.width || y >= cam.height)
        return;
    __global HfrHit *out = hits + (y * cam.width + x);
    /* The pixel's ray; its forward component is 1, so the ray parameter is camera depth. */
    float sx = 2.0f * ((float)x + 0.5f) / (float)cam.width - 1.0f;
    float sy = 1.0f - 2.0f * ((float)y + 0.5f) / (float)cam.height;
    float3 dir = cam.forward.xyz + sx * cam.right.xyz + sy * cam.up.xyz;
    /* Where it meets the front of the base quad, in the quad's tiled uv. */
    float3 n = surf.normal.xyz;
    float facing = dot(dir, n);
    float t = dot(surf.center.xyz - cam.position.xyz, n) / facing;
    float3 rel = cam.position.xyz + t * dir - surf.center.xyz;
    float s = dot(rel, surf.tangent.xyz) / surf.size_tiling.x + 0.5f;
    float r = dot(rel, surf.bitangent.xyz) / surf.size_tiling.y + 0.5f;
    if (!(facing < 0.0f) || !(t > 0.0f) || s < 0.0f || s > 1.0f || r < 0.0f || r > 1.0f) {
        *out = pom_miss();
        return;
    }
    float2 uv = (float2)(s * surf.size_tiling.z, r * surf.size_tiling.w);
    /* The view vector in tangent space and the parallax offset vector, in uv (tiling / size
     * turns world lengths along T and B into uv). */
    float3 v = normalize(dir);
    float cos_view = fmax(-dot(v, n), 1e-6f);
    float scale = fmax(mat.depth_scale, 1e-12f) / cos_view;
    float2 offset = (float2)(dot(v, surf.tangent.xyz) * (surf.size_tiling.z / surf.size_tiling.x),
                             dot(v, surf.bitangent.xyz) * (surf.size_tiling.w / surf.size_tiling.y)) * scale;
    /* The quad sits at reference_plane within the relief: the ray enters the top above it. */
    float above = 1.0f - tech.reference_plane;
    float2 top = uv - above * offset;
    int steps = pom_steps(&tech, cos_view);
    float step = 1.0f / (float)steps;
    /* Linear search: (b2, h2) the last sample above the surface, (b1, h1) the current one. */
    float b2 = 1.0f, h2 = pom_height(height_map, &mat, top);
    float b1 = b2, h1 = h2;
    uint fetches = 1u;
    for (int i = 1; i <= steps && h1 < b1; i++) {
        b2 = b1;
        h2 = h1;
        b1 = i == steps ? 0.0f : 1.0f - (float)i * step;
        h1 = pom_height(height_map, &mat, top + (1.0f - b1) * offset);
        fetches++;
    }
    /* The secant through (b2, h2) and (b1, h1); none when the entry sample is already on it. */
    float d2 = b2 - h2, d1 = b1 - h1;
    float bound = fetches > 1u && d2 != d1 ? (b1 * d2 - b2 * d1) / (d2 - d1) : b1;
    float depth = 1.0f - bound;
    HfrHit hit;
    hit.u = top.x + depth * offset.x;
    hit.v = top.y + depth * offset.y;
    hit.height = bound;
    /* down (depth - above) x depth_scale along N from the quad: t grows by that over -dir.N */
    hit.depth = t + (depth - above) * mat.depth_scale / -facing;
    hit.fetches = fetches;
    hit.flags = HFR_HIT_FLAG_HIT;
    hit.iterations = fetches + (fetches > 1u ? 1u : 0u); /* samples + the secant estimate */
    hit.pad0 = 0u;
    if (tech.silhouettes && !(hit.u >= 0.0f && hit.u <= mat.uv_extent_u && hit.v >= 0.0f &&
                              hit.v <= mat.uv_extent_v)) {
        hit.flags = 0u;
        hit.depth = INFINITY;
    }
    *out = hit;
}
