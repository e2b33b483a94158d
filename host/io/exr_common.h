/* What the EXR reader and writer share (exr_read.c, exr_write.c, through OpenEXRCore's C API):
 * the context initializer that keeps the library's last message instead of printing it, and
 * the check that turns a library result into one-line HfrError. Private to io/. */
#ifndef HFR_EXR_COMMON_H
#define HFR_EXR_COMMON_H

#include <openexr.h>

#include "base/error.h"

/* An initializer whose error handler records the library's message for hfr_exr_check. */
exr_context_initializer_t hfr_exr_initializer(void);
/* HFR_OK for EXR_ERR_SUCCESS; otherwise "PATH: WHAT: code (detail)" in err, classed as a file
 * or input error. */
HfrStatus hfr_exr_check(exr_result_t rv, const char *path, const char *what, HfrError *err);

#endif
