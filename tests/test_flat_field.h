/* A flat height field at one elevation, for tests whose answer is then closed-form: every
 * primary ray's hit is where it meets that plane of the relief, worked out here in double
 * from the camera and the quad alone (tests/opencl/test_pom_naive.c, test_bench_embree.c). */
#ifndef HFR_TEST_FLAT_FIELD_H
#define HFR_TEST_FLAT_FIELD_H

#include <stdio.h>

#include "io/image_io.h"
#include "render/render_params.h"
#include "render/textures.h"

#define TEST_FLAT_FIELD_ELEVATION 0.6 /* 39321 / 65535 exactly in a 16-bit PNG */

/* Writes dir/flat.png, 8x8 texels at the elevation; its path into png. 1 on success. */
static inline int test_flat_field_png(const char *dir, char *png, size_t size)
{
    float texels[8 * 8];
    for (int i = 0; i < 64; i++)
        texels[i] = (float)TEST_FLAT_FIELD_ELEVATION;
    HfrImage img = {8, 8, 1, texels};
    HfrError err = {0};
    snprintf(png, size, "%s/flat.png", dir);
    return hfr_image_write_png(png, &img, 16, 0, &err) == HFR_OK;
}

/* The scene's kernel parameters (camera, quad, depth scale). 1 on success. */
static inline int test_flat_field_params(const HfrScene *s, HfrRenderParams *p)
{
    HfrTextures tex;
    HfrError err = {0};
    if (hfr_textures_load_images(s, &tex, &err) != HFR_OK)
        return 0;
    hfr_render_params_make(s, &tex, p);
    hfr_textures_free(&tex);
    return 1;
}

/* Camera-space depth, u and v where pixel (x, y)'s ray meets the plane at elevation e. */
static inline void test_flat_field_hit(const HfrRenderParams *p, int x, int y, double e, double out[3])
{
    const HfrCameraParams *c = &p->camera;
    const HfrSurfaceParams *q = &p->surface;
    double sx = 2.0 * (x + 0.5) / c->width - 1.0, sy = 1.0 - 2.0 * (y + 0.5) / c->height;
    double dir[3] = {c->forward.x + sx * c->right.x + sy * c->up.x,
                     c->forward.y + sx * c->right.y + sy * c->up.y,
                     c->forward.z + sx * c->right.z + sy * c->up.z};
    double lift = (e - p->technique.reference_plane) * p->material.depth_scale;
    double n[3] = {q->normal.x, q->normal.y, q->normal.z};
    double o[3] = {q->center.x + lift * n[0] - c->position.x, q->center.y + lift * n[1] - c->position.y,
                   q->center.z + lift * n[2] - c->position.z};
    double t = (o[0] * n[0] + o[1] * n[1] + o[2] * n[2]) / (dir[0] * n[0] + dir[1] * n[1] + dir[2] * n[2]);
    double rel[3];
    for (int k = 0; k < 3; k++)
        rel[k] = (k == 0 ? c->position.x : k == 1 ? c->position.y : c->position.z) + t * dir[k] -
                 (k == 0 ? q->center.x : k == 1 ? q->center.y : q->center.z);
    out[0] = t;
    out[1] = ((rel[0] * q->tangent.x + rel[1] * q->tangent.y + rel[2] * q->tangent.z) / q->size_tiling.x + 0.5) *
             q->size_tiling.z;
    out[2] = ((rel[0] * q->bitangent.x + rel[1] * q->bitangent.y + rel[2] * q->bitangent.z) / q->size_tiling.y + 0.5) *
             q->size_tiling.w;
}

#endif
