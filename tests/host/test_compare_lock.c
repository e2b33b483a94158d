/* hfr compare's results-folder lock: a second holder is refused with the first's PID, a lock
 * file left by a dead run does not block, and releasing removes the file. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "study/compare_lock.h"
#include "base/file_util.h"
#include "test_util.h"

static char dir[4096], path[4200];

static void test_second_refused(void)
{
    HfrCompareLock a = {-1, ""}, b = {-1, ""};
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_compare_lock_take(dir, &a, &err) == HFR_OK && a.fd >= 0);
    /* a flock belongs to the open file, so a second open in this process is refused too */
    hfr_error_clear(&err);
    CHECK(hfr_compare_lock_take(dir, &b, &err) == HFR_ERR_IO && b.fd < 0);
    char pid[64];
    snprintf(pid, sizeof pid, "(PID %ld)", (long)getpid());
    CHECK_STR_CONTAINS(err.message, pid);
    CHECK_STR_CONTAINS(err.message, dir);
    hfr_compare_lock_release(&a);
    CHECK(!hfr_file_exists(path)); /* the folder is left as it was */
    hfr_error_clear(&err);
    CHECK(hfr_compare_lock_take(dir, &b, &err) == HFR_OK);
    hfr_compare_lock_release(&b);
}

static void test_stale_file(void)
{
    FILE *f = fopen(path, "w"); /* as a SIGKILLed run leaves it: no lock held on it */
    fputs("999999999\n", f);
    fclose(f);
    HfrCompareLock a = {-1, ""};
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_compare_lock_take(dir, &a, &err) == HFR_OK);
    hfr_compare_lock_release(&a);
}

static void test_link_refused(void)
{
    CHECK(symlink("elsewhere", path) == 0);
    HfrCompareLock a = {-1, ""};
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_compare_lock_take(dir, &a, &err) == HFR_ERR_IO && a.fd < 0);
    CHECK_STR_CONTAINS(err.message, "symbolic link");
    struct stat st;
    CHECK(lstat(path, &st) == 0 && S_ISLNK(st.st_mode)); /* left alone */
    char target[4200];
    snprintf(target, sizeof target, "%s/elsewhere", dir);
    CHECK(!hfr_file_exists(target)); /* not created through the link */
    unlink(path);
}

int main(void)
{
    const char *tmp = getenv("HFR_TEST_TMP");
    snprintf(dir, sizeof dir, "%s/compare_lock", tmp ? tmp : "/tmp");
    mkdir(tmp ? tmp : "/tmp", 0777);
    mkdir(dir, 0777);
    snprintf(path, sizeof path, "%s/%s", dir, HFR_COMPARE_LOCK_NAME);
    unlink(path);
    test_second_refused();
    test_stale_file();
    test_link_refused();
    return test_report("test_compare_lock");
}
