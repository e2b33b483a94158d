/* The page's text buffer: doubling growth, sticky allocation failure, HTML escaping. */
#include "study/report_text.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int reserve(HfrReportText *t, size_t extra)
{
    if (t->failed)
        return 0;
    if (t->len + extra + 1 <= t->cap)
        return 1;
    size_t cap = t->cap ? t->cap : 4096;
    while (cap < t->len + extra + 1)
        cap *= 2;
    char *data = realloc(t->data, cap);
    if (!data) {
        t->failed = 1;
        return 0;
    }
    t->data = data;
    t->cap = cap;
    return 1;
}

void hfr_report_text_append_n(HfrReportText *t, const char *s, size_t n)
{
    if (!reserve(t, n))
        return;
    memcpy(t->data + t->len, s, n);
    t->len += n;
    t->data[t->len] = '\0';
}

void hfr_report_text_append(HfrReportText *t, const char *s)
{
    hfr_report_text_append_n(t, s, strlen(s));
}

void hfr_report_text_appendf(HfrReportText *t, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0 || !reserve(t, (size_t)n))
        return;
    va_start(ap, fmt);
    vsnprintf(t->data + t->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
    t->len += (size_t)n;
}

void hfr_report_text_escape(HfrReportText *t, const char *s)
{
    for (const char *run = s;; s++) {
        const char *entity = NULL;
        switch (*s) {
        case '&': entity = "&amp;"; break;
        case '<': entity = "&lt;"; break;
        case '>': entity = "&gt;"; break;
        case '"': entity = "&quot;"; break;
        case '\'': entity = "&#39;"; break;
        default: break;
        }
        if (!entity && *s)
            continue;
        hfr_report_text_append_n(t, run, (size_t)(s - run));
        if (!entity)
            return;
        hfr_report_text_append(t, entity);
        run = s + 1;
    }
}

void hfr_report_text_free(HfrReportText *t)
{
    free(t->data);
    memset(t, 0, sizeof *t);
}

void hfr_report_text_cell(HfrReportText *t, const char *text)
{
    char *end = NULL;
    if (*text)
        strtod(text, &end);
    hfr_report_text_append(t, end && *end == '\0' ? "<td class=\"n\">" : "<td>");
    hfr_report_text_escape(t, text);
    hfr_report_text_append(t, "</td>");
}
