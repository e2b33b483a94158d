/* The tessellation path's program, its buffers, and one launcher per stage (tessellate,
 * raster, resolve), used by tess_render.c and by the OpenCL tests that drive a stage alone. */
#ifndef HFR_TESS_STAGES_H
#define HFR_TESS_STAGES_H

#include <CL/cl.h>

#include "cl/cl_runtime.h"
#include "base/error.h"
#include "render/render_params.h"
#include "shared/hfr_tess_types.h"

typedef struct HfrTessKernels {
    cl_program program;
    cl_kernel vertices, indices;                        /* tessellate.cl */
    cl_kernel triangles, bin_count, bin_fill, tiles;    /* raster.cl */
    cl_kernel clear, resolve, count, fetches;           /* resolve.cl */
} HfrTessKernels;

/* Work sizes: local = 0 lets the driver choose; tests set it to prove determinism. */
typedef struct HfrTessLaunch {
    cl_command_queue queue;
    size_t local;       /* 1-D kernels' local size */
    size_t local_2d[2]; /* per-pixel kernels' local size, {0, 0}: the driver's */
    double *ms;         /* kernel milliseconds are added here (may be NULL) */
} HfrTessLaunch;

/* The rasterizer's device state; queue, bins and tile tables are sized by hfr_stage_raster_alloc. */
typedef struct HfrRasterBuffers {
    cl_mem vis;                /* ulong per pixel */
    cl_mem queue, queued;      /* large triangles (HfrRasterTri) and their count */
    cl_mem tile_counts, tile_offsets, tile_fill;
    cl_mem bins;
    size_t bins_capacity;      /* entries of bins */
    HfrRasterParams params;
} HfrRasterBuffers;

/* Fails with a clear message when the device lacks 64-bit atomics (atom_min on ulong). */
HfrStatus hfr_tess_kernels_check_device(const HfrClDevice *device, HfrError *err);
HfrStatus hfr_tess_kernels_create(HfrClContext *ctx, int use_cache, HfrTessKernels *k,
                                  double *build_seconds, HfrError *err);
void hfr_tess_kernels_release(HfrTessKernels *k);

typedef struct HfrTessArg {
    size_t size;
    const void *value;
} HfrTessArg;

HfrStatus hfr_tess_launch_args(cl_kernel kernel, const char *name, const HfrTessArg *args, int n,
                               HfrError *err);
HfrStatus hfr_tess_launch_1d(const HfrTessLaunch *l, cl_kernel kernel, const char *name, size_t n,
                             HfrError *err);
HfrStatus hfr_tess_launch_2d(const HfrTessLaunch *l, cl_kernel kernel, const char *name, int w, int h,
                             HfrError *err);

/* Vertices and chunk-local indices of one chunk. */
HfrStatus hfr_stage_tessellate_enqueue(const HfrTessLaunch *l, const HfrTessKernels *k,
                                       const HfrRenderParams *p, const HfrTessChunk *chunk,
                                       cl_mem patches, cl_mem height, cl_mem vertices, cl_mem indices,
                                       HfrError *err);

/* small_pixels: bounding boxes up to this many pixels are scanned at once, larger ones binned
 * (<= 0: HFR_RASTER_SMALL_PIXELS); queue_capacity 0: the default. */
HfrStatus hfr_stage_raster_alloc(cl_context context, int width, int height, int small_pixels,
                                 cl_uint queue_capacity, HfrRasterBuffers *rb, HfrError *err);
void hfr_stage_raster_release(HfrRasterBuffers *rb);
/* Rasterizes triangle_count triangles (ids first_id + i) into rb->vis: scan, then bin and walk
 * tiles for the large ones. */
HfrStatus hfr_stage_raster_enqueue(const HfrTessLaunch *l, const HfrTessKernels *k, cl_context context,
                                   const HfrCameraParams *cam, cl_uint triangle_count, cl_uint first_id,
                                   cl_mem vertices, cl_mem indices, HfrRasterBuffers *rb, HfrError *err);

/* Every pixel a miss, the visibility buffer empty. */
HfrStatus hfr_stage_resolve_clear(const HfrTessLaunch *l, const HfrTessKernels *k,
                                  const HfrCameraParams *cam, cl_mem hits, cl_mem vis, HfrError *err);
/* Hits for the pixels won by this chunk's triangles. */
HfrStatus hfr_stage_resolve_enqueue(const HfrTessLaunch *l, const HfrTessKernels *k,
                                    const HfrCameraParams *cam, const HfrTessChunk *chunk, cl_mem vis,
                                    cl_mem vertices, cl_mem indices, cl_mem hits, HfrError *err);
/* Counts covered pixels and gives each the share ceil(total_fetches / covered). */
HfrStatus hfr_stage_resolve_fetches(const HfrTessLaunch *l, const HfrTessKernels *k, cl_context context,
                                    const HfrCameraParams *cam, cl_mem vis, cl_mem hits,
                                    double total_fetches, cl_uint *covered, HfrError *err);

#endif
