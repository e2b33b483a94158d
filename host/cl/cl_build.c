#define _POSIX_C_SOURCE 200809L
#include "cl/cl_build.h"
#include "base/clock.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "base/stderr_capture.h"
#include "cl/cl_errors.h"
#include "cl/kernel_assembly.h"
#include "cl/program_cache.h"

static int echo_compiler; /* hfr_cl_build_echo_compiler */

void hfr_cl_build_echo_compiler(int on) { echo_compiler = on; }

/* clBuildProgram with what the compiler prints on fd 2 held back (base/stderr_capture.h):
 * *printed gets it (malloc'd, or NULL) for a failure's message; --verbose echoes it. */
static cl_int build_quietly(HfrClContext *ctx, cl_program program, const char *options,
                            char **printed)
{
    HfrStderrCapture capture;
    hfr_stderr_capture_begin(&capture);
    cl_int rc = clBuildProgram(program, 1, &ctx->device.device, options, NULL, NULL);
    *printed = hfr_stderr_capture_end(&capture);
    if (echo_compiler && rc == CL_SUCCESS && *printed && **printed)
        fprintf(stderr, "compiler output (%s):\n%s", ctx->device.name, *printed);
    return rc;
}

static HfrStatus build_failure(HfrClContext *ctx, cl_program program, cl_int rc,
                               const char *printed, HfrError *err)
{
    size_t size = 0;
    clGetProgramBuildInfo(program, ctx->device.device, CL_PROGRAM_BUILD_LOG, 0, NULL, &size);
    char *log = malloc(size + 1);
    if (log && clGetProgramBuildInfo(program, ctx->device.device, CL_PROGRAM_BUILD_LOG, size,
                                     log, NULL) == CL_SUCCESS) {
        log[size] = '\0';
        hfr_error_set(err, HFR_ERR_OPENCL, "kernel build failed on %s (%s); build log:\n%s%s%s",
                      ctx->device.name, hfr_cl_errors_name(rc), log,
                      printed && *printed ? "\ncompiler output:\n" : "", printed ? printed : "");
    } else {
        hfr_cl_errors_fail(err, "clBuildProgram", rc);
    }
    free(log);
    return err->status;
}

static HfrStatus build(HfrClContext *ctx, cl_program program, const char *options, HfrError *err)
{
    char *printed = NULL;
    cl_int rc = build_quietly(ctx, program, options, &printed);
    if (rc == CL_BUILD_PROGRAM_FAILURE || rc == CL_INVALID_BUILD_OPTIONS)
        build_failure(ctx, program, rc, printed, err);
    else if (rc != CL_SUCCESS)
        hfr_cl_errors_fail(err, "clBuildProgram", rc);
    free(printed);
    return err->status;
}

/* A cached binary that the driver refuses is treated as a miss. */
static cl_program program_from_cache(HfrClContext *ctx, const HfrProgramCacheKey *key,
                                     const char *options)
{
    unsigned char *binary = NULL;
    size_t size = 0;
    if (!hfr_program_cache_load(key, &binary, &size))
        return NULL;
    cl_int rc, bin_status;
    const unsigned char *bins[1] = {binary};
    cl_program program = clCreateProgramWithBinary(ctx->context, 1, &ctx->device.device, &size,
                                                   bins, &bin_status, &rc);
    free(binary);
    if (rc != CL_SUCCESS || bin_status != CL_SUCCESS)
        return NULL;
    char *printed = NULL;
    rc = build_quietly(ctx, program, options, &printed);
    free(printed);
    if (rc != CL_SUCCESS) {
        clReleaseProgram(program);
        return NULL;
    }
    return program;
}

static void store_binary(HfrClContext *ctx, cl_program program, const HfrProgramCacheKey *key,
                         HfrBuildInfo *info)
{
    (void)ctx;
    size_t size = 0;
    if (clGetProgramInfo(program, CL_PROGRAM_BINARY_SIZES, sizeof size, &size, NULL) != CL_SUCCESS ||
        size == 0)
        return;
    unsigned char *binary = malloc(size);
    unsigned char *bins[1] = {binary};
    HfrError ignored; /* a cache that cannot be written only costs the next run a build */
    hfr_error_clear(&ignored);
    if (binary && clGetProgramInfo(program, CL_PROGRAM_BINARIES, sizeof bins, bins, NULL) == CL_SUCCESS)
        info->cache_stored = hfr_program_cache_store(key, binary, size, &ignored) == HFR_OK;
    free(binary);
}

/* The context's program for this key (retained for the caller), or NULL. */
static cl_program program_from_context(HfrClContext *ctx, const char *id)
{
    for (int i = 0; i < HFR_CL_PROGRAM_SLOTS; i++)
        if (ctx->programs[i].program && strcmp(ctx->programs[i].id, id) == 0) {
            clRetainProgram(ctx->programs[i].program);
            return ctx->programs[i].program;
        }
    return NULL;
}

/* Keeps a reference in a free slot (or the oldest's, released). */
static void keep_in_context(HfrClContext *ctx, const char *id, cl_program program)
{
    int slot = HFR_CL_PROGRAM_SLOTS - 1;
    for (int i = 0; i < HFR_CL_PROGRAM_SLOTS; i++)
        if (!ctx->programs[i].program) {
            slot = i;
            break;
        }
    if (ctx->programs[slot].program)
        clReleaseProgram(ctx->programs[slot].program);
    clRetainProgram(program);
    snprintf(ctx->programs[slot].id, sizeof ctx->programs[slot].id, "%s", id);
    ctx->programs[slot].program = program;
}

void hfr_cl_build_forget(HfrClContext *ctx)
{
    for (int i = 0; i < HFR_CL_PROGRAM_SLOTS; i++)
        if (ctx->programs[i].program)
            clReleaseProgram(ctx->programs[i].program);
    memset(ctx->programs, 0, sizeof ctx->programs);
}

HfrStatus hfr_cl_build_program(HfrClContext *ctx, const char *const *files, int file_count,
                               const char *options, int use_cache, cl_program *program,
                               HfrBuildInfo *info, HfrError *err)
{
    double start = hfr_clock_seconds();
    memset(info, 0, sizeof *info);
    *program = NULL;
    char all_options[1024];
    snprintf(all_options, sizeof all_options, "-cl-std=CL1.2%s%s", options ? " " : "",
             options ? options : "");
    char *source = NULL;
    if (hfr_kernel_assembly_build(files, file_count, &source, err) != HFR_OK)
        return err->status;
    HfrProgramCacheKey key;
    hfr_program_cache_key(&ctx->device, all_options, source, &key);
    snprintf(info->cache_file, sizeof info->cache_file, "%s", key.file);
    char id[33];
    hfr_program_cache_hash(key.text, strlen(key.text), id);
    if (use_cache && (*program = program_from_context(ctx, id)) != NULL) {
        info->from_cache = info->from_context = 1;
    } else if (use_cache && (*program = program_from_cache(ctx, &key, all_options)) != NULL) {
        info->from_cache = 1;
    } else {
        cl_int rc;
        const char *sources[1] = {source};
        *program = clCreateProgramWithSource(ctx->context, 1, sources, NULL, &rc);
        if (rc != CL_SUCCESS)
            hfr_cl_errors_fail(err, "clCreateProgramWithSource", rc);
        else if (build(ctx, *program, all_options, err) == HFR_OK && use_cache)
            store_binary(ctx, *program, &key, info);
    }
    free(source);
    if (err->status != HFR_OK && *program) {
        clReleaseProgram(*program);
        *program = NULL;
    }
    if (*program && use_cache && !info->from_context)
        keep_in_context(ctx, id, *program);
    info->seconds = hfr_clock_seconds() - start;
    return err->status;
}

HfrStatus hfr_cl_build_kernel(cl_program program, const char *name, cl_kernel *kernel, HfrError *err)
{
    cl_int rc;
    *kernel = clCreateKernel(program, name, &rc);
    if (rc != CL_SUCCESS) {
        char call[128];
        snprintf(call, sizeof call, "clCreateKernel(%s)", name);
        return hfr_cl_errors_fail(err, call, rc);
    }
    return HFR_OK;
}
