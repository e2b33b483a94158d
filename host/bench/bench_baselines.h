/* The bench's independent baselines, timed beside their case run for run (the job's extra
 * hook, bench_run.h), so that every ratio pairs frames that saw the same load:
 *  - naive OpenCL pom: kernels/baseline/pom_naive.cl, the textbook loop (bench_pom_naive.h);
 *  - native C for this CPU: the native loops' copy for the newest x86-64 level the CPU has
 *    (render/native_isa.h), beside the case's portable native frames;
 *  - Embree 3 for exact, where this build has it (bench_embree.h).
 * bench/README.md, "Baselines". */
#ifndef HFR_BENCH_BASELINES_H
#define HFR_BENCH_BASELINES_H

#include "bench/bench_embree.h"
#include "bench/bench_pom_naive.h"
#include "bench/bench_run.h"

/* One case's baselines while they are measured. */
typedef struct HfrBenchBaselineRun {
    HfrBenchResult *result;   /* where the measures go (result->baseline[]) */
    const HfrScene *scene;
    unsigned long long memory_cap;
    int kinds;                /* HFR_BENCH_BASELINE_* bits still being measured */
    HfrPomNaive naive;
    HfrBenchEmbree embree;
} HfrBenchBaselineRun;

/* Opens the baselines of kinds (the case's bits) for scene: builds the naive program and
 * uploads its map, builds Embree's BVH. One that cannot run here (Embree not in this build)
 * is left unavailable with its note; other failures are returned. */
HfrStatus hfr_bench_baselines_begin(HfrClContext *ctx, const HfrScene *scene, int kinds, int runs,
                                    unsigned long long memory_cap, HfrBenchResult *result,
                                    HfrBenchBaselineRun *b, HfrError *err);
/* The job's extra hook: run i of every open baseline (i = -1: the warm-up). */
HfrStatus hfr_bench_baselines_sample(HfrClContext *ctx, void *state, int i, HfrError *err);
/* Summarises the measures and releases what begin opened. */
void hfr_bench_baselines_end(HfrBenchBaselineRun *b);

/* The baseline's name in the report ("naive OpenCL pom", ...). */
const char *hfr_bench_baselines_name(int kind);

#endif
