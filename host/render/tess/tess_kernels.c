/* The tessellation path's program and kernels, and the launch helpers its stages share. */
#include <stdio.h>

#include "cl/cl_build.h"
#include "cl/cl_errors.h"
#include "cl/cl_launch.h"
#include "render/tess/tess_stages.h"

HfrStatus hfr_tess_kernels_check_device(const HfrClDevice *device, HfrError *err)
{
    if (hfr_cl_runtime_has_extension(device, "cl_khr_int64_base_atomics") &&
        hfr_cl_runtime_has_extension(device, "cl_khr_int64_extended_atomics"))
        return HFR_OK;
    return hfr_error_set(err, HFR_ERR_OPENCL,
                         "%s: technique tessellation needs cl_khr_int64_base_atomics and "
                         "cl_khr_int64_extended_atomics (64-bit atom_min for the visibility buffer); "
                         "this device lacks them",
                         device->name);
}

HfrStatus hfr_tess_kernels_create(HfrClContext *ctx, int use_cache, HfrTessKernels *k,
                                  double *build_seconds, HfrError *err)
{
    static const char *const files[] = {"tessellate.cl", "raster.cl", "resolve.cl"};
    HfrBuildInfo info;
    if (hfr_tess_kernels_check_device(&ctx->device, err) ||
        hfr_cl_build_program(ctx, files, 3, NULL, use_cache, &k->program, &info, err))
        return err->status;
    if (build_seconds)
        *build_seconds += info.seconds;
    struct { cl_kernel *kernel; const char *name; } all[] = {
        {&k->vertices, "hfr_tess_vertices"}, {&k->indices, "hfr_tess_indices"},
        {&k->triangles, "hfr_raster_triangles"}, {&k->bin_count, "hfr_raster_bin_count"},
        {&k->bin_fill, "hfr_raster_bin_fill"}, {&k->tiles, "hfr_raster_tiles"},
        {&k->clear, "hfr_resolve_clear"}, {&k->resolve, "hfr_resolve"},
        {&k->count, "hfr_resolve_count"}, {&k->fetches, "hfr_resolve_fetches"}};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        if (hfr_cl_build_kernel(k->program, all[i].name, all[i].kernel, err))
            return err->status;
    return HFR_OK;
}

void hfr_tess_kernels_release(HfrTessKernels *k)
{
    cl_kernel *all[] = {&k->vertices, &k->indices, &k->triangles, &k->bin_count, &k->bin_fill,
                        &k->tiles, &k->clear, &k->resolve, &k->count, &k->fetches};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        if (*all[i])
            clReleaseKernel(*all[i]), *all[i] = NULL;
    if (k->program)
        clReleaseProgram(k->program), k->program = NULL;
}

HfrStatus hfr_tess_launch_args(cl_kernel kernel, const char *name, const HfrTessArg *args, int n,
                               HfrError *err)
{
    for (int i = 0; i < n; i++)
        if (hfr_cl_launch_arg(kernel, name, (cl_uint)i, args[i].size, args[i].value, err))
            return err->status;
    return HFR_OK;
}

static size_t round_up(size_t n, size_t m) { return m ? (n + m - 1) / m * m : n; }

/* Enqueues and, when timing, waits for the kernel (the queue is in order anyway). */
static HfrStatus launch(const HfrTessLaunch *l, cl_kernel kernel, const char *name, cl_uint dims,
                        const size_t *global, const size_t *local, HfrError *err)
{
    cl_event ev = NULL;
    cl_int rc = clEnqueueNDRangeKernel(l->queue, kernel, dims, NULL, global, local, 0, NULL,
                                       l->ms ? &ev : NULL);
    if (rc == CL_SUCCESS && ev)
        rc = clWaitForEvents(1, &ev);
    if (ev) {
        if (rc == CL_SUCCESS)
            *l->ms += hfr_cl_launch_event_ms(ev);
        clReleaseEvent(ev);
    }
    if (rc == CL_SUCCESS)
        return HFR_OK;
    char call[160];
    snprintf(call, sizeof call, "clEnqueueNDRangeKernel(%s)", name);
    return hfr_cl_errors_fail(err, call, rc);
}

HfrStatus hfr_tess_launch_1d(const HfrTessLaunch *l, cl_kernel kernel, const char *name, size_t n,
                             HfrError *err)
{
    if (n == 0)
        return HFR_OK;
    size_t global = round_up(n, l->local);
    return launch(l, kernel, name, 1, &global, l->local ? &l->local : NULL, err);
}

HfrStatus hfr_tess_launch_2d(const HfrTessLaunch *l, cl_kernel kernel, const char *name, int w, int h,
                             HfrError *err)
{
    int local = l->local_2d[0] && l->local_2d[1];
    size_t global[2] = {round_up((size_t)w, local ? l->local_2d[0] : 0),
                        round_up((size_t)h, local ? l->local_2d[1] : 0)};
    return launch(l, kernel, name, 2, global, local ? l->local_2d : NULL, err);
}
