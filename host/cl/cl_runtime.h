/* The one place that enumerates OpenCL platforms and devices and opens a context on one. */
#ifndef HFR_CL_RUNTIME_H
#define HFR_CL_RUNTIME_H

#include <CL/cl.h>

#include "base/error.h"

typedef struct HfrClDevice {
    int index; /* position in the global listing, platforms in order */
    cl_platform_id platform;
    cl_device_id device;
    cl_device_type type;
    char platform_name[256];
    char platform_vendor[256];
    char name[256];
    char version[256];
    char driver_version[256];
    char extensions[4096];
    cl_uint compute_units;
    cl_ulong global_mem;
    cl_ulong max_alloc;
    /* CL_DEVICE_NATIVE_ / PREFERRED_VECTOR_WIDTH_FLOAT: the packet kernels' lane count
     * (simd_width.h); 0 where the driver will not say */
    cl_uint float_width_native, float_width_preferred;
} HfrClDevice;

/* Programs built in this context, kept for the next frame (host/cl/cl_build.c). */
#define HFR_CL_PROGRAM_SLOTS 8
typedef struct HfrClProgramSlot {
    char id[33]; /* hash of the program cache key: device, options, source */
    cl_program program;
} HfrClProgramSlot;

typedef struct HfrClContext {
    HfrClDevice device;
    cl_context context;
    cl_command_queue queue; /* in-order, with profiling enabled */
    HfrClProgramSlot programs[HFR_CL_PROGRAM_SLOTS];
    /* What a higher layer keeps with the context from frame to frame (render/texture_cache.c:
     * the last frame's textures and derived maps), opaque here; release_kept, when set,
     * releases it (hfr_cl_runtime_close calls it), so the runtime needs no knowledge of it. */
    void *kept;
    void (*release_kept)(struct HfrClContext *ctx);
} HfrClContext;

/* Lists every device of every platform; *devices is malloc'd. */
HfrStatus hfr_cl_runtime_list(HfrClDevice **devices, int *count, HfrError *err);
/* Chooses a device: selector is a type (cpu, gpu, accelerator: the first of it; none is an
 * HFR_ERR_OPENCL error), an index ("1") or a case-insensitive substring of the
 * platform or device name; NULL uses $HFR_DEVICE, and without it the first CPU device,
 * else the first device. */
HfrStatus hfr_cl_runtime_select(const HfrClDevice *devices, int count, const char *selector,
                                int *chosen, HfrError *err);
HfrStatus hfr_cl_runtime_open(const char *selector, HfrClContext *ctx, HfrError *err);
void hfr_cl_runtime_close(HfrClContext *ctx);
int hfr_cl_runtime_has_extension(const HfrClDevice *device, const char *extension);
const char *hfr_cl_runtime_type_name(cl_device_type type);

#endif
