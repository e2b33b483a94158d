/* hfr's image I/O through its helper process (image_io_client.c, hfr-image) against known
 * answers: PNG code values k/255 and k/65535 come back exactly, in one band or many; the
 * helper's errors arrive as the in-process writer words them; a label changes pixels; a
 * helper that cannot start or dies is an error naming the file, and the next call starts a
 * new one; the memory bound counts the helper. */
#define _POSIX_C_SOURCE 200809L
#include "image_io.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "test_temp_dir.h"
#include "test_util.h"

static char dir[2048];

static void path_of(char *buf, size_t size, const char *name) { snprintf(buf, size, "%s/%s", dir, name); }

static HfrImage make_image(int w, int h, int c, int levels)
{
    HfrImage img = {w, h, c, malloc((size_t)w * (size_t)h * (size_t)c * sizeof(float))};
    for (int i = 0; i < w * h * c; i++)
        img.pixels[i] = (float)((i * 37) % (levels + 1)) / (float)levels;
    return img;
}

static int same_pixels(const HfrImage *a, const HfrImage *b, int channels)
{
    if (a->width != b->width || a->height != b->height || b->channels != channels)
        return 0;
    for (int p = 0; p < a->width * a->height; p++)
        for (int c = 0; c < channels; c++)
            if (a->pixels[p * a->channels + c] != b->pixels[p * channels + c])
                return 0;
    return 1;
}

/* Writes the first `channels` of a w x h x c image of codes k/levels at `bits`, reads it back. */
static void check_round_trip(const char *name, int w, int h, int c, int channels, int bits)
{
    char path[4096];
    path_of(path, sizeof path, name);
    HfrImage src = make_image(w, h, c, bits == 8 ? 255 : 65535), back;
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_image_write_png_channels(path, &src, channels, bits, 0, &err) == HFR_OK);
    CHECK(hfr_image_load(path, HFR_IMAGE_DATA, &back, &err) == HFR_OK);
    CHECK(err.status == HFR_OK && same_pixels(&src, &back, channels));
    hfr_image_free(&back);
    free(src.pixels);
}

static void check_errors(void)
{
    char path[4096], missing[4096];
    path_of(path, sizeof path, "bad.png");
    path_of(missing, sizeof missing, "missing.png");
    HfrImage src = make_image(4, 4, 3, 255), back;
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_image_write_png(path, &src, 12, 0, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "PNG bit depth must be 8 or 16, not 12");
    hfr_error_clear(&err);
    CHECK(hfr_image_write_png_channels(path, &src, 4, 8, 0, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "4 channels asked of a 3-channel image");
    hfr_error_clear(&err);
    CHECK(hfr_image_load(missing, HFR_IMAGE_DATA, &back, &err) == HFR_ERR_IO);
    CHECK_STR_CONTAINS(err.message, missing);
    CHECK_STR_CONTAINS(err.message, "cannot open");
    /* the helper answered errors and goes on serving */
    hfr_error_clear(&err);
    CHECK(hfr_image_write_png(path, &src, 8, 0, &err) == HFR_OK);
    free(src.pixels);
}

static void check_label(void)
{
    HfrImage img = {64, 32, 3, calloc(64 * 32 * 3, sizeof(float))};
    const float white[3] = {1.0f, 1.0f, 1.0f};
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_image_draw_text(&img, 2, 2, 20, "hfr", white, &err) == HFR_OK);
    int lit = 0;
    for (int i = 0; i < 64 * 32 * 3; i++)
        lit += img.pixels[i] > 0.5f;
    CHECK(lit > 20);
    free(img.pixels);
}

/* A helper that is not there, or that ends without answering. */
static void check_lost_helpers(const char *helper)
{
    char path[4096];
    path_of(path, sizeof path, "rgb8.png");
    HfrImage back;
    HfrError err;
    hfr_image_io_release();
    setenv("HFR_IMAGE_HELPER", "/nonexistent/hfr-image", 1);
    hfr_error_clear(&err);
    CHECK(hfr_image_load(path, HFR_IMAGE_DATA, &back, &err) == HFR_ERR_INTERNAL);
    CHECK_STR_CONTAINS(err.message, "cannot start the image helper /nonexistent/hfr-image");
    setenv("HFR_IMAGE_HELPER", "/bin/true", 1);
    hfr_error_clear(&err);
    CHECK(hfr_image_load(path, HFR_IMAGE_DATA, &back, &err) == HFR_ERR_INTERNAL);
    CHECK_STR_CONTAINS(err.message, path);
    CHECK_STR_CONTAINS(err.message, "the image helper (hfr-image) exited with status 0 before answering");
    setenv("HFR_IMAGE_HELPER", helper, 1);
    hfr_error_clear(&err);
    CHECK(hfr_image_load(path, HFR_IMAGE_DATA, &back, &err) == HFR_OK);
    hfr_image_free(&back);
}

int main(void)
{
    const char *helper = getenv("HFR_IMAGE_HELPER");
    CHECK(helper != NULL);
    if (!helper || !test_temp_dir_make(dir, sizeof dir, "test_image_client"))
        return test_report("test_image_client");
    CHECK(hfr_image_io_peak_beside_kb() == 0);
    check_round_trip("rgb8.png", 7, 5, 4, 3, 8); /* RGB of RGBA */
    /* more rows than one band of the writer (32): the helper asks for several */
    check_round_trip("grey16.png", 9, 70, 1, 1, 16);
    check_errors();
    check_label();
    hfr_image_io_release();
    /* hfr and the helper each hold well over a megabyte: libraries at least */
    CHECK(hfr_image_io_peak_beside_kb() > 1024);
    check_lost_helpers(helper);
    hfr_image_io_release();
    CHECK(test_temp_dir_remove(dir));
    return test_report("test_image_client");
}
