/* hfr report's "All results" table: every row of results.csv, sortable by a click on a header
 * (numbers as numbers) and filtered by a text box, by one inline script (no network); it scrolls
 * inside its own box, so the page keeps its width. The address's #sort=COLUMN[:desc] and
 * #filter=TEXT are applied on load, so a link (and a headless browser) can open it sorted. */
#ifndef HFR_REPORT_TABLE_H
#define HFR_REPORT_TABLE_H

#include "study/report_results.h"
#include "study/report_text.h"

/* The table's style rules, for the page's <style>. */
extern const char *const hfr_report_table_style;
/* Appends the section: heading, filter box, table and its script. */
void hfr_report_table_results(HfrReportText *t, const HfrReportResults *r);

#endif
