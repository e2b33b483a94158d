/* Holds what is written to file descriptor 2 between begin and end, instead of letting it reach
 * the terminal. For libraries that print on their own: PoCL's clang writes its diagnostics
 * summary ("291 warnings generated.", "2 errors generated.") straight to fd 2 during
 * clBuildProgram, past stdio and past the build log's API. Process-wide while it lasts: call it
 * only where no other thread writes to stderr. */
#ifndef HFR_STDERR_CAPTURE_H
#define HFR_STDERR_CAPTURE_H

#include <stddef.h>

typedef struct HfrStderrCapture {
    int saved_fd;  /* the real stderr, dup'ed; -1 when nothing is captured */
    void *file;    /* FILE * of the anonymous temporary file fd 2 points to meanwhile */
} HfrStderrCapture;

/* Points fd 2 at a temporary file; when that cannot be done, stderr stays as it was. */
void hfr_stderr_capture_begin(HfrStderrCapture *c);
/* Restores fd 2 and returns what was written meanwhile (malloc'd, NUL-terminated, "" when
 * nothing; NULL only when nothing could be captured or read). */
char *hfr_stderr_capture_end(HfrStderrCapture *c);

#endif
