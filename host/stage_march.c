#include "cl_errors.h"
#include "cl_launch.h"
#include "march_variant.h"
#include "shared/hfr_march_simd_lanes.h"
#include "stages.h"

/* The packet kernel covers the tile [origin, origin + size) with one work-item per block of
 * HFR_SIMD_COLUMNS x HFR_SIMD_ROWS pixels: its range starts at 0 and the tile is an argument. */
static HfrStatus launch_simd(cl_command_queue queue, cl_kernel kernel, const char *name,
                             const size_t origin[2], const size_t size[2], cl_event *event,
                             HfrError *err)
{
    cl_int bounds[4] = {(cl_int)origin[0], (cl_int)(origin[0] + size[0]), (cl_int)origin[1],
                        (cl_int)(origin[1] + size[1])};
    size_t blocks[2] = {(size[0] + HFR_SIMD_COLUMNS - 1) / HFR_SIMD_COLUMNS,
                        (size[1] + HFR_SIMD_ROWS - 1) / HFR_SIMD_ROWS};
    size_t zero[2] = {0, 0};
    for (cl_uint i = 0; i < 4; i++)
        if (hfr_cl_launch_arg(kernel, name, 8 + i, sizeof bounds[i], &bounds[i], err))
            return err->status;
    /* One row of blocks per work-group: fine-grained enough to balance the cores (PoCL's own
     * choice for a row-of-16 packet, 16x128 for a 256 tile, gave each core half of it). */
    size_t local[2] = {blocks[0], 1};
    int own = blocks[0] <= 256; /* within any device's work-group limit; else the driver's */
    cl_int rc = clEnqueueNDRangeKernel(queue, kernel, 2, zero, blocks, own ? local : NULL, 0, NULL, event);
    if (rc != CL_SUCCESS)
        return hfr_cl_errors_fail(err, "clEnqueueNDRangeKernel(hfr_march_simd)", rc);
    return HFR_OK;
}

HfrStatus hfr_stage_march_enqueue(cl_command_queue queue, cl_kernel kernel,
                                  const HfrRenderParams *p, const HfrFrameBuffers *b,
                                  const size_t origin[2], const size_t size[2], cl_event *event,
                                  HfrError *err)
{
    int simd = hfr_march_variant_of(kernel) == HFR_MARCH_VARIANT_SIMD;
    const char *name = simd ? "hfr_march_simd" : "hfr_march";
    cl_uint i = 0;
    if (hfr_cl_launch_arg(kernel, name, i++, sizeof p->camera, &p->camera, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof p->surface, &p->surface, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof p->material, &p->material, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof p->technique, &p->technique, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof p->pyramid, &p->pyramid, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof(cl_mem), &b->hits, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof(cl_mem), &b->height, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof(cl_mem), &b->pyramid, err))
        return err->status;
    if (simd)
        return launch_simd(queue, kernel, name, origin, size, event, err);
    return hfr_cl_launch_2d(queue, kernel, name, origin, size, event, err);
}
