/* hfr report: the one self-contained HTML page (inline CSS and one inline script, images as data: URIs,
 * no external references), so that it reads offline from a file:// URL or an attachment. */
#ifndef HFR_REPORT_HTML_H
#define HFR_REPORT_HTML_H

#include "base/error.h"
#include "study/report_results.h"
#include "study/report_text.h"

#define HFR_REPORT_MAX_NOTES 16
#define HFR_REPORT_WORST 6              /* heat maps shown for this many worst configurations */
#define HFR_REPORT_GOOD_RMS_TEXELS 0.5 /* the summary's bound on RMS uv error */

/* What the user should hear about on stderr (absent plots, skipped files); the command prints. */
typedef struct HfrReportNotes {
    char lines[HFR_REPORT_MAX_NOTES][1024];
    int count;
} HfrReportNotes;

/* Appends the page for the rows read from dir/results.csv; plots, grids and heat maps are
 * read from dir/plots/, dir/grids/ and dir/images/ where present. */
HfrStatus hfr_report_html_build(const char *dir, const HfrReportResults *r, HfrReportText *page,
                                HfrReportNotes *notes, HfrError *err);

#endif
