/* Plain regression runner for a fuzz harness in the normal builds: runs every file named on
 * the command line, or found directly in a folder named there, through
 * LLVMFuzzerTestOneInput once. A crash or sanitizer report fails the ctest; so does finding
 * no input at all (a moved corpus must not turn the test into a no-op). */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fuzz_util.h"

/* Returns 1 when the file ran, 0 when it is not a regular file, -1 on a read error. */
static int run_file(const char *path)
{
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISREG(st.st_mode))
        return 0;
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1;
    uint8_t *data = malloc((size_t)st.st_size + 1); /* +1: never malloc(0) */
    size_t got = data ? fread(data, 1, (size_t)st.st_size, f) : 0;
    fclose(f);
    if (!data || got != (size_t)st.st_size) {
        free(data);
        return -1;
    }
    fprintf(stderr, "replay: %s (%zu bytes)\n", path, got);
    LLVMFuzzerTestOneInput(data, got);
    free(data);
    return 1;
}

static int cmp_names(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Every entry of a folder, in name order (a stable log), hidden files skipped. */
static int run_dir(const char *dir, int *ran)
{
    DIR *d = opendir(dir);
    if (!d)
        return -1;
    char **names = NULL;
    size_t n = 0, cap = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (e->d_name[0] == '.')
            continue;
        if (n == cap) {
            cap = cap ? 2 * cap : 64;
            char **grown = realloc(names, cap * sizeof *names);
            if (!grown)
                abort();
            names = grown;
        }
        size_t len = strlen(dir) + strlen(e->d_name) + 2;
        names[n] = malloc(len);
        if (!names[n])
            abort();
        snprintf(names[n++], len, "%s/%s", dir, e->d_name);
    }
    closedir(d);
    if (n > 1) /* qsort must not see the NULL of an empty folder */
        qsort(names, n, sizeof *names, cmp_names);
    int rc = 0;
    for (size_t i = 0; i < n; i++) {
        int r = run_file(names[i]);
        rc = r < 0 ? -1 : rc;
        *ran += r > 0;
        free(names[i]);
    }
    free(names);
    return rc;
}

int main(int argc, char **argv)
{
    int ran = 0, bad = 0;
    for (int i = 1; i < argc; i++) {
        struct stat st;
        int r = stat(argv[i], &st) == 0 && S_ISDIR(st.st_mode) ? run_dir(argv[i], &ran)
                                                              : (ran += run_file(argv[i]) > 0, 0);
        if (r < 0) {
            fprintf(stderr, "replay: cannot read %s\n", argv[i]);
            bad = 1;
        }
    }
    printf("replay: %d input(s) ran\n", ran);
    return bad || ran == 0 ? 1 : 0;
}
