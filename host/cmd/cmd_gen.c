/* `hfr gen PATTERN [--size N] [--seed S] [--set name=value]... -o DIR`: procedural height,
 * albedo and normal maps from the generate kernels. Everything is validated before the
 * device is opened, so a bad argument leaves no file behind. */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "base/progress.h"
#include "cl/cl_build.h"
#include "cl/cl_runtime.h"
#include "base/path_print.h"
#include "base/clock.h"
#include "base/file_util.h"
#include "base/cli_options.h"
#include "cmd/commands.h"
#include "gen/gen_device.h"
#include "gen/gen_output.h"
#include "gen/gen_patterns.h"

#define MAX_SETS 64

#define TEXT(x) #x
#define DEFAULT_SIZE_OF(x) TEXT(x)
#define DEFAULT_SIZE DEFAULT_SIZE_OF(HFR_GEN_DEFAULT_SIZE)

enum { OPT_OUTPUT = 1, OPT_SIZE, OPT_SEED, OPT_SET, OPT_DEVICE, OPT_LIST, OPT_VERBOSE, OPT_NO_CACHE,
       OPT_QUIET, OPT_PROGRESS };

static const HfrCliOption gen_options[] = {
    {"output", 'o', "DIR", "the folder to write into; missing folders are made (required)", NULL,
     OPT_OUTPUT},
    {"size", 0, "N", "texels a side", DEFAULT_SIZE, OPT_SIZE},
    {"seed", 0, "S", "the noise seed, in [0, 4294967295]", "1", OPT_SEED},
    {"set", 0, "NAME=VALUE", "a pattern parameter (repeatable; hfr gen --list)", NULL, OPT_SET},
    {"device", 0, "D", "cpu, gpu, accelerator, an index or a name",
     "$HFR_DEVICE, else the first CPU device", OPT_DEVICE},
    {"list", 0, NULL, "list the patterns, their parameters and defaults", NULL, OPT_LIST},
    {"no-cache", 0, NULL, "neither read nor write the kernel cache", NULL, OPT_NO_CACHE},
    {"verbose", 'v', NULL, "print the device, the build and each pattern's time", NULL, OPT_VERBOSE},
    {"progress", 0, NULL, "show the progress bar even when stderr is not a terminal", NULL,
     OPT_PROGRESS},
    {"quiet", 'q', NULL, "no progress", NULL, OPT_QUIET},
};

const HfrCliCommand hfr_cli_gen = {
    "gen", "PATTERN|all",
    "Writes DIR/<pattern>_height.png (16-bit), _height.exr (float), _albedo.png (sRGB) and\n"
    "_normal.png; the same arguments give the same bytes. See docs/gen.md.",
    {HFR_CLI_GROUP(gen_options)},
    1,
};

typedef struct GenArgs {
    const char *pattern, *out_dir, *device;
    int size;
    hfr_uint seed;
    const char *sets[MAX_SETS];
    int set_count, list, help, verbose, no_cache, quiet, progress;
} GenArgs;

/* Whole-string integer in [lo, hi]. */
static int parse_int(const char *text, long long lo, long long hi, long long *out)
{
    char *end;
    long long v = strtoll(text, &end, 10);
    if (end == text || *end != '\0' || v < lo || v > hi)
        return 0;
    *out = v;
    return 1;
}

static HfrStatus parse_numbers(int id, const char *value, GenArgs *a, HfrError *err)
{
    long long v;
    if (id == OPT_SIZE) {
        if (!parse_int(value, HFR_GEN_MIN_SIZE, HFR_GEN_MAX_SIZE, &v))
            return hfr_error_set(err, HFR_ERR_INPUT, "gen: --size %s: must be an integer in [%d, %d]",
                                 value, HFR_GEN_MIN_SIZE, HFR_GEN_MAX_SIZE);
        a->size = (int)v;
    } else {
        if (!parse_int(value, 0, 4294967295LL, &v))
            return hfr_error_set(err, HFR_ERR_INPUT, "gen: --seed %s: must be an integer in [0, 4294967295]", value);
        a->seed = (hfr_uint)v;
    }
    return HFR_OK;
}

static HfrStatus gen_option(void *user, int id, const char *v, HfrError *err)
{
    GenArgs *a = user;
    switch (id) {
    case HFR_CLI_OPERAND:
        if (a->pattern)
            return hfr_error_set(err, HFR_ERR_INPUT, "gen: one PATTERN only (got %s and %s; use all)", a->pattern, v);
        a->pattern = v;
        break;
    case OPT_SIZE: case OPT_SEED: return parse_numbers(id, v, a, err);
    case OPT_OUTPUT: a->out_dir = v; break;
    case OPT_DEVICE: a->device = v; break;
    case OPT_LIST: a->list = 1; break;
    case OPT_VERBOSE: a->verbose = 1; break;
    case OPT_NO_CACHE: a->no_cache = 1; break;
    case OPT_QUIET: a->quiet = 1; break;
    case OPT_PROGRESS: a->progress = 1; break;
    default:
        if (a->set_count == MAX_SETS)
            return hfr_error_set(err, HFR_ERR_INPUT, "gen: more than %d --set options", MAX_SETS);
        a->sets[a->set_count++] = v;
    }
    return HFR_OK;
}

static HfrStatus parse_args(int argc, char **argv, GenArgs *a, HfrError *err)
{
    memset(a, 0, sizeof *a);
    a->size = HFR_GEN_DEFAULT_SIZE;
    a->seed = HFR_GEN_DEFAULT_SEED;
    if (hfr_cli_parse(&hfr_cli_gen, argc, argv, gen_option, a, &a->help, err) != HFR_OK)
        return err->status;
    if (!a->help && !a->list && (!a->pattern || !a->out_dir))
        hfr_error_set(err, HFR_ERR_INPUT, "gen: %s (see hfr gen --help)",
                      a->pattern ? "-o DIR is required" : "PATTERN is required");
    return err->status;
}

/* Generates and writes one pattern; stdout gets each written file. */
static HfrStatus gen_one(HfrClContext *ctx, const HfrGenDevice *dev, const HfrGenParams *p,
                         const GenArgs *a, HfrError *err)
{
    char description[1024];
    hfr_gen_patterns_describe(p, description, sizeof description);
    double t0 = hfr_clock_seconds();
    HfrGenMaps maps;
    if (hfr_gen_device_run(ctx, dev, p, NULL, &maps, err) != HFR_OK)
        return err->status;
    static char paths[HFR_GEN_OUTPUT_FILES][HFR_GEN_OUTPUT_PATH_MAX];
    int written = 0;
    if (hfr_progress_wanted(a->quiet, a->progress)) /* the output phase, said */
        fprintf(stderr, "gen: writing %s/%s_* (%d files)\n", a->out_dir,
                hfr_gen_patterns_get(p->pattern)->name, HFR_GEN_OUTPUT_FILES);
    hfr_gen_output_write(a->out_dir, hfr_gen_patterns_get(p->pattern)->name, &maps, description,
                         paths, &written, err);
    for (int k = 0; k < written; k++)
        hfr_path_print(stdout, paths[k]);
    if (a->verbose)
        fprintf(stderr, "gen: %s (%.3f s)\n", description, hfr_clock_seconds() - t0);
    hfr_gen_device_free_maps(&maps);
    return err->status;
}

static HfrStatus generate(const GenArgs *a, const HfrGenParams *params, int count, HfrError *err)
{
    HfrClContext ctx;
    if (hfr_cl_runtime_open(a->device, &ctx, err) != HFR_OK)
        return err->status;
    HfrGenDevice dev;
    /* the folder is made once the device works: a failed start leaves nothing behind */
    if (hfr_gen_device_open(&ctx, !a->no_cache, &dev, err) == HFR_OK) {
        if (!hfr_file_make_dirs(a->out_dir))
            hfr_error_set(err, HFR_ERR_IO, "gen: -o %s: cannot create the folder: %s", a->out_dir,
                          strerror(errno));
        if (a->verbose && err->status == HFR_OK)
            fprintf(stderr, "gen: device %s (%s); kernel build %.3f s (%s)\n", ctx.device.name,
                    ctx.device.platform_name, dev.build_seconds,
                    dev.build_from_cache ? "from cache" : "compiled");
        HfrProgress bar;
        hfr_progress_begin(&bar, "gen", "patterns", count, a->quiet, a->progress);
        for (int q = 0; q < count && err->status == HFR_OK; q++)
            if (gen_one(&ctx, &dev, &params[q], a, err) == HFR_OK)
                hfr_progress_update(&bar, q + 1);
        hfr_progress_end(&bar);
        hfr_gen_device_close(&dev);
    }
    hfr_cl_runtime_close(&ctx);
    return err->status;
}

HfrStatus hfr_cmd_gen(int argc, char **argv, HfrError *err)
{
    GenArgs a;
    if (parse_args(argc, argv, &a, err) != HFR_OK)
        return err->status;
    if (a.help || a.list) {
        if (a.help)
            hfr_cli_print_help(&hfr_cli_gen, stdout);
        else
            hfr_gen_patterns_list(stdout);
        return HFR_OK;
    }
    hfr_cl_build_echo_compiler(a.verbose); /* the compiler's own lines: --verbose only */
    HfrGenParams params[HFR_PATTERN_COUNT];
    int count;
    if (hfr_gen_patterns_resolve(a.pattern, a.size, a.seed, a.sets, a.set_count, params, &count, err) ||
        hfr_gen_output_check_dir(a.out_dir, err))
        return err->status;
    return generate(&a, params, count, err);
}
