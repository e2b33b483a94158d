/* Shared by the fuzz harnesses: a private scratch folder per process and a whole-file write,
 * because hfr's loaders take paths, not buffers. */
#ifndef HFR_FUZZ_UTIL_H
#define HFR_FUZZ_UTIL_H

#include <stddef.h>
#include <stdint.h>

/* The libFuzzer entry point every harness defines (declared for -Wmissing-prototypes). */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* The scratch folder (created on first use, removed at exit with everything in it); aborts
 * when it cannot be made: a harness without it would test nothing. */
const char *hfr_fuzz_dir(void);

/* dir/name into out (aborts when it does not fit). */
void hfr_fuzz_path(char *out, size_t size, const char *name);

/* Writes size bytes to path, replacing it; aborts on failure (a full disk is not a finding). */
void hfr_fuzz_write(const char *path, const void *data, size_t size);

#endif
