/* Writes a finished frame: a PNG preview (sRGB) and the full EXR with AOVs and metadata. */
#ifndef HFR_RENDER_OUTPUT_H
#define HFR_RENDER_OUTPUT_H

#include "cl/cl_runtime.h"
#include "render/render.h"
#include "scene/scene.h"

typedef struct HfrOutputMeta {
    const char *command_line;
    const HfrClDevice *device;
} HfrOutputMeta;

/* The preview in the format path's extension names (.png, .jpg, .tif), 8 or 16 bits: the
 * linear colour times 2^output->exposure, through output->tonemap, then sRGB. */
HfrStatus hfr_render_output_image(const char *path, const HfrFrame *frame, int bits,
                                  const HfrSceneOutput *output, HfrError *err);
/* Channels R G B A Z uv.U uv.V height.Y fetches.Y; Z is +inf where the ray misses. */
HfrStatus hfr_render_output_exr(const char *path, const HfrFrame *frame, const HfrScene *scene,
                                const HfrOutputMeta *meta, HfrError *err);

#endif
