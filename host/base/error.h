/* Error records: every fallible function returns a status and fills one of these.
 * The first error set survives; later ones (e.g. from cleanup) are dropped. */
#ifndef HFR_ERROR_H
#define HFR_ERROR_H

typedef enum HfrStatus {
    HFR_OK = 0,
    HFR_ERR_INTERNAL = 1, /* a bug or an unexpected library failure */
    HFR_ERR_INPUT = 2,    /* bad scene, texture, option or argument: the user's to fix */
    HFR_ERR_IO = 3,       /* a file could not be read or written */
    HFR_ERR_OPENCL = 4,   /* no device, build failure, runtime error */
    HFR_ERR_INTERRUPTED = 5
} HfrStatus;

typedef struct HfrError {
    HfrStatus status;
    char message[8192]; /* one line, except kernel build logs */
} HfrError;

void hfr_error_clear(HfrError *err);
/* Records the error unless one is already recorded; returns the status kept. */
HfrStatus hfr_error_set(HfrError *err, HfrStatus status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

#endif
