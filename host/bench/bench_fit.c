#include "bench/bench_fit.h"

#include <string.h>

static double mean(const double *v, int n)
{
    double s = 0.0;
    for (int i = 0; i < n; i++)
        s += v[i];
    return s / n;
}

int hfr_bench_fit_linear(const double *x, const double *y, int n, HfrBenchFit *fit)
{
    memset(fit, 0, sizeof *fit);
    if (n < 2)
        return 0;
    /* Centred sums: the x here are pixel counts up to ~1e7, so raw sums of squares would
     * lose the digits that the slope depends on. */
    double mx = mean(x, n), my = mean(y, n), sxx = 0.0, sxy = 0.0, syy = 0.0;
    for (int i = 0; i < n; i++) {
        double dx = x[i] - mx, dy = y[i] - my;
        sxx += dx * dx;
        sxy += dx * dy;
        syy += dy * dy;
    }
    if (sxx <= 0.0)
        return 0;
    fit->n = n;
    fit->slope = sxy / sxx;
    fit->intercept = my - fit->slope * mx;
    double ss_res = 0.0;
    for (int i = 0; i < n; i++) {
        double r = y[i] - (fit->slope * x[i] + fit->intercept);
        ss_res += r * r;
    }
    fit->r2 = syy > 0.0 ? 1.0 - ss_res / syy : 1.0;
    fit->linear = fit->r2 >= HFR_BENCH_LINEAR_R2;
    return 1;
}
