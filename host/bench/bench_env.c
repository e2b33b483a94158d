#define _POSIX_C_SOURCE 200809L
#include "bench/bench_env.h"

#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <time.h>
#include <unistd.h>

#include "bench_build.h"
#include "base/cpu_affinity.h"

const char *hfr_bench_env_source_dir(void) { return HFR_BENCH_SOURCE_DIR; }

static void cpu_model(char *out, size_t size)
{
    FILE *f = fopen("/proc/cpuinfo", "r");
    char line[512];
    snprintf(out, size, "unknown");
    while (f && fgets(line, sizeof line, f)) {
        const char *colon = strchr(line, ':');
        if (strncmp(line, "model name", 10) == 0 && colon) {
            snprintf(out, size, "%s", colon + 2);
            out[strcspn(out, "\n")] = '\0';
            break;
        }
    }
    if (f)
        fclose(f);
}

static void os_name(char *out, size_t size)
{
    struct utsname u;
    if (uname(&u) == 0)
        snprintf(out, size, "%.64s %.96s %.32s", u.sysname, u.release, u.machine);
    else
        snprintf(out, size, "unknown");
}

/* Best effort: one line of a command's stdout, "" when it fails (no git, not a checkout). */
static void command_line(const char *cmd, char *out, size_t size)
{
    out[0] = '\0';
    FILE *p = popen(cmd, "r");
    if (!p)
        return;
    if (!fgets(out, (int)size, p))
        out[0] = '\0';
    out[strcspn(out, "\n")] = '\0';
    pclose(p);
}

static void git_state(HfrBenchEnv *env)
{
    char cmd[4200], line[64];
    snprintf(cmd, sizeof cmd, "git -C '%s' rev-parse HEAD 2>/dev/null", HFR_BENCH_SOURCE_DIR);
    command_line(cmd, env->git_commit, sizeof env->git_commit);
    if (!env->git_commit[0])
        return;
    snprintf(cmd, sizeof cmd, "git -C '%s' status --porcelain --untracked-files=no 2>/dev/null | head -n 1",
             HFR_BENCH_SOURCE_DIR);
    command_line(cmd, line, sizeof line);
    env->git_dirty = line[0] != '\0';
}

static void device_info(const HfrClContext *ctx, HfrBenchEnv *env)
{
    const HfrClDevice *d = &ctx->device;
    snprintf(env->device, sizeof env->device, "%s", d->name);
    snprintf(env->device_type, sizeof env->device_type, "%s", hfr_cl_runtime_type_name(d->type));
    snprintf(env->device_version, sizeof env->device_version, "%s", d->version);
    snprintf(env->driver, sizeof env->driver, "%s", d->driver_version);
    snprintf(env->platform, sizeof env->platform, "%s", d->platform_name);
    env->compute_units = d->compute_units;
    if (!d->platform ||
        clGetPlatformInfo(d->platform, CL_PLATFORM_VERSION, sizeof env->platform_version,
                          env->platform_version, NULL) != CL_SUCCESS)
        snprintf(env->platform_version, sizeof env->platform_version, "unknown");
}

void hfr_bench_env_collect(const HfrClContext *ctx, HfrBenchEnv *env)
{
    memset(env, 0, sizeof *env);
    time_t t = time(NULL);
    struct tm utc;
    gmtime_r(&t, &utc);
    strftime(env->date, sizeof env->date, "%Y-%m-%dT%H:%M:%SZ", &utc);
    cpu_model(env->cpu, sizeof env->cpu);
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    env->cores = cores > 0 ? (int)cores : 0;
    env->omp_threads = omp_get_max_threads();
    env->omp_pinned = hfr_cpu_affinity_openmp_begin(); /* what the native frames will run with */
    hfr_cpu_affinity_openmp_end();
    const char *pocl_affinity = getenv("POCL_AFFINITY");
    snprintf(env->pocl_affinity, sizeof env->pocl_affinity, "%s", pocl_affinity ? pocl_affinity : "");
    os_name(env->os, sizeof env->os);
    device_info(ctx, env);
    snprintf(env->build_type, sizeof env->build_type, "%s", HFR_BENCH_BUILD_TYPE);
    snprintf(env->compiler, sizeof env->compiler, "%s", HFR_BENCH_COMPILER);
    snprintf(env->c_flags, sizeof env->c_flags, "%s", HFR_BENCH_C_FLAGS);
    /* What hfr_cl_build_program passes for every program; a CPU render adds the packet kernels'
     * -DHFR_SIMD_LANES/-DHFR_SIMD_REFILL (cl/simd_width.h; the JSON's `lanes` names each build). */
    snprintf(env->kernel_options, sizeof env->kernel_options, "-cl-std=CL1.2");
    git_state(env);
}
