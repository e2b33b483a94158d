/* A scratch folder per test process, $HFR_TEST_TMP (else /tmp)/NAME-PID, for tests that write
 * scenes, maps or outputs; removed with everything in it at the end. Needs a POSIX feature
 * macro for getpid (tests define _POSIX_C_SOURCE before their includes). */
#ifndef HFR_TEST_TEMP_DIR_H
#define HFR_TEST_TEMP_DIR_H

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

/* Makes the folder; its path goes to dir. 1 on success. */
static inline int test_temp_dir_make(char *dir, size_t size, const char *name)
{
    const char *tmp = getenv("HFR_TEST_TMP");
    snprintf(dir, size, "%s/%s-%d", tmp ? tmp : "/tmp", name, (int)getpid());
    char cmd[4200];
    snprintf(cmd, sizeof cmd, "mkdir -p '%s'", dir);
    return system(cmd) == 0;
}

/* 1 when the folder and its contents are gone. */
static inline int test_temp_dir_remove(const char *dir)
{
    char cmd[4200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    return system(cmd) == 0;
}

#endif
