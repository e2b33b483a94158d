/* The scene's textures as float buffers ready for upload: height 1 channel clamped to [0, 1],
 * albedo and normal maps 4 channels, and the height map's max-mipmap. Absent maps become a
 * 1x1 placeholder. */
#ifndef HFR_TEXTURES_H
#define HFR_TEXTURES_H

#include "height_pyramid.h"
#include "image_io.h"
#include "scene.h"

typedef struct HfrTextures {
    HfrImage height, albedo, normal;
    int has_height, has_albedo, has_normal;
    HfrHeightPyramid pyramid; /* max-mipmap of the height map, for the exact intersector */
} HfrTextures;

HfrStatus hfr_textures_load(const HfrScene *scene, HfrTextures *tex, HfrError *err);
void hfr_textures_free(HfrTextures *tex);
/* Bytes of the three maps as loaded (floats, 1 or 4 channels) and of what is derived from them
 * (the max-mipmap): a frame holds both on the device. From the sizes, which a free clears:
 * call them on the loaded maps, or on a copy of the struct made before the free. */
unsigned long long hfr_textures_map_bytes(const HfrTextures *tex);
unsigned long long hfr_textures_derived_bytes(const HfrTextures *tex);

#endif
