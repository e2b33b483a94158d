#define _POSIX_C_SOURCE 200809L
#include "base/checked_file.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

HfrStatus hfr_checked_file_open(HfrCheckedFile *f, const char *tmp, const char *shown, HfrError *err)
{
    f->error = 0;
    f->end = 0;
    f->fd = open(tmp, O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (f->fd < 0)
        return hfr_error_set(err, HFR_ERR_IO, "%s: cannot write: %s", shown, strerror(errno));
    return HFR_OK;
}

size_t hfr_checked_file_pwrite(HfrCheckedFile *f, const void *buf, size_t size, int64_t offset)
{
    size_t done = 0;
    while (done < size && !f->error) {
        ssize_t n = pwrite(f->fd, (const char *)buf + done, size - done, (off_t)(offset + (int64_t)done));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            f->error = n < 0 ? errno : EIO; /* a write of nothing: never expected */
        else
            done += (size_t)n;
    }
    if (offset + (int64_t)done > f->end)
        f->end = offset + (int64_t)done;
    return done;
}

int hfr_checked_file_pread(const HfrCheckedFile *f, void *buf, size_t size, int64_t offset)
{
    size_t done = 0;
    while (done < size) {
        ssize_t n = pread(f->fd, (char *)buf + done, size - done, (off_t)(offset + (int64_t)done));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return 0;
        done += (size_t)n;
    }
    return 1;
}

HfrStatus hfr_checked_file_finish(HfrCheckedFile *f, const char *shown, HfrError *err)
{
    struct stat st;
    int e = f->error;
    /* fsync: a file system that allocates at write-back (NFS, ext4's delalloc, quotas) reports
     * a full disk here, not at write(); and after a crash the final name must not hold a
     * renamed but empty file */
    if (!e && fsync(f->fd) != 0)
        e = errno;
    if (!e && fstat(f->fd, &st) != 0)
        e = errno;
    if (!e && (int64_t)st.st_size != f->end)
        e = EIO; /* something else changed the file: it is not what was written */
    if (close(f->fd) != 0 && !e)
        e = errno;
    f->fd = -1;
    if (e)
        return hfr_error_set(err, HFR_ERR_IO, "%s: cannot write: %s", shown, strerror(e));
    return HFR_OK;
}

void hfr_checked_file_abandon(HfrCheckedFile *f)
{
    if (f->fd >= 0)
        close(f->fd);
    f->fd = -1;
}
