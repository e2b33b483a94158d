/* The PNG writer's argument checks (image_io_oiio.cpp calls them), in the order their messages
 * are given. Whole images are written as rows by image_png.c. */
#ifndef HFR_IMAGE_PNG_H
#define HFR_IMAGE_PNG_H

#include "base/checked_file.h"
#include "base/error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Bit depth, then pixels (width and height > 0), then channels (1 to 4). */
HfrStatus hfr_image_png_check(const char *path, int width, int height, int channels, int bits,
                              HfrError *err);
/* A written PNG must end in its IEND chunk: the last check that the writer finished it, made
 * on the bytes read back from the file (HFR_ERR_IO naming path otherwise). */
HfrStatus hfr_image_png_check_end(const HfrCheckedFile *file, const char *path, HfrError *err);

#ifdef __cplusplus
}
#endif

#endif
