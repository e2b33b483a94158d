#include "march_variant.h"

#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cl_build.h"

HfrStatus hfr_march_variant_choose(cl_device_type type, HfrMarchVariant *variant, HfrError *err)
{
    const char *env = getenv("HFR_MARCH_VARIANT");
    /* One work-item per pixel is what GPUs want; CPUs need pixels in vector lanes. */
    *variant = (type & CL_DEVICE_TYPE_CPU) ? HFR_MARCH_VARIANT_SIMD : HFR_MARCH_VARIANT_PLAIN;
    if (!env || !*env)
        return HFR_OK;
    if (strcasecmp(env, "plain") == 0)
        *variant = HFR_MARCH_VARIANT_PLAIN;
    else if (strcasecmp(env, "simd") == 0)
        *variant = HFR_MARCH_VARIANT_SIMD;
    else
        return hfr_error_set(err, HFR_ERR_INPUT, "HFR_MARCH_VARIANT=%s: expected plain or simd", env);
    return HFR_OK;
}

const char *hfr_march_variant_kernel_name(HfrMarchVariant variant)
{
    return variant == HFR_MARCH_VARIANT_SIMD ? "hfr_march_simd" : "hfr_march";
}

HfrStatus hfr_march_variant_kernel(cl_program program, cl_device_type type, cl_kernel *kernel,
                                   HfrError *err)
{
    HfrMarchVariant variant;
    if (hfr_march_variant_choose(type, &variant, err))
        return err->status;
    return hfr_cl_build_kernel(program, hfr_march_variant_kernel_name(variant), kernel, err);
}

HfrMarchVariant hfr_march_variant_of(cl_kernel kernel)
{
    char name[64] = "";
    if (clGetKernelInfo(kernel, CL_KERNEL_FUNCTION_NAME, sizeof name, name, NULL) != CL_SUCCESS)
        return HFR_MARCH_VARIANT_PLAIN;
    return strcmp(name, "hfr_march_simd") == 0 ? HFR_MARCH_VARIANT_SIMD : HFR_MARCH_VARIANT_PLAIN;
}
