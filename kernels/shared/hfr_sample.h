/* Explicit bilinear sampling from float buffers (deterministic, and the exact
 * intersector sees the very same surface). Texel (i, j) has its centre at
 * uv = ((i + 0.5) / w, (j + 0.5) / h); row j = 0 is the first row of the image file. */
#ifndef HFR_SAMPLE_H
#define HFR_SAMPLE_H

#include "hfr_types.h"

HFR_INLINE int hfr_texel_index(int i, int n, int address)
{
    if (address == HFR_ADDRESS_CLAMP_MODE)
        return i < 0 ? 0 : (i >= n ? n - 1 : i);
    if ((n & (n - 1)) == 0) /* power of two: a mask (two's complement wraps negatives too) */
        return i & (n - 1);
    int r = i % n;
    return r < 0 ? r + n : r;
}

/* Bilinear weights and the four texel indices around (u, v). */
typedef struct HfrBilinear {
    int i0, i1, j0, j1;
    float fx, fy;
} HfrBilinear;

HFR_INLINE HfrBilinear hfr_bilinear_setup(float u, float v, int w, int h, int address)
{
    HfrBilinear b;
    float x = u * (float)w - 0.5f;
    float y = v * (float)h - 0.5f;
    float x0 = hfr_floor(x), y0 = hfr_floor(y);
    b.fx = x - x0;
    b.fy = y - y0;
    b.i0 = hfr_texel_index((int)x0, w, address);
    b.i1 = hfr_texel_index((int)x0 + 1, w, address);
    b.j0 = hfr_texel_index((int)y0, h, address);
    b.j1 = hfr_texel_index((int)y0 + 1, h, address);
    return b;
}

HFR_INLINE float hfr_sample1(const HFR_GLOBAL float *tex, int w, int h, float u, float v,
                             int address)
{
    HfrBilinear b = hfr_bilinear_setup(u, v, w, h, address);
    float top = hfr_mix(tex[b.j0 * w + b.i0], tex[b.j0 * w + b.i1], b.fx);
    float bottom = hfr_mix(tex[b.j1 * w + b.i0], tex[b.j1 * w + b.i1], b.fx);
    return hfr_mix(top, bottom, b.fy);
}

HFR_INLINE hfr_float4 hfr_texel4(const HFR_GLOBAL float *tex, int w, int i, int j)
{
    const HFR_GLOBAL float *p = tex + 4 * (j * w + i);
    hfr_float4 r;
    r.x = p[0];
    r.y = p[1];
    r.z = p[2];
    r.w = p[3];
    return r;
}

HFR_INLINE hfr_float4 hfr_lerp4(hfr_float4 a, hfr_float4 b, float t)
{
    hfr_float4 r;
    r.x = hfr_mix(a.x, b.x, t);
    r.y = hfr_mix(a.y, b.y, t);
    r.z = hfr_mix(a.z, b.z, t);
    r.w = hfr_mix(a.w, b.w, t);
    return r;
}

HFR_INLINE hfr_float4 hfr_sample4(const HFR_GLOBAL float *tex, int w, int h, float u, float v,
                                  int address)
{
    HfrBilinear b = hfr_bilinear_setup(u, v, w, h, address);
    hfr_float4 top = hfr_lerp4(hfr_texel4(tex, w, b.i0, b.j0), hfr_texel4(tex, w, b.i1, b.j0), b.fx);
    hfr_float4 bottom = hfr_lerp4(hfr_texel4(tex, w, b.i0, b.j1), hfr_texel4(tex, w, b.i1, b.j1), b.fx);
    return hfr_lerp4(top, bottom, b.fy);
}

#endif
