#include <math.h>

#include "cl/cl_errors.h"
#include "cl/cl_launch.h"
#include "render/tess/tess_stages.h"

#define ARG(x) {sizeof(x), &(x)}

HfrStatus hfr_stage_resolve_clear(const HfrTessLaunch *l, const HfrTessKernels *k,
                                  const HfrCameraParams *cam, cl_mem hits, cl_mem vis, HfrError *err)
{
    HfrTessArg a[] = {ARG(*cam), ARG(hits), ARG(vis)};
    if (hfr_tess_launch_args(k->clear, "hfr_resolve_clear", a, 3, err))
        return err->status;
    return hfr_tess_launch_2d(l, k->clear, "hfr_resolve_clear", cam->width, cam->height, err);
}

HfrStatus hfr_stage_resolve_enqueue(const HfrTessLaunch *l, const HfrTessKernels *k,
                                    const HfrCameraParams *cam, const HfrTessChunk *chunk, cl_mem vis,
                                    cl_mem vertices, cl_mem indices, cl_mem hits, HfrError *err)
{
    HfrTessArg a[] = {ARG(*cam), ARG(*chunk), ARG(vis), ARG(vertices), ARG(indices), ARG(hits)};
    if (hfr_tess_launch_args(k->resolve, "hfr_resolve", a, 6, err))
        return err->status;
    return hfr_tess_launch_2d(l, k->resolve, "hfr_resolve", cam->width, cam->height, err);
}

/* fetches.Y of the tessellation path: every vertex costs one bilinear height fetch; the frame's
 * fetches are shared evenly over the pixels the surface covers (docs/tessellation.md). */
HfrStatus hfr_stage_resolve_fetches(const HfrTessLaunch *l, const HfrTessKernels *k, cl_context context,
                                    const HfrCameraParams *cam, cl_mem vis, cl_mem hits,
                                    double total_fetches, cl_uint *covered, HfrError *err)
{
    cl_uint zero = 0;
    cl_mem counter = NULL;
    *covered = 0;
    HfrTessArg ca[] = {ARG(*cam), ARG(vis), ARG(counter)};
    if (hfr_cl_launch_buffer(context, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, sizeof zero, &zero,
                             "covered-pixel counter", &counter, err) == HFR_OK &&
        hfr_tess_launch_args(k->count, "hfr_resolve_count", ca, 3, err) == HFR_OK &&
        hfr_tess_launch_2d(l, k->count, "hfr_resolve_count", cam->width, cam->height, err) == HFR_OK) {
        cl_int rc = clEnqueueReadBuffer(l->queue, counter, CL_TRUE, 0, sizeof *covered, covered, 0, NULL, NULL);
        if (rc != CL_SUCCESS)
            hfr_cl_errors_fail(err, "clEnqueueReadBuffer(covered pixels)", rc);
    }
    if (counter)
        clReleaseMemObject(counter);
    if (err->status != HFR_OK || *covered == 0)
        return err->status;
    double share = ceil(total_fetches / (double)*covered); /* any work shows as >= 1 */
    cl_uint fetches = share > 4294967295.0 ? 4294967295u : (cl_uint)share;
    HfrTessArg fa[] = {ARG(*cam), ARG(fetches), ARG(hits)};
    if (hfr_tess_launch_args(k->fetches, "hfr_resolve_fetches", fa, 3, err))
        return err->status;
    return hfr_tess_launch_2d(l, k->fetches, "hfr_resolve_fetches", cam->width, cam->height, err);
}
