#include "bench/bench_baselines_report.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench/bench_baselines.h"

static const char *const keys[HFR_BENCH_BASELINES] = {"naive_opencl", "native_host", "embree"};

/* hfr's time over the baseline's, run for run: above 1, hfr is faster. */
static double speedup(const HfrBenchResult *r, int k)
{
    return hfr_bench_run_paired_ratio(&r->baseline[k], &r->cl, hfr_bench_setup_march_ms);
}

cJSON *hfr_bench_baselines_json(const HfrBenchResult *r)
{
    if (!r->c.baselines)
        return cJSON_CreateNull();
    cJSON *o = cJSON_CreateObject();
    for (int k = 0; k < HFR_BENCH_BASELINES; k++) {
        if (!(r->c.baselines & (1 << k)))
            continue;
        const HfrBenchMeasure *m = &r->baseline[k];
        cJSON *b = hfr_bench_report_measure_json(m, &r->c, k == HFR_BENCH_BASELINE_NAIVE_CL);
        cJSON_AddStringToObject(b, "name", hfr_bench_baselines_name(k));
        m->available ? cJSON_AddNumberToObject(b, "speedup", speedup(r, k)) : cJSON_AddNullToObject(b, "speedup");
        const HfrBenchBaselineInfo *i = &r->baseline_info;
        if (k == HFR_BENCH_BASELINE_NATIVE_HOST)
            cJSON_AddStringToObject(b, "isa", i->isa);
        if (k == HFR_BENCH_BASELINE_EMBREE && m->available) {
            cJSON_AddNumberToObject(b, "build_ms", i->build_ms);
            cJSON_AddNumberToObject(b, "triangles", i->triangles);
            cJSON_AddNumberToObject(b, "instances", i->instances);
            cJSON_AddNumberToObject(b, "packet", i->packet);
            cJSON_AddNumberToObject(b, "hits", i->hits);
            cJSON_AddNumberToObject(b, "mrays_per_s", m->median.march_ms > 0.0
                                    ? (double)r->c.width * r->c.height / (m->median.march_ms * 1e3) : 0.0);
        }
        cJSON_AddItemToObject(o, keys[k], b);
    }
    return o;
}

static int append(char **s, size_t *len, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

static int append(char **s, size_t *len, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    char *grown = n >= 0 ? realloc(*s, *len + (size_t)n + 1) : NULL;
    if (!grown)
        return 0;
    *s = grown;
    va_start(ap, fmt);
    vsnprintf(*s + *len, (size_t)n + 1, fmt, ap);
    va_end(ap);
    *len += (size_t)n;
    return 1;
}

static int row(char **s, size_t *len, const HfrBenchResult *r, int k)
{
    const HfrBenchMeasure *m = &r->baseline[k];
    const char *isa = k == HFR_BENCH_BASELINE_NATIVE_HOST ? r->baseline_info.isa : "";
    if (!m->available)
        return append(s, len, "| %s | %s %s | – | %.1f | – | %s |\n", r->c.label, hfr_bench_baselines_name(k),
                      isa, hfr_bench_setup_march_ms(&r->cl.median), m->note);
    char extra[160] = "";
    if (k == HFR_BENCH_BASELINE_EMBREE)
        snprintf(extra, sizeof extra, "BVH build %.0f ms (not counted), %.2f M triangles x %d, %d-ray packets",
                 r->baseline_info.build_ms, r->baseline_info.triangles / 1e6, r->baseline_info.instances,
                 r->baseline_info.packet);
    return append(s, len, "| %s | %s %s | %.1f | %.1f | %.2fx | %s |\n", r->c.label, hfr_bench_baselines_name(k),
                  isa, hfr_bench_setup_march_ms(&m->median), hfr_bench_setup_march_ms(&r->cl.median),
                  speedup(r, k), extra);
}

char *hfr_bench_baselines_markdown(const HfrBenchReport *r)
{
    char *s = calloc(1, 1);
    size_t len = 0;
    int ok = s != NULL, any = 0;
    for (int i = 0; ok && i < r->count; i++) {
        const HfrBenchResult *res = &r->results[i];
        if (!res->c.baselines || !res->cl.available)
            continue;
        if (!any++)
            ok = append(&s, &len, "## Baselines (ray set-up + march, medians in ms; speed-up: median of "
                        "the runs' ratios, frames alternating)\n\n| case | baseline | baseline ms | hfr ms "
                        "| speed-up | note |\n|---|---|---:|---:|---:|---|\n");
        if (ok && res->native.available) /* the portable native build, the case's own native run */
            ok = append(&s, &len, "| %s | native C, portable build | %.1f | %.1f | %.2fx | |\n", res->c.label,
                        hfr_bench_setup_march_ms(&res->native.median), hfr_bench_setup_march_ms(&res->cl.median),
                        hfr_bench_run_paired_ratio(&res->native, &res->cl, hfr_bench_setup_march_ms));
        for (int k = 0; ok && k < HFR_BENCH_BASELINES; k++)
            if (res->c.baselines & (1 << k))
                ok = row(&s, &len, res, k);
    }
    if (ok && any)
        ok = append(&s, &len, "\n");
    if (!ok) {
        free(s);
        return NULL;
    }
    return s;
}
