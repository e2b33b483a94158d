/* hfr report: a growing text buffer for the page, with HTML escaping.
 * An allocation failure sticks in `failed` so that writers need not check every append. */
#ifndef HFR_REPORT_TEXT_H
#define HFR_REPORT_TEXT_H

#include <stddef.h>

typedef struct HfrReportText {
    char *data; /* NUL-terminated */
    size_t len, cap;
    int failed;
} HfrReportText;

void hfr_report_text_append(HfrReportText *t, const char *s);
void hfr_report_text_append_n(HfrReportText *t, const char *s, size_t n);
void hfr_report_text_appendf(HfrReportText *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Appends s with & < > " ' escaped, so that any CSV text is inert in HTML text and attributes. */
void hfr_report_text_escape(HfrReportText *t, const char *s);
/* A table cell: <td>, the text escaped; numbers get class "n" (right-aligned). */
void hfr_report_text_cell(HfrReportText *t, const char *text);
void hfr_report_text_free(HfrReportText *t);

#endif
