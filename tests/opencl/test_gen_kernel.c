/* OpenCL tier: the generate kernels on the PoCL device. Output is byte-identical across local
 * work sizes (including sizes that do not divide the map), agrees with the host build of the
 * same pattern code, its normals are central differences of its heights, and the written files
 * read back to the same maps. */
#include <stddef.h>
#include <stdlib.h>
#include <sys/stat.h>

#include "cl_fixture.h"
#include "gen/gen_device.h"
#include "gen/gen_output.h"
#include "gen/gen_patterns.h"
#include "io/image_io.h"
#include "test_util.h"

static ClFixture fx;
static HfrGenDevice dev;

static HfrGenParams params(int pattern, int size)
{
    HfrGenParams p;
    hfr_gen_patterns_defaults(pattern, size, 11u, &p);
    if (pattern == HFR_PATTERN_SINE && size < 16)
        p.param[HFR_SINE_FREQ_U] = p.param[HFR_SINE_FREQ_V] = 1;
    return p;
}

static int run(const HfrGenParams *p, const size_t *local, HfrGenMaps *maps)
{
    hfr_error_clear(&fx.err);
    if (hfr_gen_device_run(&fx.ctx, &dev, p, local, maps, &fx.err) != HFR_OK) {
        fprintf(stderr, "run: %s\n", fx.err.message);
        return 0;
    }
    return 1;
}

static void test_layout(void)
{
    cl_program prog = cl_fixture_build_test_file(&fx, "test_gen_layout.cl");
    CHECK(prog != NULL);
    if (!prog)
        return;
    cl_int rc;
    cl_kernel k = clCreateKernel(prog, "test_gen_layout", &rc);
    cl_mem buf = cl_fixture_buffer(&fx, 4 * sizeof(cl_uint), NULL);
    size_t one = 1;
    cl_uint got[4] = {0};
    CHECK(clSetKernelArg(k, 0, sizeof buf, &buf) == CL_SUCCESS);
    CHECK(clEnqueueNDRangeKernel(fx.ctx.queue, k, 1, NULL, &one, NULL, 0, NULL, NULL) == CL_SUCCESS);
    CHECK(cl_fixture_read(&fx, buf, sizeof got, got));
    CHECK(got[0] == sizeof(HfrGenParams));
    CHECK(got[1] == offsetof(HfrGenParams, seed));
    CHECK(got[2] == offsetof(HfrGenParams, normal_scale));
    CHECK(got[3] == offsetof(HfrGenParams, param));
    clReleaseMemObject(buf);
    clReleaseKernel(k);
    clReleaseProgram(prog);
}

static int same_maps(const HfrGenMaps *a, const HfrGenMaps *b)
{
    size_t n = (size_t)a->size * (size_t)a->size;
    return memcmp(a->height, b->height, n * sizeof(float)) == 0 &&
           memcmp(a->albedo, b->albedo, 4 * n * sizeof(float)) == 0 &&
           memcmp(a->normal, b->normal, 4 * n * sizeof(float)) == 0;
}

/* Every pattern at a size no local size below divides: bytes equal whatever the work-groups. */
static void test_local_sizes(void)
{
    static const size_t locals[][2] = {{1, 1}, {8, 8}, {16, 4}, {3, 7}, {32, 1}};
    for (int q = 0; q < HFR_PATTERN_COUNT; q++) {
        HfrGenParams p = params(q, 100);
        HfrGenMaps base;
        if (!run(&p, NULL, &base)) {
            CHECK(0);
            continue;
        }
        for (size_t l = 0; l < sizeof locals / sizeof locals[0]; l++) {
            HfrGenMaps other;
            CHECK(run(&p, locals[l], &other));
            if (!other.height)
                continue;
            int same = same_maps(&base, &other);
            if (!same)
                fprintf(stderr, "%s: local %zux%zu differs\n", hfr_gen_patterns_get(q)->name,
                        locals[l][0], locals[l][1]);
            CHECK(same);
            hfr_gen_device_free_maps(&other);
        }
        hfr_gen_device_free_maps(&base);
    }
}

/* The device runs the very code the host tests check: results agree (to float rounding). */
static void test_matches_host(void)
{
    for (int q = 0; q < HFR_PATTERN_COUNT; q++) {
        HfrGenParams p = params(q, 64);
        HfrGenMaps m;
        if (!run(&p, NULL, &m)) {
            CHECK(0);
            continue;
        }
        double worst = 0.0;
        int exact = 1;
        for (int j = 0; j < 64; j++)
            for (int i = 0; i < 64; i++) {
                hfr_float4 t = hfr_patterns_texel(&p, i, j);
                const float *a = m.albedo + 4 * (j * 64 + i);
                float want[4] = {t.w, t.x, t.y, t.z}, got[4] = {m.height[j * 64 + i], a[0], a[1], a[2]};
                for (int c = 0; c < 4; c++) {
                    worst = fmax(worst, fabs(got[c] - want[c]));
                    exact &= got[c] == want[c];
                }
            }
        if (!exact)
            fprintf(stderr, "%s: device differs from host by up to %g\n", hfr_gen_patterns_get(q)->name, worst);
        CHECK(worst <= 1e-5);
        hfr_gen_device_free_maps(&m);
    }
}

static float height_at(const float *h, int n, int i, int j)
{
    return h[hfr_gen_noise_wrap(j, n) * n + hfr_gen_noise_wrap(i, n)];
}

/* Largest error of an encoded normal map against central differences of a height map
 * (independent of the kernel's code): n ~ (-s N dh/di / 2, -s N dh/dj / 2, 1). */
static double normal_error(const float *h, const float *normal, int channels, int n, double s)
{
    double worst = 0.0;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            double gx = s * n * (height_at(h, n, i + 1, j) - height_at(h, n, i - 1, j)) / 2.0;
            double gy = s * n * (height_at(h, n, i, j + 1) - height_at(h, n, i, j - 1)) / 2.0;
            double len = sqrt(gx * gx + gy * gy + 1.0);
            const float *c = normal + (size_t)channels * (size_t)(j * n + i);
            worst = fmax(worst, fabs(c[0] - (0.5 - 0.5 * gx / len)));
            worst = fmax(worst, fabs(c[1] - (0.5 - 0.5 * gy / len)));
            worst = fmax(worst, fabs(c[2] - (0.5 + 0.5 / len)));
        }
    return worst;
}

static void test_normals(void)
{
    for (int q = 0; q < HFR_PATTERN_COUNT; q++) {
        HfrGenParams p = params(q, 64);
        p.normal_scale = 0.1f;
        HfrGenMaps m;
        if (!run(&p, NULL, &m)) {
            CHECK(0);
            continue;
        }
        CHECK_NEAR(normal_error(m.height, m.normal, 4, 64, 0.1), 0.0, 1e-5);
        hfr_gen_device_free_maps(&m);
    }
}

static void tmp_dir(char *dir, size_t size)
{
    const char *tmp = getenv("HFR_TEST_TMP");
    snprintf(dir, size, "%s/test_gen_kernel", tmp ? tmp : "/tmp");
    mkdir(tmp ? tmp : "/tmp", 0777);
    mkdir(dir, 0777);
}

/* The height files against the maps: EXR exact, 16-bit PNG within half a code. */
static void check_height_files(const char paths[][HFR_GEN_OUTPUT_PATH_MAX], const HfrGenMaps *m)
{
    HfrImage png;
    HfrExrImage exr;
    CHECK(hfr_image_load(paths[0], HFR_IMAGE_DATA, &png, &fx.err) == HFR_OK);
    CHECK(png.width == m->size && png.channels == 1);
    double worst = 0.0;
    for (int k = 0; png.pixels && k < m->size * m->size; k++)
        worst = fmax(worst, fabs(png.pixels[k] - m->height[k]));
    CHECK(worst <= 0.5 / 65535.0 + 1e-7);
    hfr_image_free(&png);
    CHECK(hfr_exr_read(paths[1], &exr, &fx.err) == HFR_OK);
    const float *y = hfr_exr_channel(&exr, "Y");
    CHECK(y && memcmp(y, m->height, sizeof(float) * (size_t)(m->size * m->size)) == 0);
    CHECK(hfr_exr_attr(&exr, "hfr:gen") && strstr(hfr_exr_attr(&exr, "hfr:gen"), "bricks size=48"));
    hfr_exr_free(&exr);
}

/* Albedo read back (sRGB decoded) within 8-bit quantisation; the normal PNG against central
 * differences of the EXR heights, within 8-bit quantisation. */
static void check_colour_files(const char paths[][HFR_GEN_OUTPUT_PATH_MAX], const HfrGenMaps *m)
{
    HfrImage albedo, normal;
    CHECK(hfr_image_load(paths[2], HFR_IMAGE_COLOR, &albedo, &fx.err) == HFR_OK);
    CHECK(albedo.channels == 3);
    double worst = 0.0;
    for (int k = 0; albedo.pixels && k < m->size * m->size; k++)
        for (int c = 0; c < 3; c++)
            worst = fmax(worst, fabs(albedo.pixels[3 * k + c] - m->albedo[4 * k + c]));
    CHECK(worst <= 0.01); /* half an sRGB code is at most ~0.0045 linear near 1 */
    hfr_image_free(&albedo);
    CHECK(hfr_image_load(paths[3], HFR_IMAGE_DATA, &normal, &fx.err) == HFR_OK);
    CHECK(normal.channels == 3);
    if (normal.pixels)
        CHECK(normal_error(m->height, normal.pixels, 3, m->size, 0.05) <= 0.5 / 255.0 + 1e-5);
    hfr_image_free(&normal);
}

static void test_files(void)
{
    char dir[4096];
    tmp_dir(dir, sizeof dir);
    HfrGenParams p = params(HFR_PATTERN_BRICKS, 48);
    HfrGenMaps m;
    if (!run(&p, NULL, &m)) {
        CHECK(0);
        return;
    }
    char paths[HFR_GEN_OUTPUT_FILES][HFR_GEN_OUTPUT_PATH_MAX];
    int written = 0;
    hfr_error_clear(&fx.err);
    CHECK(hfr_gen_output_write(dir, "bricks", &m, "bricks size=48", paths, &written, &fx.err) == HFR_OK);
    CHECK(written == HFR_GEN_OUTPUT_FILES);
    CHECK_STR_CONTAINS(paths[3], "/bricks_normal.png");
    check_height_files(paths, &m);
    check_colour_files(paths, &m);
    hfr_gen_device_free_maps(&m);
}

int main(void)
{
    if (!cl_fixture_open(&fx))
        return 1;
    if (hfr_gen_device_open(&fx.ctx, 1, &dev, &fx.err) != HFR_OK) {
        fprintf(stderr, "%s\n", fx.err.message);
        return 1;
    }
    test_layout();
    test_local_sizes();
    test_matches_host();
    test_normals();
    test_files();
    hfr_gen_device_close(&dev);
    cl_fixture_close(&fx);
    return test_report("test_gen_kernel");
}
