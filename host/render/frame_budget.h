/* The memory a frame will take, estimated from the scene and the textures' headers before
 * anything is decoded or allocated, and checked against the budget of the device and of the
 * host (docs/decisions.md, "Memory budget"). A texture within the size limit (image_io.h) can
 * still be a decompression bomb: a 249 KB PNG declaring 16000² took 3.75 GB once decoded, so
 * its cost is judged from what it declares. Every renderer and command goes through here:
 * render, compare, grid and bench, on an OpenCL device or --device host. */
#ifndef HFR_FRAME_BUDGET_H
#define HFR_FRAME_BUDGET_H

#include "cl/cl_runtime.h"
#include "io/image_io.h"
#include "render/frame.h"
#include "scene/scene.h"

/* One texture as the frame holds it: declared (header), decoded as stored, as held. */
typedef struct HfrBudgetMap {
    const char *field, *path; /* "material.albedo", the file ("" when absent) */
    HfrImageInfo info;        /* the header's; a 1x1 placeholder when absent */
    int channels;             /* as held: 1 (height) or 4 */
    unsigned long long decoded; /* floats of the channels as stored */
    unsigned long long samples; /* the stored samples while they decode (the decoder's and hfr's) */
    unsigned long long held;    /* floats of the channels as held */
    unsigned long long derived; /* the derived maps the frame makes of it (the max-mipmap) */
} HfrBudgetMap;

typedef struct HfrFrameBudget {
    HfrBudgetMap maps[3];             /* height, albedo, normal: the order they decode in */
    int width, height;                /* the image's pixels: the crop's, else the scene's */
    unsigned long long frame_host;    /* the frame's own arrays: hits and colour */
    unsigned long long frame_device;  /* buffers only the device has: base frames, visibility */
    unsigned long long largest_frame_buffer;
    unsigned long long held;          /* what the command holds beside the frame (opt->held_bytes) */
    const char *held_what;
    unsigned long long host, device;  /* the peaks: host memory, device memory (0: no device) */
    unsigned long long host_cap, device_cap; /* the budgets they were checked against */
} HfrFrameBudget;

/* The estimate: device NULL for --device host; base_frames where the per-pixel kernels read a
 * base-frame buffer. Fails only where a texture's header cannot be read (the loader's line). */
HfrStatus hfr_frame_budget_estimate(const HfrScene *scene, const HfrClDevice *device,
                                    int base_frames, const HfrRenderOptions *opt,
                                    HfrFrameBudget *b, HfrError *err);

/* The estimate, then the check: the device's need against --memory-cap, else the device's
 * memory (half of it on a CPU device), each buffer against its largest allocation, and the
 * host's peak against --memory-cap, else the host's available memory (host_memory.h). One
 * line, exit 2, naming what is too big: a texture with its declared size, the frame, or what
 * the command holds, with the MiB needed and the budget. The estimate and the caps into *out
 * (may be NULL). */
HfrStatus hfr_frame_budget_check(const HfrScene *scene, const HfrClDevice *device,
                                 int base_frames, const HfrRenderOptions *opt,
                                 HfrFrameBudget *out, HfrError *err);

/* --memory-cap's value for every command: MiB in [1, 1048576], into bytes. */
HfrStatus hfr_frame_budget_parse_cap(const char *value, unsigned long long *bytes, HfrError *err);

#endif
