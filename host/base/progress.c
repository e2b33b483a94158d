#define _POSIX_C_SOURCE 200809L
#include "base/progress.h"
#include "base/clock.h"

#include <stdio.h>
#include <time.h>
#include <unistd.h>

void hfr_progress_begin(HfrProgress *p, const char *label, int total, int quiet, int force)
{
    p->label = label;
    p->total = total > 0 ? total : 1;
    p->quiet = quiet;
    p->force = force;
    p->tty = isatty(STDERR_FILENO);
    p->last_decile = -1;
    p->shown = 0;
    p->start = hfr_clock_seconds();
}

void hfr_progress_update(HfrProgress *p, int done)
{
    if (p->quiet || (!p->force && hfr_clock_seconds() - p->start < 1.0))
        return;
    int percent = (int)(100.0 * done / p->total);
    if (p->tty) {
        int filled = percent * 30 / 100;
        fprintf(stderr, "\r%s [%.*s%*s] %3d%%", p->label, filled, "==============================",
                30 - filled, "", percent);
        p->shown = 1;
    } else if (percent / 10 > p->last_decile) {
        p->last_decile = percent / 10;
        fprintf(stderr, "%s: %d%%\n", p->label, p->last_decile * 10);
    }
    fflush(stderr);
}

void hfr_progress_end(HfrProgress *p)
{
    if (p->shown && p->tty)
        fputc('\n', stderr);
}
