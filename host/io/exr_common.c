/* OpenEXRCore's errors as hfr's one-line errors, and the library's version (exr_common.h). */
#define _POSIX_C_SOURCE 200809L
#include "io/exr_common.h"

#include <stdio.h>
#include <string.h>

/* The library's own message is more specific than the error code's; the default handler would
 * print it to stderr, so keep the last one per thread to put in our one-line error instead. */
static _Thread_local char exr_detail[512];

static void record_detail(exr_const_context_t ctxt, exr_result_t code, const char *msg)
{
    (void)ctxt;
    (void)code;
    snprintf(exr_detail, sizeof exr_detail, "%s", msg ? msg : "");
    for (char *c = exr_detail; *c; c++)
        if (*c == '\n' || *c == '\r')
            *c = ' ';
}

exr_context_initializer_t hfr_exr_initializer(void)
{
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = record_detail;
    exr_detail[0] = '\0';
    return init;
}

static HfrStatus status_for(exr_result_t rv)
{
    switch (rv) {
    case EXR_ERR_FILE_ACCESS:
    case EXR_ERR_READ_IO:
    case EXR_ERR_WRITE_IO:
        return HFR_ERR_IO;
    case EXR_ERR_FILE_BAD_HEADER:
    case EXR_ERR_BAD_CHUNK_LEADER:
    case EXR_ERR_CORRUPT_CHUNK:
    case EXR_ERR_INCORRECT_CHUNK:
    case EXR_ERR_INVALID_ATTR:
    case EXR_ERR_NAME_TOO_LONG:
    case EXR_ERR_MISSING_REQ_ATTR:
    case EXR_ERR_FEATURE_NOT_IMPLEMENTED:
        return HFR_ERR_INPUT;
    default:
        return HFR_ERR_INTERNAL;
    }
}

/* Returns HFR_OK for success, otherwise records "path: what: CODE (detail)". */
HfrStatus hfr_exr_check(exr_result_t rv, const char *path, const char *what, HfrError *err)
{
    if (rv == EXR_ERR_SUCCESS) {
        exr_detail[0] = '\0'; /* a message the library recovered from is not this call's */
        return HFR_OK;
    }
    const char *detail = exr_detail[0] ? exr_detail : exr_get_default_error_message(rv);
    return hfr_error_set(err, status_for(rv), "%s: %s: %s (%s)", path, what,
                         exr_get_error_code_as_string(rv), detail);
}

void hfr_image_io_exr_version(char *out, size_t size)
{
    int maj = 0, min = 0, patch = 0;
    const char *extra = NULL;
    exr_get_library_version(&maj, &min, &patch, &extra);
    snprintf(out, size, "%d.%d.%d%s", maj, min, patch, extra ? extra : "");
}
