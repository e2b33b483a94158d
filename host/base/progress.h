/* Progress on stderr for long jobs: a bar on a terminal, else a line every 10 %.
 * Nothing is shown for jobs that finish within a second, unless forced. */
#ifndef HFR_PROGRESS_H
#define HFR_PROGRESS_H

typedef struct HfrProgress {
    const char *label;
    int total, quiet, force, tty, last_decile, shown;
    double start;
} HfrProgress;

void hfr_progress_begin(HfrProgress *p, const char *label, int total, int quiet, int force);
void hfr_progress_update(HfrProgress *p, int done);
void hfr_progress_end(HfrProgress *p);

#endif
