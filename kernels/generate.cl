/* `hfr gen`: one work-item per texel evaluates a procedural pattern (kernels/shared/
 * hfr_patterns.h), then a second pass derives the normal map from the finished height map.
 * Each texel is computed on its own from integers, so the output is the same for any local
 * work size. Contraction of a * b + c into fma is off so that the device performs the same
 * float operations as the host build of the same header (gcc in ISO C mode does not contract). */
#pragma OPENCL FP_CONTRACT OFF

#include "shared/hfr_patterns.h"

/* Height (1 channel) and linear albedo (RGBA, A = 1) of every texel. The global size may be
 * rounded up to a multiple of the local size: extra work-items return at once. */
__kernel void hfr_gen_surface(HfrGenParams gp, __global float *height, __global float4 *albedo)
{
    int i = (int)get_global_id(0), j = (int)get_global_id(1);
    if (i >= gp.size || j >= gp.size)
        return;
    hfr_float4 t = hfr_patterns_texel(&gp, i, j);
    height[j * gp.size + i] = t.w;
    albedo[j * gp.size + i] = (float4)(t.x, t.y, t.z, 1.0f);
}

/* Encoded tangent-space normal (n + 1) / 2 in xyz, w = 1, from the height map above. */
__kernel void hfr_gen_normal(HfrGenParams gp, __global const float *height, __global float4 *normal)
{
    int i = (int)get_global_id(0), j = (int)get_global_id(1);
    if (i >= gp.size || j >= gp.size)
        return;
    hfr_float4 n = hfr_patterns_normal(height, &gp, i, j);
    normal[j * gp.size + i] = (float4)(n.x, n.y, n.z, 1.0f);
}
