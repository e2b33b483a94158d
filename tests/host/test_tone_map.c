/* The previews' tone curves against their formulas (render/tone_map.h): clip, Reinhard's
 * c / (1 + c) and Narkowicz's ACES fit at 0, 1, large values and between; each monotone and in
 * [0, 1]; NaN, negatives and inf; exposure doubling per stop; and a clip preview at 0 stops
 * written byte for byte as the plain sRGB writer writes the frame. */
#define _POSIX_C_SOURCE 200809L
#include "render/tone_map.h"

#include <errno.h>
#include <stdlib.h>
#include <sys/stat.h>

#include "io/image_io.h"
#include "render/render_output.h"
#include "test_util.h"

/* The formulas, in double, written out again from their papers. */
static double reinhard_formula(double c) { return c / (1.0 + c); }
static double aces_formula(double x)
{
    double y = x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14);
    return y < 1.0 ? y : 1.0;
}

static const float samples[] = {0.0f, 1e-6f, 0.01f, 0.18f, 0.5f, 1.0f, 2.0f, 6.0f, 7.0f, 8.0f,
                                100.0f, 1e4f, 1e6f, 1e12f, 3e38f};
enum { SAMPLES = sizeof samples / sizeof samples[0] };

static void test_clip(void)
{
    for (int i = 0; i < SAMPLES; i++) {
        float c = samples[i];
        CHECK(hfr_tone_curve(HFR_TONEMAP_CLIP, c) == (c < 1.0f ? c : 1.0f));
    }
    CHECK(hfr_tone_curve(HFR_TONEMAP_CLIP, 0.25f) == 0.25f); /* below 1: untouched, bit for bit */
}

static void test_reinhard(void)
{
    for (int i = 0; i < SAMPLES; i++)
        CHECK_NEAR(hfr_tone_curve(HFR_TONEMAP_REINHARD, samples[i]), reinhard_formula(samples[i]), 1e-6);
    CHECK(hfr_tone_curve(HFR_TONEMAP_REINHARD, 0.0f) == 0.0f);
    CHECK(hfr_tone_curve(HFR_TONEMAP_REINHARD, 1.0f) == 0.5f);
    CHECK_NEAR(hfr_tone_curve(HFR_TONEMAP_REINHARD, 3.0f), 0.75, 1e-7);
    CHECK(hfr_tone_curve(HFR_TONEMAP_REINHARD, 6.0f) < 1.0f); /* the brief's bright light: not white */
}

static void test_aces(void)
{
    for (int i = 0; i < SAMPLES; i++)
        CHECK_NEAR(hfr_tone_curve(HFR_TONEMAP_ACES, samples[i]), aces_formula(samples[i]), 1e-6);
    CHECK(hfr_tone_curve(HFR_TONEMAP_ACES, 0.0f) == 0.0f);
    /* at 1: 2.54 / 3.16 */
    CHECK_NEAR(hfr_tone_curve(HFR_TONEMAP_ACES, 1.0f), 2.54 / 3.16, 1e-6);
    /* mid grey: 0.18 (0.4518 + 0.03) / (0.18 (0.4374 + 0.59) + 0.14) */
    CHECK_NEAR(hfr_tone_curve(HFR_TONEMAP_ACES, 0.18f), 0.086724 / 0.324932, 1e-6);
    CHECK(hfr_tone_curve(HFR_TONEMAP_ACES, 7.0f) < 1.0f); /* it reaches 1 at x = 7.24 */
    CHECK(hfr_tone_curve(HFR_TONEMAP_ACES, 8.0f) == 1.0f); /* and is clamped there */
}

/* Non-decreasing on a fine ramp through [0, 20] and up the decades, and always in [0, 1]. */
static void test_monotone(void)
{
    for (int curve = HFR_TONEMAP_CLIP; curve <= HFR_TONEMAP_ACES; curve++) {
        float prev = 0.0f;
        int ok = 1;
        for (int i = 0; i <= 20000; i++) {
            float y = hfr_tone_curve((HfrToneCurve)curve, (float)i * 1e-3f);
            ok = ok && y >= prev && y >= 0.0f && y <= 1.0f;
            prev = y;
        }
        for (float c = 20.0f; c < 1e38f; c *= 10.0f) {
            float y = hfr_tone_curve((HfrToneCurve)curve, c);
            ok = ok && y >= prev && y <= 1.0f;
            prev = y;
        }
        CHECK(ok);
    }
}

/* What the quantiser did before tone mapping, kept: NaN and negatives black, inf white. */
static void test_edges(void)
{
    for (int curve = HFR_TONEMAP_CLIP; curve <= HFR_TONEMAP_ACES; curve++) {
        CHECK(hfr_tone_curve((HfrToneCurve)curve, NAN) == 0.0f);
        CHECK(hfr_tone_curve((HfrToneCurve)curve, -1.0f) == 0.0f);
        CHECK(hfr_tone_curve((HfrToneCurve)curve, INFINITY) == 1.0f);
        CHECK(hfr_tone_curve((HfrToneCurve)curve, -INFINITY) == 0.0f);
    }
}

static void test_exposure(void)
{
    CHECK(hfr_tone_exposure_scale(0.0f) == 1.0f);
    CHECK(hfr_tone_exposure_scale(1.0f) == 2.0f);
    CHECK(hfr_tone_exposure_scale(-1.0f) == 0.5f);
    for (float s = -32.0f; s < 32.0f; s += 0.5f)
        CHECK_NEAR(hfr_tone_exposure_scale(s + 1.0f) / hfr_tone_exposure_scale(s), 2.0, 1e-6);
    CHECK(hfr_tone_exposure_scale(32.0f) == 4294967296.0f);
    /* per channel, after the exposure: 0.25 at +1 stop through Reinhard is 0.5 / 1.5 */
    HfrSceneOutput out = {.exposure = 1.0f, .tonemap = HFR_TONEMAP_REINHARD};
    HfrToneMap tone = hfr_tone_map_of(&out);
    const float rgba[8] = {0.25f, 1.0f, 0.0f, 0.5f, 3.0f, 0.5f, 9.0f, 0.0f};
    float rgb[6];
    hfr_tone_map_rgb(&tone, rgba, 4, 2, rgb);
    CHECK_NEAR(rgb[0], 1.0 / 3.0, 1e-6);
    CHECK_NEAR(rgb[1], 2.0 / 3.0, 1e-6);
    CHECK(rgb[2] == 0.0f);
    CHECK_NEAR(rgb[3], 6.0 / 7.0, 1e-6); /* the alpha of pixel 0 (0.5) is skipped */
    CHECK_NEAR(rgb[4], 0.5, 1e-6);
    CHECK_NEAR(rgb[5], 18.0 / 19.0, 1e-6);
}

static unsigned char *read_all(const char *path, long *size)
{
    FILE *f = fopen(path, "rb");
    unsigned char *buf = NULL;
    if (f && fseek(f, 0, SEEK_END) == 0 && (*size = ftell(f)) > 0 && fseek(f, 0, SEEK_SET) == 0 &&
        (buf = malloc((size_t)*size)) && fread(buf, 1, (size_t)*size, f) != (size_t)*size) {
        free(buf);
        buf = NULL;
    }
    if (f)
        fclose(f);
    return buf;
}

static int same_file(const char *a, const char *b)
{
    long na = 0, nb = 0;
    unsigned char *x = read_all(a, &na), *y = read_all(b, &nb);
    int same = x && y && na == nb && memcmp(x, y, (size_t)na) == 0;
    free(x);
    free(y);
    return same;
}

/* A frame with levels below 0, across [0, 1], over 1, NaN and inf: the clip preview at 0 stops
 * is the file the writer made of the raw RGB before tone mapping existed. */
static void test_clip_preview_unchanged(const char *dir)
{
    enum { W = 37, H = 41 };
    static float rgba[4 * W * H];
    for (int i = 0; i < W * H; i++)
        for (int c = 0; c < 4; c++)
            rgba[4 * i + c] = (float)((i * 7 + c * 13) % 97) / 40.0f - 0.2f;
    rgba[0] = NAN, rgba[5] = INFINITY, rgba[10] = -INFINITY;
    HfrFrame frame = {.width = W, .height = H, .rgba = rgba};
    HfrImage img = {W, H, 4, rgba};
    char plain[2048], toned[2048], bright[2048];
    snprintf(plain, sizeof plain, "%s/plain.png", dir);
    snprintf(toned, sizeof toned, "%s/clip.png", dir);
    snprintf(bright, sizeof bright, "%s/reinhard.png", dir);
    HfrError err = {0};
    HfrSceneOutput clip = {.exposure = 0.0f, .tonemap = HFR_TONEMAP_CLIP};
    HfrSceneOutput reinhard = {.exposure = 0.0f, .tonemap = HFR_TONEMAP_REINHARD};
    for (int bits = 8; bits <= 16; bits += 8) {
        CHECK(hfr_image_write_png_channels(plain, &img, 3, bits, 1, &err) == HFR_OK);
        CHECK(hfr_render_output_image(toned, &frame, bits, &clip, &err) == HFR_OK);
        CHECK(hfr_render_output_image(bright, &frame, bits, &reinhard, &err) == HFR_OK);
        CHECK(same_file(plain, toned));
        CHECK(!same_file(plain, bright)); /* the comparison can fail */
    }
}

int main(void)
{
    const char *tmp = getenv("HFR_TEST_TMP");
    char dir[1024];
    snprintf(dir, sizeof dir, "%s/test_tone_map", tmp ? tmp : "/tmp");
    test_clip();
    test_reinhard();
    test_aces();
    test_monotone();
    test_edges();
    test_exposure();
    CHECK(mkdir(dir, 0777) == 0 || errno == EEXIST);
    test_clip_preview_unchanged(dir);
    return test_report("test_tone_map");
}
