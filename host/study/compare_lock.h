/* The results folder's lock: one `hfr compare` at a time writes into a results folder, so two
 * runs never append the same configurations twice or cut each other's lines on resume
 * (docs/compare.md, "One run per folder"). */
#ifndef HFR_COMPARE_LOCK_H
#define HFR_COMPARE_LOCK_H

#include "base/error.h"

#define HFR_COMPARE_LOCK_NAME ".hfr-compare.lock"

typedef struct HfrCompareLock {
    int fd; /* -1: not held */
    char path[4200];
} HfrCompareLock;

/* Takes dir/.hfr-compare.lock (flock, exclusive, not waiting), writing this process's PID into
 * it. Fails (HFR_ERR_IO) with one line naming the folder, and the holder's PID when it has
 * written it, when another process holds it. The kernel drops the lock when its holder dies,
 * however it dies, so a lock file left behind never blocks a later run. */
HfrStatus hfr_compare_lock_take(const char *dir, HfrCompareLock *lock, HfrError *err);
/* Removes the lock file and releases the lock; nothing when not held. */
void hfr_compare_lock_release(HfrCompareLock *lock);

#endif
