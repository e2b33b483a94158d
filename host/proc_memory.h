/* This process's resident memory from /proc/self/status (Linux): the peak, and what is
 * resident now split into anonymous pages (heap and mmap'd buffers: ours and the libraries')
 * and file-backed ones (the libraries' code and read-only data, mapped from their files). */
#ifndef HFR_PROC_MEMORY_H
#define HFR_PROC_MEMORY_H

typedef struct HfrProcMemory {
    long peak_kb; /* VmHWM: the most ever resident, what getrusage's ru_maxrss reports */
    long rss_kb;  /* VmRSS: resident now */
    long anon_kb; /* RssAnon */
    long file_kb; /* RssFile */
} HfrProcMemory;

/* Fills *m (KiB) and returns 1; 0 where /proc/self/status cannot be read or lacks the fields
 * (not Linux, or a kernel before 4.5 for the split), with the fields it lacks at -1. */
int hfr_proc_memory_read(HfrProcMemory *m);

#endif
