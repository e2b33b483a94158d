/* Progress lines show paths relative to the working folder (issue 19: compare printed the
 * absolute scene path of every configuration). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "base/path_relative.h"
#include "test_util.h"

static int relative_is(const char *path, const char *want)
{
    char out[4096];
    hfr_path_relative(path, out, sizeof out);
    if (strcmp(out, want) != 0)
        fprintf(stderr, "%s: got %s, want %s\n", path, out, want);
    return strcmp(out, want) == 0;
}

int main(void)
{
    CHECK(chdir("/usr/share") == 0);
    CHECK(relative_is("/usr/share/doc/x.json", "doc/x.json"));
    CHECK(relative_is("/usr/share//doc/", "doc/"));
    CHECK(relative_is("/usr/lib/y.json", "../lib/y.json"));
    CHECK(relative_is("/tmp/y.json", "../../tmp/y.json"));
    CHECK(relative_is("/usr/share", "."));
    CHECK(relative_is("/usr", ".."));
    CHECK(relative_is("/usr/shared/z", "../shared/z")); /* a component, not a prefix of bytes */
    CHECK(relative_is("scenes/a.json", "scenes/a.json"));
    return test_report("test_path_relative");
}
