#include "cl/kernel_variant.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cl/cl_build.h"
#include "cl/cl_errors.h"
#include "cl/cl_launch.h"
#include "shared/hfr_march_simd_lanes.h"

HfrStatus hfr_kernel_variant_choose(cl_device_type type, HfrKernelVariant *variant, HfrError *err)
{
    const char *env = getenv("HFR_KERNEL_VARIANT");
    /* One work-item per pixel is what GPUs want; CPUs need pixels in vector lanes. */
    *variant = (type & CL_DEVICE_TYPE_CPU) ? HFR_KERNEL_VARIANT_SIMD : HFR_KERNEL_VARIANT_PLAIN;
    if (!env || !*env)
        return HFR_OK;
    if (strcasecmp(env, "plain") == 0)
        *variant = HFR_KERNEL_VARIANT_PLAIN;
    else if (strcasecmp(env, "simd") == 0)
        *variant = HFR_KERNEL_VARIANT_SIMD;
    else
        return hfr_error_set(err, HFR_ERR_INPUT, "HFR_KERNEL_VARIANT=%s: expected plain or simd", env);
    return HFR_OK;
}

HfrStatus hfr_kernel_variant_create(cl_program program, HfrKernelVariant variant, const char *name,
                                    cl_kernel *kernel, HfrError *err)
{
    char full[64];
    snprintf(full, sizeof full, "%s%s", name, variant == HFR_KERNEL_VARIANT_SIMD ? "_simd" : "");
    return hfr_cl_build_kernel(program, full, kernel, err);
}

HfrKernelVariant hfr_kernel_variant_of(cl_kernel kernel)
{
    char name[64] = "";
    if (clGetKernelInfo(kernel, CL_KERNEL_FUNCTION_NAME, sizeof name, name, NULL) != CL_SUCCESS)
        return HFR_KERNEL_VARIANT_PLAIN;
    size_t n = strlen(name);
    return n > 5 && strcmp(name + n - 5, "_simd") == 0 ? HFR_KERNEL_VARIANT_SIMD
                                                       : HFR_KERNEL_VARIANT_PLAIN;
}

/* The kernel's largest work-group on the queue's device; 1 (which every device takes) if the
 * driver will not say. */
static size_t work_group_limit(cl_command_queue queue, cl_kernel kernel)
{
    cl_device_id device = NULL;
    size_t limit = 0;
    if (clGetCommandQueueInfo(queue, CL_QUEUE_DEVICE, sizeof device, &device, NULL) != CL_SUCCESS ||
        clGetKernelWorkGroupInfo(kernel, device, CL_KERNEL_WORK_GROUP_SIZE, sizeof limit, &limit,
                                 NULL) != CL_SUCCESS || limit == 0)
        return 1;
    return limit;
}

HfrStatus hfr_kernel_variant_launch_simd(cl_command_queue queue, cl_kernel kernel, const char *name,
                                         const HfrSimdLaunch *shape, cl_uint bounds_arg,
                                         const size_t origin[2], const size_t size[2],
                                         cl_event *event, HfrError *err)
{
    cl_int bounds[4] = {(cl_int)origin[0], (cl_int)(origin[0] + size[0]), (cl_int)origin[1],
                        (cl_int)(origin[1] + size[1])};
    size_t columns = (size_t)(shape->lanes > 0 ? shape->lanes : HFR_SIMD_LANES) / HFR_SIMD_ROWS;
    size_t item = shape->item_blocks > 0 ? (size_t)shape->item_blocks : 1u;
    size_t span = columns * item; /* pixels of a row a work-item takes */
    size_t items[2] = {(size[0] + span - 1) / span, (size[1] + HFR_SIMD_ROWS - 1) / HFR_SIMD_ROWS};
    size_t limit = work_group_limit(queue, kernel);
    size_t zero[2] = {0, 0};
    for (cl_uint i = 0; i < 4; i++)
        if (hfr_cl_launch_arg(kernel, name, bounds_arg + i, sizeof bounds[i], &bounds[i], err))
            return err->status;
    /* Work-groups of a few blocks: PoCL's CPU driver deals a launch's work-groups to its threads
     * in runs of at least 32 per thread (pthread_scheduler.c), so with one row of blocks per
     * work-group a run was a quarter of a 1080p frame and a thread the hypervisor paused
     * mid-run held the frame up; runs of 8-block work-groups are a few rows (median march
     * 15.5 -> 13.6 ms, bench/simd_notes.md). (PoCL, left to choose for a 1920x1080 launch,
     * picked work-groups whose private state overflowed its threads' stacks.) The padding
     * work-items of the last group in a row find their block past x_end and return. A
     * work-item of several blocks (the march's queue) makes a group of fewer work-items, the
     * same pixels. */
    size_t group = HFR_SIMD_GROUP_BLOCKS / item > 0 ? HFR_SIMD_GROUP_BLOCKS / item : 1u;
    group = group < limit ? group : limit;
    size_t local[2] = {items[0] < group ? items[0] : group, 1};
    size_t global[2] = {(items[0] + local[0] - 1) / local[0] * local[0], items[1]};
    cl_int rc = clEnqueueNDRangeKernel(queue, kernel, 2, zero, global, local, 0, NULL, event);
    if (rc != CL_SUCCESS) {
        char what[96];
        snprintf(what, sizeof what, "clEnqueueNDRangeKernel(%s)", name);
        return hfr_cl_errors_fail(err, what, rc);
    }
    return HFR_OK;
}
