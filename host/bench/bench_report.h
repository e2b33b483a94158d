/* The bench's results: one JSON document with every measurement and the environment, and a
 * markdown summary (printed and written beside the JSON). */
#ifndef HFR_BENCH_REPORT_H
#define HFR_BENCH_REPORT_H

#include "bench/bench_cases.h"
#include "bench/bench_env.h"
#include "bench/bench_lanes.h"
#include "bench/bench_memory.h"
#include "bench/bench_run.h"
#include "bench/bench_scaling.h"
#include "bench/bench_targets.h"
#include "base/error.h"

typedef struct HfrBenchReport {
    HfrBenchEnv env;
    const HfrBenchPlan *plan;
    const char *scene;
    const char *const *scene_files; /* each of plan->scenes' files (scene 0: scene) */
    const HfrBenchResult *results;
    int count;
    HfrBenchSeries series[HFR_BENCH_MAX_SERIES];
    int series_count;
    HfrBenchProcess process;
    HfrBenchTarget targets[HFR_BENCH_MAX_TARGETS];
    int target_count;
    double total_seconds;
    HfrBenchLanes lanes; /* the packet builds (bench_lanes.h) */
} HfrBenchReport;

/* Both malloc'd; NULL when out of memory. The markdown is in bench_markdown.c. */
char *hfr_bench_report_json(const HfrBenchReport *r);
char *hfr_bench_report_markdown(const HfrBenchReport *r);
/* "dir/results.json" -> "dir/results.md" (the extension replaced, or ".md" appended). */
void hfr_bench_report_markdown_path(const char *json_path, char *out, size_t size);
/* Writes the JSON to json_path and the markdown beside it, each through temp + rename. */
HfrStatus hfr_bench_report_write(const char *json_path, const char *json, const char *markdown,
                                 HfrError *err);

#endif
