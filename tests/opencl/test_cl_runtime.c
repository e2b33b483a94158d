/* Device listing and selection, and the naming of OpenCL status codes. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>

#include "cl/cl_errors.h"
#include "cl/cl_runtime.h"
#include "test_util.h"

static void test_error_names(void)
{
    CHECK(strcmp(hfr_cl_errors_name(CL_OUT_OF_RESOURCES), "CL_OUT_OF_RESOURCES") == 0);
    CHECK(strcmp(hfr_cl_errors_name(CL_INVALID_KERNEL_ARGS), "CL_INVALID_KERNEL_ARGS") == 0);
    CHECK(strcmp(hfr_cl_errors_name(CL_BUILD_PROGRAM_FAILURE), "CL_BUILD_PROGRAM_FAILURE") == 0);
    CHECK(strcmp(hfr_cl_errors_name(-1001), "CL_PLATFORM_NOT_FOUND_KHR") == 0);
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_cl_errors_fail(&err, "clEnqueueNDRangeKernel(march)", CL_OUT_OF_RESOURCES) == HFR_ERR_OPENCL);
    CHECK(strcmp(err.message, "clEnqueueNDRangeKernel(march): CL_OUT_OF_RESOURCES") == 0);
    hfr_error_clear(&err);
    hfr_cl_errors_fail(&err, "clFinish", -9999);
    CHECK_STR_CONTAINS(err.message, "clFinish: unknown OpenCL error (-9999)");
}

/* Selection rules on a made-up listing: index, substring of device or platform, default CPU. */
static void test_selection(void)
{
    HfrClDevice devs[3];
    memset(devs, 0, sizeof devs);
    strcpy(devs[0].name, "Some GPU");
    strcpy(devs[0].platform_name, "Vendor A");
    devs[0].type = CL_DEVICE_TYPE_GPU;
    strcpy(devs[1].name, "pthread-skylake");
    strcpy(devs[1].platform_name, "Portable Computing Language");
    devs[1].type = CL_DEVICE_TYPE_CPU;
    strcpy(devs[2].name, "Another CPU");
    strcpy(devs[2].platform_name, "Vendor B");
    devs[2].type = CL_DEVICE_TYPE_CPU;
    HfrError err;
    int chosen = -1;
    unsetenv("HFR_DEVICE");
    hfr_error_clear(&err);
    CHECK(hfr_cl_runtime_select(devs, 3, NULL, &chosen, &err) == HFR_OK && chosen == 1);
    CHECK(hfr_cl_runtime_select(devs, 3, "2", &chosen, &err) == HFR_OK && chosen == 2);
    CHECK(hfr_cl_runtime_select(devs, 3, "gpu", &chosen, &err) == HFR_OK && chosen == 0);
    CHECK(hfr_cl_runtime_select(devs, 3, "portable", &chosen, &err) == HFR_OK && chosen == 1);
    CHECK(hfr_cl_runtime_select(devs, 3, "7", &chosen, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "--device 7: no such device");
    hfr_error_clear(&err);
    CHECK(hfr_cl_runtime_select(devs, 3, "tpu", &chosen, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "no device name matches");
    hfr_error_clear(&err);
    setenv("HFR_DEVICE", "another", 1);
    CHECK(hfr_cl_runtime_select(devs, 3, NULL, &chosen, &err) == HFR_OK && chosen == 2);
    CHECK(hfr_cl_runtime_select(devs, 3, "0", &chosen, &err) == HFR_OK && chosen == 0);
    setenv("HFR_DEVICE", "nothing-like-it", 1);
    CHECK(hfr_cl_runtime_select(devs, 3, NULL, &chosen, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "HFR_DEVICE nothing-like-it");
    unsetenv("HFR_DEVICE");
    /* the first device when there is no CPU */
    devs[1].type = devs[2].type = CL_DEVICE_TYPE_ACCELERATOR;
    hfr_error_clear(&err);
    CHECK(hfr_cl_runtime_select(devs, 3, NULL, &chosen, &err) == HFR_OK && chosen == 0);
}

static void test_real_listing(void)
{
    HfrClDevice *devs = NULL;
    int count = 0;
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_cl_runtime_list(&devs, &count, &err) == HFR_OK);
    CHECK(count >= 1);
    int cpus = 0;
    for (int i = 0; i < count; i++) {
        CHECK(devs[i].index == i);
        CHECK(devs[i].name[0] != '\0');
        CHECK(devs[i].compute_units >= 1);
        CHECK(devs[i].global_mem > 0);
        cpus += (devs[i].type & CL_DEVICE_TYPE_CPU) != 0;
    }
    CHECK(cpus >= 1); /* PoCL's pthread device */
    if (count >= 1) {
        CHECK(hfr_cl_runtime_has_extension(&devs[0], "cl_khr_int64_base_atomics") ==
              (strstr(devs[0].extensions, "cl_khr_int64_base_atomics") != NULL));
        CHECK(!hfr_cl_runtime_has_extension(&devs[0], "cl_khr_int64"));
    }
    free(devs);
    HfrClContext ctx;
    CHECK(hfr_cl_runtime_open(NULL, &ctx, &err) == HFR_OK);
    CHECK(ctx.queue != NULL);
    hfr_cl_runtime_close(&ctx);
}

int main(void)
{
    test_error_names();
    test_selection();
    test_real_listing();
    return test_report("test_cl_runtime");
}
