/* What the SIMD parity tests (test_march_simd.c, test_shade_simd.c) share: the quad and camera
 * they look at, and the height pattern — smooth waves plus a checker step, both the
 * refinements' easy and hard cases. Each test adds its own technique, light and maps. */
#ifndef HFR_SIMD_TEST_SCENE_H
#define HFR_SIMD_TEST_SCENE_H

#include <math.h>
#include <string.h>

#include "scene/scene.h"

/* A 2x2 quad tiled twice, y up, seen from (0.3, cam_y, cam_z) toward the origin. */
static inline void simd_test_scene(HfrScene *s, int width, int height, float cam_y, float cam_z,
                                   int address, int convention)
{
    memset(s, 0, sizeof *s);
    float pos[3] = {0.3f, cam_y, cam_z}, up[3] = {0, 1, 0};
    memcpy(s->camera.position, pos, sizeof pos);
    memcpy(s->camera.up, up, sizeof up);
    s->camera.fov_y_deg = 50.0f;
    s->camera.width = width;
    s->camera.height = height;
    s->surface.size[0] = s->surface.size[1] = 2.0f;
    s->surface.normal[1] = 1.0f;
    s->surface.tangent[0] = 1.0f;
    s->surface.uv_tiling[0] = s->surface.uv_tiling[1] = 2.0f;
    s->surface.address = address;
    s->material.depth_scale = 0.15f;
    s->material.convention = convention;
}

/* Texel (i, j) of a w x h height map. */
static inline float simd_test_height(int i, int j, int w, int h)
{
    return (float)(0.45 + 0.2 * sin(2 * M_PI * i / w) * cos(4 * M_PI * j / h) +
                   ((i / 8 + j / 8) % 2 ? 0.3 : 0.0));
}

#endif
