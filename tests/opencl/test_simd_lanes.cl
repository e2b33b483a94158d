/* Runs the packet kernels' lane helpers (kernels/shared/hfr_march_simd.h) and their fused base
 * frames (hfr_march_simd_ray.h) on the device, so tests/opencl/test_simd_lanes.c can compare
 * them with C's floor, a lane-by-lane any and the scalar hfr_primary_frame. */
#include "shared/hfr_march_simd_ray.h"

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
    float u[HFR_SIMD_LANES], v[HFR_SIMD_LANES], depth[HFR_SIMD_LANES];
    float t[3][HFR_SIMD_LANES], n[3][HFR_SIMD_LANES], j[3][HFR_SIMD_LANES];
    hfr_vstore(f.u, 0, u), hfr_vstore(f.v, 0, v), hfr_vstore(f.depth, 0, depth);
    hfr_vstore(f.t.x, 0, t[0]), hfr_vstore(f.t.y, 0, t[1]), hfr_vstore(f.t.z, 0, t[2]);
    hfr_vstore(f.n.x, 0, n[0]), hfr_vstore(f.n.y, 0, n[1]), hfr_vstore(f.n.z, 0, n[2]);
    hfr_vstore(f.du_dt, 0, j[0]), hfr_vstore(f.dv_db, 0, j[1]), hfr_vstore(f.du_db, 0, j[2]);
    for (int k = 0; k < HFR_SIMD_LANES; k++) {
        HfrBaseFrame r = {u[k], v[k], depth[k], j[0][k], t[0][k], t[1][k], t[2][k], j[1][k],
                          n[0][k], n[1][k], n[2][k], j[2][k]};
        out[first + k] = r;
    }
}
