/* The march for CPU devices: each work-item marches a block of HFR_SIMD_COLUMNS x
 * HFR_SIMD_ROWS pixels in vector lanes (packet/hfr_march_packet.h), since PoCL runs the
 * per-pixel kernel (march.cl) one pixel at a time. It also does the primary stage's work: it
 * computes the quad's base frames itself (hfr_simd_primary_frame, the records hfr_primary
 * writes) and writes every pixel of the launch, so hfr_primary does not run before it
 * (host/render/render.c). Same arguments as hfr_march, with the quad in place of the base-frame buffer,
 * plus the pixels [x_begin, x_end) x [y_begin, y_end) of the launch: work-item (i, j) takes the
 * block at (x_begin + i * HFR_SIMD_COLUMNS, y_begin + j * HFR_SIMD_ROWS), lane k its pixel
 * (k % HFR_SIMD_COLUMNS, k / HFR_SIMD_COLUMNS).
 * The hits equal hfr_march's (tests/opencl/test_march_simd.c). Built with
 * -DHFR_PACKET_FALLBACK_ID=<id>, technique id runs through the per-lane fallback instead of its
 * packet code (the test of the fallback). */
#include "packet/hfr_march_packet.h"

__kernel void hfr_march_simd(HfrCameraParams cam, HfrSurfaceParams surf, HfrMaterialParams mat,
                             HfrTechniqueParams tech, HfrPyramidParams pyramid_params,
                             __global HfrHit *hits, __global const float *height_map,
                             __global const float *pyramid, int x_begin, int x_end, int y_begin,
                             int y_end)
{
    SimdBlock b = {x_begin + (int)get_global_id(0) * HFR_SIMD_COLUMNS,
                   y_begin + (int)get_global_id(1) * HFR_SIMD_ROWS, min(x_end, cam.width),
                   min(y_end, cam.height)};
    if (b.x0 >= b.x_end || b.y0 >= b.y_end)
        return;
    SimdScene s = {&cam, &surf, &mat, &tech};
    HfrHeightField hf = {height_map, mat.height_width, mat.height_height, mat.address, mat.convention};
#ifdef HFR_PACKET_FALLBACK_ID
    if (tech.id == HFR_PACKET_FALLBACK_ID) {
        HfrPixelMaps m = {height_map, 0, 0, pyramid};
        packet_fallback(&s, &m, &pyramid_params, &b, hits);
        return;
    }
#endif
    /* every id, no default, as hfr_technique_march's; a per-pixel technique without packet code
     * yet gets a case calling packet_fallback */
    switch ((HfrTechniqueId)tech.id) {
    case HFR_TECHNIQUE_EXACT:
        packet_exact(&s, &hf, pyramid, &pyramid_params, &b, hits);
        return;
    case HFR_TECHNIQUE_PARALLAX:
    case HFR_TECHNIQUE_PARALLAX_LIMITED:
        packet_parallax(&s, &hf, &b, hits);
        return;
    case HFR_TECHNIQUE_STEEP:
    case HFR_TECHNIQUE_POM:
    case HFR_TECHNIQUE_RELIEF:
        packet_search(&s, &hf, &b, hits);
        return;
    case HFR_TECHNIQUE_FLAT: /* no relief: the base point is the hit */
    case HFR_TECHNIQUE_NORMAL:
        packet_base(&s, &b, hits);
        return;
    case HFR_TECHNIQUE_TESSELLATION: /* rasterized */
    case HFR_TECHNIQUE_COUNT:
        break;
    }
    packet_store_no_path(&b, cam.width, hits);
}
