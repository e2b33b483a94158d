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

/* An image name's stem, from the config key's fields: the scene file's stem, the map's, the
 * technique, then refine, "s" steps, tess, "a" angle and the size where the key has them:
 * "scene-sine-pom-secant1-s8-a30-64x48". Other bytes than ASCII letters, digits and '_' are
 * '_'. When that text could be another key's too (the scene had a folder or is not *.json, the
 * map had a folder or an extension, a byte was replaced, the name was cut to
 * HFR_COMPARE_SLUG_MAX), '-' and 12 hex digits of a 64-bit hash of the whole key follow. hfr
 * report finds images by it (compare_image_name.c). */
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
