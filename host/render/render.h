/* One frame on an OpenCL device: textures and parameters to the device, then base frames,
 * the technique's march (or the tessellation path) and shading, and the read-back. The frame
 * is dispatched in tiles so long renders report progress. */
#ifndef HFR_RENDER_H
#define HFR_RENDER_H

#include "cl/cl_runtime.h"
#include "render/frame.h"
#include "scene/scene.h"

#define HFR_RENDER_DEFAULT_TILE 256
/* A CPU device's tiles: whole rows, at least this many pixels (a 1080p frame is one). */
#define HFR_RENDER_CPU_STRIP_PIXELS (1 << 22)

/* The tiles a frame of the given width is dispatched in, extent = {columns, rows}: tile_size
 * squared when tile_size > 0; on a GPU HFR_RENDER_DEFAULT_TILE squared (short launches); on a
 * CPU device whole-row strips of HFR_RENDER_CPU_STRIP_PIXELS, so that PoCL's threads meet once
 * a frame rather than once per small tile (bench/simd_notes.md, "Launch size"). A frame renders
 * in these fixed strips only with HFR_CPU_STRIP_SECONDS=0: by default its strips are sized by
 * its pace to ~0.5 s each (cpu_strips.h). */
void hfr_render_tile_extent(cl_device_type type, int width, int tile_size, size_t extent[2]);

/* The check hfr_render_frame makes first (frame_budget.h, with the device's kernel variant): for
 * a command that must know before it writes anything that a frame of this scene fits. */
HfrStatus hfr_render_check_budget(const HfrClContext *ctx, const HfrScene *scene,
                                  const HfrRenderOptions *opt, HfrError *err);

/* Renders the scene into frame (frame.h): textures and derived maps to the device, then the
 * stages tile by tile and the read-back. */
HfrStatus hfr_render_frame(HfrClContext *ctx, const HfrScene *scene, const HfrRenderOptions *opt,
                           HfrFrame *frame, HfrError *err);
#endif
