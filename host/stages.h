/* One launcher per kernel stage: sets the stage's arguments and enqueues it over a tile. */
#ifndef HFR_STAGES_H
#define HFR_STAGES_H

#include <CL/cl.h>

#include "error.h"
#include "render_params.h"

typedef struct HfrFrameBuffers {
    cl_mem hits, rgba;
    cl_mem height, albedo, normal;
    cl_mem pyramid; /* the height map's max-mipmap (exact) */
} HfrFrameBuffers;

HfrStatus hfr_stage_primary_enqueue(cl_command_queue queue, cl_kernel kernel,
                                    const HfrRenderParams *p, const HfrFrameBuffers *b,
                                    const size_t origin[2], const size_t size[2], cl_event *event,
                                    HfrError *err);
/* Only for techniques with relief (parallax and on); flat and normal keep the base hit. */
HfrStatus hfr_stage_march_enqueue(cl_command_queue queue, cl_kernel kernel,
                                  const HfrRenderParams *p, const HfrFrameBuffers *b,
                                  const size_t origin[2], const size_t size[2], cl_event *event,
                                  HfrError *err);
HfrStatus hfr_stage_shade_enqueue(cl_command_queue queue, cl_kernel kernel,
                                  const HfrRenderParams *p, const HfrFrameBuffers *b,
                                  const size_t origin[2], const size_t size[2], cl_event *event,
                                  HfrError *err);

#endif
