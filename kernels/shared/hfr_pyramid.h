/* The maximum mipmap of a height map (Tevs, Ihrke & Seidel 2008, "Maximum mipmaps for fast,
 * accurate, and scalable dynamic height field rendering", sec. 3): a quadtree over the
 * bilinear CELLS of the height field, each node holding the largest elevation found in its
 * footprint, so a ray that stays above that elevation across the node can skip it whole.
 *
 * Cell (i, j) is the bilinear patch between texel centres i..i+1 and j..j+1 (texel coordinates
 * x = u w - 0.5, y = v h - 0.5). Level 0 has w x h cells: cell (i, j) holds the max elevation
 * of texels (i, j), (i+1, j), (i, j+1), (i+1, j+1), indices wrapped or clamped exactly like
 * hfr_sample1 does (so with wrap the last column of cells joins the last texel column to the
 * first; with clamp it is the flat strip beyond the last texel centre). A bilinear patch never
 * exceeds its largest corner, so the value bounds the whole cell. Level k+1 is the max over
 * 2 x 2 nodes of level k, sizes rounded up (ceil) for non-power-of-two maps; the last level is
 * 1 x 1. All levels live back to back in one float buffer passed beside this struct. */
#ifndef HFR_PYRAMID_H
#define HFR_PYRAMID_H

#include "hfr_compat.h"

/* 16 levels: maps up to 32768 texels on a side. */
#define HFR_PYRAMID_MAX_LEVELS 16
#define HFR_PYRAMID_MAX_SIZE 32768

/* Passed by value to kernels (the shared-struct rules of hfr_types.h: 32-bit scalars, fixed arrays,
 * pads written out, size a multiple of 16). */
typedef struct HfrPyramidParams {
    hfr_int level_count; /* 1 + ceil(log2(max(w, h))) */
    hfr_int total;       /* floats in the buffer, all levels */
    hfr_int pad0, pad1;
    hfr_int offset[HFR_PYRAMID_MAX_LEVELS]; /* first float of each level */
    hfr_int width[HFR_PYRAMID_MAX_LEVELS];  /* nodes per row: ceil(w / 2^k) */
    hfr_int height[HFR_PYRAMID_MAX_LEVELS]; /* rows: ceil(h / 2^k) */
} HfrPyramidParams;

HFR_STATIC_ASSERT(sizeof(HfrPyramidParams) == 208, "HfrPyramidParams layout");

/* Fills level sizes and offsets for a w x h map; returns 0 when the map is empty or larger
 * than HFR_PYRAMID_MAX_SIZE on a side (the struct is then left with level_count 0). */
HFR_INLINE int hfr_pyramid_layout(int w, int h, HfrPyramidParams *pp)
{
    pp->level_count = 0;
    pp->total = 0;
    pp->pad0 = pp->pad1 = 0;
    for (int k = 0; k < HFR_PYRAMID_MAX_LEVELS; k++)
        pp->offset[k] = pp->width[k] = pp->height[k] = 0;
    if (w < 1 || h < 1 || w > HFR_PYRAMID_MAX_SIZE || h > HFR_PYRAMID_MAX_SIZE)
        return 0;
    int lw = w, lh = h, total = 0, k = 0;
    for (;;) {
        pp->offset[k] = total;
        pp->width[k] = lw;
        pp->height[k] = lh;
        total += lw * lh;
        k++;
        if (lw == 1 && lh == 1)
            break;
        lw = (lw + 1) / 2;
        lh = (lh + 1) / 2;
    }
    pp->level_count = k;
    pp->total = total;
    return 1;
}

/* Index of node (x, y) of a level in the pyramid buffer. */
HFR_INLINE int hfr_pyramid_index(const HfrPyramidParams *pp, int level, int x, int y)
{
    return pp->offset[level] + y * pp->width[level] + x;
}

#endif
