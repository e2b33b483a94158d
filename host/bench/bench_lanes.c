/* The bench's packet builds: lane utilisation, bit-identity and paired kernel times
 * (bench_lanes.h). */
#define _DEFAULT_SOURCE
#include "bench/bench_lanes.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench/bench_env.h"
#include "bench/bench_run.h"
#include "base/file_util.h"
#include "cl/kernel_variant.h"
#include "cl/program_cache.h"
#include "cl/simd_width.h"
#include "render/render.h"
#include "scene/scene.h"

static const int build_lanes[HFR_BENCH_LANE_BUILDS] = {16, 16, 8, 8};
static const int build_refill[HFR_BENCH_LANE_BUILDS] = {1, 0, 1, 0};

double hfr_bench_lanes_utilisation(const HfrBenchLaneBuild *b)
{
    return b->issued ? (double)b->useful / (double)b->issued : 0.0;
}

double hfr_bench_lanes_ratio(const HfrBenchLaneBuild *a, const HfrBenchLaneBuild *b)
{
    double r[HFR_BENCH_MAX_RUNS];
    int n = 0;
    for (int i = 0; i < a->runs && i < b->runs; i++)
        if (b->march_ms[i] > 0.0)
            r[n++] = a->march_ms[i] / b->march_ms[i];
    return n ? hfr_bench_run_median(r, n) : 0.0;
}

/* The first assets/scenes/deep*.json of the source tree (sorted by name), or "". */
static void find_deep_scene(char *path, size_t size)
{
    char dir[700];
    snprintf(dir, sizeof dir, "%.680s/assets/scenes", hfr_bench_env_source_dir());
    path[0] = '\0';
    DIR *d = opendir(dir);
    if (!d)
        return;
    char best[256] = "";
    for (struct dirent *e; (e = readdir(d)) != NULL;) {
        size_t n = strlen(e->d_name);
        if (strncmp(e->d_name, "deep", 4) == 0 && n > 5 && strcmp(e->d_name + n - 5, ".json") == 0 &&
            n < sizeof best && (!best[0] || strcmp(e->d_name, best) < 0))
            snprintf(best, sizeof best, "%s", e->d_name);
    }
    closedir(d);
    if (best[0])
        snprintf(path, size, "%s/%.255s", dir, best);
}

static void add_case(HfrBenchLanes *l, const char *scene, const char *path, const char *override,
                     const char *technique)
{
    if (l->count >= HFR_BENCH_LANE_CASES)
        return;
    HfrBenchLaneCase *c = &l->cases[l->count++];
    memset(c, 0, sizeof *c);
    snprintf(c->scene, sizeof c->scene, "%s", scene);
    snprintf(c->path, sizeof c->path, "%s", path);
    snprintf(c->override, sizeof c->override, "%s", override);
    snprintf(c->technique, sizeof c->technique, "%s", technique);
    for (int b = 0; b < HFR_BENCH_LANE_BUILDS; b++) {
        c->builds[b].lanes = build_lanes[b];
        c->builds[b].refill = build_refill[b];
    }
}

static void plan_cases(const char *scene, int quick, HfrBenchLanes *l)
{
    char grazing[1024], deep[1024];
    snprintf(grazing, sizeof grazing, "%.900s/assets/scenes/grazing.json", hfr_bench_env_source_dir());
    find_deep_scene(deep, sizeof deep);
    static const char *const techniques[] = {"pom 32 secant:1", "exact"};
    for (int t = 0; t < (quick ? 1 : 2); t++) {
        add_case(l, "default", scene, "", techniques[t]);
        if (!quick && hfr_file_exists(grazing))
            add_case(l, "grazing", grazing, "", techniques[t]);
        if (!quick && deep[0])
            add_case(l, "deep", deep, "", techniques[t]);
        else /* until a deep scene ships: the bench's scene, four times deeper */
            add_case(l, "deep", scene, "material.depth_scale=0.2", techniques[t]);
    }
}

static HfrStatus load_scene(const HfrBenchLanes *l, const HfrBenchLaneCase *c, HfrScene *s,
                            HfrError *err)
{
    char sets[6][96];
    const char *p[6];
    int n = 0;
    int pom = strncmp(c->technique, "pom", 3) == 0;
    snprintf(sets[n++], 96, "technique.name=\"%s\"", pom ? "pom" : "exact");
    snprintf(sets[n++], 96, "camera.width=%d", l->width);
    snprintf(sets[n++], 96, "camera.height=%d", l->height);
    if (pom) {
        snprintf(sets[n++], 96, "technique.steps=32");
        snprintf(sets[n++], 96, "technique.refine=\"secant:1\"");
    }
    if (c->override[0])
        snprintf(sets[n++], 96, "%s", c->override);
    for (int i = 0; i < n; i++)
        p[i] = sets[i];
    return hfr_scene_load(c->path, p, n, s, err);
}

/* One frame of build b; counting: the lane counts and the hits' hash, else run i's times (i < 0:
 * a warm-up, thrown away). */
static HfrStatus frame(HfrClContext *ctx, const HfrScene *s, unsigned long long cap, int counting,
                       HfrBenchLaneBuild *b, int i, HfrError *err)
{
    HfrRenderOptions opt = {.quiet = 1, .memory_cap = cap, .simd_lanes = b->lanes,
                            .simd_refill = b->refill ? 1 : 2, .count_lanes = counting};
    HfrFrame f;
    if (hfr_render_frame(ctx, s, &opt, &f, err) != HFR_OK)
        return err->status;
    if (counting) {
        b->issued = f.lane_issued;
        b->useful = f.lane_useful;
        b->setups = f.lane_setups;
        hfr_program_cache_hash(f.hits, (size_t)f.width * (size_t)f.height * sizeof *f.hits, b->hits_hash);
    } else if (i >= 0) {
        b->march_ms[i] = f.march_ms;
        b->shade_ms[i] = f.shade_ms;
    }
    hfr_render_frame_free(&f);
    return HFR_OK;
}

/* Counting frames, warm-ups, then `runs` rounds of one frame of every build, round r starting at
 * build r (mod builds) so that no build always follows the same one. */
static HfrStatus measure_case(HfrClContext *ctx, const HfrBenchLanes *l, HfrBenchLaneCase *c, int runs,
                              unsigned long long cap, HfrError *err)
{
    static HfrScene s; /* large: off the stack */
    if (load_scene(l, c, &s, err) != HFR_OK)
        return err->status;
    for (int b = 0; b < HFR_BENCH_LANE_BUILDS; b++)
        if (frame(ctx, &s, cap, 1, &c->builds[b], 0, err) || frame(ctx, &s, cap, 0, &c->builds[b], -1, err))
            return err->status;
    for (int r = 0; r < runs; r++)
        for (int k = 0; k < HFR_BENCH_LANE_BUILDS; k++)
            if (frame(ctx, &s, cap, 0, &c->builds[(r + k) % HFR_BENCH_LANE_BUILDS], r, err))
                return err->status;
    c->identical = 1;
    for (int b = 0; b < HFR_BENCH_LANE_BUILDS; b++) {
        HfrBenchLaneBuild *x = &c->builds[b];
        x->runs = runs;
        x->march_median = hfr_bench_run_median(x->march_ms, runs);
        x->shade_median = hfr_bench_run_median(x->shade_ms, runs);
        c->identical &= strcmp(x->hits_hash, c->builds[0].hits_hash) == 0;
    }
    return HFR_OK;
}

HfrStatus hfr_bench_lanes_run(HfrClContext *ctx, const char *scene, int quick, int runs,
                              unsigned long long memory_cap, HfrBenchLanes *out, HfrError *err)
{
    memset(out, 0, sizeof *out);
    out->width = quick ? 128 : 1920;
    out->height = quick ? 72 : 1080;
    out->float_width_native = ctx->device.float_width_native;
    out->float_width_preferred = ctx->device.float_width_preferred;
    out->device_lanes = hfr_simd_width_of_device(ctx->device.float_width_native,
                                                 ctx->device.float_width_preferred);
    runs = runs < 1 ? 1 : runs > HFR_BENCH_MAX_RUNS ? HFR_BENCH_MAX_RUNS : runs;
    HfrKernelVariant variant;
    if (hfr_kernel_variant_choose(ctx->device.type, &variant, err) != HFR_OK ||
        variant != HFR_KERNEL_VARIANT_SIMD)
        return err->status; /* no packet kernels on this device: no cases */
    plan_cases(scene, quick, out);
    for (int i = 0; i < out->count && err->status == HFR_OK; i++)
        measure_case(ctx, out, &out->cases[i], runs, memory_cap, err);
    return err->status;
}
