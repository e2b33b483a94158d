/* Progress on stderr for long jobs, counted in the work done (pixels, micro-triangles,
 * configurations, images), with the time elapsed and an ETA: a bar redrawn in place on a
 * terminal, else a line every 10 % or every HFR_PROGRESS_LINE_SECONDS. Nothing is shown for
 * jobs that finish within a second, unless forced (--progress). Lines stay under 80 columns. */
#ifndef HFR_PROGRESS_H
#define HFR_PROGRESS_H

#include <stddef.h>
#include <stdio.h>

#define HFR_PROGRESS_WIDTH 79        /* the longest line, in columns */
#define HFR_PROGRESS_LINE_SECONDS 5.0 /* off a terminal: at least a line this often */

typedef struct HfrProgress {
    const char *label; /* "render" */
    const char *unit;  /* "px": counts of 10 000 and more get a k or M prefix */
    double total, done;
    int quiet, force, tty, last_decile, shown;
    double start, last_line;
    double (*clock)(void); /* seconds; hfr_clock_seconds, a test's own */
    FILE *out;             /* stderr; a test's own */
} HfrProgress;

void hfr_progress_begin(HfrProgress *p, const char *label, const char *unit, double total,
                        int quiet, int force);
/* done of total, in the unit: shown if due. */
void hfr_progress_update(HfrProgress *p, double done);
/* A line of the command's own (a configuration's result) while the bar runs: on a terminal,
 * above the bar, which is drawn again under it. */
void hfr_progress_print(HfrProgress *p, const char *line);
/* Ends the bar's line on a terminal. */
void hfr_progress_end(HfrProgress *p);

/* Whether progress shows at all: not --quiet, and stderr a terminal or forced (--progress);
 * for a command's own lines beside the bar (render's output phase). */
int hfr_progress_wanted(int quiet, int force);

/* The line for done of total after elapsed seconds: "render [=====     ]  42% 3.5/8.3 Mpx,
 * 0:03 elapsed, ETA 0:05"; bar 0 leaves the bar out ("render: 42% ..."). At most
 * HFR_PROGRESS_WIDTH columns whatever the label; returns out. */
char *hfr_progress_format(char *out, size_t size, const char *label, const char *unit, double done,
                          double total, double elapsed, int bar);
/* Seconds as m:ss, or h:mm:ss from an hour on. */
void hfr_progress_time(char *out, size_t size, double seconds);

#endif
