/* Writes the four files of one generated pattern into a folder. */
#ifndef HFR_GEN_OUTPUT_H
#define HFR_GEN_OUTPUT_H

#include "base/error.h"
#include "gen/gen_device.h"

#define HFR_GEN_OUTPUT_FILES 4
#define HFR_GEN_OUTPUT_PATH_MAX 4096

/* DIR/<name>_height.png (16-bit grey), DIR/<name>_height.exr (float, channel Y, the resolved
 * parameters in the header attribute "hfr:gen"), DIR/<name>_albedo.png (8-bit sRGB RGB) and
 * DIR/<name>_normal.png (8-bit RGB data), each through a temp file and rename. Fills paths
 * with the files written, in that order; *written counts them. */
HfrStatus hfr_gen_output_write(const char *dir, const char *name, const HfrGenMaps *maps,
                               const char *description,
                               char paths[HFR_GEN_OUTPUT_FILES][HFR_GEN_OUTPUT_PATH_MAX],
                               int *written, HfrError *err);
/* Fails with a clear message when dir is not an existing, writable folder. */
HfrStatus hfr_gen_output_check_dir(const char *dir, HfrError *err);

#endif
