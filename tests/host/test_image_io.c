/* Image I/O against known answers: PNG code values k/255 and k/65535, the closed-form sRGB
 * curves, bit-exact EXR channels by name, and clean failures that name the file. */
#define _POSIX_C_SOURCE 200809L
#include "io/image_io.h"

#include <dirent.h>
#include <errno.h>
#include <float.h>
#include <stdint.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "test_util.h"

/* OpenImageIO 2.4's PNG reader builds an error string inside a libpng callback and libpng then
 * longjmps past its destructor: 31 bytes lost per truncated PNG, inside OIIO. The sanitizers
 * read these hooks in ASan builds (elsewhere they are unused): the slow unwinder is needed for
 * the suppression to see OIIO's frames through libstdc++, which has no frame pointers. */
const char *__asan_default_options(void);
const char *__asan_default_options(void)
{
    return "fast_unwind_on_malloc=0";
}
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
    return "leak:PNGInput::PngReadCallback\n";
}

static char tmp_dir[2048];

static void tmp_path(char *buf, size_t size, const char *name)
{
    snprintf(buf, size, "%s/%s", tmp_dir, name);
}

static int file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static long file_size(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (long)st.st_size : -1;
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    CHECK(f != NULL);
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

/* A fresh, empty folder per run so the leftover-temp check sees only this run's files. */
static void setup_tmp_dir(void)
{
    const char *base = getenv("HFR_TEST_TMP");
    snprintf(tmp_dir, sizeof tmp_dir, "%s/image_io", base ? base : "/tmp");
    mkdir(tmp_dir, 0777);
    DIR *d = opendir(tmp_dir);
    CHECK(d != NULL);
    if (!d)
        return;
    struct dirent *e;
    char path[4096];
    while ((e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
            snprintf(path, sizeof path, "%s/%s", tmp_dir, e->d_name);
            remove(path);
        }
    closedir(d);
}

static int count_temp_files(void)
{
    DIR *d = opendir(tmp_dir);
    int n = 0;
    if (!d)
        return -1;
    struct dirent *e;
    while ((e = readdir(d)))
        if (strstr(e->d_name, ".tmp-"))
            n++;
    closedir(d);
    return n;
}

/* Closed-form sRGB curves (IEC 61966-2-1), written out here rather than shared with the code. */
static double srgb_encode(double c)
{
    return c <= 0.0031308 ? 12.92 * c : 1.055 * pow(c, 1.0 / 2.4) - 0.055;
}

static double clamp01(double v)
{
    return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0;
}

/* ---- PNG round trips --------------------------------------------------------------------- */

/* Every value is an exact code k/max; the first two pixels hold 0 and max. */
static unsigned code_at(size_t i, int bits)
{
    unsigned max = bits == 8 ? 255u : 65535u;
    if (i == 0)
        return 0;
    if (i == 1)
        return max;
    return (unsigned)((i * 2654435761u) >> 7) % (max + 1);
}

static void test_png_round_trip(int bits, int channels)
{
    enum { W = 13, H = 7 };
    const float max = bits == 8 ? 255.0f : 65535.0f;
    float px[W * H * 4];
    size_t n = (size_t)W * H * channels;
    for (size_t i = 0; i < n; i++)
        px[i] = (float)code_at(i, bits) / max;
    char path[4096], name[64];
    snprintf(name, sizeof name, "round_%d_%d.png", bits, channels);
    tmp_path(path, sizeof path, name);

    HfrImage img = {W, H, channels, px}, back = {0};
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_image_write_png(path, &img, bits, 0, &err) == HFR_OK);
    CHECK(hfr_image_load(path, HFR_IMAGE_DATA, &back, &err) == HFR_OK);
    if (err.status)
        fprintf(stderr, "  %s\n", err.message);
    CHECK(back.width == W && back.height == H && back.channels == channels);
    int mismatches = 0;
    for (size_t i = 0; back.pixels && back.channels == channels && i < n; i++)
        mismatches += back.pixels[i] != (float)code_at(i, bits) / max;
    CHECK(back.pixels != NULL);
    CHECK(mismatches == 0);
    hfr_image_free(&back);
    CHECK(back.pixels == NULL);
}

/* The first channels of a wider image (the RGB of an RGBA frame): read through the stride. */
static void test_png_channels(int bits, int channels)
{
    enum { W = 11, H = 5 };
    const float max = bits == 8 ? 255.0f : 65535.0f;
    float px[W * H * 4];
    for (size_t i = 0; i < sizeof px / sizeof px[0]; i++)
        px[i] = (float)code_at(i, bits) / max;
    char path[4096], name[64];
    snprintf(name, sizeof name, "first_%d_%d.png", bits, channels);
    tmp_path(path, sizeof path, name);
    HfrImage img = {W, H, 4, px}, back = {0};
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_image_write_png_channels(path, &img, channels, bits, 0, &err) == HFR_OK);
    CHECK(hfr_image_load(path, HFR_IMAGE_DATA, &back, &err) == HFR_OK);
    CHECK(back.pixels && back.width == W && back.height == H && back.channels == channels);
    int mismatches = 0;
    for (size_t p = 0; back.pixels && back.channels == channels && p < (size_t)W * H; p++)
        for (int c = 0; c < channels; c++)
            mismatches += back.pixels[p * (size_t)channels + (size_t)c] != px[p * 4 + (size_t)c];
    CHECK(mismatches == 0);
    hfr_image_free(&back);
}

/* More rows than the writer's band (32, image_io_oiio.cpp) and a height no multiple of it: every
 * band, the short last one included, is asked for once and in order, and lands in its rows. */
typedef struct BandLog {
    int next_y, calls, bad;
} BandLog;

static int fill_bands(void *user, int y, int rows, float *dst)
{
    BandLog *log = user;
    log->bad += y != log->next_y || rows < 1 || rows > 32;
    log->next_y = y + rows;
    log->calls++;
    for (int i = 0; i < rows * 3 * 2; i++)
        dst[i] = (float)code_at((size_t)y * 6 + (size_t)i, 16) / 65535.0f;
    return 1;
}

static void test_png_bands(void)
{
    enum { W = 2, H = 100 };
    char path[4096];
    tmp_path(path, sizeof path, "bands.png");
    BandLog log = {0, 0, 0};
    HfrImage back = {0};
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_image_write_png_rows(path, W, H, 3, 16, 0, fill_bands, &log, &err) == HFR_OK);
    CHECK(log.calls == 4 && log.bad == 0 && log.next_y == H);
    CHECK(hfr_image_load(path, HFR_IMAGE_DATA, &back, &err) == HFR_OK);
    CHECK(back.pixels && back.width == W && back.height == H && back.channels == 3);
    int mismatches = 0;
    for (size_t i = 0; back.pixels && back.channels == 3 && i < (size_t)W * H * 3; i++)
        mismatches += back.pixels[i] != (float)code_at(i, 16) / 65535.0f;
    CHECK(mismatches == 0);
    hfr_image_free(&back);
}

/* A label lights pixels of the image it is drawn into (the font is DejaVu Sans, or $HFR_FONT). */
static void test_label(void)
{
    HfrImage img = {64, 32, 3, calloc(64 * 32 * 3, sizeof(float))};
    const float white[3] = {1.0f, 1.0f, 1.0f};
    HfrError err;
    hfr_error_clear(&err);
    CHECK(img.pixels && hfr_image_draw_text(&img, 2, 2, 20, "hfr", white, &err) == HFR_OK);
    int lit = 0;
    for (int i = 0; img.pixels && i < 64 * 32 * 3; i++)
        lit += img.pixels[i] > 0.5f;
    CHECK(lit > 20);
    free(img.pixels);
}

/* ---- sRGB -------------------------------------------------------------------------------- */

static const double srgb_inputs[] = {0.0,  0.0005, 0.0031308, 0.004, 0.01, 0.05, 0.18,
                                     0.25, 0.5,    0.73,      0.9,   1.0,  -0.5, 1.5};
enum { SRGB_N = sizeof srgb_inputs / sizeof srgb_inputs[0] };

static void test_srgb(int bits)
{
    const double max = bits == 8 ? 255.0 : 65535.0;
    float px[SRGB_N * 4];
    for (int i = 0; i < SRGB_N; i++) {
        for (int c = 0; c < 3; c++)
            px[i * 4 + c] = (float)srgb_inputs[(i + c) % SRGB_N];
        px[i * 4 + 3] = (float)(i / (double)(SRGB_N - 1)); /* alpha: stored linearly */
    }
    char path[4096], name[64];
    snprintf(name, sizeof name, "srgb_%d.png", bits);
    tmp_path(path, sizeof path, name);
    HfrImage img = {SRGB_N, 1, 4, px}, color = {0}, data = {0};
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_image_write_png(path, &img, bits, 1, &err) == HFR_OK);
    CHECK(hfr_image_load(path, HFR_IMAGE_COLOR, &color, &err) == HFR_OK);
    CHECK(hfr_image_load(path, HFR_IMAGE_DATA, &data, &err) == HFR_OK);
    if (!color.pixels || !data.pixels || color.channels != 4 || data.channels != 4) {
        CHECK(!"sRGB images did not load");
        hfr_image_free(&color);
        hfr_image_free(&data);
        return;
    }
    /* Half a code step in encoded space, times the decode curve's largest slope (~2.28). */
    const double color_tol = 2.3 * 0.5 / max + 1e-6;
    for (int i = 0; i < SRGB_N * 4; i++) {
        double lin = clamp01(px[i]);
        if (i % 4 == 3) {
            double stored = floor(lin * max + 0.5) / max;
            CHECK_NEAR(data.pixels[i], stored, 1e-7);
            CHECK_NEAR(color.pixels[i], stored, 1e-7);
        } else {
            CHECK_NEAR(data.pixels[i], srgb_encode(lin), 0.5 / max + 1e-7);
            CHECK_NEAR(color.pixels[i], lin, color_tol);
        }
    }
    hfr_image_free(&color);
    hfr_image_free(&data);
}

/* ---- EXR --------------------------------------------------------------------------------- */

enum { EXR_W = 37, EXR_H = 21, EXR_CH = 9 }; /* 21 rows: a full ZIP chunk of 16 and a partial */
static const char *const exr_names[EXR_CH] = {"R",    "G",    "B",        "A",        "Z",
                                              "uv.U", "uv.V", "height.Y", "fetches.Y"};

static float bits_to_float(uint32_t u)
{
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* Distinct per channel; finite randoms plus the awkward ones: +-0, +-inf, denormals, NaN. */
static void fill_exr_channel(float *dst, int ch)
{
    uint32_t state = 0x9e3779b9u * (uint32_t)(ch + 1);
    for (int i = 0; i < EXR_W * EXR_H; i++) {
        state = state * 1664525u + 1013904223u;
        dst[i] = (float)((double)state / 4294967296.0 * 200.0 - 100.0) * (float)(ch + 1);
    }
    dst[0] = -0.0f;
    dst[1] = INFINITY;
    dst[2] = -INFINITY;
    dst[3] = bits_to_float(1u); /* smallest denormal */
    dst[4] = FLT_MAX;
    dst[5] = bits_to_float(0x7fc00001u); /* quiet NaN with a payload */
    dst[6] = (float)ch;
}

static void test_exr_aov_round_trip(void)
{
    static float data[EXR_CH][EXR_W * EXR_H];
    HfrExrChannel channels[EXR_CH];
    for (int c = 0; c < EXR_CH; c++) {
        fill_exr_channel(data[c], c);
        channels[c] = (HfrExrChannel){exr_names[c], data[c]};
    }
    const HfrExrAttr attrs[] = {
        {"hfr:version", HFR_EXR_ATTR_STRING, "0.1.0", 0.0f},
        {"hfr:scene", HFR_EXR_ATTR_STRING, "scenes/cornell box.json", 0.0f},
        {"hfr:note", HFR_EXR_ATTR_STRING, "", 0.0f},
        {"hfr:spp", HFR_EXR_ATTR_FLOAT, NULL, 0.1f},
        {"hfr:seconds", HFR_EXR_ATTR_FLOAT, NULL, -123.456f},
    };
    const int attr_count = (int)(sizeof attrs / sizeof attrs[0]);
    char path[4096];
    tmp_path(path, sizeof path, "aov.exr");
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_exr_write(path, EXR_W, EXR_H, channels, EXR_CH, attrs, attr_count, &err) == HFR_OK);
    HfrExrImage img;
    CHECK(hfr_exr_read(path, &img, &err) == HFR_OK);
    if (err.status)
        fprintf(stderr, "  %s\n", err.message);
    CHECK(img.width == EXR_W && img.height == EXR_H && img.channel_count == EXR_CH);
    for (int c = 0; c < EXR_CH; c++) {
        const float *got = hfr_exr_channel(&img, exr_names[c]);
        CHECK(got != NULL);
        if (got && memcmp(got, data[c], sizeof data[c]) != 0) {
            CHECK(!"EXR channel differs bit-wise");
            fprintf(stderr, "  channel %s\n", exr_names[c]);
        }
    }
    CHECK(hfr_exr_channel(&img, "nope") == NULL);
    for (int i = 0; i < attr_count; i++) {
        const char *v = hfr_exr_attr(&img, attrs[i].name);
        CHECK(v != NULL);
        if (!v)
            continue;
        if (attrs[i].type == HFR_EXR_ATTR_STRING)
            CHECK(strcmp(v, attrs[i].string_value) == 0);
        else
            CHECK(strtof(v, NULL) == attrs[i].float_value);
    }
    CHECK(hfr_exr_attr(&img, "compression") != NULL);
    CHECK(hfr_exr_attr(&img, "no such attribute") == NULL);
    hfr_exr_free(&img);
    CHECK(img.channel_count == 0 && img.channel_names == NULL);
}

/* Float EXR through OIIO: values as stored (never linearised), R G B A interleaved in order. */
static void test_exr_texture(void)
{
    enum { W = 5, H = 3, N = W * H };
    float r[N], g[N], b[N], a[N];
    for (int i = 0; i < N; i++) {
        r[i] = 0.1f * (float)i;
        g[i] = 2.0f + 0.25f * (float)i; /* above 1: HDR stays HDR */
        b[i] = 0.003f * (float)i;
        a[i] = 1.0f - 0.05f * (float)i;
    }
    /* Given out of name order: the writer must not care. */
    const HfrExrChannel channels[] = {{"A", a}, {"B", b}, {"R", r}, {"G", g}};
    char path[4096];
    tmp_path(path, sizeof path, "texture.exr");
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_exr_write(path, W, H, channels, 4, NULL, 0, &err) == HFR_OK);
    HfrImage img;
    CHECK(hfr_image_load(path, HFR_IMAGE_COLOR, &img, &err) == HFR_OK);
    if (err.status)
        fprintf(stderr, "  %s\n", err.message);
    CHECK(img.width == W && img.height == H && img.channels == 4);
    int mismatches = 0;
    for (int i = 0; img.pixels && img.channels == 4 && i < N; i++)
        mismatches += img.pixels[i * 4 + 0] != r[i] || img.pixels[i * 4 + 1] != g[i] ||
                      img.pixels[i * 4 + 2] != b[i] || img.pixels[i * 4 + 3] != a[i];
    CHECK(img.pixels != NULL);
    CHECK(mismatches == 0);
    hfr_image_free(&img);
}

/* A row source: values made on demand chunk by chunk, and every row asked for exactly once, in
 * chunks of at most 16 rows (ZIP), even where the height is not a multiple of that. */
enum { ROWS_W = 23, ROWS_H = 37, ROWS_CH = 3 };
static const char *const rows_names[ROWS_CH] = {"Z", "A", "depth.Y"}; /* not in name order */

typedef struct RowLog {
    int asked[ROWS_H];
    int too_big;
} RowLog;

static float row_value(int c, int x, int y)
{
    return c == 0 && x == 3 ? INFINITY : (float)(c * 100000 + y * 100 + x) * 0.25f - 7.0f;
}

static void fill_test_rows(const void *user, int y, int rows, float *const *planes)
{
    RowLog *log = (RowLog *)user; /* the test's own log: written through the source's pointer */
    log->too_big += rows < 1 || rows > 16 || y < 0 || y + rows > ROWS_H;
    for (int r = 0; r < rows && y + r < ROWS_H; r++) {
        log->asked[y + r]++;
        for (int c = 0; c < ROWS_CH; c++)
            for (int x = 0; x < ROWS_W; x++)
                planes[c][r * ROWS_W + x] = row_value(c, x, y + r);
    }
}

static void test_exr_row_source(void)
{
    RowLog log;
    memset(&log, 0, sizeof log);
    HfrExrRowSource src = {rows_names, ROWS_CH, fill_test_rows, &log};
    char path[4096];
    tmp_path(path, sizeof path, "rows.exr");
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_exr_write_rows(path, ROWS_W, ROWS_H, &src, NULL, 0, &err) == HFR_OK);
    CHECK(log.too_big == 0);
    int once = 0;
    for (int y = 0; y < ROWS_H; y++)
        once += log.asked[y] == 1;
    CHECK(once == ROWS_H);
    HfrExrImage img;
    CHECK(hfr_exr_read(path, &img, &err) == HFR_OK);
    CHECK(img.width == ROWS_W && img.height == ROWS_H && img.channel_count == ROWS_CH);
    int mismatches = 0;
    for (int c = 0; c < ROWS_CH; c++) {
        const float *got = hfr_exr_channel(&img, rows_names[c]);
        CHECK(got != NULL);
        for (int i = 0; got && i < ROWS_W * ROWS_H; i++)
            mismatches += got[i] != row_value(c, i % ROWS_W, i / ROWS_W);
    }
    CHECK(mismatches == 0);
    hfr_exr_free(&img);

    const char *const twice[] = {"Y", "Y"};
    HfrExrRowSource dup = {twice, 2, fill_test_rows, &log};
    tmp_path(path, sizeof path, "rows-twice.exr");
    hfr_error_clear(&err);
    CHECK(hfr_exr_write_rows(path, 1, 1, &dup, NULL, 0, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "given twice");
    CHECK(!file_exists(path));
}

/* ---- failures ---------------------------------------------------------------------------- */

static void expect_load_failure(const char *path)
{
    HfrImage img;
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_image_load(path, HFR_IMAGE_COLOR, &img, &err) != HFR_OK);
    CHECK(err.status != HFR_OK);
    CHECK_STR_CONTAINS(err.message, path);
    CHECK(strchr(err.message, '\n') == NULL);
    CHECK(img.pixels == NULL);
    fprintf(stderr, "  expected failure: %s\n", err.message);
}

static void expect_exr_read_failure(const char *path)
{
    HfrExrImage img;
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_exr_read(path, &img, &err) != HFR_OK);
    CHECK_STR_CONTAINS(err.message, path);
    CHECK(img.channel_count == 0 && img.channel_data == NULL);
    fprintf(stderr, "  expected failure: %s\n", err.message);
}

/* Writes a noisy image (so it compresses poorly) and cuts the file to half its bytes. */
static void write_truncated_png(const char *path)
{
    enum { W = 64, H = 64 };
    static float px[W * H * 3];
    uint32_t state = 777u;
    for (int i = 0; i < W * H * 3; i++) {
        state = state * 1664525u + 1013904223u;
        px[i] = (float)(state >> 24) / 255.0f;
    }
    HfrImage img = {W, H, 3, px};
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_image_write_png(path, &img, 8, 0, &err) == HFR_OK);
    long size = file_size(path);
    CHECK(size > 1000);
    CHECK(truncate(path, size / 2) == 0);
}

static void write_truncated_exr(const char *path)
{
    enum { W = 64, H = 64 };
    static float px[W * H];
    uint32_t state = 12345u;
    for (int i = 0; i < W * H; i++) {
        state = state * 1664525u + 1013904223u;
        px[i] = (float)state / 4294967296.0f;
    }
    const HfrExrChannel ch = {"Y", px};
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_exr_write(path, W, H, &ch, 1, NULL, 0, &err) == HFR_OK);
    long size = file_size(path);
    CHECK(size > 1000);
    CHECK(truncate(path, size / 2) == 0);
}

static void test_bad_inputs(void)
{
    char path[4096];
    tmp_path(path, sizeof path, "does-not-exist.png");
    expect_load_failure(path);

    tmp_path(path, sizeof path, "not-an-image.png");
    write_text(path, "this is a text file, not a PNG\n");
    expect_load_failure(path);

    tmp_path(path, sizeof path, "truncated.png");
    write_truncated_png(path);
    expect_load_failure(path);

    tmp_path(path, sizeof path, "does-not-exist.exr");
    expect_exr_read_failure(path);

    tmp_path(path, sizeof path, "not-an-image.exr");
    write_text(path, "this is a text file, not an EXR\n");
    expect_exr_read_failure(path);

    tmp_path(path, sizeof path, "truncated.exr");
    write_truncated_exr(path);
    expect_exr_read_failure(path);
}

static void test_bad_writes(void)
{
    float px[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    HfrImage img = {1, 1, 4, px};
    const HfrExrChannel ch = {"Y", px};
    char path[4096];
    HfrError err;

    tmp_path(path, sizeof path, "no-such-folder/out.png");
    hfr_error_clear(&err);
    CHECK(hfr_image_write_png(path, &img, 8, 1, &err) != HFR_OK);
    CHECK_STR_CONTAINS(err.message, path);
    CHECK(!file_exists(path));

    tmp_path(path, sizeof path, "no-such-folder/out.exr");
    hfr_error_clear(&err);
    CHECK(hfr_exr_write(path, 1, 1, &ch, 1, NULL, 0, &err) != HFR_OK);
    CHECK_STR_CONTAINS(err.message, path);
    CHECK(!file_exists(path));

    tmp_path(path, sizeof path, "bad-args.png");
    hfr_error_clear(&err);
    CHECK(hfr_image_write_png(path, &img, 12, 0, &err) == HFR_ERR_INPUT);
    HfrImage five = {1, 1, 5, px};
    hfr_error_clear(&err);
    CHECK(hfr_image_write_png(path, &five, 8, 0, &err) == HFR_ERR_INPUT);
    hfr_error_clear(&err);
    CHECK(hfr_image_write_png_channels(path, &img, 5, 8, 0, &err) == HFR_ERR_INPUT);
    hfr_error_clear(&err);
    HfrImage one = {1, 1, 1, px};
    CHECK(hfr_image_write_png_channels(path, &one, 3, 8, 0, &err) == HFR_ERR_INPUT);
    CHECK(!file_exists(path));

    const HfrExrChannel twice[] = {{"Y", px}, {"Y", px}};
    tmp_path(path, sizeof path, "bad-args.exr");
    hfr_error_clear(&err);
    CHECK(hfr_exr_write(path, 1, 1, twice, 2, NULL, 0, &err) == HFR_ERR_INPUT);
    CHECK(!file_exists(path));
}

int main(void)
{
    setup_tmp_dir();
    for (int channels = 1; channels <= 4; channels++) {
        test_png_round_trip(8, channels);
        test_png_round_trip(16, channels);
    }
    test_png_channels(8, 3);
    test_png_channels(16, 3);
    test_png_channels(8, 1);
    test_png_bands();
    test_label();
    test_srgb(8);
    test_srgb(16);
    test_exr_aov_round_trip();
    test_exr_texture();
    test_exr_row_source();
    test_bad_inputs();
    test_bad_writes();
    CHECK(count_temp_files() == 0);
    return test_report("test_image_io");
}
