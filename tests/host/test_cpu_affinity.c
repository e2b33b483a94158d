/* cpu_affinity.c: POCL_AFFINITY is set only when unset and when the process may run on every
 * online CPU; a user's value is kept; OpenMP thread i ends up on CPU i alone during a native
 * frame and the calling thread gets every CPU back after it, read back with sched_getaffinity
 * in each thread (not through the code under test). */
#define _GNU_SOURCE
#include <omp.h>
#include <sched.h>
#include <stdlib.h>
#include <unistd.h>

#include "base/cpu_affinity.h"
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
    /* more PoCL threads than CPUs (or no count): pinned, PoCL would abort (issue 17) */
    char more[32];
    snprintf(more, sizeof more, "%d", online + 1);
    const char *no_fit[] = {more, "0", "-1", "2x"};
    for (int i = 0; i < 4; i++) {
        setenv("POCL_MAX_PTHREAD_COUNT", no_fit[i], 1);
        CHECK(hfr_cpu_affinity_pin_pocl() == 0);
        CHECK(getenv("POCL_AFFINITY") == NULL);
    }
    snprintf(more, sizeof more, "%d", online); /* as many as the CPUs: fits */
    setenv("POCL_MAX_PTHREAD_COUNT", more, 1);
    CHECK(hfr_cpu_affinity_pin_pocl() == 1);
    unsetenv("POCL_AFFINITY");
    unsetenv("POCL_MAX_PTHREAD_COUNT");
    CHECK(hfr_cpu_affinity_pin_pocl() == 1);
    CHECK(getenv("POCL_AFFINITY") && strcmp(getenv("POCL_AFFINITY"), "1") == 0);
}

/* Team threads whose mask is not {i}. */
static int team_off_their_cpu(int online)
{
    int wrong = 0;
#pragma omp parallel reduction(+ : wrong)
    {
        cpu_set_t m;
        int i = omp_get_thread_num();
        wrong += sched_getaffinity(0, sizeof m, &m) != 0 || CPU_COUNT(&m) != 1 || !CPU_ISSET(i % online, &m);
    }
    return wrong;
}

/* Between begin and end thread i is on CPU i; after end the calling thread has every CPU again
 * (what it starts later is not confined to CPU 0); a second begin pins the same threads. */
static void check_openmp(int online)
{
    int threads = omp_get_max_threads();
    cpu_set_t m;
    CHECK(hfr_cpu_affinity_openmp_begin() == threads);
    CHECK(team_off_their_cpu(online) == 0);
    CHECK(hfr_cpu_affinity_openmp_begin() == 0); /* already begun: no nesting */
    hfr_cpu_affinity_openmp_end();
    CHECK(sched_getaffinity(0, sizeof m, &m) == 0 && owns_all(&m, online));
    CHECK(hfr_cpu_affinity_openmp_begin() == threads); /* the same answer, the team kept */
    CHECK(team_off_their_cpu(online) == 0);
    hfr_cpu_affinity_openmp_end();
    CHECK(sched_getaffinity(0, sizeof m, &m) == 0 && owns_all(&m, online));
    hfr_cpu_affinity_openmp_end(); /* without a begin: nothing */
    CHECK(sched_getaffinity(0, sizeof m, &m) == 0 && owns_all(&m, online));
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
