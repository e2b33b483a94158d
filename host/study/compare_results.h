/* The results of `hfr compare`: RESULTS_DIR/results.csv and results.jsonl, one row per
 * configuration, appended and flushed (and fsync'd) a row at a time and never rewritten, so a
 * killed run keeps every finished row and a rerun skips them (docs/compare.md, "Resuming"). */
#ifndef HFR_COMPARE_RESULTS_H
#define HFR_COMPARE_RESULTS_H

#include <stdio.h>

#include "study/compare_metrics.h"
#include "base/error.h"

/* One configuration's row, before formatting. */
typedef struct HfrCompareRecord {
    const char *key, *scene, *map, *technique, *steps, *refine, *device;
    double angle_deg;
    int width, height, texels_u, texels_v;
    HfrCompareStats stats;
    double kernel_ms;
    /* schema 2 (docs/compare.md): the tessellation item and the frame's cost */
    const char *tess;             /* "level:64", "pixels:1"; empty for the other techniques */
    unsigned long long triangles; /* micro-triangles (tessellation), else 0 */
    double device_mb;             /* the frame's device buffers plus the micro-geometry, MiB */
    double frame_ms;              /* every kernel of the frame, summed */
} HfrCompareRecord;

typedef struct HfrCompareResults {
    char csv_path[4200], jsonl_path[4200];
    FILE *csv, *jsonl;
    char **keys; /* the config keys of the rows in results.csv, in order */
    int key_count, key_cap;
} HfrCompareResults;

/* The CSV header line (no newline): the column names, in order. */
const char *hfr_compare_results_header(void);
/* Fails (HFR_ERR_INPUT) when dir/results.csv exists with other columns, or cannot be read;
 * writes nothing, so it can run before the results folder is touched. */
HfrStatus hfr_compare_results_check(const char *dir, HfrError *err);
/* Opens (creating) both files in dir for appending: drops a torn last line of either, loads
 * the CSV's keys, and brings the JSONL in step with the CSV (see docs/compare.md). */
HfrStatus hfr_compare_results_open(const char *dir, HfrCompareResults *r, HfrError *err);
int hfr_compare_results_has(const HfrCompareResults *r, const char *key);
/* Appends the row to the CSV, then to the JSONL, each flushed and fsync'd. */
HfrStatus hfr_compare_results_append(HfrCompareResults *r, const HfrCompareRecord *rec, HfrError *err);
void hfr_compare_results_close(HfrCompareResults *r);

/* The two formats of one row (exposed for tests); *line is malloc'd, newline included. */
HfrStatus hfr_compare_results_csv_line(const HfrCompareRecord *rec, char **line, HfrError *err);
HfrStatus hfr_compare_results_json_line(const HfrCompareRecord *rec, char **line, HfrError *err);
/* A CSV row of results.csv (no newline) as the JSONL line the same record gives. */
HfrStatus hfr_compare_results_csv_to_json(const char *csv_row, char **line, HfrError *err);

#endif
