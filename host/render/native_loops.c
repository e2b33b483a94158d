/* Compiled once per instruction set (host/CMakeLists.txt): HFR_NATIVE_ISA names the variant
 * (x86_64, x86_64_v3, x86_64_v4) and so the one HfrNativeLoops this copy defines. Every copy
 * is built with -ffp-contract=off, so FMA hardware does not change a rounding: all variants
 * give the same bits (test_native_isa). */
#include "render/native_loops.h"

#include <omp.h>

#ifndef HFR_NATIVE_ISA /* the portable copy */
#define HFR_NATIVE_ISA x86_64
#if defined(__x86_64__)
#define HFR_NATIVE_ISA_NAME "x86-64"
#else
#define HFR_NATIVE_ISA_NAME "portable" /* the compiler's default target, whatever the CPU */
#endif
#endif
#define HFR_NATIVE_CAT_(a, b) a##b
#define HFR_NATIVE_CAT(a, b) HFR_NATIVE_CAT_(a, b)
#define HFR_NATIVE_NAME(name) HFR_NATIVE_CAT(name##_, HFR_NATIVE_ISA)

/* The technique's hits (rows in parallel; every pixel is independent), each from its pixel's
 * base frame made in place from the quad, as the packet kernels make theirs: a buffer of frames
 * would be 48 bytes a pixel written and read again for records a loop computes as fast
 * (bench: the native ray set-up went 14.5 -> 33-36 ms with one, which would flatter every
 * OpenCL speed-up measured against this renderer). So primary_ms is 0, as the packet march's. */
static void march_all(const HfrPixelScene *s, const HfrSurfaceParams *surf, const HfrPixelMaps *m,
                      HfrFrame *f)
{
    int w = f->width, h = f->height;
    double t0 = omp_get_wtime();
#pragma omp parallel for schedule(dynamic, 4)
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            HfrBaseFrame frame = hfr_primary_frame(&s->cam, surf, x, y);
            f->hits[y * w + x] = hfr_pixel_march(s, m, &frame, x, y);
        }
    f->primary_ms = 0.0;
    f->march_ms = 1e3 * (omp_get_wtime() - t0);
}

/* Shading reads a base frame's axes and Jacobian, never its point (the hit has its own uv and
 * depth), and on the quad those are the same at every pixel: one record serves them all. */
static void shade_all(const HfrPixelScene *s, const HfrSurfaceParams *surf, const HfrPixelMaps *m,
                      HfrFrame *f)
{
    int w = f->width, h = f->height;
    HfrBaseFrame axes = hfr_primary_quad_frame(surf);
    double t0 = omp_get_wtime();
#pragma omp parallel for schedule(dynamic, 4)
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            hfr_float4 c = hfr_pixel_shade(s, m, &axes, f->hits[y * w + x], x, y);
            float *out = f->rgba + 4 * ((size_t)y * (size_t)w + (size_t)x);
            out[0] = c.x, out[1] = c.y, out[2] = c.z, out[3] = c.w;
        }
    f->shade_ms = 1e3 * (omp_get_wtime() - t0);
}

const HfrNativeLoops HFR_NATIVE_NAME(hfr_native_loops) = {HFR_NATIVE_ISA_NAME, march_all, shade_all};
