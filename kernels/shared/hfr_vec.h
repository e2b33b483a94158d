/* Small vector helpers on hfr_float4 (w ignored) written component-wise so that the same
 * code compiles as OpenCL C and host C. */
#ifndef HFR_VEC_H
#define HFR_VEC_H

#include "hfr_compat.h"

HFR_INLINE hfr_float4 hfr_vec3(float x, float y, float z)
{
    hfr_float4 r;
    r.x = x;
    r.y = y;
    r.z = z;
    r.w = 0.0f;
    return r;
}

HFR_INLINE hfr_float4 hfr_add(hfr_float4 a, hfr_float4 b) { return hfr_vec3(a.x + b.x, a.y + b.y, a.z + b.z); }
HFR_INLINE hfr_float4 hfr_sub(hfr_float4 a, hfr_float4 b) { return hfr_vec3(a.x - b.x, a.y - b.y, a.z - b.z); }
HFR_INLINE hfr_float4 hfr_scale(hfr_float4 a, float s) { return hfr_vec3(a.x * s, a.y * s, a.z * s); }
HFR_INLINE hfr_float4 hfr_mul(hfr_float4 a, hfr_float4 b) { return hfr_vec3(a.x * b.x, a.y * b.y, a.z * b.z); }
HFR_INLINE float hfr_dot(hfr_float4 a, hfr_float4 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

HFR_INLINE hfr_float4 hfr_cross(hfr_float4 a, hfr_float4 b)
{
    return hfr_vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

HFR_INLINE hfr_float4 hfr_normalize(hfr_float4 a)
{
    float len = hfr_sqrt(hfr_dot(a, a));
    return len > 0.0f ? hfr_scale(a, 1.0f / len) : a;
}

/* a + b * s */
HFR_INLINE hfr_float4 hfr_madd(hfr_float4 a, hfr_float4 b, float s)
{
    return hfr_vec3(a.x + b.x * s, a.y + b.y * s, a.z + b.z * s);
}

#endif
