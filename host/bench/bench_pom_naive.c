#include "bench/bench_pom_naive.h"

#include <stdio.h>
#include <string.h>

#include "cl/cl_build.h"
#include "cl/cl_errors.h"
#include "cl/cl_launch.h"
#include "render/textures.h"

static HfrStatus check_technique(const HfrScene *scene, HfrError *err)
{
    if (scene->technique.id != HFR_TECHNIQUE_POM || scene->technique.refine_kind != HFR_REFINE_SECANT ||
        scene->technique.refine_steps != 1)
        return hfr_error_set(err, HFR_ERR_INPUT, "%s: the naive pom baseline computes pom with "
                             "secant:1 only, not technique %s", scene->path, scene->technique.name);
    return HFR_OK;
}

/* The height map as a read-only device buffer (copied: the host image is freed after). */
static HfrStatus upload_height(HfrClContext *ctx, const HfrScene *scene, HfrPomNaive *pn, HfrError *err)
{
    HfrTextures tex;
    if (hfr_textures_load_images(scene, &tex, err) != HFR_OK)
        return err->status;
    hfr_render_params_make(scene, &tex, &pn->params);
    size_t bytes = (size_t)tex.height.width * (size_t)tex.height.height * sizeof(float);
    hfr_cl_launch_buffer(ctx->context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, bytes,
                         tex.height.pixels, "naive pom height map", &pn->height, err);
    hfr_textures_free(&tex);
    return err->status;
}

HfrStatus hfr_pom_naive_open(HfrClContext *ctx, const HfrScene *scene, HfrPomNaive *pn, HfrError *err)
{
    static const char *const files[] = {"baseline/pom_naive.cl"};
    memset(pn, 0, sizeof *pn);
    pn->width = scene->camera.width;
    pn->height_px = scene->camera.height;
    HfrBuildInfo info;
    size_t hit_bytes = (size_t)pn->width * (size_t)pn->height_px * sizeof(HfrHit);
    if (check_technique(scene, err) || upload_height(ctx, scene, pn, err) ||
        hfr_cl_launch_buffer(ctx->context, CL_MEM_WRITE_ONLY, hit_bytes, NULL, "naive pom hits",
                             &pn->hits, err) ||
        hfr_cl_build_program(ctx, files, 1, NULL, 1, &pn->program, &info, err) ||
        hfr_cl_build_kernel(pn->program, "hfr_pom_naive", &pn->kernel, err))
        hfr_pom_naive_close(pn);
    return err->status;
}

static HfrStatus set_args(HfrPomNaive *pn, HfrError *err)
{
    const char *name = "hfr_pom_naive";
    const HfrRenderParams *p = &pn->params;
    if (hfr_cl_launch_arg(pn->kernel, name, 0, sizeof p->camera, &p->camera, err) ||
        hfr_cl_launch_arg(pn->kernel, name, 1, sizeof p->surface, &p->surface, err) ||
        hfr_cl_launch_arg(pn->kernel, name, 2, sizeof p->material, &p->material, err) ||
        hfr_cl_launch_arg(pn->kernel, name, 3, sizeof p->technique, &p->technique, err) ||
        hfr_cl_launch_arg(pn->kernel, name, 4, sizeof(cl_mem), &pn->height, err) ||
        hfr_cl_launch_arg(pn->kernel, name, 5, sizeof(cl_mem), &pn->hits, err))
        return err->status;
    return HFR_OK;
}

HfrStatus hfr_pom_naive_run(HfrClContext *ctx, HfrPomNaive *pn, double *kernel_ms, HfrHit *hits,
                            HfrError *err)
{
    /* one launch over the whole frame, the driver choosing the work-group: the textbook way */
    size_t origin[2] = {0, 0}, size[2] = {(size_t)pn->width, (size_t)pn->height_px};
    cl_event ev = NULL;
    if (set_args(pn, err) ||
        hfr_cl_launch_2d(ctx->queue, pn->kernel, "hfr_pom_naive", origin, size, &ev, err))
        return err->status;
    cl_int rc = clWaitForEvents(1, &ev);
    *kernel_ms = rc == CL_SUCCESS ? hfr_cl_launch_event_ms(ev) : 0.0;
    clReleaseEvent(ev);
    if (rc != CL_SUCCESS)
        return hfr_cl_errors_fail(err, "clWaitForEvents(hfr_pom_naive)", rc);
    if (!hits)
        return HFR_OK;
    rc = clEnqueueReadBuffer(ctx->queue, pn->hits, CL_TRUE, 0,
                             (size_t)pn->width * (size_t)pn->height_px * sizeof(HfrHit), hits, 0, NULL, NULL);
    return rc == CL_SUCCESS ? HFR_OK : hfr_cl_errors_fail(err, "clEnqueueReadBuffer(naive pom hits)", rc);
}

void hfr_pom_naive_close(HfrPomNaive *pn)
{
    if (pn->kernel)
        clReleaseKernel(pn->kernel);
    if (pn->program)
        clReleaseProgram(pn->program);
    if (pn->hits)
        clReleaseMemObject(pn->hits);
    if (pn->height)
        clReleaseMemObject(pn->height);
    memset(pn, 0, sizeof *pn);
}
