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

void hfr_render_params_make(const HfrScene *scene, const HfrTextures *tex, HfrRenderParams *p);

#endif
