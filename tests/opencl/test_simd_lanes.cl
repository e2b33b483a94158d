/* Runs the packet kernels' lane helpers (kernels/packet/hfr_march_simd.h) and their fused base
 * frames (hfr_march_simd_ray.h) on the device, so tests/opencl/test_simd_lanes.c can compare
 * them with C's floor, a lane-by-lane any and the scalar hfr_primary_frame. */
#include "packet/hfr_march_simd_ray.h"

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

/* The packet kernels' fused base frames (hfr_simd_primary_frame) of a width x height image, one
 * work-item per row of HFR_SIMD_LANES pixels, stored as HfrBaseFrame records. */
__kernel void test_simd_primary_frames(HfrCameraParams cam, HfrSurfaceParams surf,
                                       __global HfrBaseFrame *out)
{
    int first = (int)get_global_id(0) * HFR_SIMD_LANES;
    hfr_vi i = first + HFR_SIMD_LANE_IDS;
    HfrSimdFrame f = hfr_simd_primary_frame(&cam, &surf, hfr_simd_primary_direction(&cam, i % cam.width, i / cam.width));
    HfrBaseFrame r[HFR_SIMD_LANES];
    hfr_simd_frame_store(&f, r);
    for (int k = 0; k < HFR_SIMD_LANES; k++)
        out[first + k] = r[k];
}
