/* Wall-clock seconds from a monotonic clock, for timings and progress. */
#ifndef HFR_CLOCK_H
#define HFR_CLOCK_H

double hfr_clock_seconds(void);

#endif
