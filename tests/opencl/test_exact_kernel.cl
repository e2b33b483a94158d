/* Runs the exact intersector (kernels/shared/hfr_exact.h) on the device for a batch of rays,
 * so tests/opencl/test_exact_kernel.c can compare it with the host compilation. */
#include "shared/hfr_exact.h"

#define HFR_OFFSET(type, field) ((uint)(size_t)&(((type *)0)->field))

/* rays[i] = (u0, v0, du, dv) */
__kernel void test_exact_batch(__global const float *texels, int width, int height, int address,
                               int convention, __global const float *pyramid,
                               HfrPyramidParams pp, __global const float4 *rays,
                               __global HfrExactResult *out, int count)
{
    int i = (int)get_global_id(0);
    if (i >= count)
        return;
    HfrHeightField hf;
    hf.texels = texels;
    hf.width = width;
    hf.height = height;
    hf.address = address;
    hf.convention = convention;
    HfrReliefRay ray;
    ray.u0 = rays[i].x;
    ray.v0 = rays[i].y;
    ray.du = rays[i].z;
    ray.dv = rays[i].w;
    ray.dist_per_depth = ray.cos_view = ray.z_per_dist = ray.z0 = 0.0f;
    out[i] = hfr_exact_intersect(&hf, pyramid, &pp, &ray);
}

/* The device's layout of the structs this test exchanges with the host. */
__kernel void test_exact_layout(__global uint *out)
{
    out[0] = sizeof(HfrPyramidParams);
    out[1] = HFR_OFFSET(HfrPyramidParams, offset);
    out[2] = HFR_OFFSET(HfrPyramidParams, width);
    out[3] = HFR_OFFSET(HfrPyramidParams, height);
    out[4] = sizeof(HfrExactResult);
    out[5] = HFR_OFFSET(HfrExactResult, visits);
}
