/* hfr report: PNG files embedded in the page as base64 data: URIs (the page needs no server). */
#ifndef HFR_REPORT_EMBED_H
#define HFR_REPORT_EMBED_H

#include <stddef.h>

#include "base/error.h"
#include "study/report_text.h"

/* Appends the RFC 4648 base64 of data (with padding, no line breaks). */
void hfr_report_embed_base64(HfrReportText *t, const unsigned char *data, size_t size);
/* Appends "data:image/png;base64,..." of the file at path; HFR_ERR_IO when unreadable,
 * HFR_ERR_INPUT when it does not start with the PNG signature. *width: its pixels across (0
 * when its header is short). */
HfrStatus hfr_report_embed_png(HfrReportText *t, const char *path, int *width, HfrError *err);

typedef struct HfrReportFiles {
    char **names; /* file names (not paths), sorted bytewise so the page is deterministic */
    int count;
} HfrReportFiles;

/* The *.png files in dir; an absent dir gives none. */
HfrStatus hfr_report_embed_list(const char *dir, HfrReportFiles *files, HfrError *err);
void hfr_report_embed_list_free(HfrReportFiles *files);

#endif
