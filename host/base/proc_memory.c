#include "base/proc_memory.h"

#include <stdio.h>
#include <string.h>

int hfr_proc_memory_read(HfrProcMemory *m)
{
    m->peak_kb = m->rss_kb = m->anon_kb = m->file_kb = -1;
    FILE *f = fopen("/proc/self/status", "r");
    if (!f)
        return 0;
    static const char *const keys[] = {"VmHWM:", "VmRSS:", "RssAnon:", "RssFile:"};
    long *fields[] = {&m->peak_kb, &m->rss_kb, &m->anon_kb, &m->file_kb};
    char line[256];
    while (fgets(line, sizeof line, f))
        for (int i = 0; i < 4; i++) {
            size_t n = strlen(keys[i]);
            if (strncmp(line, keys[i], n) == 0)
                sscanf(line + n, "%ld", fields[i]);
        }
    fclose(f);
    return m->peak_kb >= 0 && m->rss_kb >= 0 && m->anon_kb >= 0 && m->file_kb >= 0;
}

static long anon_peak_kb = -1;

void hfr_proc_memory_sample_anon(void)
{
    HfrProcMemory m;
    hfr_proc_memory_read(&m);
    if (m.anon_kb > anon_peak_kb)
        anon_peak_kb = m.anon_kb;
}

long hfr_proc_memory_anon_peak_kb(void) { return anon_peak_kb; }
