#include "cmd/cli_args.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/frame_budget.h"

static int takes_value(const char *opt)
{
    static const char *const with_value[] = {"-o", "--exr", "--device", "--set", "--technique",
                                             "--width", "--height", "--steps", "--refine",
                                             "--tess-level", "--tess-pixels", "--tess-memory",
                                             "--memory-cap", "--tile"};
    for (size_t i = 0; i < sizeof with_value / sizeof with_value[0]; i++)
        if (strcmp(opt, with_value[i]) == 0)
            return 1;
    return 0;
}

static HfrStatus add_set(HfrRenderArgs *a, const char *assignment, HfrError *err)
{
    if (a->set_count >= HFR_SCENE_MAX_SETS + HFR_CLI_SHORTHANDS)
        return hfr_error_set(err, HFR_ERR_INPUT, "--set: more than %d overrides", HFR_SCENE_MAX_SETS);
    a->sets[a->set_count++] = assignment;
    return HFR_OK;
}

/* --technique/--width/--height/--steps/--refine are shorthands for scene overrides. */
static HfrStatus add_derived(HfrRenderArgs *a, int slot, const char *key, const char *value,
                             int quote, HfrError *err)
{
    snprintf(a->derived[slot], sizeof a->derived[slot], quote ? "%s=\"%s\"" : "%s=%s", key, value);
    return add_set(a, a->derived[slot], err);
}

/* --steps N or MIN:MAX becomes technique.steps=N or [MIN, MAX]. */
static HfrStatus add_steps(HfrRenderArgs *a, const char *value, HfrError *err)
{
    char json[64];
    const char *colon = strchr(value, ':');
    if (strlen(value) > 40)
        return hfr_error_set(err, HFR_ERR_INPUT, "--steps %s: expected N or MIN:MAX", value);
    if (colon)
        snprintf(json, sizeof json, "[%.*s, %s]", (int)(colon - value), value, colon + 1);
    else
        snprintf(json, sizeof json, "%s", value);
    return add_derived(a, 3, "technique.steps", json, 0, err);
}

static HfrStatus option_with_value(HfrRenderArgs *a, const char *opt, const char *value,
                                   HfrError *err)
{
    if (strcmp(opt, "-o") == 0)
        a->png = value;
    else if (strcmp(opt, "--exr") == 0)
        a->exr = value;
    else if (strcmp(opt, "--device") == 0)
        a->device = value;
    else if (strcmp(opt, "--set") == 0)
        return add_set(a, value, err);
    else if (strcmp(opt, "--technique") == 0)
        return add_derived(a, 0, "technique.name", value, 1, err);
    else if (strcmp(opt, "--steps") == 0)
        return add_steps(a, value, err);
    else if (strcmp(opt, "--refine") == 0)
        return add_derived(a, 4, "technique.refine", value, 1, err);
    else if (strcmp(opt, "--memory-cap") == 0)
        return hfr_frame_budget_parse_cap(value, &a->memory_cap, err);
    else if (strcmp(opt, "--tile") == 0) {
        char *end = NULL;
        long side = strtol(value, &end, 10);
        if (end == value || *end != '\0' || side < 1 || side > 65536)
            return hfr_error_set(err, HFR_ERR_INPUT, "--tile %s: expected pixels in [1, 65536]", value);
        a->tile = (int)side;
    } else if (strcmp(opt, "--tess-level") == 0)
        return add_derived(a, 5, "technique.tess_level", value, 0, err);
    else if (strcmp(opt, "--tess-pixels") == 0)
        return add_derived(a, 6, "technique.tess_pixels", value, 0, err);
    else if (strcmp(opt, "--tess-memory") == 0)
        return add_derived(a, 7, "technique.tess_memory", value, 0, err);
    else if (strcmp(opt, "--width") == 0)
        return add_derived(a, 1, "camera.width", value, 0, err);
    else if (strcmp(opt, "--height") == 0)
        return add_derived(a, 2, "camera.height", value, 0, err);
    return HFR_OK;
}

static HfrStatus flag(HfrRenderArgs *a, const char *opt, HfrError *err)
{
    if (strcmp(opt, "--quiet") == 0 || strcmp(opt, "-q") == 0)
        a->quiet = 1;
    else if (strcmp(opt, "--verbose") == 0 || strcmp(opt, "-v") == 0)
        a->verbose = 1;
    else if (strcmp(opt, "--no-cache") == 0)
        a->no_cache = 1;
    else if (strcmp(opt, "--progress") == 0)
        a->progress = 1;
    else if (strcmp(opt, "--help") == 0 || strcmp(opt, "-h") == 0)
        a->help = 1;
    else
        return hfr_error_set(err, HFR_ERR_INPUT, "render: unknown option %s (see hfr render --help)", opt);
    return HFR_OK;
}

HfrStatus hfr_cli_args_render(int argc, char **argv, HfrRenderArgs *a, HfrError *err)
{
    memset(a, 0, sizeof *a);
    for (int i = 0; i < argc && err->status == HFR_OK; i++) {
        const char *arg = argv[i];
        if (takes_value(arg)) {
            if (i + 1 >= argc)
                return hfr_error_set(err, HFR_ERR_INPUT, "render: %s needs a value", arg);
            /* `--width -o x`: the next word is an option, not the value it lacks (a negative
             * number, "-5", goes on to the field's own check) */
            const char *v = argv[i + 1];
            if (v[0] == '-' && (v[1] == '-' || (v[1] >= 'a' && v[1] <= 'z') || (v[1] >= 'A' && v[1] <= 'Z')))
                return hfr_error_set(err, HFR_ERR_INPUT, "render: %s needs a value, got the option %s",
                                     arg, v);
            option_with_value(a, arg, argv[++i], err);
        } else if (arg[0] == '-' && arg[1] != '\0') {
            flag(a, arg, err);
        } else if (!a->scene) {
            a->scene = arg;
        } else {
            return hfr_error_set(err, HFR_ERR_INPUT, "render: unexpected argument %s", arg);
        }
    }
    if (err->status == HFR_OK && !a->scene && !a->help)
        hfr_error_set(err, HFR_ERR_INPUT, "render: no scene file given (usage: hfr render SCENE [options])");
    if (a->quiet && a->verbose)
        a->verbose = 0;
    return err->status;
}

char *hfr_cli_args_join(int argc, char **argv)
{
    size_t len = 1;
    for (int i = 0; i < argc; i++)
        len += strlen(argv[i]) + 1;
    char *out = malloc(len);
    if (!out)
        return NULL;
    out[0] = '\0';
    for (int i = 0; i < argc; i++) {
        if (i)
            strcat(out, " ");
        strcat(out, argv[i]);
    }
    return out;
}
