/* Command-line parsing for `hfr render` (and the options other commands share). */
#ifndef HFR_CLI_ARGS_H
#define HFR_CLI_ARGS_H

#include "base/error.h"
#include "scene/scene_override.h"

#define HFR_CLI_SHORTHANDS 8 /* --technique --width --height --steps --refine --tess-* */

typedef struct HfrRenderArgs {
    const char *scene;
    const char *png;    /* -o */
    const char *exr;    /* --exr */
    const char *device; /* --device */
    const char *sets[HFR_SCENE_MAX_SETS + HFR_CLI_SHORTHANDS]; /* --set, then the shorthands */
    int set_count;
    char derived[HFR_CLI_SHORTHANDS][96]; /* the overrides made from the shorthands */
    int quiet, verbose, no_cache, progress, help;
    unsigned long long memory_cap; /* --memory-cap MiB, in bytes; 0: none */
    int tile; /* --tile N: N x N pixel tiles; 0: the device's default (hfr_render_tile_extent) */
} HfrRenderArgs;

HfrStatus hfr_cli_args_render(int argc, char **argv, HfrRenderArgs *args, HfrError *err);
/* Joins argv into one line for the EXR header (malloc'd). */
char *hfr_cli_args_join(int argc, char **argv);

#endif
