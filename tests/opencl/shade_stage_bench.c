/* Bench (not a ctest): a scene's frames rendered again and again in one process, as
 * `hfr bench` renders them (the context forgets its programs and textures before each frame),
 * with the median and least of each stage's kernel time. Unlike `hfr render --verbose`, whose
 * one frame pays PoCL's compilation at the first enqueue of each kernel, every frame after the
 * warm-up here times the kernels alone (bench/shade_notes.md, "Shading a third of the march").
 * Each frame is rendered twice, the stages apart and then fused in one kernel (render_simd.cl);
 * "fused-march" is what shading adds to the march when fused.
 * usage: shade_stage_bench SCENE REPS [key.path=value]...   (HFR_DEVICE chooses the device) */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>

#include "cl/cl_build.h"
#include "render/render.h"
#include "render/texture_cache.h"

enum { MAX_REPS = 64 };

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void report(const char *name, double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    printf("%-8s median %8.2f ms  least %8.2f ms\n", name, n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]), v[0]);
}

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: shade_stage_bench SCENE REPS [key.path=value]...\n");
        return 2;
    }
    int reps = atoi(argv[2]);
    reps = reps < 1 ? 1 : reps > MAX_REPS ? MAX_REPS : reps;
    static HfrScene scene;
    HfrError err = {0};
    HfrClContext ctx;
    if (hfr_scene_load(argv[1], (const char *const *)argv + 3, argc - 3, &scene, &err) != HFR_OK ||
        hfr_cl_runtime_open(getenv("HFR_DEVICE"), &ctx, &err) != HFR_OK) {
        fprintf(stderr, "%s\n", err.message);
        return 1;
    }
    /* each rep: the frame with the stages apart, then fused (render_simd.cl), back to back */
    double march[MAX_REPS], shade[MAX_REPS], primary[MAX_REPS], fused[MAX_REPS], cost[MAX_REPS];
    for (int i = -1; i < reps; i++)
        for (int fuse = 0; fuse < 2; fuse++) {
            HfrRenderOptions opt = {.quiet = 1, .fuse_shading = fuse};
            HfrFrame f;
            hfr_cl_build_forget(&ctx);
            hfr_texture_cache_forget(&ctx);
            if (hfr_render_frame(&ctx, &scene, &opt, &f, &err) != HFR_OK) {
                fprintf(stderr, "%s\n", err.message);
                return 1;
            }
            if (i >= 0 && !fuse)
                primary[i] = f.primary_ms, march[i] = f.march_ms, shade[i] = f.shade_ms;
            if (i >= 0 && fuse)
                fused[i] = f.march_shade_ms, cost[i] = f.march_shade_ms - march[i] - primary[i];
            hfr_render_frame_free(&f);
        }
    report("primary", primary, reps);
    report("march", march, reps);
    report("shade", shade, reps);
    report("fused", fused, reps);
    report("fused-march", cost, reps);
    hfr_cl_runtime_close(&ctx);
    return 0;
}
