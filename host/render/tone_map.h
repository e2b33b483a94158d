/* The previews' exposure and tone curves (output.exposure, output.tonemap): pure functions from
 * linear scene colour to display-referred [0, 1], applied to the 8/16-bit images before the
 * sRGB transfer; the EXR keeps the linear, unclipped colour. docs/decisions.md, "Tone mapping". */
#ifndef HFR_TONE_MAP_H
#define HFR_TONE_MAP_H

#include <stddef.h>

#include "scene/scene.h"

/* 2^stops, the factor linear colour is multiplied by; exactly 1 at 0 stops. */
float hfr_tone_exposure_scale(float stops);

/* One channel through a curve, into [0, 1]; NaN and negative values give 0.
 * clip: min(c, 1). reinhard: c / (1 + c). aces: Narkowicz's fit, clamped to [0, 1]. */
float hfr_tone_curve(HfrToneCurve curve, float c);

/* A preview's settings: the exposure as its factor, and the curve. */
typedef struct HfrToneMap {
    float scale;
    HfrToneCurve curve;
} HfrToneMap;

HfrToneMap hfr_tone_map_of(const HfrSceneOutput *output);

/* count pixels of RGB: the first 3 of every src_stride floats, each channel by itself (per
 * channel, not on luminance) times the scale and through the curve, into dst (3 a pixel). */
void hfr_tone_map_rgb(const HfrToneMap *tone, const float *src, size_t src_stride, size_t count,
                      float *dst);

#endif
