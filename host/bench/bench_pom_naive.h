/* The naive OpenCL baseline of pom + secant (kernels/baseline/pom_naive.cl): the textbook loop,
 * one work-item per pixel, on the scene's height map. Opened once per bench case (textures
 * loaded and uploaded, program built), then timed frame after frame by kernel events. */
#ifndef HFR_BENCH_POM_NAIVE_H
#define HFR_BENCH_POM_NAIVE_H

#include "cl/cl_runtime.h"
#include "base/error.h"
#include "render/render_params.h"
#include "scene/scene.h"
#include "shared/hfr_types.h"

typedef struct HfrPomNaive {
    HfrRenderParams params;
    cl_program program;
    cl_kernel kernel;
    cl_mem height, hits;
    int width, height_px;
} HfrPomNaive;

/* The scene must be pom with secant refinement of one estimate (what the kernel computes);
 * anything else is HFR_ERR_INPUT naming the technique. */
HfrStatus hfr_pom_naive_open(HfrClContext *ctx, const HfrScene *scene, HfrPomNaive *pn,
                             HfrError *err);
/* One frame: the kernel's time from its profiling event into *kernel_ms; hits (width x height
 * records, may be NULL) receive the hit buffer. */
HfrStatus hfr_pom_naive_run(HfrClContext *ctx, HfrPomNaive *pn, double *kernel_ms, HfrHit *hits,
                            HfrError *err);
void hfr_pom_naive_close(HfrPomNaive *pn);

#endif
