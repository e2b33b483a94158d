#define _POSIX_C_SOURCE 200809L
#include "base/progress.h"
#include "base/clock.h"

#include <math.h>
#include <string.h>
#include <unistd.h>

void hfr_progress_begin(HfrProgress *p, const char *label, const char *unit, double total,
                        int quiet, int force)
{
    memset(p, 0, sizeof *p);
    p->label = label;
    p->unit = unit;
    p->total = total > 0 ? total : 1;
    p->quiet = quiet;
    p->force = force;
    p->tty = isatty(STDERR_FILENO);
    p->last_decile = -1;
    p->clock = hfr_clock_seconds;
    p->out = stderr;
    p->start = p->last_line = p->clock();
}

int hfr_progress_wanted(int quiet, int force)
{
    return !quiet && (force || isatty(STDERR_FILENO));
}

void hfr_progress_time(char *out, size_t size, double seconds)
{
    long s = seconds > 0 ? (long)(seconds + 0.5) : 0;
    if (s >= 3600)
        snprintf(out, size, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
    else
        snprintf(out, size, "%ld:%02ld", s / 60, s % 60);
}

/* "1.2/8.3 Mpx": a prefix from the total's size, so both counts read alike. */
static void counts(char *out, size_t size, double done, double total, const char *unit)
{
    if (total >= 1e6)
        snprintf(out, size, "%.1f/%.1f M%s", done / 1e6, total / 1e6, unit);
    else if (total >= 1e4)
        snprintf(out, size, "%.1f/%.1f k%s", done / 1e3, total / 1e3, unit);
    else
        snprintf(out, size, "%.0f/%.0f %s", done, total, unit);
}

/* The ETA from the rate so far: the rest of the work at the pace of what is done. */
static void eta(char *out, size_t size, double done, double total, double elapsed)
{
    if (done <= 0 || elapsed <= 0)
        snprintf(out, size, "--:--");
    else
        hfr_progress_time(out, size, done >= total ? 0.0 : elapsed * (total - done) / done);
}

char *hfr_progress_format(char *out, size_t size, const char *label, const char *unit, double done,
                          double total, double elapsed, int bar)
{
    if (size == 0)
        return out;
    total = total > 0 ? total : 1;
    done = done < 0 ? 0 : done > total ? total : done;
    char count[48], spent[24], left[24], text[128];
    counts(count, sizeof count, done, total, unit);
    hfr_progress_time(spent, sizeof spent, elapsed);
    eta(left, sizeof left, done, total, elapsed);
    int percent = (int)floor(100.0 * done / total);
    snprintf(text, sizeof text, "%3d%% %s, %s elapsed, ETA %s", percent, count, spent, left);
    int width = HFR_PROGRESS_WIDTH - (int)strlen(label) - 4 - (int)strlen(text); /* " [" "] " */
    width = width > 30 ? 30 : width;
    char line[512];
    int filled = percent * width / 100;
    if (!bar || width < 5)
        snprintf(line, sizeof line, "%s: %s", label, text);
    else
        snprintf(line, sizeof line, "%s [%.*s%*s] %s", label, filled,
                 "==============================", width - filled, "", text);
    size_t room = size < HFR_PROGRESS_WIDTH + 1 ? size : HFR_PROGRESS_WIDTH + 1;
    size_t len = strlen(line) < room - 1 ? strlen(line) : room - 1; /* a long label: cut */
    memcpy(out, line, len);
    out[len] = '\0';
    return out;
}

static void show(HfrProgress *p, double elapsed)
{
    char line[HFR_PROGRESS_WIDTH + 1];
    hfr_progress_format(line, sizeof line, p->label, p->unit, p->done, p->total, elapsed, p->tty);
    if (p->tty)
        fprintf(p->out, "\r%-*s", HFR_PROGRESS_WIDTH, line); /* over a longer earlier line */
    else
        fprintf(p->out, "%s\n", line);
    fflush(p->out);
    p->shown = 1;
}

void hfr_progress_update(HfrProgress *p, double done)
{
    p->done = done;
    if (p->quiet)
        return;
    double now = p->clock(), elapsed = now - p->start;
    if (!p->force && elapsed < 1.0)
        return;
    int decile = (int)floor(10.0 * (done < p->total ? done : p->total) / p->total);
    if (!p->tty && decile <= p->last_decile && now - p->last_line < HFR_PROGRESS_LINE_SECONDS)
        return; /* off a terminal, a line a decile or every few seconds */
    p->last_decile = decile;
    p->last_line = now;
    show(p, elapsed);
}

void hfr_progress_print(HfrProgress *p, const char *line)
{
    int redraw = p->shown && p->tty;
    if (redraw) /* the bar's line cleared first */
        fprintf(p->out, "\r%-*s\r", HFR_PROGRESS_WIDTH, "");
    fprintf(p->out, "%s\n", line);
    if (redraw)
        show(p, p->clock() - p->start);
    else
        fflush(p->out);
}

void hfr_progress_end(HfrProgress *p)
{
    if (p->shown && p->tty)
        fputc('\n', p->out);
}
