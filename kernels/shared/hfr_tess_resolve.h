/* A pixel's hit on its visible micro-triangle: the primary ray meets the triangle's plane at
 * barycentrics (b0, b1, b2) (Moller & Trumbore 1997), the perspective-correct weights at the
 * pixel centre; uv, elevation and position are interpolated with them. The mesh is
 * piecewise linear, so the interpolated elevation is that of the hit point. A pixel centre
 * just outside its triangle (snapping moves edges by up to half a subpixel) is clamped onto it. */
#ifndef HFR_TESS_RESOLVE_H
#define HFR_TESS_RESOLVE_H

#include "hfr_tess_types.h"
#include "hfr_vec.h"

HFR_INLINE HfrHit hfr_tess_resolve_miss(void)
{
    HfrHit h;
    h.u = h.v = h.height = 0.0f;
    h.depth = INFINITY;
    h.fetches = h.flags = h.iterations = h.pad0 = 0u;
    return h;
}

/* Barycentrics of the ray (eye, dir) on triangle (p0, p1, p2), clamped to the triangle. */
HFR_INLINE hfr_float4 hfr_tess_resolve_weights(hfr_float4 eye, hfr_float4 dir, hfr_float4 p0,
                                               hfr_float4 p1, hfr_float4 p2)
{
    hfr_float4 e1 = hfr_sub(p1, p0), e2 = hfr_sub(p2, p0);
    hfr_float4 pv = hfr_cross(dir, e2);
    float det = hfr_dot(e1, pv);
    float b1 = 1.0f / 3.0f, b2 = 1.0f / 3.0f;
    if (det != 0.0f) {
        hfr_float4 tv = hfr_sub(eye, p0);
        hfr_float4 qv = hfr_cross(tv, e1);
        b1 = hfr_dot(tv, pv) / det;
        b2 = hfr_dot(dir, qv) / det;
    }
    float b0 = 1.0f - b1 - b2;
    b0 = hfr_max(b0, 0.0f), b1 = hfr_max(b1, 0.0f), b2 = hfr_max(b2, 0.0f);
    float sum = b0 + b1 + b2;
    return hfr_vec3(b0 / sum, b1 / sum, b2 / sum);
}

HFR_INLINE float hfr_tess_resolve_mix3(hfr_float4 w, float a, float b, float c)
{
    return w.x * a + w.y * b + w.z * c;
}

/* dir: the pixel's primary direction (forward component 1). The depth is that of the hit point
 * along the camera's forward axis, as the per-pixel techniques write it. */
HFR_INLINE HfrHit hfr_tess_resolve_hit(const HfrCameraParams *cam, hfr_float4 dir, HfrTessVertex a,
                                       HfrTessVertex b, HfrTessVertex c)
{
    HfrHit h = hfr_tess_resolve_miss();
    hfr_float4 w = hfr_tess_resolve_weights(cam->position, dir, a.position, b.position, c.position);
    hfr_float4 p = hfr_vec3(hfr_tess_resolve_mix3(w, a.position.x, b.position.x, c.position.x),
                            hfr_tess_resolve_mix3(w, a.position.y, b.position.y, c.position.y),
                            hfr_tess_resolve_mix3(w, a.position.z, b.position.z, c.position.z));
    h.u = hfr_tess_resolve_mix3(w, a.u, b.u, c.u);
    h.v = hfr_tess_resolve_mix3(w, a.v, b.v, c.v);
    h.height = hfr_tess_resolve_mix3(w, a.position.w, b.position.w, c.position.w);
    h.depth = hfr_dot(hfr_sub(p, cam->position), cam->forward);
    h.flags = HFR_HIT_FLAG_HIT;
    return h;
}

#endif
