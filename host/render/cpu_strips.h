/* The rows of each launch of a frame on a CPU device, sized from the launches before it so that
 * one takes about HFR_CPU_STRIP_SECONDS: the progress bar moves that often, and the launches
 * stay long enough that PoCL's threads meeting between them costs little (bench/simd_notes.md,
 * "Launch size"; docs/decisions.md, "Progress"). Pixels do not depend on the strips: each is
 * whole rows of whole packet blocks. */
#ifndef HFR_CPU_STRIPS_H
#define HFR_CPU_STRIPS_H

#include "base/error.h"

#define HFR_CPU_STRIP_SECONDS 0.5
/* the first launch: this fraction of the frame's rows, to learn the frame's pace */
#define HFR_CPU_STRIP_FIRST_FRACTION 16
/* a frame the first launch says ends within this: the rest in one launch (no bar to move) */
#define HFR_CPU_STRIP_SHORT_FRAME 1.0
/* a launch takes at most this many times the rows of the one before (cheap rows first) */
#define HFR_CPU_STRIP_GROWTH 4

typedef struct HfrCpuStrips {
    int height, block; /* the frame's rows; a launch's rows are a multiple of block */
    int fixed_rows;    /* > 0: every launch this many rows (target 0: the old fixed strips) */
    double target;     /* seconds a launch */
    int next;          /* rows of the next launch, before the clamp to what is left */
    int launches;
} HfrCpuStrips;

/* target: seconds a launch, else fixed_rows a launch when target <= 0. */
void hfr_cpu_strips_init(HfrCpuStrips *s, int height, int block, double target, int fixed_rows);
/* Rows of the launch that starts at row. */
int hfr_cpu_strips_rows(const HfrCpuStrips *s, int row);
/* The launch at row took rows in seconds: sizes the next. */
void hfr_cpu_strips_done(HfrCpuStrips *s, int row, int rows, double seconds);
/* $HFR_CPU_STRIP_SECONDS if set (seconds in [0, 60]; 0: the fixed strips, for measuring the
 * cost), else HFR_CPU_STRIP_SECONDS; another value is one line, exit 2. */
HfrStatus hfr_cpu_strips_target(double *seconds, HfrError *err);

#endif
