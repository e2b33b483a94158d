/* hfr report: what the page derives from the rows: distinct values (the configuration),
 * the cheapest configuration under an error bound, the most accurate one, the worst cases. */
#ifndef HFR_REPORT_SUMMARY_H
#define HFR_REPORT_SUMMARY_H

#include <stddef.h>

#include "base/error.h"
#include "study/report_results.h"

typedef enum HfrReportKey {
    HFR_REPORT_SCENE,
    HFR_REPORT_MAP,
    HFR_REPORT_ANGLE,
    HFR_REPORT_TECHNIQUE,
    HFR_REPORT_STEPS,
    HFR_REPORT_REFINE,
    HFR_REPORT_SIZE, /* "WxH" */
    HFR_REPORT_DEVICE
} HfrReportKey;

typedef struct HfrReportValues {
    const char **items; /* point into the rows */
    int count;
} HfrReportValues;

/* Rows matching every non-NULL field; techniques "exact" never match a NULL technique, since
 * the reference's zero error says nothing about cost. */
typedef struct HfrReportView {
    const char *scene, *map, *angle, *technique;
} HfrReportView;

const char *hfr_report_summary_field(const HfrReportRow *row, HfrReportKey key);
/* Distinct non-empty values of key: angles and steps in numeric order, the rest in the order
 * they first appear (compare's own order, which is meaningful for techniques). */
HfrStatus hfr_report_summary_distinct(const HfrReportResults *r, HfrReportKey key,
                                      HfrReportValues *out, HfrError *err);
void hfr_report_summary_values_free(HfrReportValues *v);
int hfr_report_summary_matches(const HfrReportRow *row, const HfrReportView *view);
/* The matching row with the fewest mean fetches whose RMS uv error is below max_rms_texels
 * (ties: lower RMS, then the earlier row); -1 when none. */
int hfr_report_summary_cheapest(const HfrReportResults *r, const HfrReportView *view, double max_rms_texels);
/* The matching row with the lowest RMS uv error (ties: fewer fetches); -1 when none. */
int hfr_report_summary_most_accurate(const HfrReportResults *r, const HfrReportView *view);
/* Up to n row indices with the largest max_uv_texels, largest first, the exact reference and
 * unmeasured rows left out; returns how many. */
int hfr_report_summary_worst(const HfrReportResults *r, int *rows, int n);
/* "pom 32 secant:1": the technique and what sets its cost. */
void hfr_report_summary_label(const HfrReportRow *row, char *out, size_t size);

#endif
