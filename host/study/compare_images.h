/* hfr compare --images: per configuration, the rendered image, the uv-error heat map (EXR
 * floats and a PNG with a colour scale and legend) and the layer-error mask. */
#ifndef HFR_COMPARE_IMAGES_H
#define HFR_COMPARE_IMAGES_H

#include <stddef.h>

#include "base/error.h"
#include "render/render.h"
#include "shared/hfr_metrics.h"

/* The colour of pixels where exactly one of the two hits (a silhouette disagreement). */
#define HFR_COMPARE_SILHOUETTE_RGB {1.0f, 0.0f, 1.0f}

#define HFR_COMPARE_SLUG_MAX 200

/* An image name's stem: the config key with every byte but an ASCII letter or digit replaced
 * by '_' (its first HFR_COMPARE_SLUG_MAX - 17 characters when longer), then '-' and 16 hex
 * digits of a 64-bit hash of the whole key, so that keys the readable part maps alike get
 * distinct names, and names stay within the 255-byte limit. hfr report finds images by it. */
void hfr_compare_images_slug(const char *key, char *out, size_t size);
/* The heat map's perceptual ramp (viridis, display-encoded): t in [0, 1], clamped. */
void hfr_compare_images_ramp(float t, float rgb[3]);
/* The heat map scale's top, texels: max(1, p99 of the uv error). */
double hfr_compare_images_scale(double p99_uv);

/* Fails (HFR_ERR_IO) when one of the names below is taken by a link, a folder or another
 * non-regular file; looks only. */
HfrStatus hfr_compare_images_check(const char *dir, const char *key, HfrError *err);
/* Writes dir/<slug>_render.png, _error.exr, _error.png and _layer.png. */
HfrStatus hfr_compare_images_write(const char *dir, const char *key, const HfrFrame *frame,
                                   const HfrPixelError *px, double p99_uv, HfrError *err);
/* 1 when all four files are there and whole (each PNG ends in IEND, the EXR's header reads):
 * a resumed run redoes the images of a finished row that lacks them. */
int hfr_compare_images_complete(const char *dir, const char *key);

#endif
