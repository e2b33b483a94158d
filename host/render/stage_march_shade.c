#include "cl/cl_launch.h"
#include "cl/kernel_variant.h"
#include "render/stages.h"

HfrStatus hfr_stage_march_shade_enqueue(cl_command_queue queue, cl_kernel kernel,
                                        const HfrRenderParams *p, const HfrFrameBuffers *b,
                                        const size_t origin[2], const size_t size[2],
                                        cl_event *event, HfrError *err)
{
    const char *name = "hfr_render_simd";
    cl_uint i = 0;
    if (hfr_cl_launch_arg(kernel, name, i++, sizeof p->camera, &p->camera, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof p->surface, &p->surface, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof p->material, &p->material, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof p->light, &p->light, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof p->technique, &p->technique, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof p->pyramid, &p->pyramid, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof p->background, &p->background, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof(cl_mem), &b->hits, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof(cl_mem), &b->height, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof(cl_mem), &b->albedo, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof(cl_mem), &b->normal, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof(cl_mem), &b->pyramid, err) ||
        hfr_cl_launch_arg(kernel, name, i++, sizeof(cl_mem), &b->rgba, err))
        return err->status;
    if (b->lane_counts && /* after the four bounds the launch sets */
        hfr_cl_launch_arg(kernel, name, i + 4, sizeof(cl_mem), &b->lane_counts, err))
        return err->status;
    HfrSimdLaunch shape = {b->simd_lanes, b->simd_item_blocks};
    return hfr_kernel_variant_launch_simd(queue, kernel, name, &shape, i, origin, size, event, err);
}
