/* The baselines in the bench's results: each case's baselines in its JSON, and the markdown's
 * "Baselines" section (bench_baselines.h, bench/README.md). */
#ifndef HFR_BENCH_BASELINES_REPORT_H
#define HFR_BENCH_BASELINES_REPORT_H

#include <cjson/cJSON.h>

#include "bench/bench_report.h"

/* One measure as the JSON's "opencl" and "native" objects are (bench_report.c). */
cJSON *hfr_bench_report_measure_json(const HfrBenchMeasure *m, const HfrBenchCase *c, int device);
/* The case's "baselines": null when it has none, else one object per baseline it runs. */
cJSON *hfr_bench_baselines_json(const HfrBenchResult *r);
/* The markdown section (malloc'd, "" when no case has baselines); NULL when out of memory. */
char *hfr_bench_baselines_markdown(const HfrBenchReport *r);

#endif
