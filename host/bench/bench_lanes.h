/* The bench's packet section (issue 18, items 3 and 4): on each bench scene, the packet march
 * built four ways, 16 and 8 lanes (AVX-512's and AVX2's width; the 8-lane build is what an
 * AVX2 CPU runs) each with and without lane refill. For each build: the march's lane
 * utilisation from a counting build (-DHFR_COUNT_LANES: useful / issued lane-iterations, exact
 * counts), the hit buffer's hash (every build must give the same hits, bit for bit), and the
 * kernel times of the uncounted build, its frames alternating with the other builds' so that
 * the ratios between builds are paired (bench_run.h). */
#ifndef HFR_BENCH_LANES_H
#define HFR_BENCH_LANES_H

#include "base/error.h"
#include "bench/bench_cases.h"
#include "cl/cl_runtime.h"

#define HFR_BENCH_LANE_BUILDS 4 /* 16 lanes refill, 16 without, 8 refill, 8 without */
#define HFR_BENCH_LANE_CASES 8

typedef struct HfrBenchLaneBuild {
    int lanes, refill;
    unsigned long long issued, useful; /* the counting build's lane-iterations */
    unsigned long long setups;         /* and its packet set-ups (lane_counts.h) */
    char hits_hash[33];                /* of the counting frame's hit buffer */
    int runs;
    double march_ms[HFR_BENCH_MAX_RUNS], shade_ms[HFR_BENCH_MAX_RUNS]; /* uncounted frames */
    double march_median, shade_median;
} HfrBenchLaneBuild;

typedef struct HfrBenchLaneCase {
    char scene[16];      /* "default", "grazing", "deep" */
    char path[1024];     /* the scene file */
    char override[64];   /* the set applied to it ("" none): the deep stand-in */
    char technique[64];  /* "pom 32 secant:1", "exact" */
    HfrBenchLaneBuild builds[HFR_BENCH_LANE_BUILDS];
    int identical;       /* every build's hits hash alike */
} HfrBenchLaneCase;

typedef struct HfrBenchLanes {
    int width, height;
    int device_lanes; /* what a render picks on this device (cl/simd_width.h) */
    unsigned float_width_native, float_width_preferred;
    int count;
    HfrBenchLaneCase cases[HFR_BENCH_LANE_CASES];
} HfrBenchLanes;

/* The cases on the bench's scene (`scene`), the grazing scene and the deep-relief one
 * (assets/scenes/deep*.json where there is one, else `scene` with material.depth_scale=0.2);
 * quick: `scene` and its deep stand-in at 128x72, pom only. runs: timed frames per build. */
HfrStatus hfr_bench_lanes_run(HfrClContext *ctx, const char *scene, int quick, int runs,
                              unsigned long long memory_cap, HfrBenchLanes *out, HfrError *err);
/* useful / issued; 0 when nothing was issued. */
double hfr_bench_lanes_utilisation(const HfrBenchLaneBuild *b);
/* The median over runs of build a's march ms over build b's, frame beside frame. */
double hfr_bench_lanes_ratio(const HfrBenchLaneBuild *a, const HfrBenchLaneBuild *b);
/* The section as a cJSON object (cJSON *, as void * to keep cJSON out of this header), and as
 * markdown (malloc'd; NULL when out of memory). */
void *hfr_bench_lanes_json(const HfrBenchLanes *l);
char *hfr_bench_lanes_markdown(const HfrBenchLanes *l);

#endif
