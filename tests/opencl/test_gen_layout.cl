/* Reports the device's view of HfrGenParams (size and field offsets) for test_gen_kernel. */
#include "shared/hfr_patterns.h"

#define GEN_OFFSET(field) ((uint)(size_t)&(((HfrGenParams *)0)->field))

__kernel void test_gen_layout(__global uint *out)
{
    out[0] = sizeof(HfrGenParams);
    out[1] = GEN_OFFSET(seed);
    out[2] = GEN_OFFSET(normal_scale);
    out[3] = GEN_OFFSET(param);
}
