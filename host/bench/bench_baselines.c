#define _POSIX_C_SOURCE 200809L
#include "bench/bench_baselines.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

#include "base/clock.h"
#include "render/native_isa.h"
#include "render/native_render.h"

const char *hfr_bench_baselines_name(int kind)
{
    static const char *const names[HFR_BENCH_BASELINES] = {"naive OpenCL pom", "native C for this CPU", "Embree 3"};
    return kind >= 0 && kind < HFR_BENCH_BASELINES ? names[kind] : "?";
}

static void unavailable(HfrBenchMeasure *m, const char *why)
{
    m->available = 0;
    m->runs = 0;
    snprintf(m->note, sizeof m->note, "%s", why);
}

static HfrStatus open_embree(HfrBenchBaselineRun *b, HfrError *err)
{
    char why[256];
    HfrBenchMeasure *m = &b->result->baseline[HFR_BENCH_BASELINE_EMBREE];
    if (!hfr_bench_embree_available(why, sizeof why)) {
        unavailable(m, why);
        b->kinds &= ~(1 << HFR_BENCH_BASELINE_EMBREE);
        return HFR_OK;
    }
    if (hfr_bench_embree_open(b->scene, &b->embree, err) != HFR_OK)
        return err->status;
    HfrBenchBaselineInfo *info = &b->result->baseline_info;
    info->build_ms = b->embree.build_ms;
    info->triangles = b->embree.triangles;
    info->instances = b->embree.instances;
    info->packet = b->embree.packet;
    return HFR_OK;
}

HfrStatus hfr_bench_baselines_begin(HfrClContext *ctx, const HfrScene *scene, int kinds, int runs,
                                    unsigned long long memory_cap, HfrBenchResult *result,
                                    HfrBenchBaselineRun *b, HfrError *err)
{
    memset(b, 0, sizeof *b);
    b->result = result;
    b->scene = scene;
    b->memory_cap = memory_cap;
    b->kinds = kinds;
    for (int k = 0; k < HFR_BENCH_BASELINES; k++) {
        memset(&result->baseline[k], 0, sizeof result->baseline[k]);
        result->baseline[k].runs = (kinds & (1 << k)) ? runs : 0;
        snprintf(result->baseline[k].note, sizeof result->baseline[k].note, "not run for this case");
    }
    const HfrNativeLoops *loops;
    if (hfr_native_isa_select("auto", &loops, err) != HFR_OK)
        return err->status;
    snprintf(result->baseline_info.isa, sizeof result->baseline_info.isa, "%s", loops->isa);
    if ((kinds & (1 << HFR_BENCH_BASELINE_NAIVE_CL)) && hfr_pom_naive_open(ctx, scene, &b->naive, err) != HFR_OK)
        return err->status;
    if ((kinds & (1 << HFR_BENCH_BASELINE_EMBREE)) && open_embree(b, err) != HFR_OK) {
        b->kinds = 0; /* nothing measured: release only */
        hfr_bench_baselines_end(b);
        return err->status;
    }
    return HFR_OK;
}

/* The naive kernel: its one kernel is ray set-up and march (march_ms, as the packet march's). */
static HfrStatus naive_sample(HfrClContext *ctx, HfrBenchBaselineRun *b, HfrBenchSample *s, HfrError *err)
{
    double start = hfr_clock_seconds(), ms = 0.0;
    if (hfr_pom_naive_run(ctx, &b->naive, &ms, NULL, err) != HFR_OK)
        return err->status;
    s->march_ms = s->kernels_ms = ms;
    s->wall_ms = 1e3 * (hfr_clock_seconds() - start);
    return HFR_OK;
}

/* A whole native frame with the copy for this CPU, as the case's portable native frame. */
static HfrStatus native_host_sample(HfrBenchBaselineRun *b, HfrBenchSample *s, HfrError *err)
{
    HfrFrame f;
    HfrRenderOptions opt = {.quiet = 1, .memory_cap = b->memory_cap};
    if (hfr_native_render_frame_isa(b->scene, &opt, "auto", &f, err) != HFR_OK)
        return err->status;
    *s = hfr_bench_run_sample_of(&f);
    hfr_render_frame_free(&f);
    return HFR_OK;
}

/* Embree's trace of every primary ray (its BVH was built in begin). */
static HfrStatus embree_sample(HfrBenchBaselineRun *b, HfrBenchSample *s, HfrError *err)
{
    double ms = 0.0;
    long hits = 0;
    if (hfr_bench_embree_trace(&b->embree, &ms, &hits, NULL, err) != HFR_OK)
        return err->status;
    s->march_ms = s->kernels_ms = s->wall_ms = ms;
    b->result->baseline_info.hits = (double)hits;
    return HFR_OK;
}

/* The worker threads of the runtime that ran last (PoCL's, OpenMP's, Embree's TBB) spin for a
 * few ms after their work; a baseline started within that time shares the cores with them
 * (--quick, load ~4: the native copy for this CPU read 19-33 ms at 128x128 right after the
 * naive kernel, 0.7 ms when it happened to start later). So each waits for them to sleep. */
static void settle(void)
{
    struct timespec pause = {0, 20 * 1000 * 1000};
    nanosleep(&pause, NULL);
}

HfrStatus hfr_bench_baselines_sample(HfrClContext *ctx, void *state, int i, HfrError *err)
{
    HfrBenchBaselineRun *b = state;
    for (int k = 0; k < HFR_BENCH_BASELINES; k++) {
        if (!(b->kinds & (1 << k)))
            continue;
        settle();
        HfrBenchSample s;
        memset(&s, 0, sizeof s);
        s.start_s = hfr_clock_seconds();
        HfrStatus st = k == HFR_BENCH_BASELINE_NAIVE_CL      ? naive_sample(ctx, b, &s, err)
                       : k == HFR_BENCH_BASELINE_NATIVE_HOST ? native_host_sample(b, &s, err)
                                                             : embree_sample(b, &s, err);
        if (st != HFR_OK)
            return st;
        if (i >= 0 && i < b->result->baseline[k].runs)
            b->result->baseline[k].samples[i] = s;
    }
    return HFR_OK;
}

void hfr_bench_baselines_end(HfrBenchBaselineRun *b)
{
    for (int k = 0; k < HFR_BENCH_BASELINES; k++)
        if (b->kinds & (1 << k)) {
            b->result->baseline[k].available = 1;
            b->result->baseline[k].note[0] = '\0';
            hfr_bench_run_summarise(&b->result->baseline[k]);
        }
    b->kinds = 0;
    hfr_pom_naive_close(&b->naive);
    hfr_bench_embree_close(&b->embree);
}
