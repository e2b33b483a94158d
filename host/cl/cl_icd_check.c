/* See cl_icd_check.h. The registry's layout is the Khronos ICD loader's (and ocl-icd's): a
 * folder of *.icd text files, each holding the file name or path of one driver library. */
#define _POSIX_C_SOURCE 200809L
#include "cl/cl_icd_check.h"

#include <dirent.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "base/file_util.h"

enum { ICD_TEXT_MAX = 4096 };

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && strcmp(s + n - m, suffix) == 0;
}

/* The library an .icd file names: its first line, trimmed; "" when it cannot be read. */
static void icd_library(const char *icd, char *lib, size_t size)
{
    char *text = NULL;
    HfrError err;
    hfr_error_clear(&err);
    lib[0] = '\0';
    if (hfr_file_read_limited(icd, ICD_TEXT_MAX, &text, NULL, &err) != HFR_OK)
        return;
    size_t n = strcspn(text, "\r\n");
    while (n > 0 && (text[n - 1] == ' ' || text[n - 1] == '\t'))
        n--;
    const char *start = text + strspn(text, " \t");
    n -= (size_t)(start - text) < n ? (size_t)(start - text) : n;
    snprintf(lib, size, "%.*s", (int)n, start);
    free(text);
}

/* 1 with why filled when the driver icd names does not load. */
static int driver_fails(const char *icd, char *why, size_t size)
{
    char lib[1024];
    icd_library(icd, lib, sizeof lib);
    if (!lib[0]) {
        snprintf(why, size, "%s names no driver library", icd);
        return 1;
    }
    void *h = dlopen(lib, RTLD_NOW | RTLD_LOCAL);
    if (h) {
        dlclose(h);
        return 0;
    }
    const char *e = dlerror();
    e = e ? e : "unknown reason";
    /* glibc's words when mmap fails: with `ulimit -v` set this low the library is there */
    const char *hint = strstr(e, "failed to map segment") ? " (is the address space limited, ulimit -v?)" : "";
    snprintf(why, size, "%s names %s, which could not be loaded: %s%s", icd, lib, e, hint);
    return 1;
}

int hfr_cl_icd_explain(char *why, size_t size)
{
    const char *env = getenv("OCL_ICD_VENDORS");
    const char *dir = env && *env ? env : "/etc/OpenCL/vendors";
    struct stat st;
    if (stat(dir, &st) == 0 && S_ISREG(st.st_mode)) /* ocl-icd also takes one .icd file */
        return driver_fails(dir, why, size);
    DIR *d = opendir(dir);
    if (!d)
        return 0;
    int failed = 0;
    for (struct dirent *e; !failed && (e = readdir(d)) != NULL;) {
        if (!ends_with(e->d_name, ".icd"))
            continue;
        char icd[4096];
        snprintf(icd, sizeof icd, "%s/%s", dir, e->d_name);
        failed = driver_fails(icd, why, size);
    }
    closedir(d);
    return failed;
}
