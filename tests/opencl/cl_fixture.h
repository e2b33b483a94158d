/* The one OpenCL fixture every opencl-tier test uses: opens the PoCL CPU device (the default
 * selection: first CPU device, or $HFR_DEVICE) and builds test kernels from tests/opencl/
 * with kernels/ on the include path. */
#ifndef HFR_CL_FIXTURE_H
#define HFR_CL_FIXTURE_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cl/cl_errors.h"
#include "cl/cl_runtime.h"
#include "base/file_util.h"

typedef struct ClFixture {
    HfrClContext ctx;
    HfrError err;
} ClFixture;

static inline int cl_fixture_open(ClFixture *fx)
{
    hfr_error_clear(&fx->err);
    if (hfr_cl_runtime_open(NULL, &fx->ctx, &fx->err) != HFR_OK) {
        fprintf(stderr, "fixture: %s\n", fx->err.message);
        return 0;
    }
    if (!(fx->ctx.device.type & CL_DEVICE_TYPE_CPU))
        fprintf(stderr, "fixture: warning: %s is not a CPU device\n", fx->ctx.device.name);
    return 1;
}

static inline void cl_fixture_close(ClFixture *fx) { hfr_cl_runtime_close(&fx->ctx); }

/* Builds tests/opencl/<name> (path from HFR_TEST_SOURCE); NULL on failure (log printed). */
static inline cl_program cl_fixture_build_test_file(ClFixture *fx, const char *name)
{
    const char *src_dir = getenv("HFR_TEST_SOURCE");
    char path[4096], options[4200];
    snprintf(path, sizeof path, "%s/opencl/%s", src_dir ? src_dir : "tests", name);
    snprintf(options, sizeof options, "-cl-std=CL1.2 -I %s/../kernels", src_dir ? src_dir : "tests");
    char *source = NULL;
    if (hfr_file_read_all(path, &source, NULL, &fx->err) != HFR_OK) {
        fprintf(stderr, "fixture: %s\n", fx->err.message);
        return NULL;
    }
    cl_int rc;
    const char *sources[1] = {source};
    cl_program program = clCreateProgramWithSource(fx->ctx.context, 1, sources, NULL, &rc);
    free(source);
    if (rc == CL_SUCCESS)
        rc = clBuildProgram(program, 1, &fx->ctx.device.device, options, NULL, NULL);
    if (rc != CL_SUCCESS) {
        static char log[65536];
        log[0] = '\0';
        if (program)
            clGetProgramBuildInfo(program, fx->ctx.device.device, CL_PROGRAM_BUILD_LOG,
                                  sizeof log, log, NULL);
        fprintf(stderr, "fixture: building %s: %s\n%s\n", path, hfr_cl_errors_name(rc), log);
        if (program)
            clReleaseProgram(program);
        return NULL;
    }
    return program;
}

/* Creates a buffer, optionally initialised from host memory. */
static inline cl_mem cl_fixture_buffer(ClFixture *fx, size_t size, const void *init)
{
    cl_int rc;
    cl_mem m = clCreateBuffer(fx->ctx.context, CL_MEM_READ_WRITE | (init ? CL_MEM_COPY_HOST_PTR : 0),
                              size, (void *)init, &rc);
    return rc == CL_SUCCESS ? m : NULL;
}

static inline int cl_fixture_read(ClFixture *fx, cl_mem m, size_t size, void *out)
{
    return clEnqueueReadBuffer(fx->ctx.queue, m, CL_TRUE, 0, size, out, 0, NULL, NULL) == CL_SUCCESS;
}

#endif
