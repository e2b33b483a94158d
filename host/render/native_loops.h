/* The native renderer's hot loops (the march and shade of every pixel over OpenMP), compiled
 * once per instruction set: native_loops.c is built for the portable x86-64 baseline and, on
 * x86-64, again for x86-64-v3 (AVX2, FMA) and x86-64-v4 (AVX-512), each under its own names.
 * native_isa.c picks one at run time (docs/decisions.md, "Native build for the host CPU"). */
#ifndef HFR_NATIVE_LOOPS_H
#define HFR_NATIVE_LOOPS_H

#include "render/frame.h"
#include "shared/hfr_pixel.h"

typedef struct HfrNativeLoops {
    const char *isa; /* "x86-64", "x86-64-v3", "x86-64-v4" */
    /* The technique's hit of every pixel, its base frame made in place from the quad;
     * f->march_ms the loop's wall time (primary_ms 0). */
    void (*march)(const HfrPixelScene *s, const HfrSurfaceParams *surf, const HfrPixelMaps *m,
                  HfrFrame *f);
    /* Every pixel's colour from its hit; f->shade_ms the loop's wall time. */
    void (*shade)(const HfrPixelScene *s, const HfrSurfaceParams *surf, const HfrPixelMaps *m,
                  HfrFrame *f);
} HfrNativeLoops;

extern const HfrNativeLoops hfr_native_loops_x86_64;
extern const HfrNativeLoops hfr_native_loops_x86_64_v3;
extern const HfrNativeLoops hfr_native_loops_x86_64_v4;

#endif
