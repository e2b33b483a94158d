/* The native renderer: the shared pixel code of kernels/shared/hfr_pixel.h compiled as host C
 * and run on every core with OpenMP. It renders with `--device host` when no OpenCL device
 * exists, and is the bench's same-algorithm reference. */
#ifndef HFR_NATIVE_RENDER_H
#define HFR_NATIVE_RENDER_H

#include "cl/cl_runtime.h"
#include "render/render.h"
#include "scene/scene.h"

/* The selector that picks this renderer: --device host / HFR_DEVICE=host. */
int hfr_native_render_selected(const char *selector);
/* A device record describing the host (for --verbose and the EXR header). */
void hfr_native_render_describe(HfrClDevice *device);
/* Same outputs as hfr_render_frame; primary_ms/march_ms/shade_ms are wall times of each loop.
 * Of opt: no_cache (derived maps built, the disk cache left alone) and the budget's fields
 * (memory_cap, held_bytes: frame_budget.h, checked before anything is decoded). */
HfrStatus hfr_native_render_frame(const HfrScene *scene, const HfrRenderOptions *opt,
                                  HfrFrame *frame, HfrError *err);
/* The same with the loops compiled for instruction set isa (native_isa.h: "x86-64", the
 * portable copy; "auto", the newest this CPU runs; NULL: $HFR_NATIVE_ISA, else auto). */
HfrStatus hfr_native_render_frame_isa(const HfrScene *scene, const HfrRenderOptions *opt,
                                      const char *isa, HfrFrame *frame, HfrError *err);

#endif
