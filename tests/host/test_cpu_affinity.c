/* cpu_affinity.c: POCL_AFFINITY is set only when unset and when the process may run on every
 * online CPU; a user's value is kept; OpenMP thread i ends up on CPU i alone, read back with
 * sched_getaffinity in each thread (not through the code under test). */
#define _GNU_SOURCE
#include <omp.h>
#include <sched.h>
#include <stdlib.h>
#include <unistd.h>

#include "cpu_affinity.h"
#include "test_util.h"

static int owns_all(const cpu_set_t *m, int online)
{
    if (CPU_COUNT(m) != online)
        return 0;
    for (int i = 0; i < online; i++)
        if (!CPU_ISSET(i, m))
            return 0;
    return 1;
}

static void check_pocl(const cpu_set_t *full, int online)
{
    setenv("POCL_AFFINITY", "0", 1); /* the user's choice stays */
    CHECK(hfr_cpu_affinity_pin_pocl() == 0);
    CHECK(strcmp(getenv("POCL_AFFINITY"), "0") == 0);
    unsetenv("POCL_AFFINITY");
    if (online > 1) { /* confined to CPU 1: PoCL would pin worker 0 to CPU 0 and abort */
        cpu_set_t one;
        CPU_ZERO(&one);
        CPU_SET(1, &one);
        CHECK(sched_setaffinity(0, sizeof one, &one) == 0);
        CHECK(hfr_cpu_affinity_pin_pocl() == 0);
        CHECK(getenv("POCL_AFFINITY") == NULL);
        CHECK(sched_setaffinity(0, sizeof *full, full) == 0);
    }
    CHECK(hfr_cpu_affinity_pin_pocl() == 1);
    CHECK(getenv("POCL_AFFINITY") && strcmp(getenv("POCL_AFFINITY"), "1") == 0);
}

static void check_openmp(int online)
{
    int threads = omp_get_max_threads();
    CHECK(hfr_cpu_affinity_pin_openmp() == threads);
    CHECK(hfr_cpu_affinity_pin_openmp() == threads); /* once: the same answer, no second pass */
    int wrong = 0;
#pragma omp parallel reduction(+ : wrong)
    {
        cpu_set_t m;
        int i = omp_get_thread_num();
        wrong += sched_getaffinity(0, sizeof m, &m) != 0 || CPU_COUNT(&m) != 1 || !CPU_ISSET(i % online, &m);
    }
    CHECK(wrong == 0);
}

int main(void)
{
    cpu_set_t full;
    int online = (int)sysconf(_SC_NPROCESSORS_ONLN);
    if (sched_getaffinity(0, sizeof full, &full) != 0 || !owns_all(&full, online) ||
        getenv("OMP_PROC_BIND") || getenv("OMP_PLACES") || getenv("GOMP_CPU_AFFINITY")) {
        printf("skipped: this process may not run on every CPU, or OpenMP binding is set\n");
        return 0;
    }
    check_pocl(&full, online);
    check_openmp(online);
    return test_report("test_cpu_affinity");
}
