/* Fuzz harness: texture loading (hfr_image_load) and height-map preparation (the max-mipmap
 * pyramid, hfr_height_pyramid_build). The first byte chooses the mode and the pyramid's
 * options; the rest is the payload:
 *   mode = byte0 % 3: 0 the payload is a .png file, 1 an .exr file, 2 raw: two bytes of
 *   dimensions (1 + b % 64 each) then little-endian float32 texels (missing ones are 0);
 *   byte0 & 4: clamp addressing (else wrap); byte0 & 8: the depth convention (else height).
 * The pyramid is checked against its definition: every node bounds its children and the root
 * is the largest elevation of the map. See docs/hardening.md. */
#include <float.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_util.h"
#include "render/height_pyramid.h"
#include "io/image_io.h"
#include "shared/hfr_shading.h"

/* Larger files are skipped: a decoder's cost per byte is not what we are after. */
#define MAX_INPUT (64 * 1024)
/* Images declaring more texels than this are not handed to the pyramid (still loaded). */
#define MAX_TEXELS (1 << 22)

/* OpenImageIO 2.4 leaks a libpng read error's message: PNGInput::PngReadCallback builds a
 * std::string (ImageInput::geterror) and png_error() longjmps past its destructor (every PNG
 * truncated inside IDAT; tests/fuzz/regressions/texture/oiio_png_idat_truncated_leak.bin).
 * Not hfr's to fix. LeakSanitizer's fast unwinder stops in libstdc++ (no frame pointers), so
 * the suppression also names the frame it does see there. */
const char *__lsan_default_suppressions(void);
const char *__lsan_default_suppressions(void)
{
    return "leak:PngReadCallback\nleak:basic_string*_M_assign\n";
}

/* The suppression is expected: do not list it after every leak check. */
const char *__lsan_default_options(void);
const char *__lsan_default_options(void) { return "print_suppressions=0"; }

static void check(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "fuzz_texture: pyramid invariant broken: %s\n", what);
        abort();
    }
}

/* Each node of level k+1 is the max of its (up to 2x2) children in level k. */
static void check_levels(const HfrHeightPyramid *p)
{
    const HfrPyramidParams *pp = &p->params;
    check(pp->level_count >= 1 && pp->width[pp->level_count - 1] == 1 &&
              pp->height[pp->level_count - 1] == 1, "the last level is 1x1");
    for (int k = 0; k + 1 < pp->level_count; k++) {
        const float *src = p->values + pp->offset[k], *dst = p->values + pp->offset[k + 1];
        for (int y = 0; y < pp->height[k]; y++)
            for (int x = 0; x < pp->width[k]; x++)
                check(src[y * pp->width[k] + x] <= dst[(y / 2) * pp->width[k + 1] + x / 2],
                      "a parent is below a child");
    }
}

/* The root is exactly the highest elevation (every texel is a corner of some cell). */
static void check_root(const HfrHeightPyramid *p, const float *texels, long n, int convention)
{
    float top = -FLT_MAX;
    for (long i = 0; i < n; i++) {
        float e = hfr_elevation(texels[i], convention);
        top = e > top ? e : top;
    }
    check(p->values[p->params.offset[p->params.level_count - 1]] == top, "the root is the max");
}

static void pyramid(const float *texels, int w, int h, uint8_t flags)
{
    int address = (flags & 4) ? HFR_ADDRESS_CLAMP_MODE : HFR_ADDRESS_WRAP_MODE;
    int convention = (flags & 8) ? HFR_CONVENTION_DEPTH : HFR_CONVENTION_HEIGHT;
    HfrHeightPyramid p;
    HfrError err;
    hfr_error_clear(&err);
    if (hfr_height_pyramid_build(texels, w, h, address, convention, &p, &err) == HFR_OK) {
        check_levels(&p);
        check_root(&p, texels, (long)w * h, convention);
    } else {
        check(p.values == NULL, "a failed build leaves no values");
    }
    hfr_height_pyramid_free(&p);
}

/* Raw mode: a tiny float map straight from the bytes (NaN and infinities included). */
static void raw_map(const uint8_t *data, size_t size, uint8_t flags)
{
    if (size < 2)
        return;
    int w = 1 + data[0] % 64, h = 1 + data[1] % 64;
    float *texels = calloc((size_t)w * (size_t)h, sizeof *texels);
    if (!texels)
        abort();
    size_t avail = (size - 2) / sizeof(float), n = (size_t)w * (size_t)h;
    memcpy(texels, data + 2, (avail < n ? avail : n) * sizeof(float));
    pyramid(texels, w, h, flags);
    free(texels);
}

/* File mode: the payload as a .png or .exr, loaded as data; channel 0 becomes the height map. */
static void file_map(const uint8_t *data, size_t size, const char *name, uint8_t flags)
{
    char path[512];
    hfr_fuzz_path(path, sizeof path, name);
    hfr_fuzz_write(path, data, size);
    HfrImage img = {0};
    HfrError err;
    hfr_error_clear(&err);
    if (hfr_image_load(path, HFR_IMAGE_DATA, &img, &err) != HFR_OK) {
        check(img.pixels == NULL && err.status != HFR_OK, "a failed load leaves no pixels");
        return;
    }
    check(img.width > 0 && img.height > 0 && img.channels > 0 && img.pixels, "a loaded image");
    long n = (long)img.width * img.height;
    if (n <= MAX_TEXELS) {
        float *first = malloc((size_t)n * sizeof *first);
        if (!first)
            abort();
        for (long i = 0; i < n; i++)
            first[i] = img.pixels[i * img.channels];
        pyramid(first, img.width, img.height, flags);
        free(first);
    }
    hfr_image_free(&img);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > MAX_INPUT)
        return 0;
    uint8_t mode = data[0];
    switch (mode % 3) {
    case 0:
        file_map(data + 1, size - 1, "texture.png", mode);
        break;
    case 1:
        file_map(data + 1, size - 1, "texture.exr", mode);
        break;
    default:
        raw_map(data + 1, size - 1, mode);
        break;
    }
    return 0;
}
