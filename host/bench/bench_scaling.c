#include "bench/bench_scaling.h"

#include <stdio.h>
#include <string.h>

typedef double (*Quantity)(const HfrBenchResult *r);

static double pixels(const HfrBenchResult *r) { return (double)r->c.width * (double)r->c.height; }
static double steps(const HfrBenchResult *r) { return (double)r->c.steps; }
static double triangles(const HfrBenchResult *r) { return r->cl.micro_triangles; }
static double fetches(const HfrBenchResult *r) { return r->cl.fetches; }
/* Each case's mean over its runs: a series measured in rotation has its run i of every case
 * within a second, so a busy stretch that slows that round shifts or scales all its points
 * alike, which leaves R² as it is in the means; a least or a median takes each point from
 * whichever run it likes, busy or not (bench/README.md, "Scaling"). */
static double kernels_ms(const HfrBenchResult *r) { return r->cl.mean.kernels_ms; }
static double march_ms(const HfrBenchResult *r) { return r->cl.mean.march_ms; }

typedef struct SeriesSpec {
    int sweep;
    const char *x_name, *y_name, *what;
    Quantity x, y;
    int per_technique; /* one series per technique (pixels, steps) or one for all (dicing) */
} SeriesSpec;

static const SeriesSpec specs[] = {
    {HFR_BENCH_SWEEP_PIXELS, "pixels", "kernels_ms", "kernel ms vs pixels", pixels, kernels_ms, 1},
    {HFR_BENCH_SWEEP_STEPS, "steps", "march_ms", "march ms vs steps", steps, march_ms, 1},
    /* A search stops at its first sample under the surface, so its fetches (the work done)
     * grow slower than its step count: time against fetches is the fairer linearity check. */
    {HFR_BENCH_SWEEP_STEPS, "fetches", "march_ms", "march ms vs fetches", fetches, march_ms, 1},
    {HFR_BENCH_SWEEP_DICING, "micro_triangles", "kernels_ms", "kernel ms vs micro-triangles",
     triangles, kernels_ms, 0},
};

/* Adds the available cases of one sweep (and, per technique, of one technique) to s. */
static void collect(const SeriesSpec *spec, const char *technique, const HfrBenchResult *results,
                    int count, HfrBenchSeries *s)
{
    memset(s, 0, sizeof *s);
    snprintf(s->name, sizeof s->name, "%.24s: %.36s", technique ? technique : "tessellation", spec->what);
    snprintf(s->x_name, sizeof s->x_name, "%s", spec->x_name);
    snprintf(s->y_name, sizeof s->y_name, "%s", spec->y_name);
    for (int i = 0; i < count && s->n < HFR_BENCH_MAX_POINTS; i++) {
        const HfrBenchResult *r = &results[i];
        if (!(r->c.sweeps & spec->sweep) || !r->cl.available ||
            (technique && strcmp(r->c.technique, technique) != 0))
            continue;
        s->x[s->n] = spec->x(r);
        s->y[s->n] = spec->y(r);
        s->n++;
    }
    s->fitted = hfr_bench_fit_linear(s->x, s->y, s->n, &s->fit);
}

/* 1 when an earlier case of this sweep has the same technique (so it has its series). */
static int seen(const HfrBenchResult *results, int i, int sweep)
{
    for (int j = 0; j < i; j++)
        if ((results[j].c.sweeps & sweep) && strcmp(results[j].c.technique, results[i].c.technique) == 0)
            return 1;
    return 0;
}

int hfr_bench_scaling_make(const HfrBenchResult *results, int count, HfrBenchSeries *out, int max)
{
    int n = 0;
    for (size_t k = 0; k < sizeof specs / sizeof specs[0]; k++) {
        const SeriesSpec *spec = &specs[k];
        if (!spec->per_technique) {
            if (n < max)
                collect(spec, NULL, results, count, &out[n++]);
            continue;
        }
        for (int i = 0; i < count && n < max; i++)
            if ((results[i].c.sweeps & spec->sweep) && !seen(results, i, spec->sweep))
                collect(spec, results[i].c.technique, results, count, &out[n++]);
    }
    return n;
}
