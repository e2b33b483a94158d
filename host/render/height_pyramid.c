/* Max-mipmap construction (Tevs, Ihrke & Seidel 2008, sec. 3), on the host. */
#include "render/height_pyramid.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shared/hfr_sample.h"
#include "shared/hfr_shading.h"

static HfrStatus check_args(const float *texels, int width, int height, int address,
                            int convention, HfrError *err)
{
    if (!texels)
        return hfr_error_set(err, HFR_ERR_INPUT, "height pyramid: no height texels");
    if (width < 1 || height < 1 || width > HFR_PYRAMID_MAX_SIZE || height > HFR_PYRAMID_MAX_SIZE)
        return hfr_error_set(err, HFR_ERR_INPUT,
                             "height pyramid: height map is %dx%d; sides must be 1..%d", width,
                             height, HFR_PYRAMID_MAX_SIZE);
    if (address != HFR_ADDRESS_WRAP_MODE && address != HFR_ADDRESS_CLAMP_MODE)
        return hfr_error_set(err, HFR_ERR_INPUT, "height pyramid: unknown address mode %d",
                             address);
    if (convention != HFR_CONVENTION_HEIGHT && convention != HFR_CONVENTION_DEPTH)
        return hfr_error_set(err, HFR_ERR_INPUT, "height pyramid: unknown height convention %d",
                             convention);
    for (long n = 0; n < (long)width * height; n++)
        if (!isfinite(texels[n]))
            return hfr_error_set(err, HFR_ERR_INPUT,
                                 "height pyramid: texel (%ld, %ld) is not finite", n % width,
                                 n / width);
    return HFR_OK;
}

static float elevation_at(const float *texels, int w, int h, int i, int j, int address,
                          int convention)
{
    int x = hfr_texel_index(i, w, address), y = hfr_texel_index(j, h, address);
    return hfr_elevation(texels[(long)y * w + x], convention);
}

/* Level 0: one value per cell, the max of its 4 corners (a bilinear patch is a convex
 * combination of its corners, so it never rises above the largest). */
static void build_cells(const float *texels, int w, int h, int address, int convention,
                        float *out)
{
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++) {
            float m = elevation_at(texels, w, h, i, j, address, convention);
            m = fmaxf(m, elevation_at(texels, w, h, i + 1, j, address, convention));
            m = fmaxf(m, elevation_at(texels, w, h, i, j + 1, address, convention));
            m = fmaxf(m, elevation_at(texels, w, h, i + 1, j + 1, address, convention));
            out[(long)j * w + i] = m;
        }
}

/* Level k+1 from level k: max over the (up to) 2 x 2 children; odd sizes have a last row or
 * column with a single child. */
static void build_level(const HfrPyramidParams *pp, int k, float *values)
{
    const float *src = values + pp->offset[k];
    float *dst = values + pp->offset[k + 1];
    int sw = pp->width[k], sh = pp->height[k];
    for (int y = 0; y < pp->height[k + 1]; y++)
        for (int x = 0; x < pp->width[k + 1]; x++) {
            int x0 = 2 * x, y0 = 2 * y;
            int x1 = x0 + 1 < sw ? x0 + 1 : x0, y1 = y0 + 1 < sh ? y0 + 1 : y0;
            float m = fmaxf(fmaxf(src[y0 * sw + x0], src[y0 * sw + x1]),
                            fmaxf(src[y1 * sw + x0], src[y1 * sw + x1]));
            dst[y * pp->width[k + 1] + x] = m;
        }
}

/* All levels into values, the arguments already checked and pp laid out for them. */
static void build_all(const float *texels, int width, int height, int address, int convention,
                      const HfrPyramidParams *pp, float *values)
{
    build_cells(texels, width, height, address, convention, values);
    for (int k = 0; k + 1 < pp->level_count; k++)
        build_level(pp, k, values);
}

HfrStatus hfr_height_pyramid_fill(const float *texels, int width, int height, int address,
                                  int convention, float *values, HfrError *err)
{
    HfrStatus st = check_args(texels, width, height, address, convention, err);
    HfrPyramidParams pp;
    if (st != HFR_OK)
        return st;
    if (!hfr_pyramid_layout(width, height, &pp))
        return hfr_error_set(err, HFR_ERR_INTERNAL, "height pyramid: layout of %dx%d failed",
                             width, height);
    build_all(texels, width, height, address, convention, &pp, values);
    return HFR_OK;
}

HfrStatus hfr_height_pyramid_build(const float *texels, int width, int height, int address,
                                   int convention, HfrHeightPyramid *out, HfrError *err)
{
    memset(out, 0, sizeof *out);
    HfrStatus st = check_args(texels, width, height, address, convention, err);
    if (st != HFR_OK)
        return st;
    if (!hfr_pyramid_layout(width, height, &out->params))
        return hfr_error_set(err, HFR_ERR_INTERNAL, "height pyramid: layout of %dx%d failed",
                             width, height);
    out->values = malloc((size_t)out->params.total * sizeof(float));
    if (!out->values) {
        int total = out->params.total;
        memset(out, 0, sizeof *out);
        return hfr_error_set(err, HFR_ERR_INPUT,
                             "height pyramid: out of host memory (%d floats)", total);
    }
    build_all(texels, width, height, address, convention, &out->params, out->values);
    return HFR_OK;
}

void hfr_height_pyramid_free(HfrHeightPyramid *pyramid)
{
    free(pyramid->values);
    memset(pyramid, 0, sizeof *pyramid);
}
