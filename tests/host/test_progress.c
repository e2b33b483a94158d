/* Progress (host/base/progress.c) and a CPU device's strip sizes (host/render/cpu_strips.c),
 * on an injected clock and stream: the line counts the work with its unit, the elapsed time and
 * an ETA from the pace so far, stays under 80 columns, and off a terminal comes a decile or
 * every few seconds; the strips learn the frame's pace and aim at 0.5 s a launch. */
#include <stdio.h>
#include <string.h>

#include "base/progress.h"
#include "render/cpu_strips.h"
#include "test_util.h"

static void test_format(void)
{
    char line[128];
    /* 3.5 of 8.3 Mpx in 3 s: 4.8 Mpx to go at 1.17 Mpx/s, 4.1 s */
    hfr_progress_format(line, sizeof line, "render", "px", 3.5e6, 8.3e6, 3.0, 0);
    CHECK(strcmp(line, "render:  42% 3.5/8.3 Mpx, 0:03 elapsed, ETA 0:04") == 0);
    hfr_progress_format(line, sizeof line, "grid", "images", 3, 12, 75.0, 0);
    CHECK(strcmp(line, "grid:  25% 3/12 images, 1:15 elapsed, ETA 3:45") == 0);
    hfr_progress_format(line, sizeof line, "tessellate", "tri", 20000, 462344, 1.0, 0);
    CHECK_STR_CONTAINS(line, "20.0/462.3 ktri");
    hfr_progress_format(line, sizeof line, "gen", "patterns", 0, 5, 0.5, 0);
    CHECK_STR_CONTAINS(line, "ETA --:--"); /* nothing done: no pace yet */
    hfr_progress_format(line, sizeof line, "gen", "patterns", 5, 5, 9.0, 0);
    CHECK_STR_CONTAINS(line, "100% 5/5 patterns, 0:09 elapsed, ETA 0:00");
    /* the bar: 42 % of its width filled, the whole line 79 columns */
    hfr_progress_format(line, sizeof line, "render", "px", 3.5e6, 8.3e6, 3.0, 1);
    CHECK(strncmp(line, "render [=", 9) == 0 && strlen(line) <= HFR_PROGRESS_WIDTH);
    CHECK_STR_CONTAINS(line, "]  42% 3.5/8.3 Mpx, 0:03 elapsed, ETA 0:04");
    /* a long label, a long job: the bar gives way, the line never passes 79 columns */
    hfr_progress_format(line, sizeof line, "compare", "configurations", 1, 1200, 4000.0, 1);
    CHECK(strlen(line) <= HFR_PROGRESS_WIDTH);
    CHECK_STR_CONTAINS(line, "1/1200 configurations, 1:06:40 elapsed, ETA 1332:");
    hfr_progress_format(line, sizeof line, "a-label-that-is-far-too-long-for-any-progress-line-at-all",
                        "configurations", 1, 1200, 4000.0, 1);
    CHECK(strlen(line) == HFR_PROGRESS_WIDTH);
}

static double fake_now;
static double fake_clock(void) { return fake_now; }

/* A job on the fake clock, off a terminal; returns the lines it printed. */
static int run_job(int force, double seconds_per_step, int steps, char *text, size_t size)
{
    FILE *out = tmpfile();
    HfrProgress p;
    fake_now = 100.0;
    hfr_progress_begin(&p, "render", "px", steps * 1000.0, 0, force);
    p.clock = fake_clock, p.out = out, p.tty = 0, p.start = p.last_line = fake_now;
    for (int i = 1; i <= steps; i++) {
        fake_now += seconds_per_step;
        hfr_progress_update(&p, i * 1000.0);
    }
    hfr_progress_end(&p);
    rewind(out);
    size_t n = fread(text, 1, size - 1, out);
    text[n] = '\0';
    fclose(out);
    int lines = 0;
    for (const char *c = text; *c; c++)
        lines += *c == '\n';
    return lines;
}

static void test_lines_off_a_terminal(void)
{
    char text[8192];
    /* 80 steps of 0.125 s: a line a decile from the first second on */
    int lines = run_job(0, 0.125, 80, text, sizeof text);
    CHECK(lines == 10);
    CHECK_STR_CONTAINS(text, "render:  10% 8.0/80.0 kpx, 0:01 elapsed, ETA 0:09\n");
    CHECK_STR_CONTAINS(text, "render:  50% 40.0/80.0 kpx, 0:05 elapsed, ETA 0:05\n");
    CHECK_STR_CONTAINS(text, "render: 100% 80.0/80.0 kpx, 0:10 elapsed, ETA 0:00\n");
    /* forced: from the first step on */
    lines = run_job(1, 0.001, 100, text, sizeof text);
    CHECK(lines == 11 && strncmp(text, "render:   1% ", 13) == 0);
    /* unforced and over within a second: nothing */
    CHECK(run_job(0, 0.001, 100, text, sizeof text) == 0);
    /* 4 steps of 12 s: a decile each, and still at least a line every 5 s in a long step */
    CHECK(run_job(0, 12.0, 4, text, sizeof text) == 4);
    /* 1000 steps of 0.1 s: the deciles and, between them, every HFR_PROGRESS_LINE_SECONDS */
    lines = run_job(0, 0.1, 1000, text, sizeof text);
    CHECK(lines >= 20 && lines <= 21);
}

static void test_time(void)
{
    char t[32];
    hfr_progress_time(t, sizeof t, 0.4);
    CHECK(strcmp(t, "0:00") == 0);
    hfr_progress_time(t, sizeof t, 59.6);
    CHECK(strcmp(t, "1:00") == 0);
    hfr_progress_time(t, sizeof t, 3725.0);
    CHECK(strcmp(t, "1:02:05") == 0);
}

/* A frame of 2160 rows at a pace of rows_per_second: the launches and their longest. */
static int simulate_strips(double target, double rows_per_second, double *longest)
{
    HfrCpuStrips s;
    hfr_cpu_strips_init(&s, 2160, 4, target, 1096);
    *longest = 0;
    int launches = 0;
    for (int row = 0; row < 2160;) {
        int rows = hfr_cpu_strips_rows(&s, row);
        CHECK(rows > 0 && (rows % 4 == 0 || row + rows == 2160));
        double t = rows / rows_per_second;
        *longest = t > *longest ? t : *longest;
        hfr_cpu_strips_done(&s, row, rows, t);
        row += rows;
        launches++;
    }
    return launches;
}

static void test_strips(void)
{
    double longest;
    /* 8.6 s for 2160 rows: the first 1/16 (0.54 s), then launches of at most ~0.5 s */
    int n = simulate_strips(0.5, 2160 / 8.6, &longest);
    CHECK(n >= 15 && n <= 19);
    CHECK(longest < 0.7);
    /* a frame of 0.3 s: the first 1/16, then the rest at once */
    CHECK(simulate_strips(0.5, 2160 / 0.3, &longest) == 2);
    /* target 0: the fixed strips of old (1096 rows: two launches) */
    CHECK(simulate_strips(0.0, 2160 / 8.6, &longest) == 2);
    /* cheap first rows (the sky) do not make a launch more than 4x the one before */
    HfrCpuStrips s;
    hfr_cpu_strips_init(&s, 2160, 4, 0.5, 0);
    CHECK(hfr_cpu_strips_rows(&s, 0) == 136);
    hfr_cpu_strips_done(&s, 0, 136, 0.1); /* 1360 rows/s: frame > 1 s, wants 680 rows */
    CHECK(hfr_cpu_strips_rows(&s, 136) == 544);
    hfr_cpu_strips_done(&s, 136, 544, 2.0); /* 272 rows/s: 136 rows for 0.5 s */
    CHECK(hfr_cpu_strips_rows(&s, 680) == 136);
}

int main(void)
{
    test_format();
    test_time();
    test_lines_off_a_terminal();
    test_strips();
    return test_report("test_progress");
}
