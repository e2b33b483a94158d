/* The relief seen from one pixel, in tangent space: the height field as a depth function and
 * the view ray through it. Shared by every technique, the exact reference and shadows.
 *
 * Depth d is measured down from the top plane (height 1) in units of the height range:
 * a texel of elevation e lies at depth 1 - e. A ray entering the top plane at uv0 reaches
 * depth d at uv(d) = uv0 + d * delta, where (Policarpo et al. 2005, sec. 3; Tatarchuk 2006,
 * eq. 1) delta = J V_xy / (-V_z) * depth_scale, V the unit view direction in tangent space
 * (V_z < 0 going into the surface) and J the base frame's uv-per-world Jacobian, which turns
 * world units along the tangent and bitangent into uv (tiling / size on the quad). */
#ifndef HFR_RELIEF_H
#define HFR_RELIEF_H

#include "hfr_base_frame.h"
#include "hfr_sample.h"
#include "hfr_shading.h"
#include "hfr_vec.h"

typedef struct HfrHeightField {
    const HFR_GLOBAL float *texels;
    int width, height, address, convention;
} HfrHeightField;

typedef struct HfrReliefRay {
    float u0, v0;         /* uv where the ray crosses the top plane (depth 0) */
    float du, dv;         /* uv per unit of depth */
    float dist_per_depth; /* world distance along the ray per unit of depth */
    float cos_view;       /* N.V in (0, 1]: 1 looking straight down */
    float z_per_dist;     /* camera-space depth per world distance along the ray */
    float z0;             /* camera-space depth of the top-plane crossing */
} HfrReliefRay;

/* Depth of the height field below the top plane at (u, v); one fetch. */
HFR_INLINE float hfr_relief_depth(const HfrHeightField *hf, float u, float v, hfr_uint *fetches)
{
    *fetches += 1u;
    return 1.0f - hfr_elevation(hfr_sample1(hf->texels, hf->width, hf->height, u, v, hf->address),
                                hf->convention);
}

/* Builds the ray of a pixel from its base frame. The base surface lies at height
 * `reference_plane` of the relief (1: relief carved below it, the default), so the top plane is
 * (1 - reference_plane) * depth_scale above it. */
HFR_INLINE HfrReliefRay hfr_relief_ray(const HfrBaseFrame *f, const HfrMaterialParams *mat,
                                       const HfrCameraParams *cam, hfr_float4 dir, float reference_plane)
{
    HfrReliefRay r;
    float len = hfr_sqrt(hfr_dot(dir, dir));
    hfr_float4 unit = hfr_scale(dir, 1.0f / len);
    float vx = hfr_dot(unit, hfr_base_frame_tangent(f)), vy = hfr_dot(unit, hfr_base_frame_bitangent(f));
    r.cos_view = hfr_max(-hfr_dot(unit, hfr_base_frame_normal(f)), 1e-6f);
    float depth_world = hfr_max(mat->depth_scale, 1e-12f);
    r.dist_per_depth = depth_world / r.cos_view;
    r.du = hfr_base_frame_du(f, vx * r.dist_per_depth, vy * r.dist_per_depth);
    r.dv = hfr_base_frame_dv(f, vy * r.dist_per_depth);
    r.z_per_dist = hfr_dot(unit, cam->forward);
    /* step back from the base surface to the top plane */
    float above = 1.0f - reference_plane;
    r.u0 = f->u - above * r.du;
    r.v0 = f->v - above * r.dv;
    r.z0 = f->depth - above * r.dist_per_depth * r.z_per_dist;
    return r;
}

HFR_INLINE float hfr_relief_u(const HfrReliefRay *r, float d) { return r->u0 + d * r->du; }
HFR_INLINE float hfr_relief_v(const HfrReliefRay *r, float d) { return r->v0 + d * r->dv; }

/* Signed gap at depth d: < 0 while the ray is above the surface, >= 0 at or below it. */
HFR_INLINE float hfr_relief_gap(const HfrHeightField *hf, const HfrReliefRay *r, float d,
                                hfr_uint *fetches)
{
    return d - hfr_relief_depth(hf, hfr_relief_u(r, d), hfr_relief_v(r, d), fetches);
}

#endif
