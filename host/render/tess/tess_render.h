/* The tessellation technique's frame: the whole hit buffer from tessellate -> raster -> resolve,
 * chunk by chunk under the memory cap; render.c then shades it like any other technique's. */
#ifndef HFR_TESS_RENDER_H
#define HFR_TESS_RENDER_H

#include "cl/cl_runtime.h"
#include "render/frame.h"
#include "render/render_params.h"
#include "render/stages.h"

HfrStatus hfr_tess_render_hits(HfrClContext *ctx, const HfrScene *scene, const HfrRenderParams *p,
                               const HfrFrameBuffers *b, const HfrRenderOptions *opt, HfrFrame *frame,
                               HfrError *err);

#endif
