/* This process's resident memory from /proc/self/status (Linux): the peak, what is resident
 * now split into anonymous pages (heap and mmap'd buffers: ours and the libraries') and
 * file-backed ones (the libraries' code and read-only data, mapped from their files), and the
 * anonymous pages' sampled peak. */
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

/* The process's peak anonymous memory: its heap and mmap'd buffers (on a CPU OpenCL device the
 * device buffers too), not the libraries' file-backed pages. Linux reports RssAnon as it is now
 * and keeps no peak of it, so hfr samples it where a frame's memory is highest (each texture
 * decoded and uploaded beside its host copy, the micro-geometry of a tessellated frame, the
 * frame's buffers rendered, the EXR encoding)
 * and keeps the most seen: sample takes one reading (a read of /proc/self/status, ~20 us),
 * peak returns the most seen in KiB, -1 before any reading. */
void hfr_proc_memory_sample_anon(void);
long hfr_proc_memory_anon_peak_kb(void);

#endif
