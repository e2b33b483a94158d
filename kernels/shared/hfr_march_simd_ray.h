/* The per-pixel set-up and finish of the march in vector lanes: the primary direction
 * (hfr_primary.h), the relief ray (hfr_relief.h) and the hit record (hfr_technique.h), each
 * the scalar function's expressions in the same order, so every lane rounds exactly as the
 * per-pixel kernel does. Vectorised because, scalar, this work per pixel costs about as much
 * as a 32-step search in lanes (bench/simd_notes.md). OpenCL C only. */
#ifndef HFR_MARCH_SIMD_RAY_H
#define HFR_MARCH_SIMD_RAY_H

#include "hfr_march_simd.h"
#include "hfr_technique.h"

/* A packet's rays with everything hfr_technique_hit needs. */
typedef struct HfrSimdRays {
    HfrSimdRay r; /* what the search reads */
    hfr_vf dist_per_depth, z_per_dist, z0;
} HfrSimdRays;

/* A 3-vector per lane. */
typedef struct HfrSimdVec3 {
    hfr_vf x, y, z;
} HfrSimdVec3;

/* hfr_dot(a, b) with b the same for every lane. */
HFR_SIMD_INLINE hfr_vf hfr_simd_dot(HfrSimdVec3 a, hfr_float4 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

/* hfr_primary_direction for pixels (x, y) per lane. */
HFR_SIMD_INLINE HfrSimdVec3 hfr_simd_primary_direction(const HfrCameraParams *cam, hfr_vi x, hfr_vi y)
{
    hfr_vf sx = 2.0f * (hfr_vf_from_i(x) + 0.5f) / (float)cam->width - 1.0f;
    hfr_vf sy = 1.0f - 2.0f * (hfr_vf_from_i(y) + 0.5f) / (float)cam->height;
    HfrSimdVec3 d; /* madd(madd(forward, right, sx), up, sy) */
    d.x = (cam->forward.x + cam->right.x * sx) + cam->up.x * sy;
    d.y = (cam->forward.y + cam->right.y * sx) + cam->up.y * sy;
    d.z = (cam->forward.z + cam->right.z * sx) + cam->up.z * sy;
    return d;
}

/* hfr_primary_hit per lane: the base-quad hits of pixels (x, y), computed here rather than read
 * from the hit buffer (the packet march needs no primary pass: the buffer's round trip through
 * memory cost as much as the set-up itself). */
typedef struct HfrSimdBase {
    hfr_vf u, v, depth;
    hfr_vi hit; /* -1: the ray meets the quad's front face */
} HfrSimdBase;

HFR_SIMD_INLINE HfrSimdBase hfr_simd_primary_hit(const HfrCameraParams *cam,
                                                 const HfrSurfaceParams *surf, HfrSimdVec3 dir)
{
    HfrSimdBase b;
    hfr_float4 c = surf->center, e = cam->position;
    hfr_vf facing = hfr_simd_dot(dir, surf->normal);
    hfr_vf t = hfr_dot(hfr_sub(c, e), surf->normal) / facing;
    HfrSimdVec3 rel = {(e.x + dir.x * t) - c.x, (e.y + dir.y * t) - c.y, (e.z + dir.z * t) - c.z};
    hfr_vf s = hfr_simd_dot(rel, surf->tangent) / surf->size_tiling.x + 0.5f;
    hfr_vf r = hfr_simd_dot(rel, surf->bitangent) / surf->size_tiling.y + 0.5f;
    /* the scalar tests' exact negations, so NaNs go the same way */
    b.hit = (facing < 0.0f) & (t > 0.0f) & ~((s < 0.0f) | (s > 1.0f) | (r < 0.0f) | (r > 1.0f));
    b.u = select((hfr_vf)0.0f, s * surf->size_tiling.z, b.hit);
    b.v = select((hfr_vf)0.0f, r * surf->size_tiling.w, b.hit);
    b.depth = select((hfr_vf)INFINITY, t, b.hit);
    return b;
}

/* hfr_relief_ray per lane from the base-quad hits (base_u, base_v, base_depth). */
HFR_SIMD_INLINE HfrSimdRays hfr_simd_relief_ray(const HfrSurfaceParams *surf,
                                                const HfrMaterialParams *mat,
                                                const HfrCameraParams *cam, HfrSimdVec3 dir,
                                                hfr_vf base_u, hfr_vf base_v, hfr_vf base_depth,
                                                float reference_plane)
{
    HfrSimdRays r;
    hfr_vf len = sqrt(dir.x * dir.x + dir.y * dir.y + dir.z * dir.z);
    hfr_vf inv = 1.0f / len;
    HfrSimdVec3 unit = {dir.x * inv, dir.y * inv, dir.z * inv};
    hfr_vf vx = hfr_simd_dot(unit, surf->tangent), vy = hfr_simd_dot(unit, surf->bitangent);
    r.r.cos_view = fmax(-hfr_simd_dot(unit, surf->normal), 1e-6f);
    float depth_world = fmax(mat->depth_scale, 1e-12f);
    r.dist_per_depth = depth_world / r.r.cos_view;
    r.r.du = vx * r.dist_per_depth * surf->size_tiling.z / surf->size_tiling.x;
    r.r.dv = vy * r.dist_per_depth * surf->size_tiling.w / surf->size_tiling.y;
    r.z_per_dist = hfr_simd_dot(unit, cam->forward);
    float above = 1.0f - reference_plane;
    r.r.u0 = base_u - above * r.r.du;
    r.r.v0 = base_v - above * r.r.dv;
    r.z0 = base_depth - above * r.dist_per_depth * r.z_per_dist;
    return r;
}

/* hfr_technique_hit's fields per lane for hits at depth d (found: the search always finds). */
typedef struct HfrSimdHit {
    hfr_vf u, v, height, depth;
    hfr_vi hit; /* -1: a hit; 0: a miss (off the quad with silhouettes) */
} HfrSimdHit;

HFR_SIMD_INLINE HfrSimdHit hfr_simd_technique_hit(const HfrSimdRays *r, hfr_vf d,
                                                  const HfrSurfaceParams *surf,
                                                  const HfrTechniqueParams *t)
{
    HfrSimdHit h;
    h.u = r->r.u0 + d * r->r.du;
    h.v = r->r.v0 + d * r->r.dv;
    h.height = 1.0f - d;
    h.depth = r->z0 + d * r->dist_per_depth * r->z_per_dist;
    h.hit = (hfr_vi)(-1);
    if (t->silhouettes)
        h.hit = (h.u >= 0.0f) & (h.u <= surf->size_tiling.z) & (h.v >= 0.0f) & (h.v <= surf->size_tiling.w);
    h.depth = select((hfr_vf)INFINITY, h.depth, h.hit);
    return h;
}

#endif
