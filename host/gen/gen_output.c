#define _POSIX_C_SOURCE 200809L
#include "gen/gen_output.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/file_util.h"
#include "io/image_io.h"

HfrStatus hfr_gen_output_check_dir(const char *dir, HfrError *err)
{
    struct stat st;
    if (stat(dir, &st) == 0 && !S_ISDIR(st.st_mode))
        return hfr_error_set(err, HFR_ERR_IO, "gen: -o %s: is not a folder", dir);
    return hfr_file_check_dir_creatable(dir, err); /* a missing folder is made when written */
}

/* RGB out of RGBA: the PNGs carry no alpha (it is always 1). */
static float *drop_alpha(const float *rgba, size_t texels)
{
    float *rgb = malloc(3 * texels * sizeof *rgb);
    for (size_t t = 0; rgb && t < texels; t++)
        for (int c = 0; c < 3; c++)
            rgb[3 * t + (size_t)c] = rgba[4 * t + (size_t)c];
    return rgb;
}

static HfrStatus write_rgb(const char *path, const float *rgba, int size, int srgb, HfrError *err)
{
    float *rgb = drop_alpha(rgba, (size_t)size * (size_t)size);
    if (!rgb)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "gen: out of host memory");
    HfrImage img = {size, size, 3, rgb};
    hfr_image_write_png(path, &img, 8, srgb, err);
    free(rgb);
    return err->status;
}

static HfrStatus write_exr(const char *path, const HfrGenMaps *maps, const char *description,
                           HfrError *err)
{
    HfrExrChannel ch = {"Y", maps->height};
    HfrExrAttr attr = {"hfr:gen", HFR_EXR_ATTR_STRING, description, 0.0f};
    return hfr_exr_write(path, maps->size, maps->size, &ch, 1, &attr, 1, err);
}

static HfrStatus write_one(int which, const char *path, const HfrGenMaps *maps,
                           const char *description, HfrError *err)
{
    HfrImage height = {maps->size, maps->size, 1, maps->height};
    switch (which) {
    case 0: return hfr_image_write_png(path, &height, 16, 0, err);
    case 1: return write_exr(path, maps, description, err);
    case 2: return write_rgb(path, maps->albedo, maps->size, 1, err);
    default: return write_rgb(path, maps->normal, maps->size, 0, err);
    }
}

HfrStatus hfr_gen_output_write(const char *dir, const char *name, const HfrGenMaps *maps,
                               const char *description,
                               char paths[HFR_GEN_OUTPUT_FILES][HFR_GEN_OUTPUT_PATH_MAX],
                               int *written, HfrError *err)
{
    static const char *const suffix[HFR_GEN_OUTPUT_FILES] = {"_height.png", "_height.exr",
                                                             "_albedo.png", "_normal.png"};
    size_t len = strlen(dir);
    const char *sep = len && dir[len - 1] == '/' ? "" : "/";
    *written = 0;
    for (int k = 0; k < HFR_GEN_OUTPUT_FILES; k++) {
        snprintf(paths[k], HFR_GEN_OUTPUT_PATH_MAX, "%s%s%s%s", dir, sep, name, suffix[k]);
        if (write_one(k, paths[k], maps, description, err) != HFR_OK)
            return err->status;
        *written = k + 1;
    }
    return HFR_OK;
}
