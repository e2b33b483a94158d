/* One frame: textures and parameters to the device, primary rays, shading, read-back.
 * The frame is dispatched in tiles so long renders report progress. */
#ifndef HFR_RENDER_H
#define HFR_RENDER_H

#include "cl_runtime.h"
#include "scene.h"
#include "shared/hfr_types.h"

typedef struct HfrRenderOptions {
    int no_cache;  /* 1: build kernels from source, leave the cache alone */
    int quiet;     /* errors only */
    int force_progress;
    int tile_size; /* pixels per tile side; 0: HFR_RENDER_DEFAULT_TILE */
    unsigned long long memory_cap; /* device bytes a frame may use; 0: the device's global memory */
} HfrRenderOptions;

#define HFR_RENDER_DEFAULT_TILE 256

/* What the tessellation technique made (docs/tessellation.md); zero for the other techniques. */
typedef struct HfrTessStats {
    int patches, culled, chunks;       /* patches kept, culled by the frustum; passes under the cap */
    unsigned long long vertices, triangles; /* micro-geometry over the frame */
    unsigned long long bytes;          /* the most vertex + index bytes held at once */
    unsigned covered;                  /* pixels the surface covers */
    double tessellate_ms, raster_ms, resolve_ms;
} HfrTessStats;

typedef struct HfrFrame {
    int width, height;
    float *rgba;  /* linear RGBA, 4 floats a pixel, rows top to bottom */
    HfrHit *hits; /* the hit buffer */
    double seconds;      /* wall time from texture load to read-back */
    double build_seconds;
    int build_from_cache;
    int textures_kept; /* the textures were the context's, kept from an earlier frame */
    double primary_ms, march_ms, shade_ms; /* summed kernel times from profiling events */
    unsigned long long device_bytes; /* the frame's device buffers: textures, pyramid, hits, colour */
    HfrTessStats tess;
} HfrFrame;

HfrStatus hfr_render_frame(HfrClContext *ctx, const HfrScene *scene, const HfrRenderOptions *opt,
                           HfrFrame *frame, HfrError *err);
void hfr_render_frame_free(HfrFrame *frame);
/* Frees the hit buffer now, its memory back to the system (not to the frame pool): for a
 * one-frame command whose outputs from here on need only the colour. */
void hfr_render_frame_drop_hits(HfrFrame *frame);

#endif
