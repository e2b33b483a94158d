/* Ordinary least squares of y = slope * x + intercept, with the coefficient of determination,
 * for the bench's scaling checks (time against pixels, steps and micro-triangles). */
#ifndef HFR_BENCH_FIT_H
#define HFR_BENCH_FIT_H

/* A cost "grows linearly" when the straight-line fit explains this much of its variance. */
#define HFR_BENCH_LINEAR_R2 0.98

typedef struct HfrBenchFit {
    int n;            /* points fitted */
    double slope, intercept;
    double r2;        /* 1 - SS_res / SS_tot; 1 when every y is on the line */
    int linear;       /* r2 >= HFR_BENCH_LINEAR_R2 */
} HfrBenchFit;

/* Returns 1 and fills *fit, or 0 (fit zeroed) with fewer than 2 points or all x equal. */
int hfr_bench_fit_linear(const double *x, const double *y, int n, HfrBenchFit *fit);

#endif
