/* The bench's packet section in the JSON and the markdown (bench_lanes.h). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "base/text_buffer.h"
#include "bench/bench_lanes.h"

static cJSON *build_json(const HfrBenchLaneBuild *b)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddNumberToObject(o, "lanes", b->lanes);
    cJSON_AddBoolToObject(o, "refill", b->refill);
    cJSON_AddNumberToObject(o, "issued_lane_iterations", (double)b->issued);
    cJSON_AddNumberToObject(o, "useful_lane_iterations", (double)b->useful);
    cJSON_AddNumberToObject(o, "lane_utilisation", hfr_bench_lanes_utilisation(b));
    cJSON_AddNumberToObject(o, "packet_setups", (double)b->setups);
    cJSON_AddStringToObject(o, "hits_hash", b->hits_hash);
    cJSON_AddNumberToObject(o, "march_ms_median", b->march_median);
    cJSON_AddNumberToObject(o, "shade_ms_median", b->shade_median);
    cJSON_AddItemToObject(o, "march_ms", cJSON_CreateDoubleArray(b->march_ms, b->runs));
    cJSON_AddItemToObject(o, "shade_ms", cJSON_CreateDoubleArray(b->shade_ms, b->runs));
    return o;
}

static cJSON *case_json(const HfrBenchLaneCase *c)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "scene", c->scene);
    cJSON_AddStringToObject(o, "path", c->path);
    cJSON_AddStringToObject(o, "override", c->override);
    cJSON_AddStringToObject(o, "technique", c->technique);
    cJSON_AddBoolToObject(o, "hits_identical", c->identical);
    const HfrBenchLaneBuild *b = c->builds; /* 16 refill, 16 without, 8 refill, 8 without */
    cJSON_AddNumberToObject(o, "march_8_over_16_lanes", hfr_bench_lanes_ratio(&b[3], &b[1])); /* no refill: the default */
    cJSON_AddNumberToObject(o, "march_refill_over_none_16", hfr_bench_lanes_ratio(&b[0], &b[1]));
    cJSON_AddNumberToObject(o, "march_refill_over_none_8", hfr_bench_lanes_ratio(&b[2], &b[3]));
    cJSON *builds = cJSON_AddArrayToObject(o, "builds");
    for (int i = 0; i < HFR_BENCH_LANE_BUILDS; i++)
        cJSON_AddItemToArray(builds, build_json(&b[i]));
    return o;
}

void *hfr_bench_lanes_json(const HfrBenchLanes *l)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddNumberToObject(o, "width", l->width);
    cJSON_AddNumberToObject(o, "height", l->height);
    cJSON_AddNumberToObject(o, "device_lanes", l->device_lanes);
    cJSON_AddNumberToObject(o, "float_width_native", l->float_width_native);
    cJSON_AddNumberToObject(o, "float_width_preferred", l->float_width_preferred);
    cJSON *cases = cJSON_AddArrayToObject(o, "cases");
    for (int i = 0; i < l->count; i++)
        cJSON_AddItemToArray(cases, case_json(&l->cases[i]));
    return o;
}

static void case_row(HfrText *t, const HfrBenchLaneCase *c)
{
    const HfrBenchLaneBuild *b = c->builds;
    hfr_text_put(t, "| %s%s%s%s | %s | %.3f → %.3f | %.3f → %.3f | %.2f / %.2f | %.2f / %.2f | %.2f× | %.2f× | %.2f× | %s |\n",
        c->scene, c->override[0] ? " (" : "", c->override, c->override[0] ? ")" : "", c->technique,
        hfr_bench_lanes_utilisation(&b[1]), hfr_bench_lanes_utilisation(&b[0]),
        hfr_bench_lanes_utilisation(&b[3]), hfr_bench_lanes_utilisation(&b[2]),
        b[1].march_median, b[0].march_median, b[3].march_median, b[2].march_median,
        hfr_bench_lanes_ratio(&b[3], &b[1]), hfr_bench_lanes_ratio(&b[0], &b[1]),
        hfr_bench_lanes_ratio(&b[2], &b[3]), c->identical ? "yes" : "**NO**");
}

char *hfr_bench_lanes_markdown(const HfrBenchLanes *l)
{
    HfrText t = {NULL, 0, 0, 0};
    hfr_text_put(&t, "\n## Packets: lanes and lane refill, %dx%d\n\n", l->width, l->height);
    if (!l->count) {
        hfr_text_put(&t, "Not measured: the device runs the plain per-pixel kernels.\n");
        return hfr_text_take(&t);
    }
    hfr_text_put(&t, "The device reports float vector width %u native, %u preferred: renders use %d lanes. "
            "Utilisation = useful / issued lane-iterations of the march loops (a counting build); "
            "march ms = medians of the uncounted builds, their frames alternating; ratios = "
            "medians of the runs' ratios (below 1: the first is faster).\n\n",
        l->float_width_native, l->float_width_preferred, l->device_lanes);
    hfr_text_put(&t, "| scene | technique | utilisation 16 lanes, none → refill | utilisation 8 lanes, none → refill "
            "| march ms 16, none / refill | march ms 8, none / refill | 8 / 16 lanes (no refill) "
            "| refill / none (16) | refill / none (8) | hits identical |\n");
    hfr_text_put(&t, "|---|---|---|---|---:|---:|---:|---:|---:|---|\n");
    for (int i = 0; i < l->count; i++)
        case_row(&t, &l->cases[i]);
    hfr_text_put(&t, "\n");
    return hfr_text_take(&t);
}
