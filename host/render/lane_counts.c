#include "render/lane_counts.h"

#include <stdlib.h>

#include "cl/cl_errors.h"
#include "cl/cl_launch.h"
#include "shared/hfr_march_simd_lanes.h"

enum { COUNT_WORDS = 3 * HFR_LANE_COUNT_SLOTS };

HfrStatus hfr_lane_counts_create(cl_context context, cl_mem *counts, HfrError *err)
{
    /* zeros copied in rather than clEnqueueFillBuffer, which Oclgrind's uninitialised-read
     * check does not count as writing (docs/hardening.md) */
    static const cl_uint zeros[COUNT_WORDS];
    return hfr_cl_launch_buffer(context, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, sizeof zeros,
                                (void *)zeros, "lane counters", counts, err);
}

HfrStatus hfr_lane_counts_read(cl_command_queue queue, cl_mem counts, unsigned long long *issued,
                               unsigned long long *useful, unsigned long long *setups, HfrError *err)
{
    cl_uint *words = malloc(COUNT_WORDS * sizeof *words);
    if (!words)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "lane counters: out of host memory");
    cl_int rc = clEnqueueReadBuffer(queue, counts, CL_TRUE, 0, COUNT_WORDS * sizeof *words, words,
                                    0, NULL, NULL);
    *issued = *useful = *setups = 0;
    for (int i = 0; rc == CL_SUCCESS && i < HFR_LANE_COUNT_SLOTS; i++) {
        *issued += words[3 * i];
        *useful += words[3 * i + 1];
        *setups += words[3 * i + 2];
    }
    free(words);
    return rc == CL_SUCCESS ? HFR_OK : hfr_cl_errors_fail(err, "clEnqueueReadBuffer(lane counters)", rc);
}
