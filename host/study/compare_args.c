#define _XOPEN_SOURCE 700
#include "study/compare_args.h"
#include "study/compare_applies.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "render/frame_budget.h"
#include "shared/hfr_limits.h"

#ifndef HFR_COMPARE_ASSET_DIR
#define HFR_COMPARE_ASSET_DIR "assets"
#endif

static const char *default_techniques = "parallax,parallax-limited,steep,pom,relief";
static const char *default_steps = "8,16,32,64";

/* Splits a comma-separated list into items (in place); empty items are errors, so "8,,16"
 * or a trailing comma is caught rather than silently dropped. */
static HfrStatus split(const char *option, const char *list, char *buf, size_t size, char **items,
                       int *count, HfrError *err)
{
    if (strlen(list) >= size)
        return hfr_error_set(err, HFR_ERR_INPUT, "compare: %s: list too long", option);
    snprintf(buf, size, "%s", list);
    *count = 0;
    for (char *p = buf;;) {
        char *comma = strchr(p, ',');
        if (comma)
            *comma = '\0';
        if (*p == '\0')
            return hfr_error_set(err, HFR_ERR_INPUT, "compare: %s %s: empty item in the list", option, list);
        if (*count >= HFR_COMPARE_MAX_ITEMS)
            return hfr_error_set(err, HFR_ERR_INPUT, "compare: %s: at most %d items", option,
                                 HFR_COMPARE_MAX_ITEMS);
        items[(*count)++] = p;
        if (!comma)
            return HFR_OK;
        p = comma + 1;
    }
}

/* A whole-string integer in [lo, hi]; 0 when it is not one. */
static int parse_int(const char *s, int lo, int hi, int *out)
{
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (end == s || *end != '\0' || errno != 0 || v < lo || v > hi)
        return 0;
    *out = (int)v;
    return 1;
}

HfrStatus hfr_compare_args_techniques(const char *list, HfrTechniqueId *out, int *count, HfrError *err)
{
    char buf[1024], *items[HFR_COMPARE_MAX_ITEMS];
    if (split("--techniques", list, buf, sizeof buf, items, count, err) != HFR_OK)
        return err->status;
    for (int i = 0; i < *count; i++)
        if ((out[i] = hfr_scene_technique_find(items[i])) == HFR_TECHNIQUE_COUNT)
            return hfr_error_set(err, HFR_ERR_INPUT, "compare: --techniques: unknown technique \"%s\"",
                                 items[i]);
    return HFR_OK;
}

HfrStatus hfr_compare_args_steps(const char *list, HfrCompareSteps *out, int *count, HfrError *err)
{
    char buf[1024], *items[HFR_COMPARE_MAX_ITEMS];
    if (split("--steps", list, buf, sizeof buf, items, count, err) != HFR_OK)
        return err->status;
    for (int i = 0; i < *count; i++) {
        char *colon = strchr(items[i], ':');
        HfrCompareSteps *s = &out[i];
        s->fixed = colon == NULL;
        if (colon)
            *colon = '\0';
        int ok = parse_int(items[i], 1, HFR_MAX_LINEAR_STEPS, &s->min) &&
                 parse_int(colon ? colon + 1 : items[i], 1, HFR_MAX_LINEAR_STEPS, &s->max) &&
                 s->min <= s->max;
        if (colon)
            *colon = ':';
        if (!ok)
            return hfr_error_set(err, HFR_ERR_INPUT,
                                 "compare: --steps %s: expected N or MIN:MAX, each in [1, %d], MIN <= MAX",
                                 items[i], HFR_MAX_LINEAR_STEPS);
    }
    return HFR_OK;
}

/* none, secant[:N], binary[:N]; a bare kind takes the scene format's default count. */
static int parse_refine_item(const char *item, HfrCompareRefine *r)
{
    const char *colon = strchr(item, ':');
    size_t kind_len = colon ? (size_t)(colon - item) : strlen(item);
    if (!colon && strcmp(item, "none") == 0) {
        *r = (HfrCompareRefine){HFR_REFINE_NONE, 0};
        return 1;
    }
    if (kind_len == 6 && strncmp(item, "secant", 6) == 0)
        *r = (HfrCompareRefine){HFR_REFINE_SECANT, 1};
    else if (kind_len == 6 && strncmp(item, "binary", 6) == 0)
        *r = (HfrCompareRefine){HFR_REFINE_BINARY, 6};
    else
        return 0;
    return !colon || parse_int(colon + 1, 1, HFR_MAX_REFINE_STEPS, &r->steps);
}

HfrStatus hfr_compare_args_refine(const char *list, HfrCompareRefine *out, int *count, HfrError *err)
{
    char buf[1024], *items[HFR_COMPARE_MAX_ITEMS];
    if (split("--refine", list, buf, sizeof buf, items, count, err) != HFR_OK)
        return err->status;
    for (int i = 0; i < *count; i++)
        if (!parse_refine_item(items[i], &out[i]))
            return hfr_error_set(err, HFR_ERR_INPUT,
                                 "compare: --refine %s: expected none, secant:N or binary:N, N in [1, %d]",
                                 items[i], HFR_MAX_REFINE_STEPS);
    return HFR_OK;
}

HfrStatus hfr_compare_args_tess_levels(const char *list, HfrCompareTess *out, int *count, HfrError *err)
{
    char buf[1024], *items[HFR_COMPARE_MAX_ITEMS];
    if (split("--tess-level", list, buf, sizeof buf, items, count, err) != HFR_OK)
        return err->status;
    for (int i = 0; i < *count; i++) {
        out[i] = (HfrCompareTess){HFR_COMPARE_TESS_LEVEL, 0, 0.0};
        if (!parse_int(items[i], 1, HFR_TESS_MAX_LEVEL, &out[i].level))
            return hfr_error_set(err, HFR_ERR_INPUT, "compare: --tess-level %s: an integer in [1, %d]",
                                 items[i], HFR_TESS_MAX_LEVEL);
    }
    return HFR_OK;
}

HfrStatus hfr_compare_args_tess_pixels(const char *list, HfrCompareTess *out, int *count, HfrError *err)
{
    char buf[1024], *items[HFR_COMPARE_MAX_ITEMS];
    if (split("--tess-pixels", list, buf, sizeof buf, items, count, err) != HFR_OK)
        return err->status;
    for (int i = 0; i < *count; i++) {
        char *end;
        double v = strtod(items[i], &end);
        /* 0 would mean uniform dicing (the scene format's tess_pixels = 0): that is --tess-level;
         * the upper bound keeps "%g" in the key exact enough to tell items apart */
        if (end == items[i] || *end != '\0' || !(v > 0.0) || v > 4096.0)
            return hfr_error_set(err, HFR_ERR_INPUT,
                                 "compare: --tess-pixels %s: pixels per micro-edge in (0, 4096]", items[i]);
        out[i] = (HfrCompareTess){HFR_COMPARE_TESS_PIXELS, 0, v};
    }
    return HFR_OK;
}

HfrStatus hfr_compare_args_angles(const char *list, double *out, int *count, HfrError *err)
{
    char buf[1024], *items[HFR_COMPARE_MAX_ITEMS];
    if (split("--angles", list, buf, sizeof buf, items, count, err) != HFR_OK)
        return err->status;
    for (int i = 0; i < *count; i++) {
        char *end;
        double v = strtod(items[i], &end);
        /* (0, 90]: written as !(v > 0) so NaN fails too */
        if (end == items[i] || *end != '\0' || !(v > 0.0) || v > 90.0)
            return hfr_error_set(err, HFR_ERR_INPUT,
                                 "compare: --angles %s: an elevation in degrees in (0, 90]", items[i]);
        out[i] = v;
    }
    return HFR_OK;
}

static int is_regular_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

/* A shipped pattern's height map: "sine" -> <assets>/textures/sine_height.png. */
static int find_pattern(const char *name, char *path, size_t size)
{
    const char *dir = getenv("HFR_ASSET_DIR");
    if (!dir || !dir[0])
        dir = HFR_COMPARE_ASSET_DIR;
    if (strchr(name, '/') || strlen(name) > 200)
        return 0;
    snprintf(path, size, "%s/textures/%s_height.png", dir, name);
    return is_regular_file(path);
}

HfrStatus hfr_compare_args_map(const char *item, HfrCompareMap *out, HfrError *err)
{
    char found[HFR_SCENE_PATH_MAX];
    if (strlen(item) >= sizeof out->name)
        return hfr_error_set(err, HFR_ERR_INPUT, "compare: --maps: name too long");
    snprintf(out->name, sizeof out->name, "%s", item);
    const char *path = is_regular_file(item) ? item : NULL;
    if (!path && find_pattern(item, found, sizeof found))
        path = found;
    if (!path)
        return hfr_error_set(err, HFR_ERR_INPUT,
                             "compare: --maps %s: unknown map (neither a file nor a shipped pattern)", item);
    /* absolute: scene overrides resolve relative paths against the scene's folder */
    char resolved[PATH_MAX];
    if (!realpath(path, resolved) || strlen(resolved) >= sizeof out->path)
        return hfr_error_set(err, HFR_ERR_INPUT, "compare: --maps %s: cannot resolve the path", item);
    snprintf(out->path, sizeof out->path, "%s", resolved);
    return HFR_OK;
}

static HfrStatus parse_maps(const char *list, HfrCompareArgs *a, HfrError *err)
{
    char buf[8192], *items[HFR_COMPARE_MAX_ITEMS];
    if (split("--maps", list, buf, sizeof buf, items, &a->map_count, err) != HFR_OK)
        return err->status;
    if (a->map_count > HFR_COMPARE_MAX_MAPS)
        return hfr_error_set(err, HFR_ERR_INPUT, "compare: --maps: at most %d maps", HFR_COMPARE_MAX_MAPS);
    for (int i = 0; i < a->map_count; i++)
        if (hfr_compare_args_map(items[i], &a->maps[i], err) != HFR_OK)
            return err->status;
    return HFR_OK;
}

static HfrStatus parse_size(const char *opt, const char *value, int *out, HfrError *err)
{
    if (!parse_int(value, 1, 16384, out))
        return hfr_error_set(err, HFR_ERR_INPUT, "compare: %s %s: an integer in [1, 16384]", opt, value);
    return HFR_OK;
}

static HfrStatus add_set(HfrCompareArgs *a, const char *value, HfrError *err)
{
    if (a->set_count >= HFR_SCENE_MAX_SETS)
        return hfr_error_set(err, HFR_ERR_INPUT, "compare: --set: more than %d overrides", HFR_SCENE_MAX_SETS);
    a->sets[a->set_count++] = value;
    return HFR_OK;
}

/* Returns 1 when opt takes a value (and handles it), 0 otherwise. */
static int option_with_value(HfrCompareArgs *a, const char *opt, const char *v, HfrError *err)
{
    if (strcmp(opt, "-o") == 0)
        a->out_dir = v;
    else if (strcmp(opt, "--techniques") == 0)
        hfr_compare_args_techniques(v, a->techniques, &a->technique_count, err);
    else if (strcmp(opt, "--steps") == 0)
        hfr_compare_args_steps(v, a->steps, &a->steps_count, err);
    else if (strcmp(opt, "--refine") == 0)
        hfr_compare_args_refine(v, a->refine, &a->refine_count, err);
    else if (strcmp(opt, "--tess-level") == 0)
        hfr_compare_args_tess_levels(v, a->tess_levels, &a->tess_level_count, err);
    else if (strcmp(opt, "--tess-pixels") == 0)
        hfr_compare_args_tess_pixels(v, a->tess_pixels, &a->tess_pixels_count, err);
    else if (strcmp(opt, "--angles") == 0)
        hfr_compare_args_angles(v, a->angles, &a->angle_count, err);
    else if (strcmp(opt, "--maps") == 0)
        parse_maps(v, a, err);
    else if (strcmp(opt, "--width") == 0)
        parse_size(opt, v, &a->width, err);
    else if (strcmp(opt, "--height") == 0)
        parse_size(opt, v, &a->height, err);
    else if (strcmp(opt, "--device") == 0)
        a->device = v;
    else if (strcmp(opt, "--set") == 0)
        add_set(a, v, err);
    else if (strcmp(opt, "--memory-cap") == 0)
        hfr_frame_budget_parse_cap(v, &a->memory_cap, err);
    else
        return 0;
    return 1;
}

static HfrStatus flag(HfrCompareArgs *a, const char *opt, HfrError *err)
{
    if (strcmp(opt, "--images") == 0)
        a->images = 1;
    else if (strcmp(opt, "--quiet") == 0 || strcmp(opt, "-q") == 0)
        a->quiet = 1;
    else if (strcmp(opt, "--verbose") == 0 || strcmp(opt, "-v") == 0)
        a->verbose = 1;
    else if (strcmp(opt, "--no-cache") == 0)
        a->no_cache = 1;
    else if (strcmp(opt, "--help") == 0 || strcmp(opt, "-h") == 0)
        a->help = 1;
    else
        return hfr_error_set(err, HFR_ERR_INPUT, "compare: unknown option %s (see hfr compare --help)", opt);
    return HFR_OK;
}

static HfrStatus apply_defaults(HfrCompareArgs *a, HfrError *err)
{
    if (!a->technique_count)
        hfr_compare_args_techniques(default_techniques, a->techniques, &a->technique_count, err);
    /* a list no listed technique reads would silently do nothing */
    if (err->status == HFR_OK && hfr_compare_applies_check(a, a->steps_count > 0, err) != HFR_OK)
        return err->status;
    if (!a->steps_count)
        hfr_compare_args_steps(default_steps, a->steps, &a->steps_count, err);
    a->width = a->width ? a->width : 320;
    a->height = a->height ? a->height : 240;
    if (a->quiet)
        a->verbose = 0;
    return err->status;
}

static int takes_value(const char *arg)
{
    static const char *const opts[] = {"-o", "--techniques", "--steps", "--refine", "--tess-level",
                                       "--tess-pixels", "--angles", "--maps", "--width", "--height",
                                       "--device", "--set", "--memory-cap"};
    for (size_t i = 0; i < sizeof opts / sizeof opts[0]; i++)
        if (strcmp(arg, opts[i]) == 0)
            return 1;
    return 0;
}

HfrStatus hfr_compare_args_parse(int argc, char **argv, HfrCompareArgs *a, HfrError *err)
{
    memset(a, 0, sizeof *a);
    for (int i = 0; i < argc && err->status == HFR_OK; i++) {
        const char *arg = argv[i];
        if (takes_value(arg)) {
            if (i + 1 >= argc)
                return hfr_error_set(err, HFR_ERR_INPUT, "compare: %s needs a value", arg);
            option_with_value(a, arg, argv[++i], err);
        } else if (arg[0] == '-' && arg[1] != '\0') {
            flag(a, arg, err);
        } else if (a->scene_count < HFR_COMPARE_MAX_SCENES) {
            a->scenes[a->scene_count++] = arg;
        } else {
            return hfr_error_set(err, HFR_ERR_INPUT, "compare: at most %d scenes", HFR_COMPARE_MAX_SCENES);
        }
    }
    if (err->status != HFR_OK || a->help)
        return err->status;
    if (!a->scene_count)
        return hfr_error_set(err, HFR_ERR_INPUT, "compare: no scene file given (usage: hfr compare SCENE... -o RESULTS_DIR)");
    if (!a->out_dir || !a->out_dir[0])
        return hfr_error_set(err, HFR_ERR_INPUT, "compare: -o RESULTS_DIR is required");
    return apply_defaults(a, err);
}

void hfr_compare_args_steps_text(const HfrCompareSteps *s, char *out, size_t size)
{
    if (s->fixed)
        snprintf(out, size, "%d", s->min);
    else
        snprintf(out, size, "%d:%d", s->min, s->max);
}

void hfr_compare_args_refine_text(const HfrCompareRefine *r, char *out, size_t size)
{
    static const char *const kinds[] = {"none", "secant", "binary"};
    if (r->kind == HFR_REFINE_NONE)
        snprintf(out, size, "none");
    else
        snprintf(out, size, "%s:%d", kinds[r->kind], r->steps);
}

void hfr_compare_args_tess_text(const HfrCompareTess *t, char *out, size_t size)
{
    if (t->kind == HFR_COMPARE_TESS_LEVEL)
        snprintf(out, size, "level:%d", t->level);
    else if (t->kind == HFR_COMPARE_TESS_PIXELS)
        snprintf(out, size, "pixels:%g", t->pixels);
    else if (size)
        out[0] = '\0';
}
