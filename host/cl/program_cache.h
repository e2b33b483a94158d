/* On-disk cache of program binaries. The key covers everything that changes the binary:
 * platform vendor, device name, device and driver version, build options, and a hash of the
 * full assembled source. Entries are written to a temp file and renamed; a corrupt or
 * mismatching entry is ignored (the caller rebuilds and overwrites it). */
#ifndef HFR_PROGRAM_CACHE_H
#define HFR_PROGRAM_CACHE_H

#include <stddef.h>

#include "cl/cl_runtime.h"
#include "base/error.h"

typedef struct HfrProgramCacheKey {
    char text[2048];  /* the key in words, stored in the entry and compared on load */
    char file[4096];  /* the entry's path */
} HfrProgramCacheKey;

/* $HFR_CACHE_DIR, else $XDG_CACHE_HOME/hfr, else ~/.cache/hfr. */
void hfr_program_cache_dir(char *dir, size_t size);
/* 128-bit FNV-1a based hash of data, as 32 hex digits. */
void hfr_program_cache_hash(const void *data, size_t size, char hex[33]);
void hfr_program_cache_key(const HfrClDevice *device, const char *options, const char *source,
                           HfrProgramCacheKey *key);
/* 1 and a malloc'd binary on a valid hit; 0 on a miss or a corrupt entry. */
int hfr_program_cache_load(const HfrProgramCacheKey *key, unsigned char **binary, size_t *size);
HfrStatus hfr_program_cache_store(const HfrProgramCacheKey *key, const unsigned char *binary,
                                  size_t size, HfrError *err);

#endif
