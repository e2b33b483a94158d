/* Timing one bench case: a warm-up frame, then N measured frames, and the median of each
 * measurement; the same for the native C renderer of the same shared code, its frames
 * alternating with the OpenCL ones. */
#ifndef HFR_BENCH_RUN_H
#define HFR_BENCH_RUN_H

#include "bench/bench_cases.h"
#include "cl/cl_runtime.h"
#include "base/error.h"
#include "render/frame.h"
#include "scene/scene.h"

/* One frame. Stage times are kernel times from profiling events (native: wall time of each
 * loop); a stage that did not run is 0. host_ms = wall - kernels - build: texture loading,
 * uploads, enqueue and read-back. */
typedef struct HfrBenchSample {
    double primary_ms, march_ms, shade_ms;
    double march_shade_ms; /* the fused march and shade kernel (HfrRenderOptions.fuse_shading) */
    double tessellate_ms, raster_ms, resolve_ms;
    double kernels_ms, build_ms, host_ms, wall_ms;
    int build_from_cache;
    double start_s; /* when the frame began (monotonic clock, s): the rotation's order; not
                     * summarised */
} HfrBenchSample;

typedef struct HfrBenchMeasure {
    int available;     /* 0: the case could not run (note says why) */
    char note[256];
    int runs;
    HfrBenchSample samples[HFR_BENCH_MAX_RUNS];
    HfrBenchSample median; /* each field the median of its own samples */
    HfrBenchSample mean;    /* each field the mean of its samples: the scaling fits' y (a busy
                             * stretch that slows a whole rotation round moves every point of a
                             * series alike in the mean, not in a median or a least) */
    HfrBenchSample fastest; /* each field the least of its samples */
    double fetches;        /* height fetches summed over the hit buffer (the same every run) */
    double micro_triangles; /* tessellation: micro-triangles in the frame; 0 otherwise */
    double device_bytes;   /* frame buffers + the most micro-geometry held at once; 0 native */
} HfrBenchMeasure;

/* The independent baselines (bench_baselines.h), each timed beside its case run for run. */
enum {
    HFR_BENCH_BASELINE_NAIVE_CL,    /* pom: the textbook scalar kernel, kernels/baseline/ */
    HFR_BENCH_BASELINE_NATIVE_HOST, /* pom: the native loops compiled for this CPU */
    HFR_BENCH_BASELINE_EMBREE,      /* exact: Embree 3 on the triangulated map */
    HFR_BENCH_BASELINES
};

typedef struct HfrBenchBaselineInfo {
    char isa[16];          /* the native-host copy's instruction set ("x86-64-v4") */
    double build_ms;       /* Embree: triangulation + BVH build, wall */
    double triangles;      /* Embree: in the triangulated period */
    int instances, packet; /* Embree: copies of it (0: one mesh), rays per rtcIntersect */
    double hits;           /* Embree: rays that hit */
} HfrBenchBaselineInfo;

typedef struct HfrBenchResult {
    HfrBenchCase c;
    HfrBenchMeasure cl, native; /* native.available = 0 when the case has no native run */
    HfrBenchCase peer_case;     /* c.peer's case, and its OpenCL frames alternating with cl's */
    HfrBenchMeasure peer;       /* (available = 0 when the case has no peer) */
    HfrBenchMeasure fused;      /* the case's frames fused (c.fused), alternating with cl's */
    HfrBenchMeasure baseline[HFR_BENCH_BASELINES]; /* available = 0 where not run (note: why) */
    HfrBenchBaselineInfo baseline_info;
} HfrBenchResult;

/* One case's measures in a rotation: its scene and where its frames go; native NULL: no
 * native run; peer_scene NULL: no peer (peer is left unavailable). */
typedef struct HfrBenchJob {
    const HfrScene *scene, *peer_scene;
    HfrBenchMeasure *cl, *native, *peer;
    unsigned long long memory_cap; /* --memory-cap for its frames (frame_budget.h); 0: none */
    /* Run after the job's native frame of each run (i = -1: the warm-up): the baselines
     * (bench_baselines.h); NULL: none. */
    HfrStatus (*extra)(HfrClContext *ctx, void *state, int i, HfrError *err);
    void *extra_state;
    HfrBenchMeasure *fused; /* the same frames with march and shade fused, after each; NULL: none */
} HfrBenchJob;

/* Measures the jobs in rotation: a warm-up frame of each, then run i of every job before run
 * i + 1 of any, so that a stretch of load on a shared machine falls on all of a series' cases
 * alike instead of on one point of its fit; run i starts at job i (mod count), so no job is
 * always the one after the heaviest (the round's first frame read ~2 ms slow, f783ab1). Within a job its OpenCL frame, its native frame
 * and its peer's OpenCL frame are adjacent, so both sides of a ratio see the same load. A
 * tessellation frame that fails leaves that job "not available" (available = 0, note says
 * why) and the others go on; any other failure is returned. */
HfrStatus hfr_bench_run_rotation(HfrClContext *ctx, const HfrBenchJob *jobs, int count, int runs,
                                 HfrError *err);
/* The sample of a finished frame (stage times, wall, build). */
HfrBenchSample hfr_bench_run_sample_of(const HfrFrame *f);
/* Fills m's median, mean and fastest from its runs' samples (the rotation does it for the
 * measures it takes). */
void hfr_bench_run_summarise(HfrBenchMeasure *m);
/* Median of n values (n >= 1; the mean of the middle two for even n); v is not modified. */
double hfr_bench_run_median(const double *v, int n);

/* A sample's quantity that a ratio is taken of. */
typedef double (*HfrBenchQuantity)(const HfrBenchSample *s);
double hfr_bench_setup_march_ms(const HfrBenchSample *s); /* primary + march */
double hfr_bench_kernels_ms(const HfrBenchSample *s);
double hfr_bench_wall_ms(const HfrBenchSample *s);
/* The median over runs of num's quantity over den's in the same run: measures whose frames
 * alternate (a case and its native run or its peer), so each run's pair saw the same load and
 * the ratio does not mix frames from different stretches of it. 0 when no run has den > 0. */
double hfr_bench_run_paired_ratio(const HfrBenchMeasure *num, const HfrBenchMeasure *den, HfrBenchQuantity q);

#endif
