/* The kernel files embedded at build time (generated/kernel_sources.c). */
#ifndef HFR_KERNEL_SOURCES_H
#define HFR_KERNEL_SOURCES_H

typedef struct HfrKernelFile {
    const char *path; /* relative to kernels/, e.g. "shared/hfr_types.h" */
    const char *data; /* NUL-terminated */
    int size;
} HfrKernelFile;

extern const HfrKernelFile hfr_kernel_files[];
extern const int hfr_kernel_file_count;

#endif
