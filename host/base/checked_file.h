/* An output file written through one descriptor whose every write, fsync and close is
 * checked, so that a temp file is renamed onto its final name only when all of it is on the
 * disk (issue 17: a full disk must not leave a truncated file under the final name). */
#ifndef HFR_CHECKED_FILE_H
#define HFR_CHECKED_FILE_H

#include <stddef.h>
#include <stdint.h>

#include "base/error.h"

typedef struct HfrCheckedFile {
    int fd;
    int error;   /* the first write's errno (0: none failed) */
    int64_t end; /* one past the last byte written */
} HfrCheckedFile;

/* Creates (or empties) tmp for writing and reading back; errors name `shown`, the file the
 * user asked for. */
HfrStatus hfr_checked_file_open(HfrCheckedFile *f, const char *tmp, const char *shown, HfrError *err);
/* Writes all of buf at offset; returns the bytes written (short only on an error, which is
 * kept for hfr_checked_file_finish). */
size_t hfr_checked_file_pwrite(HfrCheckedFile *f, const void *buf, size_t size, int64_t offset);
/* Reads back `size` bytes at offset (for checks of a format's last bytes); 1 when all came. */
int hfr_checked_file_pread(const HfrCheckedFile *f, void *buf, size_t size, int64_t offset);
/* Fails (HFR_ERR_IO, "shown: cannot write: <OS error>") when a write failed, fsync or close
 * fails, or the file on disk is not as long as what was written; closes it either way. */
HfrStatus hfr_checked_file_finish(HfrCheckedFile *f, const char *shown, HfrError *err);
/* Closes without checks (the write already failed; the caller removes the temp). */
void hfr_checked_file_abandon(HfrCheckedFile *f);

#endif
