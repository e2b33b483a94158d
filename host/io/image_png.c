/* image_io.h's whole-image PNG writers and hfr_image_free, in C: the image goes to
 * hfr_image_write_png_rows (image_io_oiio.cpp) as rows read through its own stride, so no copy
 * of it is made. And the PNG's end, checked after a write and before a resumed run trusts
 * an image. */
#include "io/image_png.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/file_util.h"
#include "io/image_io.h"

HfrStatus hfr_image_png_check(const char *path, int width, int height, int channels, int bits,
                              HfrError *err)
{
    if (bits != 8 && bits != 16)
        return hfr_error_set(err, HFR_ERR_INPUT, "%s: PNG bit depth must be 8 or 16, not %d",
                             path, bits);
    if (width <= 0 || height <= 0)
        return hfr_error_set(err, HFR_ERR_INPUT, "%s: no pixels to write", path);
    if (channels < 1 || channels > 4)
        return hfr_error_set(err, HFR_ERR_INPUT, "%s: PNG needs 1 to 4 channels, not %d", path,
                             channels);
    return HFR_OK;
}

/* IEND: length 0, the type, and the CRC of the type (the same in every PNG). */
static const unsigned char iend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
enum { PNG_SIGNATURE = 8 };

HfrStatus hfr_image_png_check_end(const HfrCheckedFile *file, const char *path, HfrError *err)
{
    unsigned char tail[sizeof iend];
    if (file->end < PNG_SIGNATURE + (int64_t)sizeof iend ||
        !hfr_checked_file_pread(file, tail, sizeof tail, file->end - (int64_t)sizeof tail) ||
        memcmp(tail, iend, sizeof iend) != 0)
        return hfr_error_set(err, HFR_ERR_IO, "%s: cannot write: the PNG written (%lld bytes) does "
                             "not end in its IEND chunk", path, (long long)file->end);
    return HFR_OK;
}

int hfr_image_png_complete(const char *path)
{
    unsigned char tail[sizeof iend];
    FILE *f = hfr_file_open_regular(path, NULL);
    int whole = f && fseek(f, -(long)sizeof tail, SEEK_END) == 0 && ftell(f) >= PNG_SIGNATURE &&
                fread(tail, 1, sizeof tail, f) == sizeof tail && memcmp(tail, iend, sizeof iend) == 0;
    if (f)
        fclose(f);
    return whole;
}

/* The first `channels` of each pixel of an image in memory. */
typedef struct ImageRows {
    const HfrImage *img;
    int channels;
} ImageRows;

static int fill_from_image(void *user, int y, int rows, float *dst)
{
    const ImageRows *r = user;
    size_t w = (size_t)r->img->width, stride = (size_t)r->img->channels, nch = (size_t)r->channels;
    const float *src = r->img->pixels + (size_t)y * w * stride;
    for (size_t p = 0; p < (size_t)rows * w; p++)
        for (size_t c = 0; c < nch; c++)
            dst[p * nch + c] = src[p * stride + c];
    return 1;
}

HfrStatus hfr_image_write_png_channels(const char *path, const HfrImage *img, int channels,
                                       int bits, int srgb, HfrError *err)
{
    int held = img && img->pixels;
    if (hfr_image_png_check(path, held ? img->width : 0, held ? img->height : 0, channels, bits, err))
        return err->status;
    if (channels > img->channels)
        return hfr_error_set(err, HFR_ERR_INPUT, "%s: %d channels asked of a %d-channel image",
                             path, channels, img->channels);
    ImageRows rows = {img, channels};
    return hfr_image_write_png_rows(path, img->width, img->height, channels, bits, srgb,
                                    fill_from_image, &rows, err);
}

HfrStatus hfr_image_write_png(const char *path, const HfrImage *img, int bits, int srgb, HfrError *err)
{
    return hfr_image_write_png_channels(path, img, img ? img->channels : 0, bits, srgb, err);
}

void hfr_image_free(HfrImage *img)
{
    if (!img)
        return;
    free(img->pixels);
    memset(img, 0, sizeof *img);
}

int hfr_image_writes_format(const char *path)
{
    static const char *const ext[] = {".png", ".jpg", ".jpeg", ".tif", ".tiff"};
    for (size_t i = 0; i < sizeof ext / sizeof ext[0]; i++)
        if (hfr_file_has_extension(path, ext[i]))
            return 1;
    return 0;
}
