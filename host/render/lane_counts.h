/* The packet march's lane counters (a -DHFR_COUNT_LANES build of march_simd.cl): a zeroed
 * buffer of HFR_LANE_COUNT_SLOTS (issued, useful, set-ups) triples of uints, which the march's
 * work-items add into, and their sums. Lane utilisation = useful / issued lane-iterations of the
 * march loops (the linear search's samples, the refinement's sampled estimates, the exact walk's
 * visits); set-ups = packets of rays computed (a block loaded, or a refill), what refilling
 * costs. */
#ifndef HFR_LANE_COUNTS_H
#define HFR_LANE_COUNTS_H

#include <CL/cl.h>

#include "base/error.h"

HfrStatus hfr_lane_counts_create(cl_context context, cl_mem *counts, HfrError *err);
/* Blocking read of the sums over every slot. */
HfrStatus hfr_lane_counts_read(cl_command_queue queue, cl_mem counts, unsigned long long *issued,
                               unsigned long long *useful, unsigned long long *setups, HfrError *err);

#endif
