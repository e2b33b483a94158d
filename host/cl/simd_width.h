/* How the packet kernels (march_simd.cl, shade_simd.cl) are built for a device: their lane
 * count, from the device's float vector width (8 on AVX2, 16 on AVX-512: what PoCL reports),
 * whether the linear searches refill finished lanes, and whether the march counts its lanes.
 * Each is a -D option of the program, so the program cache keeps one binary per choice.
 * Environment overrides, for tests and measurements: HFR_SIMD_LANES=8|16, HFR_SIMD_REFILL=0|1,
 * HFR_COUNT_LANES=0|1. Every width gives the same hits and colours, bit for bit. */
#ifndef HFR_SIMD_WIDTH_H
#define HFR_SIMD_WIDTH_H

#include <stddef.h>

#include "base/error.h"
#include "cl/cl_runtime.h"

typedef struct HfrSimdBuild {
    int lanes;  /* 8 or 16; asked: 0 for $HFR_SIMD_LANES, else the device's */
    int refill; /* 1: lane refill; asked: -1 for $HFR_SIMD_REFILL, else the kernels' default (0) */
    int count;  /* 1: -DHFR_COUNT_LANES; asked: -1 for $HFR_COUNT_LANES, else 0 */
} HfrSimdBuild;

/* The lanes for a device of these widths (the native one, else the preferred one): 16 where the
 * width is 16 or more, else 8 (the narrowest packet the kernels have). */
int hfr_simd_width_of_device(cl_uint native, cl_uint preferred);
/* Resolves what b asks for on this device; a bad environment value is an input error naming
 * the variable. */
HfrStatus hfr_simd_width_choose(const HfrClDevice *device, HfrSimdBuild *b, HfrError *err);
/* The build options: "-DHFR_SIMD_LANES=16 -DHFR_SIMD_REFILL=1" (+ " -DHFR_COUNT_LANES"). */
void hfr_simd_width_options(const HfrSimdBuild *b, char *buf, size_t size);

#endif
