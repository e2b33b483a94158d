/* Kernel source assembly: includes inlined once each, #line markers naming real files,
 * resolution against the including folder then kernels/, embedded and on-disk sources. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cl/kernel_assembly.h"
#include "test_util.h"

static char dir[1024];

static void put(const char *rel, const char *text)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", dir, rel);
    FILE *f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
}

static int count(const char *hay, const char *needle)
{
    int n = 0;
    for (const char *p = hay; (p = strstr(p, needle)) != NULL; p++)
        n++;
    return n;
}

static void test_on_disk(void)
{
    char sub[1100], want[4096];
    snprintf(sub, sizeof sub, "%s/sub", dir);
    mkdir(dir, 0755);
    mkdir(sub, 0755);
    put("a.cl", "#include \"sub/b.h\"\n  #  include \"c.h\"\nint a;\n");
    put("sub/b.h", "#include \"d.h\"\n#include \"c.h\"\nint b;\n");
    put("sub/d.h", "int d;\n");
    put("c.h", "int c;\n");
    setenv("HFR_KERNEL_DIR", dir, 1);
    HfrError err;
    hfr_error_clear(&err);
    char *src = NULL;
    const char *files[] = {"a.cl"};
    CHECK(hfr_kernel_assembly_build(files, 1, &src, &err) == HFR_OK);
    if (!src)
        return;
    CHECK(count(src, "int c;") == 1); /* included twice, inlined once */
    CHECK(count(src, "int d;") == 1);
    snprintf(want, sizeof want, "#line 1 \"%s/sub/d.h\"\nint d;\n#line 2 \"%s/sub/b.h\"\n", dir, dir);
    CHECK_STR_CONTAINS(src, want);
    /* after the second include of a.cl (line 2) the text resumes at line 3 */
    snprintf(want, sizeof want, "#line 3 \"%s/a.cl\"\nint a;\n", dir);
    CHECK_STR_CONTAINS(src, want);
    CHECK(strstr(src, "#include") == NULL);
    free(src);
    put("a.cl", "#include \"missing.h\"\n");
    CHECK(hfr_kernel_assembly_build(files, 1, &src, &err) == HFR_ERR_OPENCL);
    CHECK_STR_CONTAINS(err.message, "missing.h: kernel file not found, included from a.cl");
    CHECK(src == NULL);
    unsetenv("HFR_KERNEL_DIR");
}

static void test_embedded(void)
{
    HfrError err;
    hfr_error_clear(&err);
    char *src = NULL;
    const char *files[] = {"primary.cl", "shade.cl"};
    CHECK(hfr_kernel_assembly_build(files, 2, &src, &err) == HFR_OK);
    if (!src)
        return;
    CHECK_STR_CONTAINS(src, "#line 1 \"kernels/primary.cl\"");
    CHECK_STR_CONTAINS(src, "#line 1 \"kernels/shared/hfr_types.h\"");
    CHECK_STR_CONTAINS(src, "__kernel void hfr_primary");
    CHECK_STR_CONTAINS(src, "__kernel void hfr_shade");
    CHECK(count(src, "#define HFR_TYPES_H") == 1);
    free(src);
    const char *nope[] = {"nope.cl"};
    CHECK(hfr_kernel_assembly_build(nope, 1, &src, &err) == HFR_ERR_OPENCL);
    CHECK_STR_CONTAINS(err.message, "kernels/nope.cl: kernel file not found");
}

int main(void)
{
    const char *tmp = getenv("HFR_TEST_TMP");
    snprintf(dir, sizeof dir, "%s/assembly-%d", tmp ? tmp : "/tmp", (int)getpid());
    test_on_disk();
    test_embedded();
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    CHECK(system(cmd) == 0);
    return test_report("test_kernel_assembly");
}
