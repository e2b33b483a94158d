#include "gen/gen_device.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cl/cl_build.h"
#include "cl/cl_errors.h"
#include "cl/cl_launch.h"

HfrStatus hfr_gen_device_open(HfrClContext *ctx, int use_cache, HfrGenDevice *dev, HfrError *err)
{
    static const char *const files[] = {"generate.cl"};
    memset(dev, 0, sizeof *dev);
    HfrBuildInfo info;
    if (hfr_cl_build_program(ctx, files, 1, NULL, use_cache, &dev->program, &info, err) != HFR_OK)
        return err->status;
    dev->build_seconds = info.seconds;
    dev->build_from_cache = info.from_cache;
    if (hfr_cl_build_kernel(dev->program, "hfr_gen_surface", &dev->surface, err) == HFR_OK)
        hfr_cl_build_kernel(dev->program, "hfr_gen_normal", &dev->normal, err);
    if (err->status != HFR_OK)
        hfr_gen_device_close(dev);
    return err->status;
}

void hfr_gen_device_close(HfrGenDevice *dev)
{
    if (dev->normal)
        clReleaseKernel(dev->normal);
    if (dev->surface)
        clReleaseKernel(dev->surface);
    if (dev->program)
        clReleaseProgram(dev->program);
    memset(dev, 0, sizeof *dev);
}

void hfr_gen_device_free_maps(HfrGenMaps *maps)
{
    free(maps->height);
    free(maps->albedo);
    free(maps->normal);
    memset(maps, 0, sizeof *maps);
}

/* OpenCL 1.2 needs the global size to be a multiple of the local size: round up (the kernels
 * bounds-check). */
static HfrStatus enqueue(cl_command_queue queue, cl_kernel kernel, const char *name, int size,
                         const size_t *local, HfrError *err)
{
    size_t global[2] = {(size_t)size, (size_t)size};
    for (int d = 0; local && d < 2; d++)
        global[d] = (global[d] + local[d] - 1) / local[d] * local[d];
    cl_int rc = clEnqueueNDRangeKernel(queue, kernel, 2, NULL, global, local, 0, NULL, NULL);
    if (rc == CL_SUCCESS)
        return HFR_OK;
    char call[160];
    snprintf(call, sizeof call, "clEnqueueNDRangeKernel(%s)", name);
    return hfr_cl_errors_fail(err, call, rc);
}

static HfrStatus set_args(cl_kernel kernel, const char *name, const HfrGenParams *p, cl_mem a,
                          cl_mem b, HfrError *err)
{
    if (hfr_cl_launch_arg(kernel, name, 0, sizeof *p, p, err) ||
        hfr_cl_launch_arg(kernel, name, 1, sizeof(cl_mem), &a, err) ||
        hfr_cl_launch_arg(kernel, name, 2, sizeof(cl_mem), &b, err))
        return err->status;
    return HFR_OK;
}

static HfrStatus read_buffer(cl_command_queue queue, cl_mem buf, size_t bytes, float *out,
                             HfrError *err)
{
    cl_int rc = clEnqueueReadBuffer(queue, buf, CL_TRUE, 0, bytes, out, 0, NULL, NULL);
    return rc == CL_SUCCESS ? HFR_OK : hfr_cl_errors_fail(err, "clEnqueueReadBuffer(gen maps)", rc);
}

static HfrStatus alloc_maps(int size, HfrGenMaps *maps, HfrError *err)
{
    size_t n = (size_t)size * (size_t)size;
    maps->size = size;
    maps->height = malloc(n * sizeof(float));
    maps->albedo = malloc(4 * n * sizeof(float));
    maps->normal = malloc(4 * n * sizeof(float));
    if (!maps->height || !maps->albedo || !maps->normal) {
        hfr_gen_device_free_maps(maps);
        return hfr_error_set(err, HFR_ERR_INTERNAL, "gen: out of host memory for %dx%d maps", size, size);
    }
    return HFR_OK;
}

/* Surface pass, then the normal pass over the finished height buffer (in-order queue). */
static HfrStatus launch(HfrClContext *ctx, const HfrGenDevice *dev, const HfrGenParams *p,
                        const size_t *local, cl_mem bufs[3], HfrError *err)
{
    if (set_args(dev->surface, "hfr_gen_surface", p, bufs[0], bufs[1], err) ||
        enqueue(ctx->queue, dev->surface, "hfr_gen_surface", p->size, local, err) ||
        set_args(dev->normal, "hfr_gen_normal", p, bufs[0], bufs[2], err) ||
        enqueue(ctx->queue, dev->normal, "hfr_gen_normal", p->size, local, err))
        return err->status;
    return HFR_OK;
}

HfrStatus hfr_gen_device_run(HfrClContext *ctx, const HfrGenDevice *dev, const HfrGenParams *p,
                             const size_t *local, HfrGenMaps *maps, HfrError *err)
{
    memset(maps, 0, sizeof *maps);
    size_t n = (size_t)p->size * (size_t)p->size;
    cl_mem bufs[3] = {NULL, NULL, NULL};
    if (alloc_maps(p->size, maps, err) != HFR_OK)
        return err->status;
    if (hfr_cl_launch_buffer(ctx->context, CL_MEM_READ_WRITE, n * sizeof(float), NULL, "gen height", &bufs[0], err) ||
        hfr_cl_launch_buffer(ctx->context, CL_MEM_WRITE_ONLY, 4 * n * sizeof(float), NULL, "gen albedo", &bufs[1], err) ||
        hfr_cl_launch_buffer(ctx->context, CL_MEM_WRITE_ONLY, 4 * n * sizeof(float), NULL, "gen normal", &bufs[2], err) ||
        launch(ctx, dev, p, local, bufs, err) ||
        read_buffer(ctx->queue, bufs[0], n * sizeof(float), maps->height, err) ||
        read_buffer(ctx->queue, bufs[1], 4 * n * sizeof(float), maps->albedo, err))
        goto cleanup;
    read_buffer(ctx->queue, bufs[2], 4 * n * sizeof(float), maps->normal, err);
cleanup:
    for (int k = 2; k >= 0; k--)
        if (bufs[k])
            clReleaseMemObject(bufs[k]);
    if (err->status != HFR_OK)
        hfr_gen_device_free_maps(maps);
    return err->status;
}
