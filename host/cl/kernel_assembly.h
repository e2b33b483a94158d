/* Assembles OpenCL program sources from kernel files: each `#include "..."` is inlined once,
 * with #line markers so compiler messages name the real file and line. Files come from the
 * embedded table, or from the folder $HFR_KERNEL_DIR when it is set (for development). */
#ifndef HFR_KERNEL_ASSEMBLY_H
#define HFR_KERNEL_ASSEMBLY_H

#include "base/error.h"

/* files are paths relative to kernels/ ("primary.cl"); *source is malloc'd. */
HfrStatus hfr_kernel_assembly_build(const char *const *files, int file_count, char **source,
                                    HfrError *err);

#endif
