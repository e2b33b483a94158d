/* Distinct values, best and worst configurations: the analysis behind the page's tables. */
#include "study/report_summary.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *hfr_report_summary_field(const HfrReportRow *row, HfrReportKey key)
{
    switch (key) {
    case HFR_REPORT_SCENE: return row->scene;
    case HFR_REPORT_MAP: return row->map;
    case HFR_REPORT_ANGLE: return row->angle;
    case HFR_REPORT_TECHNIQUE: return row->technique;
    case HFR_REPORT_STEPS: return row->steps;
    case HFR_REPORT_REFINE: return row->refine;
    case HFR_REPORT_SIZE: return row->size;
    case HFR_REPORT_DEVICE: return row->device;
    }
    return "";
}

/* "8" < "16" < "16:64" < "32": by the leading number, then bytewise. */
static int compare_numeric(const void *a, const void *b)
{
    const char *sa = *(const char *const *)a, *sb = *(const char *const *)b;
    double da = strtod(sa, NULL), db = strtod(sb, NULL);
    if (da != db)
        return da < db ? -1 : 1;
    return strcmp(sa, sb);
}

static int contains(const HfrReportValues *v, const char *s)
{
    for (int i = 0; i < v->count; i++)
        if (strcmp(v->items[i], s) == 0)
            return 1;
    return 0;
}

HfrStatus hfr_report_summary_distinct(const HfrReportResults *r, HfrReportKey key,
                                      HfrReportValues *out, HfrError *err)
{
    out->count = 0;
    out->items = r->row_count ? malloc((size_t)r->row_count * sizeof *out->items) : NULL;
    if (r->row_count && !out->items)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "report: out of host memory");
    for (int i = 0; i < r->row_count; i++) {
        const char *s = hfr_report_summary_field(&r->rows[i], key);
        if (*s && !contains(out, s))
            out->items[out->count++] = s;
    }
    if ((key == HFR_REPORT_ANGLE || key == HFR_REPORT_STEPS) && out->count > 1)
        qsort(out->items, (size_t)out->count, sizeof *out->items, compare_numeric);
    return HFR_OK;
}

void hfr_report_summary_values_free(HfrReportValues *v)
{
    free(v->items);
    v->items = NULL;
    v->count = 0;
}

static int field_matches(const char *want, const char *have)
{
    return !want || strcmp(want, have) == 0;
}

int hfr_report_summary_matches(const HfrReportRow *row, const HfrReportView *view)
{
    if (!view->technique && strcmp(row->technique, "exact") == 0)
        return 0;
    return field_matches(view->scene, row->scene) && field_matches(view->map, row->map) &&
           field_matches(view->angle, row->angle) && field_matches(view->technique, row->technique);
}

static int measured(const HfrReportRow *row)
{
    return isfinite(row->rms_uv) && isfinite(row->fetches_mean);
}

/* 1 when a is a better pick than b for (primary ascending, secondary ascending). */
static int better(double a1, double a2, double b1, double b2)
{
    return a1 < b1 || (a1 == b1 && a2 < b2);
}

int hfr_report_summary_cheapest(const HfrReportResults *r, const HfrReportView *view, double max_rms_texels)
{
    int best = -1;
    for (int i = 0; i < r->row_count; i++) {
        const HfrReportRow *row = &r->rows[i];
        if (!hfr_report_summary_matches(row, view) || !measured(row) || !(row->rms_uv < max_rms_texels))
            continue;
        if (best < 0 || better(row->fetches_mean, row->rms_uv, r->rows[best].fetches_mean, r->rows[best].rms_uv))
            best = i;
    }
    return best;
}

int hfr_report_summary_most_accurate(const HfrReportResults *r, const HfrReportView *view)
{
    int best = -1;
    for (int i = 0; i < r->row_count; i++) {
        const HfrReportRow *row = &r->rows[i];
        if (!hfr_report_summary_matches(row, view) || !measured(row))
            continue;
        if (best < 0 || better(row->rms_uv, row->fetches_mean, r->rows[best].rms_uv, r->rows[best].fetches_mean))
            best = i;
    }
    return best;
}

/* Insertion into a short list kept in descending max_uv order; equal values keep row order. */
int hfr_report_summary_worst(const HfrReportResults *r, int *rows, int n)
{
    const HfrReportView any = {NULL, NULL, NULL, NULL};
    int count = 0;
    for (int i = 0; i < r->row_count; i++) {
        double v = r->rows[i].max_uv;
        if (!hfr_report_summary_matches(&r->rows[i], &any) || !isfinite(v))
            continue;
        int at = count;
        while (at > 0 && r->rows[rows[at - 1]].max_uv < v)
            at--;
        if (at >= n)
            continue;
        int last = count < n ? count : n - 1;
        memmove(rows + at + 1, rows + at, (size_t)(last - at) * sizeof *rows);
        rows[at] = i;
        count = count < n ? count + 1 : n;
    }
    return count;
}

void hfr_report_summary_label(const HfrReportRow *row, char *out, size_t size)
{
    int refine = row->refine[0] && strcmp(row->refine, "none") != 0;
    snprintf(out, size, "%s%s%s%s%s", row->technique, row->steps[0] ? " " : "", row->steps,
             refine ? " " : "", refine ? row->refine : "");
}
