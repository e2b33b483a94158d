#define _POSIX_C_SOURCE 200809L /* getcwd */
#include "base/path_relative.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

/* The length of the next component of s (after any '/'), and where it starts. */
static size_t component(const char **s)
{
    while (**s == '/')
        (*s)++;
    return strcspn(*s, "/");
}

void hfr_path_relative(const char *path, char *out, size_t size)
{
    char cwd[4096];
    if (path[0] != '/' || !getcwd(cwd, sizeof cwd)) {
        snprintf(out, size, "%s", path);
        return;
    }
    const char *p = path, *c = cwd;
    size_t pl = component(&p), cl = component(&c);
    while (pl && pl == cl && memcmp(p, c, pl) == 0) { /* the folders both lie in */
        p += pl, c += cl;
        pl = component(&p), cl = component(&c);
    }
    size_t n = 0;
    out[0] = '\0';
    for (; cl; c += cl, cl = component(&c)) /* up out of the rest of the working folder */
        n += (size_t)snprintf(out + (n < size ? n : size - 1), n < size ? size - n : 1, "../");
    if (!*p && n >= 1 && n < size)
        out[n - 1] = '\0'; /* the path is a folder above: "..", not "../" */
    else if (!*p && n == 0)
        snprintf(out, size, ".");
    else if (n < size)
        snprintf(out + n, size - n, "%s", p);
}
