/* The march for CPU devices: each work-item marches HFR_SIMD_ITEM_BLOCKS blocks of
 * HFR_SIMD_COLUMNS x HFR_SIMD_ROWS pixels in vector lanes (packet/hfr_march_packet.h; one block,
 * or with lane refill a queue of blocks for the linear searches, packet/hfr_march_refill.h),
 * since PoCL runs the
 * per-pixel kernel (march.cl) one pixel at a time. It also does the primary stage's work: it
 * computes the quad's base frames itself (hfr_simd_primary_frame, the records hfr_primary
 * writes) and writes every pixel of the launch, so hfr_primary does not run before it
 * (host/render/render.c). Same arguments as hfr_march, with the quad in place of the base-frame buffer,
 * plus the pixels [x_begin, x_end) x [y_begin, y_end) of the launch: work-item (i, j) takes the
 * blocks from (x_begin + i * HFR_SIMD_ITEM_BLOCKS * HFR_SIMD_COLUMNS, y_begin + j * HFR_SIMD_ROWS)
 * along the row, lane k the pixel (k % HFR_SIMD_COLUMNS, k / HFR_SIMD_COLUMNS) of each.
 * Built with -DHFR_COUNT_LANES, it takes one more argument, the lane counters
 * (HFR_LANE_COUNT_SLOTS triples of uints: issued and useful lane-iterations of the march loops,
 * packet set-ups of the searches and the exact walk), and adds its work-item's counts into one.
 * The hits equal hfr_march's (tests/opencl/test_march_simd.c). Built with
 * -DHFR_PACKET_FALLBACK_ID=<id>, technique id runs through the per-lane fallback instead of its
 * packet code (the test of the fallback). */
#include "packet/hfr_march_item.h"

__kernel void hfr_march_simd(HfrCameraParams cam, HfrSurfaceParams surf, HfrMaterialParams mat,
                             HfrTechniqueParams tech, HfrPyramidParams pyramid_params,
                             __global HfrHit *hits, __global const float *height_map,
                             __global const float *pyramid, int x_begin, int x_end, int y_begin,
                             int y_end HFR_LANE_COUNT_PARAM)
{
    SimdStrip st = {x_begin + (int)get_global_id(0) * (HFR_SIMD_ITEM_BLOCKS * HFR_SIMD_COLUMNS),
                    y_begin + (int)get_global_id(1) * HFR_SIMD_ROWS, min(x_end, cam.width),
                    min(y_end, cam.height)};
    if (st.x0 >= st.x_end || st.y0 >= st.y_end)
        return;
    SimdScene s = {&cam, &surf, &mat, &tech};
    HfrHeightField hf = {height_map, mat.height_width, mat.height_height, mat.address, mat.convention};
    SimdTally tally = {0u, 0u, 0u};
    march_item(&s, &hf, pyramid, &pyramid_params, &st, hits, &tally);
    march_count_lanes(&tally HFR_LANE_COUNT_ARG);
}
