/* hfr report: RESULTS_DIR/results.csv (docs/compare.md) read into rows.
 * The CSV is RFC 4180 (quoted fields may hold commas, quotes and newlines). `hfr compare`
 * appends and flushes one row at a time, so a last line without its newline is a torn row
 * from an interrupted run: it is dropped, as compare itself does. */
#ifndef HFR_REPORT_RESULTS_H
#define HFR_REPORT_RESULTS_H

#include <stddef.h>

#include "base/error.h"

typedef struct HfrReportRow {
    char **fields; /* one per column of the header, as in the file (unquoted) */
    /* The columns the report computes with (point into fields). */
    const char *config, *scene, *map, *angle, *technique, *steps, *refine, *device;
    double angle_deg, rms_uv, max_uv, layer_pct, fetches_mean; /* NaN where empty */
    int width, height;
    char size[32]; /* "WxH" */
    int line; /* the file line the row starts on */
} HfrReportRow;

typedef struct HfrReportResults {
    int column_count;
    char **columns; /* header names */
    int row_count;
    HfrReportRow *rows;
    int torn_dropped; /* 1 when a torn last line was ignored */
    char *storage;    /* every field's text, NUL-terminated in place */
    char **cells;     /* row_count * column_count field pointers, rows' fields point here */
} HfrReportResults;

/* Parses CSV text (not NUL-terminated necessarily; size bytes). name labels errors.
 * A missing required column, a row with the wrong field count or a non-number in a numeric
 * column is HFR_ERR_INPUT naming the column or line. */
HfrStatus hfr_report_results_parse(const char *text, size_t size, const char *name,
                                   HfrReportResults *out, HfrError *err);
/* Reads and parses a results.csv file (HFR_ERR_IO when it cannot be read). */
HfrStatus hfr_report_results_load(const char *path, HfrReportResults *out, HfrError *err);
void hfr_report_results_free(HfrReportResults *r);
/* The column's index, -1 when absent. */
int hfr_report_results_column(const HfrReportResults *r, const char *name);

#endif
