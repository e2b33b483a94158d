/* Scene (host structs) to the plain kernel parameter structs of kernels/shared/hfr_types.h. */
#ifndef HFR_RENDER_PARAMS_H
#define HFR_RENDER_PARAMS_H

#include "scene/scene.h"
#include "shared/hfr_pyramid.h"
#include "shared/hfr_types.h"
#include "render/textures.h"

typedef struct HfrRenderParams {
    HfrCameraParams camera;
    HfrSurfaceParams surface;
    HfrMaterialParams material;
    HfrLightParams light;
    HfrTechniqueParams technique;
    HfrPyramidParams pyramid;
    hfr_float4 background;
} HfrRenderParams;

/* The camera spans the scene's whole frame, its image all of it. */
void hfr_render_params_make(const HfrScene *scene, const HfrTextures *tex, HfrRenderParams *p);
/* Narrows the camera's image to a window of its frame (--crop): width x height pixels from
 * frame pixel (origin_x, origin_y). The rays stay the frame's. */
void hfr_render_params_window(HfrRenderParams *p, int origin_x, int origin_y, int width, int height);

#endif
