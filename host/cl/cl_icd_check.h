/* Why the OpenCL ICD loader found no platform: it says nothing itself, so when a driver is
 * registered but cannot be loaded (a missing library, `ulimit -v` too low to map it) the user
 * was told to install one they have. */
#ifndef HFR_CL_ICD_CHECK_H
#define HFR_CL_ICD_CHECK_H

#include <stddef.h>

/* Looks through the ICD registry the loader reads ($OCL_ICD_VENDORS, else /etc/OpenCL/vendors)
 * and tries to load each driver library it names. Writes into why (one line) the first that
 * fails, as "<icd file> names <library>, which could not be loaded: <dlerror>", and returns 1;
 * returns 0 when no driver is registered or every one loads. */
int hfr_cl_icd_explain(char *why, size_t size);

#endif
