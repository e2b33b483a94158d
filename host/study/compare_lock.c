#define _DEFAULT_SOURCE /* flock */
#include "study/compare_lock.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

/* The PID the holder wrote into the lock file; 0 when it has not written it yet. */
static long holder_pid(int fd)
{
    char text[32] = {0};
    ssize_t got = pread(fd, text, sizeof text - 1, 0);
    if (got <= 0)
        return 0;
    char *end;
    long pid = strtol(text, &end, 10);
    return pid > 0 && *end == '\n' ? pid : 0;
}

static HfrStatus busy(const char *dir, int fd, HfrError *err)
{
    long pid = holder_pid(fd);
    char who[64] = "";
    if (pid)
        snprintf(who, sizeof who, " (PID %ld)", pid);
    return hfr_error_set(err, HFR_ERR_IO,
                         "%s: another hfr compare%s is writing to this results folder; wait for it "
                         "to finish or use another folder", dir, who);
}

/* 1 when fd is still the file at path: a holder removes the file before it lets go, so a run
 * that opened it just before may lock a file no longer in the folder, and must start over. */
static int still_there(int fd, const char *path)
{
    struct stat held, named;
    return fstat(fd, &held) == 0 && stat(path, &named) == 0 && held.st_dev == named.st_dev &&
           held.st_ino == named.st_ino;
}

static HfrStatus write_pid(HfrCompareLock *lock, HfrError *err)
{
    char text[32];
    int n = snprintf(text, sizeof text, "%ld\n", (long)getpid());
    if (ftruncate(lock->fd, 0) != 0 || pwrite(lock->fd, text, (size_t)n, 0) != n)
        return hfr_error_set(err, HFR_ERR_IO, "%s: cannot write: %s", lock->path, strerror(errno));
    return HFR_OK;
}

HfrStatus hfr_compare_lock_take(const char *dir, HfrCompareLock *lock, HfrError *err)
{
    snprintf(lock->path, sizeof lock->path, "%s/%s", dir, HFR_COMPARE_LOCK_NAME);
    for (;;) {
        /* O_NOFOLLOW: a link planted at the lock's name is not followed (nor truncated) */
        lock->fd = open(lock->path, O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK, 0666);
        if (lock->fd < 0)
            return hfr_error_set(err, HFR_ERR_IO, "%s: cannot open the results folder's lock: %s",
                                 lock->path, errno == ELOOP ? "a symbolic link" : strerror(errno));
        struct stat st;
        if (fstat(lock->fd, &st) != 0 || !S_ISREG(st.st_mode)) {
            close(lock->fd);
            lock->fd = -1;
            return hfr_error_set(err, HFR_ERR_IO, "%s: not a regular file; not used as the lock", lock->path);
        }
        if (flock(lock->fd, LOCK_EX | LOCK_NB) != 0) {
            int e = errno;
            HfrStatus s = e == EWOULDBLOCK ? busy(dir, lock->fd, err)
                                           : hfr_error_set(err, HFR_ERR_IO, "%s: cannot lock: %s", lock->path, strerror(e));
            close(lock->fd);
            lock->fd = -1;
            return s;
        }
        if (still_there(lock->fd, lock->path)) {
            if (write_pid(lock, err) != HFR_OK)
                hfr_compare_lock_release(lock);
            return err->status;
        }
        close(lock->fd); /* locked a removed file: try again with the one now there */
    }
}

void hfr_compare_lock_release(HfrCompareLock *lock)
{
    if (lock->fd < 0)
        return;
    unlink(lock->path); /* while still held: see still_there */
    close(lock->fd);
    lock->fd = -1;
}
