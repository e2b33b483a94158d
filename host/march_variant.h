/* Which march kernel a device gets: the per-pixel kernel (hfr_march, march.cl) for GPUs, the
 * packet kernel (hfr_march_simd, march_simd.cl) for CPUs, where PoCL would otherwise march one
 * pixel per core at a time. $HFR_MARCH_VARIANT=plain|simd overrides (tests, bench). */
#ifndef HFR_MARCH_VARIANT_H
#define HFR_MARCH_VARIANT_H

#include <CL/cl.h>

#include "error.h"

typedef enum HfrMarchVariant {
    HFR_MARCH_VARIANT_PLAIN = 0,
    HFR_MARCH_VARIANT_SIMD = 1
} HfrMarchVariant;

/* The variant for a device of this type, or the one $HFR_MARCH_VARIANT names. */
HfrStatus hfr_march_variant_choose(cl_device_type type, HfrMarchVariant *variant, HfrError *err);
const char *hfr_march_variant_kernel_name(HfrMarchVariant variant);
/* Creates the march kernel of the chosen variant from a program holding march.cl and
 * march_simd.cl. */
HfrStatus hfr_march_variant_kernel(cl_program program, cl_device_type type, cl_kernel *kernel,
                                   HfrError *err);
/* The variant a march kernel is (from its function name). */
HfrMarchVariant hfr_march_variant_of(cl_kernel kernel);

#endif
