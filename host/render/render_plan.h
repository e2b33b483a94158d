/* What a render will do, for --verbose before the work starts: the frame, how it is launched
 * (a CPU device's strips, a GPU's tiles, the native loops) and the memory the budget estimates
 * (frame_budget.h). The tessellation's dicing follows from inside the render (tess_render.c). */
#ifndef HFR_RENDER_PLAN_H
#define HFR_RENDER_PLAN_H

#include <stddef.h>

#include "cl/cl_runtime.h"
#include "render/frame.h"
#include "scene/scene.h"

/* device NULL: --device host (the native C renderer). One line, no newline, into out. */
HfrStatus hfr_render_plan_describe(const HfrScene *scene, const HfrClDevice *device,
                                   const HfrRenderOptions *opt, char *out, size_t size,
                                   HfrError *err);

#endif
