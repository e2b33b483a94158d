/* Which variant of the per-pixel stages' kernels (march, shade) a device gets: one work-item
 * per pixel (hfr_march in march.cl, hfr_shade in shade.cl) for GPUs, packets of pixels in vector
 * lanes (hfr_march_simd, hfr_shade_simd) for CPUs, where PoCL would otherwise run one pixel
 * per core at a time. $HFR_KERNEL_VARIANT=plain|simd overrides (tests, bench, Oclgrind). */
#ifndef HFR_KERNEL_VARIANT_H
#define HFR_KERNEL_VARIANT_H

#include <CL/cl.h>

#include "base/error.h"

typedef enum HfrKernelVariant {
    HFR_KERNEL_VARIANT_PLAIN = 0,
    HFR_KERNEL_VARIANT_SIMD = 1
} HfrKernelVariant;

/* The variant for a device of this type, or the one $HFR_KERNEL_VARIANT names. */
HfrStatus hfr_kernel_variant_choose(cl_device_type type, HfrKernelVariant *variant, HfrError *err);
/* Creates kernel `name` (plain) or `name`_simd, as `variant` says, from a program holding it. */
HfrStatus hfr_kernel_variant_create(cl_program program, HfrKernelVariant variant, const char *name,
                                    cl_kernel *kernel, HfrError *err);
/* The variant a kernel is (from its function name). */
HfrKernelVariant hfr_kernel_variant_of(cl_kernel kernel);
/* The packet kernels' shape: lanes per packet (as built, -DHFR_SIMD_LANES; 0: the header's
 * default, what a program built without the option has) and blocks per work-item (the march's
 * queue, HFR_SIMD_QUEUE_BLOCKS; the shade's 1). */
typedef struct HfrSimdLaunch {
    int lanes, item_blocks;
} HfrSimdLaunch;

/* Enqueues a packet kernel over the tile [origin, origin + size): one work-item per
 * shape->item_blocks blocks of lanes / HFR_SIMD_ROWS x HFR_SIMD_ROWS pixels in a row, the
 * tile's bounds set as its four int arguments from `bounds_arg` on. */
HfrStatus hfr_kernel_variant_launch_simd(cl_command_queue queue, cl_kernel kernel, const char *name,
                                         const HfrSimdLaunch *shape, cl_uint bounds_arg,
                                         const size_t origin[2], const size_t size[2],
                                         cl_event *event, HfrError *err);

#endif
