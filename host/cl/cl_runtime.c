#define _POSIX_C_SOURCE 200809L
#include "cl/cl_runtime.h"

#include "cl/cl_build.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cl/cl_errors.h"
#include "cl/cl_icd_check.h"
#include "base/cpu_affinity.h"

#define NO_ICD_HINT \
    "no OpenCL platform found: install an OpenCL driver, e.g. `apt-get install pocl-opencl-icd` " \
    "(CPU) and check /etc/OpenCL/vendors/, or render on the host with --device host"

static void device_string(cl_device_id dev, cl_device_info what, char *out, size_t size)
{
    out[0] = '\0';
    if (clGetDeviceInfo(dev, what, size, out, NULL) != CL_SUCCESS)
        out[0] = '\0';
    out[size - 1] = '\0';
}

static void describe_device(cl_platform_id platform, cl_device_id dev, int index, HfrClDevice *d)
{
    memset(d, 0, sizeof *d);
    d->index = index;
    d->platform = platform;
    d->device = dev;
    clGetPlatformInfo(platform, CL_PLATFORM_NAME, sizeof d->platform_name, d->platform_name, NULL);
    clGetPlatformInfo(platform, CL_PLATFORM_VENDOR, sizeof d->platform_vendor, d->platform_vendor, NULL);
    device_string(dev, CL_DEVICE_NAME, d->name, sizeof d->name);
    device_string(dev, CL_DEVICE_VERSION, d->version, sizeof d->version);
    device_string(dev, CL_DRIVER_VERSION, d->driver_version, sizeof d->driver_version);
    device_string(dev, CL_DEVICE_EXTENSIONS, d->extensions, sizeof d->extensions);
    clGetDeviceInfo(dev, CL_DEVICE_TYPE, sizeof d->type, &d->type, NULL);
    clGetDeviceInfo(dev, CL_DEVICE_MAX_COMPUTE_UNITS, sizeof d->compute_units, &d->compute_units, NULL);
    clGetDeviceInfo(dev, CL_DEVICE_GLOBAL_MEM_SIZE, sizeof d->global_mem, &d->global_mem, NULL);
    clGetDeviceInfo(dev, CL_DEVICE_MAX_MEM_ALLOC_SIZE, sizeof d->max_alloc, &d->max_alloc, NULL);
    if (clGetDeviceInfo(dev, CL_DEVICE_NATIVE_VECTOR_WIDTH_FLOAT, sizeof d->float_width_native,
                        &d->float_width_native, NULL) != CL_SUCCESS)
        d->float_width_native = 0;
    if (clGetDeviceInfo(dev, CL_DEVICE_PREFERRED_VECTOR_WIDTH_FLOAT, sizeof d->float_width_preferred,
                        &d->float_width_preferred, NULL) != CL_SUCCESS)
        d->float_width_preferred = 0;
}

static HfrStatus append_platform_devices(cl_platform_id platform, HfrClDevice **list, int *count,
                                         HfrError *err)
{
    cl_uint n = 0;
    cl_int rc = clGetDeviceIDs(platform, CL_DEVICE_TYPE_ALL, 0, NULL, &n);
    if (rc == CL_DEVICE_NOT_FOUND || n == 0)
        return HFR_OK;
    if (rc != CL_SUCCESS)
        return hfr_cl_errors_fail(err, "clGetDeviceIDs", rc);
    cl_device_id *ids = malloc(n * sizeof *ids);
    HfrClDevice *grown = realloc(*list, ((size_t)*count + n) * sizeof *grown);
    if (!ids || !grown) {
        free(ids);
        if (grown)
            *list = grown;
        return hfr_error_set(err, HFR_ERR_INTERNAL, "out of host memory listing devices");
    }
    *list = grown;
    rc = clGetDeviceIDs(platform, CL_DEVICE_TYPE_ALL, n, ids, NULL);
    if (rc == CL_SUCCESS)
        for (cl_uint i = 0; i < n; i++, (*count)++)
            describe_device(platform, ids[i], *count, &grown[*count]);
    free(ids);
    return rc == CL_SUCCESS ? HFR_OK : hfr_cl_errors_fail(err, "clGetDeviceIDs", rc);
}

HfrStatus hfr_cl_runtime_list(HfrClDevice **devices, int *count, HfrError *err)
{
    *devices = NULL;
    *count = 0;
    cl_uint np = 0;
    hfr_cpu_affinity_pin_pocl(); /* before PoCL starts its threads (cpu_affinity.h) */
    cl_int rc = clGetPlatformIDs(0, NULL, &np);
    char why[2048];
    if ((rc == -1001 /* CL_PLATFORM_NOT_FOUND_KHR: the ICD loader found no driver */ || np == 0) &&
        hfr_cl_icd_explain(why, sizeof why))
        return hfr_error_set(err, HFR_ERR_OPENCL, "no OpenCL platform could be loaded: %s", why);
    if (rc == -1001 || np == 0)
        return hfr_error_set(err, HFR_ERR_OPENCL, NO_ICD_HINT);
    if (rc != CL_SUCCESS)
        return hfr_cl_errors_fail(err, "clGetPlatformIDs", rc);
    cl_platform_id *platforms = malloc(np * sizeof *platforms);
    if (!platforms)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "out of host memory listing platforms");
    rc = clGetPlatformIDs(np, platforms, NULL);
    if (rc != CL_SUCCESS)
        hfr_cl_errors_fail(err, "clGetPlatformIDs", rc);
    for (cl_uint p = 0; p < np && err->status == HFR_OK; p++)
        append_platform_devices(platforms[p], devices, count, err);
    free(platforms);
    if (err->status == HFR_OK && *count == 0)
        hfr_error_set(err, HFR_ERR_OPENCL,
                      "OpenCL platforms found but no device: install a driver such as "
                      "pocl-opencl-icd, or check POCL_DEVICES");
    if (err->status != HFR_OK) {
        free(*devices);
        *devices = NULL;
        *count = 0;
    }
    return err->status;
}

static int contains_nocase(const char *haystack, const char *needle)
{
    size_t n = strlen(needle);
    for (; *haystack; haystack++)
        if (strncasecmp(haystack, needle, n) == 0)
            return 1;
    return n == 0;
}

static int is_index(const char *s)
{
    if (!*s)
        return 0;
    for (; *s; s++)
        if (!isdigit((unsigned char)*s))
            return 0;
    return 1;
}

static int default_device(const HfrClDevice *devices, int count)
{
    for (int i = 0; i < count; i++)
        if (devices[i].type & CL_DEVICE_TYPE_CPU)
            return i;
    return 0;
}

/* --device cpu|gpu|accelerator: the first device of that type. -1 when selector names no
 * type; 0 when chosen; 1 when no device has it (an error: a device is missing, exit 4). */
static int select_by_type(const HfrClDevice *devices, int count, const char *selector,
                          const char *source, int *chosen, HfrError *err)
{
    static const struct { const char *name; cl_device_type type; } types[] = {
        {"cpu", CL_DEVICE_TYPE_CPU}, {"gpu", CL_DEVICE_TYPE_GPU},
        {"accelerator", CL_DEVICE_TYPE_ACCELERATOR}};
    for (size_t t = 0; t < sizeof types / sizeof types[0]; t++) {
        if (strcasecmp(selector, types[t].name) != 0)
            continue;
        for (int i = 0; i < count; i++)
            if (devices[i].type & types[t].type) {
                *chosen = i;
                return 0;
            }
        hfr_error_set(err, HFR_ERR_OPENCL, "%s %s: no %s device among the %d OpenCL device(s) "
                      "(see hfr devices)", source, selector, hfr_cl_runtime_type_name(types[t].type), count);
        return 1;
    }
    return -1;
}

HfrStatus hfr_cl_runtime_select(const HfrClDevice *devices, int count, const char *selector,
                                int *chosen, HfrError *err)
{
    const char *source = "--device";
    if (!selector || !*selector) {
        selector = getenv("HFR_DEVICE");
        source = "HFR_DEVICE";
    }
    if (!selector || !*selector) {
        *chosen = default_device(devices, count);
        return HFR_OK;
    }
    int typed = select_by_type(devices, count, selector, source, chosen, err);
    if (typed >= 0)
        return typed ? err->status : HFR_OK;
    if (is_index(selector)) {
        int i = atoi(selector);
        if (i < count) {
            *chosen = i;
            return HFR_OK;
        }
        return hfr_error_set(err, HFR_ERR_INPUT, "%s %s: no such device (there are %d; see `hfr devices`)",
                             source, selector, count);
    }
    for (int i = 0; i < count; i++)
        if (contains_nocase(devices[i].name, selector) ||
            contains_nocase(devices[i].platform_name, selector)) {
            *chosen = i;
            return HFR_OK;
        }
    return hfr_error_set(err, HFR_ERR_INPUT, "%s %s: no device name matches (see `hfr devices`)",
                         source, selector);
}

static HfrStatus open_device(const HfrClDevice *d, HfrClContext *ctx, HfrError *err)
{
    cl_int rc;
    cl_context_properties props[] = {CL_CONTEXT_PLATFORM, (cl_context_properties)d->platform, 0};
    ctx->device = *d;
    ctx->context = clCreateContext(props, 1, &d->device, NULL, NULL, &rc);
    if (rc != CL_SUCCESS)
        return hfr_cl_errors_fail(err, "clCreateContext", rc);
    /* clCreateCommandQueue is deprecated in 2.0 but is the 1.2 entry point we target. */
    ctx->queue = clCreateCommandQueue(ctx->context, d->device, CL_QUEUE_PROFILING_ENABLE, &rc);
    if (rc != CL_SUCCESS)
        return hfr_cl_errors_fail(err, "clCreateCommandQueue", rc);
    return HFR_OK;
}

HfrStatus hfr_cl_runtime_open(const char *selector, HfrClContext *ctx, HfrError *err)
{
    memset(ctx, 0, sizeof *ctx);
    HfrClDevice *devices = NULL;
    int count = 0, chosen = 0;
    if (hfr_cl_runtime_list(&devices, &count, err) == HFR_OK &&
        hfr_cl_runtime_select(devices, count, selector, &chosen, err) == HFR_OK)
        open_device(&devices[chosen], ctx, err);
    free(devices);
    if (err->status != HFR_OK)
        hfr_cl_runtime_close(ctx);
    return err->status;
}

void hfr_cl_runtime_close(HfrClContext *ctx)
{
    hfr_cl_build_forget(ctx);
    if (ctx->release_kept)
        ctx->release_kept(ctx);
    ctx->kept = NULL;
    ctx->release_kept = NULL;
    if (ctx->queue)
        clReleaseCommandQueue(ctx->queue);
    if (ctx->context)
        clReleaseContext(ctx->context);
    ctx->queue = NULL;
    ctx->context = NULL;
}

int hfr_cl_runtime_has_extension(const HfrClDevice *device, const char *extension)
{
    size_t n = strlen(extension);
    for (const char *p = device->extensions; (p = strstr(p, extension)) != NULL; p += n)
        if ((p == device->extensions || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return 1;
    return 0;
}

const char *hfr_cl_runtime_type_name(cl_device_type type)
{
    if (type & CL_DEVICE_TYPE_CPU)
        return "CPU";
    if (type & CL_DEVICE_TYPE_GPU)
        return "GPU";
    if (type & CL_DEVICE_TYPE_ACCELERATOR)
        return "accelerator";
    return "other";
}
