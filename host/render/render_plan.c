#include "render/render_plan.h"

#include <stdio.h>

#include "cl/kernel_variant.h"
#include "render/cpu_strips.h"
#include "render/frame_budget.h"
#include "render/render.h"

static HfrStatus launches(const HfrClDevice *device, int width, int height, int tile_size,
                          char *out, size_t size, HfrError *err)
{
    if (!device) {
        snprintf(out, size, "native C loops, one pass");
        return HFR_OK;
    }
    size_t tile[2];
    hfr_render_tile_extent(device->type, width, tile_size, tile);
    double target;
    if (hfr_cpu_strips_target(&target, err))
        return err->status;
    if (tile_size <= 0 && (device->type & CL_DEVICE_TYPE_CPU) && target > 0)
        snprintf(out, size, "whole-row strips of %d px, first %d rows, then sized to ~%.2g s each",
                 width, (height + HFR_CPU_STRIP_FIRST_FRACTION - 1) / HFR_CPU_STRIP_FIRST_FRACTION,
                 target);
    else {
        size_t across = ((size_t)width + tile[0] - 1) / tile[0];
        size_t down = ((size_t)height + tile[1] - 1) / tile[1];
        snprintf(out, size, "%zu launch(es) of %zux%zu px", across * down, tile[0], tile[1]);
    }
    return HFR_OK;
}

HfrStatus hfr_render_plan_describe(const HfrScene *scene, const HfrClDevice *device,
                                   const HfrRenderOptions *opt, char *out, size_t size,
                                   HfrError *err)
{
    HfrKernelVariant variant = HFR_KERNEL_VARIANT_SIMD;
    if (device && hfr_kernel_variant_choose(device->type, &variant, err))
        return err->status;
    HfrFrameBudget b;
    if (hfr_frame_budget_estimate(scene, device, device && variant != HFR_KERNEL_VARIANT_SIMD,
                                  opt, &b, err))
        return err->status;
    char how[160];
    if (launches(device, scene->camera.width, scene->camera.height, opt->tile_size, how, sizeof how,
                 err))
        return err->status;
    snprintf(out, size, "plan: %dx%d %s, %s; memory estimated %.1f MB host, %.1f MB device",
             scene->camera.width, scene->camera.height, scene->technique.name, how,
             (double)b.host / 1e6, (double)b.device / 1e6);
    return HFR_OK;
}
