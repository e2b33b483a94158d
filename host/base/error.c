#include "base/error.h"

#include <stdarg.h>
#include <stdio.h>

void hfr_error_clear(HfrError *err)
{
    err->status = HFR_OK;
    err->message[0] = '\0';
}

HfrStatus hfr_error_set(HfrError *err, HfrStatus status, const char *fmt, ...)
{
    if (err->status != HFR_OK)
        return err->status;
    err->status = status;
    va_list args;
    va_start(args, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, args);
    va_end(args);
    return status;
}
