#define _GNU_SOURCE
#include "base/cpu_affinity.h"

#include <omp.h>
#include <pthread.h>
#include <sched.h>
#include <stdlib.h>
#include <unistd.h>

static int is_set(const char *name)
{
    const char *v = getenv(name);
    return v && *v;
}

/* Whether this process may run on CPUs 0..N-1, N the online CPUs, and on no others. */
static int owns_every_cpu(void)
{
    cpu_set_t mask;
    long online = sysconf(_SC_NPROCESSORS_ONLN);
    if (online < 1 || online > CPU_SETSIZE || sched_getaffinity(0, sizeof mask, &mask) != 0)
        return 0;
    if (CPU_COUNT(&mask) != (int)online)
        return 0;
    for (long i = 0; i < online; i++)
        if (!CPU_ISSET((int)i, &mask))
            return 0;
    return 1;
}

/* 1 unless $POCL_MAX_PTHREAD_COUNT asks for more threads than there are CPUs (or is not a
 * count): PoCL pins worker i to CPU i and aborts when a worker has no CPU of its number. */
static int pocl_threads_fit(void)
{
    const char *v = getenv("POCL_MAX_PTHREAD_COUNT");
    if (!v || !*v)
        return 1;
    char *end;
    long n = strtol(v, &end, 10);
    return *end == '\0' && n >= 1 && n <= sysconf(_SC_NPROCESSORS_ONLN);
}

int hfr_cpu_affinity_pin_pocl(void)
{
    if (is_set("POCL_AFFINITY") || !owns_every_cpu() || !pocl_threads_fit())
        return 0;
    return setenv("POCL_AFFINITY", "1", 0) == 0;
}

static cpu_set_t caller_mask; /* the calling thread's CPUs while begin has it pinned */
static int caller_pinned;

/* Thread i of the team on CPU i alone; returns the threads pinned. */
static int pin_team(void)
{
    int cpus = (int)sysconf(_SC_NPROCESSORS_ONLN), count = 0;
#pragma omp parallel reduction(+ : count)
    {
        int i = omp_get_thread_num();
        cpu_set_t one;
        CPU_ZERO(&one);
        CPU_SET(i % cpus, &one);
        count += pthread_setaffinity_np(pthread_self(), sizeof one, &one) == 0;
    }
    return count;
}

int hfr_cpu_affinity_openmp_begin(void)
{
    static int team_pinned = -1; /* libgomp keeps its team's threads from one region to the next */
    if (caller_pinned || is_set("OMP_PROC_BIND") || is_set("OMP_PLACES") ||
        is_set("GOMP_CPU_AFFINITY") || !owns_every_cpu() ||
        sched_getaffinity(0, sizeof caller_mask, &caller_mask) != 0)
        return 0;
    caller_pinned = 1;
    if (team_pinned < 0) {
        team_pinned = pin_team();
        return team_pinned;
    }
    cpu_set_t cpu0; /* the calling thread is the team's thread 0 */
    CPU_ZERO(&cpu0);
    CPU_SET(0, &cpu0);
    if (team_pinned > 0)
        sched_setaffinity(0, sizeof cpu0, &cpu0);
    return team_pinned;
}

void hfr_cpu_affinity_openmp_end(void)
{
    if (caller_pinned)
        sched_setaffinity(0, sizeof caller_mask, &caller_mask);
    caller_pinned = 0;
}
