/* `hfr gen PATTERN [--size N] [--seed S] [--set name=value]... -o DIR`: procedural height,
 * albedo and normal maps from the generate kernels. Everything is validated before the
 * device is opened, so a bad argument leaves no file behind. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cl/cl_build.h"
#include "cl/cl_runtime.h"
#include "base/path_print.h"
#include "base/clock.h"
#include "cmd/commands.h"
#include "gen/gen_device.h"
#include "gen/gen_output.h"
#include "gen/gen_patterns.h"

#define MAX_SETS 64

static const char *usage =
    "usage: hfr gen PATTERN|all [--size N] [--seed S] [--set name=value]... -o DIR\n"
    "               [--device D] [--no-cache] [--verbose]\n"
    "       hfr gen --list     patterns, their parameters and defaults\n"
    "writes DIR/<pattern>_height.png (16-bit), _height.exr (float), _albedo.png (sRGB) and\n"
    "_normal.png; the same arguments give the same bytes. See docs/gen.md.\n";

typedef struct GenArgs {
    const char *pattern, *out_dir, *device;
    int size;
    hfr_uint seed;
    const char *sets[MAX_SETS];
    int set_count, list, help, verbose, no_cache;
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

static HfrStatus option_value(int argc, char **argv, int *k, const char **value, HfrError *err)
{
    if (*k + 1 >= argc)
        return hfr_error_set(err, HFR_ERR_INPUT, "gen: %s needs a value\n%s", argv[*k], usage);
    *value = argv[++*k];
    return HFR_OK;
}

static HfrStatus parse_numbers(const char *opt, const char *value, GenArgs *a, HfrError *err)
{
    long long v;
    if (strcmp(opt, "--size") == 0) {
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

/* Options that take a value. */
static HfrStatus parse_valued(int argc, char **argv, int *k, GenArgs *a, HfrError *err)
{
    const char *opt = argv[*k], *value = NULL;
    if (option_value(argc, argv, k, &value, err) != HFR_OK)
        return err->status;
    if (strcmp(opt, "--size") == 0 || strcmp(opt, "--seed") == 0)
        return parse_numbers(opt, value, a, err);
    if (strcmp(opt, "-o") == 0)
        a->out_dir = value;
    else if (strcmp(opt, "--device") == 0)
        a->device = value;
    else if (a->set_count == MAX_SETS)
        return hfr_error_set(err, HFR_ERR_INPUT, "gen: more than %d --set options", MAX_SETS);
    else
        a->sets[a->set_count++] = value;
    return HFR_OK;
}

static int takes_value(const char *opt)
{
    return strcmp(opt, "--size") == 0 || strcmp(opt, "--seed") == 0 || strcmp(opt, "-o") == 0 ||
           strcmp(opt, "--device") == 0 || strcmp(opt, "--set") == 0;
}

static HfrStatus parse_flag(const char *opt, GenArgs *a, HfrError *err)
{
    if (strcmp(opt, "--list") == 0)
        a->list = 1;
    else if (strcmp(opt, "--help") == 0 || strcmp(opt, "-h") == 0)
        a->help = 1;
    else if (strcmp(opt, "--verbose") == 0)
        a->verbose = 1;
    else if (strcmp(opt, "--no-cache") == 0)
        a->no_cache = 1;
    else
        return hfr_error_set(err, HFR_ERR_INPUT, "gen: unknown option %s\n%s", opt, usage);
    return HFR_OK;
}

static HfrStatus parse_args(int argc, char **argv, GenArgs *a, HfrError *err)
{
    memset(a, 0, sizeof *a);
    a->size = HFR_GEN_DEFAULT_SIZE;
    a->seed = HFR_GEN_DEFAULT_SEED;
    for (int k = 0; k < argc && err->status == HFR_OK; k++) {
        if (takes_value(argv[k]))
            parse_valued(argc, argv, &k, a, err);
        else if (argv[k][0] == '-')
            parse_flag(argv[k], a, err);
        else if (a->pattern)
            hfr_error_set(err, HFR_ERR_INPUT, "gen: one PATTERN only (got %s and %s; use all)", a->pattern, argv[k]);
        else
            a->pattern = argv[k];
    }
    if (err->status == HFR_OK && !a->help && !a->list && (!a->pattern || !a->out_dir))
        hfr_error_set(err, HFR_ERR_INPUT, "gen: %s\n%s", a->pattern ? "-o DIR is required" : "PATTERN is required", usage);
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
    if (hfr_gen_device_open(&ctx, !a->no_cache, &dev, err) == HFR_OK) {
        if (a->verbose)
            fprintf(stderr, "gen: device %s (%s); kernel build %.3f s (%s)\n", ctx.device.name,
                    ctx.device.platform_name, dev.build_seconds,
                    dev.build_from_cache ? "from cache" : "compiled");
        for (int q = 0; q < count && err->status == HFR_OK; q++)
            gen_one(&ctx, &dev, &params[q], a, err);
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
            fputs(usage, stdout);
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
