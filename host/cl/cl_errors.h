/* OpenCL status codes as names, so no message ever shows a bare number. */
#ifndef HFR_CL_ERRORS_H
#define HFR_CL_ERRORS_H

#include <CL/cl.h>

#include "base/error.h"

const char *hfr_cl_errors_name(cl_int code);
/* Records "<call>: <NAME>" (e.g. "clEnqueueNDRangeKernel(march): CL_OUT_OF_RESOURCES"). */
HfrStatus hfr_cl_errors_fail(HfrError *err, const char *call, cl_int code);

#endif
