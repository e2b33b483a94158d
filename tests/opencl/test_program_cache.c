/* The program binary cache: a hit on the second build, a new key when options or source
 * change, a corrupt entry ignored and rebuilt; and build logs that name file:line. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cl/cl_build.h"
#include "cl_fixture.h"
#include "cl/program_cache.h"
#include "test_util.h"

static char kernel_dir[1024];

static void write_text(const char *name, const char *text)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/%s", kernel_dir, name);
    FILE *f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
}

/* Builds k.cl, runs it once and returns what it wrote (or -1). */
static int build_kept(ClFixture *fx, const char *options, int use_cache, HfrBuildInfo *info)
{
    const char *files[] = {"k.cl"};
    cl_program program = NULL;
    cl_kernel kernel = NULL;
    hfr_error_clear(&fx->err);
    if (hfr_cl_build_program(&fx->ctx, files, 1, options, use_cache, &program, info, &fx->err) ||
        hfr_cl_build_kernel(program, "k", &kernel, &fx->err)) {
        fprintf(stderr, "%s\n", fx->err.message);
        return -1;
    }
    int value = -1;
    cl_mem out = cl_fixture_buffer(fx, sizeof value, NULL);
    size_t one = 1;
    clSetKernelArg(kernel, 0, sizeof out, &out);
    clEnqueueNDRangeKernel(fx->ctx.queue, kernel, 1, NULL, &one, NULL, 0, NULL, NULL);
    cl_fixture_read(fx, out, sizeof value, &value);
    clReleaseMemObject(out);
    clReleaseKernel(kernel);
    clReleaseProgram(program);
    return value;
}

/* The same with the context's kept programs forgotten first: the disk cache answers. */
static int build_and_run(ClFixture *fx, const char *options, int use_cache, HfrBuildInfo *info)
{
    hfr_cl_build_forget(&fx->ctx);
    return build_kept(fx, options, use_cache, info);
}

/* The context keeps what it built: the same sources and options come back from it; the disk
 * cache is tested below with the context's programs forgotten before each build. */
static void test_context_reuse(ClFixture *fx)
{
    HfrBuildInfo a, b, c;
    write_text("k.cl", "#include \"inc.h\"\n__kernel void k(__global int *o) { o[0] = VALUE; }\n");
    write_text("inc.h", "#define VALUE 7\n");
    CHECK(build_and_run(fx, NULL, 1, &a) == 7);
    CHECK(!a.from_context);
    CHECK(build_kept(fx, NULL, 1, &b) == 7);
    CHECK(b.from_cache && b.from_context);
    write_text("inc.h", "#define VALUE 8\n"); /* other source: not the kept program */
    CHECK(build_kept(fx, NULL, 1, &c) == 8);
    CHECK(!c.from_context);
    CHECK(build_kept(fx, NULL, 0, &c) == 8); /* --no-cache: neither cache */
    CHECK(!c.from_cache && !c.from_context);
}

static void test_hits_and_keys(ClFixture *fx)
{
    HfrBuildInfo a, b, c, d;
    write_text("k.cl", "#include \"inc.h\"\n__kernel void k(__global int *o) { o[0] = VALUE; }\n");
    write_text("inc.h", "#define VALUE 1\n");
    CHECK(build_and_run(fx, NULL, 1, &a) == 1);
    CHECK(!a.from_cache && a.cache_stored);
    CHECK(hfr_file_exists(a.cache_file));
    CHECK(build_and_run(fx, NULL, 1, &b) == 1);
    CHECK(b.from_cache && !b.from_context);
    CHECK(strcmp(a.cache_file, b.cache_file) == 0);
    /* other options: another key */
    CHECK(build_and_run(fx, "-cl-fast-relaxed-math", 1, &c) == 1);
    CHECK(!c.from_cache && strcmp(c.cache_file, a.cache_file) != 0);
    /* an included header changes: another key, and the new code runs */
    write_text("inc.h", "#define VALUE 2\n");
    CHECK(build_and_run(fx, NULL, 1, &d) == 2);
    CHECK(!d.from_cache && strcmp(d.cache_file, a.cache_file) != 0);
    /* --no-cache: compiled even though an entry exists, nothing stored */
    CHECK(build_and_run(fx, NULL, 0, &d) == 2);
    CHECK(!d.from_cache && !d.cache_stored);
}

static void corrupt(const char *path, long offset)
{
    FILE *f = fopen(path, "r+b");
    fseek(f, offset, SEEK_SET);
    fputc('X', f);
    fputc('Y', f);
    fclose(f);
}

static void test_corrupt_entry(ClFixture *fx)
{
    HfrBuildInfo a, b, c;
    write_text("inc.h", "#define VALUE 3\n");
    CHECK(build_and_run(fx, NULL, 1, &a) == 3);
    struct stat st;
    CHECK(stat(a.cache_file, &st) == 0);
    corrupt(a.cache_file, (long)st.st_size / 2); /* inside the binary: checksum mismatch */
    CHECK(build_and_run(fx, NULL, 1, &b) == 3);
    CHECK(!b.from_cache && b.cache_stored);
    CHECK(build_and_run(fx, NULL, 1, &c) == 3);
    CHECK(c.from_cache);
    truncate(a.cache_file, 5); /* truncated entry */
    CHECK(build_and_run(fx, NULL, 1, &b) == 3);
    CHECK(!b.from_cache);
}

static void test_build_log(ClFixture *fx)
{
    write_text("k.cl", "#include \"inc.h\"\n\n__kernel void k(__global int *o)\n{\n    o[0] = undeclared_name;\n}\n");
    HfrBuildInfo info;
    CHECK(build_and_run(fx, NULL, 1, &info) == -1);
    CHECK(fx->err.status == HFR_ERR_OPENCL);
    char where[1200];
    snprintf(where, sizeof where, "%s/k.cl:5:", kernel_dir);
    CHECK_STR_CONTAINS(fx->err.message, "kernel build failed");
    CHECK_STR_CONTAINS(fx->err.message, where);
    CHECK_STR_CONTAINS(fx->err.message, "undeclared_name");
}

static void test_key_text(const ClFixture *fx)
{
    HfrProgramCacheKey k1, k2;
    hfr_program_cache_key(&fx->ctx.device, "-cl-std=CL1.2", "source A", &k1);
    hfr_program_cache_key(&fx->ctx.device, "-cl-std=CL1.2", "source B", &k2);
    CHECK(strcmp(k1.file, k2.file) != 0);
    CHECK_STR_CONTAINS(k1.text, fx->ctx.device.name);
    CHECK_STR_CONTAINS(k1.text, fx->ctx.device.driver_version);
    CHECK_STR_CONTAINS(k1.text, fx->ctx.device.platform_vendor);
    CHECK_STR_CONTAINS(k1.text, "options=-cl-std=CL1.2");
    HfrClDevice other = fx->ctx.device;
    strcat(other.driver_version, "-next");
    hfr_program_cache_key(&other, "-cl-std=CL1.2", "source A", &k2);
    CHECK(strcmp(k1.file, k2.file) != 0);
}

/* The packet kernels' lane count is a build option (cl/simd_width.h): an 8-lane and a 16-lane
 * build of the same source must be different cache entries. */
static void test_lane_options(const ClFixture *fx)
{
    HfrProgramCacheKey k8, k16;
    hfr_program_cache_key(&fx->ctx.device, "-cl-std=CL1.2 -DHFR_SIMD_LANES=8 -DHFR_SIMD_REFILL=1", "source A", &k8);
    hfr_program_cache_key(&fx->ctx.device, "-cl-std=CL1.2 -DHFR_SIMD_LANES=16 -DHFR_SIMD_REFILL=1", "source A", &k16);
    CHECK(strcmp(k8.file, k16.file) != 0);
    CHECK_STR_CONTAINS(k8.text, "-DHFR_SIMD_LANES=8");
}

int main(void)
{
    const char *tmp = getenv("HFR_TEST_TMP");
    char cache_dir[1024];
    snprintf(kernel_dir, sizeof kernel_dir, "%s/cache-test-kernels-%d", tmp ? tmp : "/tmp", (int)getpid());
    snprintf(cache_dir, sizeof cache_dir, "%s/cache-test-cache-%d", tmp ? tmp : "/tmp", (int)getpid());
    mkdir(kernel_dir, 0755);
    setenv("HFR_KERNEL_DIR", kernel_dir, 1);
    setenv("HFR_CACHE_DIR", cache_dir, 1);
    ClFixture fx;
    if (!cl_fixture_open(&fx))
        return 1;
    test_key_text(&fx);
    test_context_reuse(&fx);
    test_hits_and_keys(&fx);
    test_corrupt_entry(&fx);
    test_build_log(&fx);
    test_lane_options(&fx);
    cl_fixture_close(&fx);
    char cmd[3000];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' '%s'", kernel_dir, cache_dir);
    CHECK(system(cmd) == 0);
    return test_report("test_program_cache");
}
