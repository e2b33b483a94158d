#include "cl/simd_width.h"
#include "shared/hfr_march_simd_lanes.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int hfr_simd_width_of_device(cl_uint native, cl_uint preferred)
{
    cl_uint width = native ? native : preferred;
    return width >= 16 ? 16 : 8;
}

/* $name as one of the two values a and b (as text); *value unchanged when unset or empty. */
static HfrStatus env_choice(const char *name, int a, int b, int *value, HfrError *err)
{
    const char *env = getenv(name);
    if (!env || !*env)
        return HFR_OK;
    char sa[16], sb[16];
    snprintf(sa, sizeof sa, "%d", a);
    snprintf(sb, sizeof sb, "%d", b);
    if (strcmp(env, sa) == 0)
        *value = a;
    else if (strcmp(env, sb) == 0)
        *value = b;
    else
        return hfr_error_set(err, HFR_ERR_INPUT, "%s=%s: expected %d or %d", name, env, a, b);
    return HFR_OK;
}

HfrStatus hfr_simd_width_choose(const HfrClDevice *device, HfrSimdBuild *b, HfrError *err)
{
    /* the caller's choice wins over the environment, which wins over the device */
    int lanes = hfr_simd_width_of_device(device->float_width_native, device->float_width_preferred);
    int refill = HFR_SIMD_REFILL, count = 0; /* the kernels' default (off: simd_notes.md) */
    if (env_choice("HFR_SIMD_LANES", 8, 16, &lanes, err) ||
        env_choice("HFR_SIMD_REFILL", 0, 1, &refill, err) ||
        env_choice("HFR_COUNT_LANES", 0, 1, &count, err))
        return err->status;
    if (b->lanes == 0)
        b->lanes = lanes;
    if (b->refill < 0)
        b->refill = refill;
    if (b->count < 0)
        b->count = count;
    if (b->lanes != 8 && b->lanes != 16)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "packet kernels: %d lanes asked (8 or 16)", b->lanes);
    return HFR_OK;
}

void hfr_simd_width_options(const HfrSimdBuild *b, char *buf, size_t size)
{
    snprintf(buf, size, "-DHFR_SIMD_LANES=%d -DHFR_SIMD_REFILL=%d%s", b->lanes, b->refill ? 1 : 0,
             b->count ? " -DHFR_COUNT_LANES" : "");
}
