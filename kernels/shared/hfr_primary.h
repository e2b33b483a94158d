/* Primary rays and their hit on the base quad (before any relief). */
#ifndef HFR_PRIMARY_H
#define HFR_PRIMARY_H

#include "hfr_types.h"
#include "hfr_vec.h"

/* Unnormalised direction through the centre of pixel (x, y); its component along
 * forward is 1, so a ray parameter t equals camera-space depth. */
HFR_INLINE hfr_float4 hfr_primary_direction(const HfrCameraParams *cam, int x, int y)
{
    float sx = 2.0f * ((float)x + 0.5f) / (float)cam->width - 1.0f;
    float sy = 1.0f - 2.0f * ((float)y + 0.5f) / (float)cam->height;
    return hfr_madd(hfr_madd(cam->forward, cam->right, sx), cam->up, sy);
}

/* Intersects the ray with the front face of the base quad. On a hit, fills the tiled uv,
 * the depth, and the height: the quad sits at `reference_plane` within the relief. */
HFR_INLINE HfrHit hfr_primary_hit(const HfrCameraParams *cam, const HfrSurfaceParams *surf,
                                  float reference_plane, int x, int y)
{
    HfrHit hit;
    hit.u = hit.v = hit.height = 0.0f;
    hit.depth = INFINITY;
    hit.fetches = hit.flags = hit.iterations = hit.pad0 = 0u;

    hfr_float4 dir = hfr_primary_direction(cam, x, y);
    float facing = hfr_dot(dir, surf->normal);
    if (!(facing < 0.0f)) /* back face or parallel: the quad is one-sided */
        return hit;
    float t = hfr_dot(hfr_sub(surf->center, cam->position), surf->normal) / facing;
    if (!(t > 0.0f))
        return hit;
    hfr_float4 rel = hfr_sub(hfr_madd(cam->position, dir, t), surf->center);
    float s = hfr_dot(rel, surf->tangent) / surf->size_tiling.x + 0.5f;
    float r = hfr_dot(rel, surf->bitangent) / surf->size_tiling.y + 0.5f;
    if (s < 0.0f || s > 1.0f || r < 0.0f || r > 1.0f)
        return hit;
    hit.u = s * surf->size_tiling.z;
    hit.v = r * surf->size_tiling.w;
    hit.depth = t;
    hit.height = reference_plane;
    hit.flags = HFR_HIT_FLAG_HIT;
    return hit;
}

#endif
