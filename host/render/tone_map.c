/* Exposure and the three tone curves, per channel (tone_map.h). */
#include "render/tone_map.h"

#include <math.h>

float hfr_tone_exposure_scale(float stops) { return exp2f(stops); }

/* Reinhard, Stark, Shirley and Ferwerda 2002, "Photographic Tone Reproduction for Digital
 * Images", eq. 3 (the simple global operator L / (1 + L)), here on each channel. */
static float reinhard(float c) { return c / (1.0f + c); }

/* Krzysztof Narkowicz 2015, "ACES Filmic Tone Mapping Curve": a rational fit of the ACES
 * reference rendering and output transforms, x (a x + b) / (x (c x + d) + e). It rises through
 * 1 at x = 7.24 towards a / c = 1.033, hence the clamp; past 1e4 the products could overflow
 * (inf / inf), and the answer is 1 already. */
static float aces_narkowicz(float x)
{
    const float a = 2.51f, b = 0.03f, c = 2.43f, d = 0.59f, e = 0.14f;
    if (x > 1e4f)
        return 1.0f;
    float y = (x * (a * x + b)) / (x * (c * x + d) + e);
    return y < 1.0f ? y : 1.0f;
}

float hfr_tone_curve(HfrToneCurve curve, float c)
{
    if (!(c > 0.0f)) /* negative, zero and NaN: black, as the quantiser does */
        return 0.0f;
    if (isinf(c)) /* each curve's limit: inf / inf would be NaN */
        return 1.0f;
    switch (curve) {
    case HFR_TONEMAP_REINHARD: return reinhard(c);
    case HFR_TONEMAP_ACES: return aces_narkowicz(c);
    default: return c < 1.0f ? c : 1.0f; /* clip */
    }
}

HfrToneMap hfr_tone_map_of(const HfrSceneOutput *output)
{
    HfrToneMap t = {hfr_tone_exposure_scale(output->exposure), output->tonemap};
    return t;
}

void hfr_tone_map_rgb(const HfrToneMap *tone, const float *src, size_t src_stride, size_t count,
                      float *dst)
{
    for (size_t p = 0; p < count; p++)
        for (int c = 0; c < 3; c++)
            dst[3 * p + (size_t)c] = hfr_tone_curve(tone->curve, src[p * src_stride + (size_t)c] * tone->scale);
}
