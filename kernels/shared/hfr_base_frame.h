/* The per-pixel base frame (HfrBaseFrame, hfr_types.h): accessors and the two conversions every
 * technique needs, tangent-space directions to uv steps and tangent-space normals to world.
 * Compiled by the host (native renderer, unit tests) and OpenCL C alike. */
#ifndef HFR_BASE_FRAME_H
#define HFR_BASE_FRAME_H

#include "hfr_types.h"
#include "hfr_vec.h"

/* 1 when the pixel's primary ray meets the base surface. */
HFR_INLINE int hfr_base_frame_has_point(const HfrBaseFrame *f) { return f->depth < INFINITY; }

HFR_INLINE hfr_float4 hfr_base_frame_tangent(const HfrBaseFrame *f) { return hfr_vec3(f->tx, f->ty, f->tz); }
HFR_INLINE hfr_float4 hfr_base_frame_normal(const HfrBaseFrame *f) { return hfr_vec3(f->nx, f->ny, f->nz); }

/* B = N x T: with T and N unit and orthogonal, a unit vector completing a right-handed frame. */
HFR_INLINE hfr_float4 hfr_base_frame_bitangent(const HfrBaseFrame *f)
{
    return hfr_cross(hfr_base_frame_normal(f), hfr_base_frame_tangent(f));
}

/* +1, or -1 where the texture is mirrored (+v along -B): what a tangent-space normal map's y
 * axis needs. */
HFR_INLINE float hfr_base_frame_handedness(const HfrBaseFrame *f) { return f->dv_db < 0.0f ? -1.0f : 1.0f; }

/* The uv change of a world displacement (along_t, along_b) in the tangent plane. */
HFR_INLINE float hfr_base_frame_du(const HfrBaseFrame *f, float along_t, float along_b)
{
    return along_t * f->du_dt + along_b * f->du_db;
}
HFR_INLINE float hfr_base_frame_dv(const HfrBaseFrame *f, float along_b) { return along_b * f->dv_db; }

/* A direction given in (T, B, N) coordinates, in world space, normalised. */
HFR_INLINE hfr_float4 hfr_base_frame_to_world(const HfrBaseFrame *f, hfr_float4 n)
{
    return hfr_normalize(hfr_madd(hfr_madd(hfr_scale(hfr_base_frame_tangent(f), n.x),
                                           hfr_base_frame_bitangent(f), n.y),
                                  hfr_base_frame_normal(f), n.z));
}

#endif
