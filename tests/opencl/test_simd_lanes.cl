/* Runs the packet kernels' lane helpers (kernels/shared/hfr_march_simd.h) on the device, so
 * tests/opencl/test_simd_lanes.c can compare them with C's floor and a lane-by-lane any. */
#include "shared/hfr_march_simd.h"

/* out[i] = hfr_simd_floor of in[i], HFR_SIMD_LANES values at a time. */
__kernel void test_simd_floor(__global const float *in, __global float *out)
{
    size_t i = get_global_id(0);
    hfr_vstore(hfr_simd_floor(hfr_vload(i, in)), i, out);
}

/* out[i] = hfr_simd_any of the i-th packet of HFR_SIMD_LANES ints. */
__kernel void test_simd_any(__global const int *in, __global int *out)
{
    size_t i = get_global_id(0);
    out[i] = hfr_simd_any(hfr_vload(i, in));
}
