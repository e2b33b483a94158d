/* The scaling checks: a cost against the quantity it should be proportional to, over the
 * cases of one sweep, with its least-squares line. */
#ifndef HFR_BENCH_SCALING_H
#define HFR_BENCH_SCALING_H

#include "bench/bench_fit.h"
#include "bench/bench_run.h"

#define HFR_BENCH_MAX_SERIES 12
#define HFR_BENCH_MAX_POINTS 8

typedef struct HfrBenchSeries {
    char name[64];    /* "pom 32 secant:1: kernel ms vs pixels" */
    char x_name[24];  /* "pixels", "steps", "fetches", "micro_triangles" */
    char y_name[24];  /* "kernels_ms", "march_ms" */
    int n;
    double x[HFR_BENCH_MAX_POINTS], y[HFR_BENCH_MAX_POINTS];
    int fitted;       /* 0: fewer than 2 distinct x (e.g. a sweep that was not available) */
    HfrBenchFit fit;
} HfrBenchSeries;

/* Kernel time against pixels per technique of the pixel sweep, march time against steps and
 * against fetches per technique of the step sweep, kernel time against micro-triangles over
 * the dicing sweep.
 * Returns the number of series written to out. */
int hfr_bench_scaling_make(const HfrBenchResult *results, int count, HfrBenchSeries *out, int max);

#endif
