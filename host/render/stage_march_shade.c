#include "cl/cl_launch.h"
#include "cl/kernel_variant.h"
#include "render/stages.h"

HfrStatus hfr_stage_march_shade_enqueue(cl_command_queue queue, cl_kernel kernel,
                                        const HfrRenderParams *p, const HfrFrameBuffers *b,
                                        const size_t origin[2], const size_t size[2],
                                        cl_event *event, HfrError *err)
{
    const char *name = "hfr_render_simd";
    cl_uint i = 0; /* the packet shade's arguments, then the lane counters after the bounds */
    if (hfr_stage_shade_args(kernel, name, 1, p, b, &i, err))
        return err->status;
    if (b->lane_counts && /* after the four bounds the launch sets */
        hfr_cl_launch_arg(kernel, name, i + 4, sizeof(cl_mem), &b->lane_counts, err))
        return err->status;
    HfrSimdLaunch shape = {b->simd_lanes, b->simd_item_blocks};
    return hfr_kernel_variant_launch_simd(queue, kernel, name, &shape, i, origin, size, event, err);
}
