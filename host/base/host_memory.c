#define _POSIX_C_SOURCE 200809L
#include "base/host_memory.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

/* The kB value of one /proc/meminfo line, in bytes; 0 when absent. */
static unsigned long long meminfo_bytes(const char *field)
{
    FILE *f = fopen("/proc/meminfo", "r");
    if (!f)
        return 0;
    char line[256];
    unsigned long long kb = 0;
    size_t n = strlen(field);
    while (fgets(line, sizeof line, f))
        if (strncmp(line, field, n) == 0 && line[n] == ':' &&
            sscanf(line + n + 1, "%llu", &kb) == 1)
            break;
    fclose(f);
    return kb * 1024ull;
}

/* One number from a cgroup file; 0 when absent or "max" (no limit). */
static unsigned long long cgroup_value(const char *path)
{
    FILE *f = fopen(path, "r");
    unsigned long long v = 0;
    if (f) {
        if (fscanf(f, "%llu", &v) != 1)
            v = 0;
        fclose(f);
    }
    return v;
}

unsigned long long hfr_host_memory_available(const char **source)
{
    unsigned long long avail = meminfo_bytes("MemAvailable");
    *source = "MemAvailable";
    if (!avail) {
        long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
        avail = pages > 0 && page > 0 ? (unsigned long long)pages * (unsigned long long)page : 0;
        *source = "physical memory";
    }
    /* In a container, MemAvailable is the whole machine's: the cgroup's limit is the real one. */
    unsigned long long max = cgroup_value("/sys/fs/cgroup/memory.max");
    unsigned long long used = cgroup_value("/sys/fs/cgroup/memory.current");
    if (max && (max <= used || max - used < avail || !avail)) {
        avail = max > used ? max - used : 0;
        *source = "the cgroup's memory.max";
    }
    return avail;
}
