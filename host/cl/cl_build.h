/* Builds OpenCL programs from kernel files, through the on-disk binary cache. A context keeps
 * the programs it built (HfrClContext.programs), so later frames in a process reuse them. */
#ifndef HFR_CL_BUILD_H
#define HFR_CL_BUILD_H

#include "cl/cl_runtime.h"
#include "base/error.h"

typedef struct HfrBuildInfo {
    int from_cache;    /* 1 when the binary came from the cache (on disk or in the context) */
    int from_context;  /* 1 when the context had built it already (an earlier frame) */
    int cache_stored;  /* 1 when a fresh binary was written to the cache */
    double seconds;    /* wall time of assembly + build */
    char cache_file[4096];
} HfrBuildInfo;

/* Options always given: -cl-std=CL1.2 plus `options` (may be NULL). */
HfrStatus hfr_cl_build_program(HfrClContext *ctx, const char *const *files, int file_count,
                               const char *options, int use_cache, cl_program *program,
                               HfrBuildInfo *info, HfrError *err);
/* What the device compiler prints itself (clang's "N warnings generated.") is held back from
 * stderr; on, it is echoed after each build (--verbose). A failed build's message holds it
 * either way, after the build log. */
void hfr_cl_build_echo_compiler(int on);
/* Releases the programs the context kept: the next builds go to the disk cache again. */
void hfr_cl_build_forget(HfrClContext *ctx);
HfrStatus hfr_cl_build_kernel(cl_program program, const char *name, cl_kernel *kernel,
                              HfrError *err);

#endif
