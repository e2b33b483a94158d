/* The environment a bench ran in: machine, OS, OpenCL device and driver, build, commit. */
#ifndef HFR_BENCH_ENV_H
#define HFR_BENCH_ENV_H

#include "cl/cl_runtime.h"

typedef struct HfrBenchEnv {
    char date[32];           /* UTC, ISO 8601 */
    char cpu[256];           /* /proc/cpuinfo "model name" */
    int cores;               /* online processors */
    int omp_threads;         /* the native renderer's threads */
    int omp_pinned;          /* of those, pinned one to a CPU (cpu_affinity.h) */
    char pocl_affinity[16];  /* POCL_AFFINITY as PoCL saw it ("" unset; hfr sets 1 where safe) */
    char os[256];            /* uname: system, release, machine */
    char device[256], device_type[16], device_version[256], driver[256];
    char platform[256], platform_version[256]; /* PoCL's version is in platform_version */
    unsigned compute_units;
    char build_type[32], compiler[128], c_flags[1024], kernel_options[64];
    char git_commit[48];     /* "" when not a git checkout */
    int git_dirty;           /* uncommitted changes to tracked files */
} HfrBenchEnv;

void hfr_bench_env_collect(const HfrClContext *ctx, HfrBenchEnv *env);
/* The source tree this hfr was built from (for the default scene when run elsewhere). */
const char *hfr_bench_env_source_dir(void);

#endif
