/* The packet kernels' build (host/cl/simd_width.c): the lanes follow the device's float vector
 * width (8 on AVX2, 16 on AVX-512, 8 for anything narrower), the caller's choice beats
 * $HFR_SIMD_LANES / $HFR_SIMD_REFILL / $HFR_COUNT_LANES, which beat the device, a bad value is
 * an input error naming its variable, and the options name every choice (they are in the
 * program cache key, so each build has its own binary). */
#define _DEFAULT_SOURCE
#include <stdlib.h>
#include <string.h>

#include "cl/simd_width.h"
#include "test_util.h"

static void test_device_width(void)
{
    CHECK(hfr_simd_width_of_device(16, 16) == 16); /* AVX-512 */
    CHECK(hfr_simd_width_of_device(8, 8) == 8);    /* AVX2 */
    CHECK(hfr_simd_width_of_device(4, 4) == 8);    /* SSE: the narrowest packet there is */
    CHECK(hfr_simd_width_of_device(0, 16) == 16);  /* no native width: the preferred one */
    CHECK(hfr_simd_width_of_device(0, 0) == 8);
    CHECK(hfr_simd_width_of_device(32, 1) == 16);
}

static HfrStatus choose(int native, int lanes, int refill, int count, HfrSimdBuild *b, HfrError *err)
{
    HfrClDevice dev;
    memset(&dev, 0, sizeof dev);
    dev.float_width_native = dev.float_width_preferred = (cl_uint)native;
    b->lanes = lanes, b->refill = refill, b->count = count;
    hfr_error_clear(err);
    return hfr_simd_width_choose(&dev, b, err);
}

static void test_choice(void)
{
    HfrSimdBuild b;
    HfrError err;
    unsetenv("HFR_SIMD_LANES"), unsetenv("HFR_SIMD_REFILL"), unsetenv("HFR_COUNT_LANES");
    CHECK(choose(16, 0, -1, -1, &b, &err) == HFR_OK && b.lanes == 16 && b.refill == 0 && b.count == 0);
    CHECK(choose(8, 0, -1, -1, &b, &err) == HFR_OK && b.lanes == 8);
    setenv("HFR_SIMD_LANES", "8", 1), setenv("HFR_SIMD_REFILL", "1", 1), setenv("HFR_COUNT_LANES", "1", 1);
    CHECK(choose(16, 0, -1, -1, &b, &err) == HFR_OK && b.lanes == 8 && b.refill == 1 && b.count == 1);
    CHECK(choose(16, 16, 0, 0, &b, &err) == HFR_OK && b.lanes == 16 && b.refill == 0 && b.count == 0);
    const char *bad[][2] = {{"HFR_SIMD_LANES", "12"}, {"HFR_SIMD_REFILL", "yes"}, {"HFR_COUNT_LANES", "2"}};
    for (int i = 0; i < 3; i++) {
        unsetenv("HFR_SIMD_LANES"), unsetenv("HFR_SIMD_REFILL"), unsetenv("HFR_COUNT_LANES");
        setenv(bad[i][0], bad[i][1], 1);
        CHECK(choose(16, 0, -1, -1, &b, &err) == HFR_ERR_INPUT);
        CHECK(strstr(err.message, bad[i][0]) != NULL && strstr(err.message, bad[i][1]) != NULL);
    }
    unsetenv("HFR_SIMD_LANES"), unsetenv("HFR_SIMD_REFILL"), unsetenv("HFR_COUNT_LANES");
}

static void test_options(void)
{
    char o[128];
    HfrSimdBuild b = {8, 1, 0};
    hfr_simd_width_options(&b, o, sizeof o);
    CHECK(strcmp(o, "-DHFR_SIMD_LANES=8 -DHFR_SIMD_REFILL=1") == 0);
    HfrSimdBuild c = {16, 0, 1};
    hfr_simd_width_options(&c, o, sizeof o);
    CHECK(strcmp(o, "-DHFR_SIMD_LANES=16 -DHFR_SIMD_REFILL=0 -DHFR_COUNT_LANES") == 0);
}

int main(void)
{
    test_device_width();
    test_choice();
    test_options();
    return test_report("test_simd_width");
}
