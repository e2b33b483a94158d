#include "cl/cl_launch.h"
#include "render/stages.h"

HfrStatus hfr_stage_primary_enqueue(cl_command_queue queue, cl_kernel kernel,
                                    const HfrRenderParams *p, const HfrFrameBuffers *b,
                                    const size_t origin[2], const size_t size[2], cl_event *event,
                                    HfrError *err)
{
    const char *name = "hfr_primary";
    if (hfr_cl_launch_arg(kernel, name, 0, sizeof p->camera, &p->camera, err) ||
        hfr_cl_launch_arg(kernel, name, 1, sizeof p->surface, &p->surface, err) ||
        hfr_cl_launch_arg(kernel, name, 2, sizeof(cl_mem), &b->frames, err))
        return err->status;
    return hfr_cl_launch_2d(queue, kernel, name, origin, size, event, err);
}
