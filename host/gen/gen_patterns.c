#include "gen/gen_patterns.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- the table: one row per parameter, in HfrGenParams.param order ---- */

static const HfrGenParamInfo bricks_params[] = {
    {"rows", HFR_BRICKS_ROWS, 8, 2, 256, 1, "brick rows across the texture (even, so the bond tiles)"},
    {"cols", HFR_BRICKS_COLS, 4, 1, 256, 1, "bricks per row"},
    {"mortar", HFR_BRICKS_MORTAR, 0.06f, 0, 0.45f, 0, "half-width of the mortar groove, in brick heights"},
    {"bevel", HFR_BRICKS_BEVEL, 0.1f, 0, 0.5f, 0, "width of the rounded bevel, in brick heights (0: sharp)"},
    {"jitter", HFR_BRICKS_JITTER, 0.15f, 0, 1, 0, "per-brick height jitter: brick tops lie in [1 - jitter, 1]"},
    {"mortar_height", HFR_BRICKS_MORTAR_HEIGHT, 0.15f, 0, 1, 0, "height of the mortar"},
};

static const HfrGenParamInfo tiles_params[] = {
    {"count", HFR_TILES_COUNT, 8, 1, 1024, 1, "tiles per side"},
    {"grout_width", HFR_TILES_GROUT_WIDTH, 4, 1, 1024, 1, "grout width in texels (exact, at every size)"},
    {"grout_depth", HFR_TILES_GROUT_DEPTH, 0.6f, 0, 1, 0, "grout depth: tiles at 1, grout at 1 - grout_depth"},
};

static const HfrGenParamInfo cobbles_params[] = {
    {"cells", HFR_COBBLES_CELLS, 6, 1, 256, 1, "Voronoi cells (stones) per side"},
    {"jitter", HFR_COBBLES_JITTER, 0.8f, 0, 1, 0, "random offset of each stone's centre, in cells"},
    {"gap", HFR_COBBLES_GAP, 0.04f, 0, 0.5f, 0, "half-width of the gap between stones, in cells"},
    {"round", HFR_COBBLES_ROUND, 0.25f, 0, 1, 0, "width of the domed rim, in cells (0: flat-topped)"},
    {"height_jitter", HFR_COBBLES_HEIGHT_JITTER, 0.3f, 0, 0.9f, 0, "per-stone height jitter: tops in [1 - height_jitter, 1]"},
};

static const HfrGenParamInfo sine_params[] = {
    {"freq_u", HFR_SINE_FREQ_U, 4, 0, 4096, 1, "periods across the texture along u (below size / 2)"},
    {"freq_v", HFR_SINE_FREQ_V, 3, 0, 4096, 1, "periods along v (below size / 2)"},
    {"amp_u", HFR_SINE_AMP_U, 0.5f, 0, 1, 0, "amplitude of the u wave (amp_u + amp_v <= 1)"},
    {"amp_v", HFR_SINE_AMP_V, 0.5f, 0, 1, 0, "amplitude of the v wave"},
};

static const HfrGenParamInfo noise_params[] = {
    {"freq", HFR_NOISE_FREQ, 8, 1, 1024, 1, "lattice cells across the texture at the first octave"},
    {"octaves", HFR_NOISE_OCTAVES, 6, 1, 12, 1, "octaves (each doubles the frequency)"},
    {"gain", HFR_NOISE_GAIN, 0.6f, 0, 1, 0, "amplitude ratio between octaves (higher: rougher)"},
};

static const HfrGenParamInfo spikes_params[] = {
    {"count", HFR_SPIKES_COUNT, 8, 1, 1024, 1, "needles per side (count^2 needles, one per grid cell)"},
    {"radius", HFR_SPIKES_RADIUS, 1.5f, 0.5f, 64, 0, "cone radius in texels: a needle is at most 2 ceil(radius) - 1 texels across"},
    {"jitter", HFR_SPIKES_JITTER, 0.8f, 0, 1, 0, "random placement of each needle within its cell (0: centred)"},
    {"height", HFR_SPIKES_HEIGHT, 1, 0, 1, 0, "height of the tallest needle tip"},
    {"ground", HFR_SPIKES_GROUND, 0, 0, 1, 0, "height of the flat ground (below height)"},
    {"height_jitter", HFR_SPIKES_HEIGHT_JITTER, 0.3f, 0, 1, 0, "per-needle height jitter, a fraction of height - ground"},
};

static const HfrGenParamInfo terraces_params[] = {
    {"levels", HFR_TERRACES_LEVELS, 6, 2, 256, 1, "plateau levels: heights k / (levels - 1)"},
    {"freq", HFR_TERRACES_FREQ, 2, 1, 256, 1, "lattice cells across of the smooth field that is quantised"},
    {"octaves", HFR_TERRACES_OCTAVES, 3, 1, 8, 1, "octaves of that field"},
};

static const HfrGenParamInfo rings_params[] = {
    {"rings", HFR_RINGS_RINGS, 32, 1, 4096, 1, "grooves from the centre to the rim (rim period: radius * size / (2 rings) texels)"},
    {"radius", HFR_RINGS_RADIUS, 0.5f, 0.05f, 0.5f, 0, "disc radius in texture widths (flat at 1 outside)"},
    {"depth", HFR_RINGS_DEPTH, 1, 0, 1, 0, "groove depth below the crests at 1"},
};

static const HfrGenParamInfo flat_params[] = {
    {"level", HFR_FLAT_LEVEL, 1.0f, 0, 1, 0, "the constant height (1: at the reference plane)"},
};

static const HfrGenParamInfo ledges_params[] = {
    {"freq", HFR_LEDGES_FREQ, 3, 0, 4096, 1, "wave periods across the texture along u and v (below size / 2)"},
    {"count", HFR_LEDGES_COUNT, 4, 2, 1024, 1, "checker squares per side (even, so the checker tiles); the raised ones sit a step higher"},
    {"step", HFR_LEDGES_STEP, 0.35f, 0, 1, 0, "height of the step at every square's border; the waves span 1 - step"},
};

#define ROWS(a) a, (int)(sizeof a / sizeof a[0])

static const HfrGenPatternInfo patterns[HFR_PATTERN_COUNT] = {
    {"bricks", HFR_PATTERN_BRICKS, "running-bond bricks with mortar grooves, bevelled edges, per-brick height jitter", ROWS(bricks_params)},
    {"tiles", HFR_PATTERN_TILES, "square tiles with deep narrow grout (sharp steps)", ROWS(tiles_params)},
    {"cobbles", HFR_PATTERN_COBBLES, "rounded stones on a Voronoi layout", ROWS(cobbles_params)},
    {"sine", HFR_PATTERN_SINE, "smooth sum of two sines: refinement converges cleanly, an analytic root exists", ROWS(sine_params)},
    {"noise", HFR_PATTERN_NOISE, "fBm gradient noise: rough, high frequency", ROWS(noise_params)},
    {"spikes", HFR_PATTERN_SPIKES, "thin needles on flat ground, narrower than a linear-search step (features get skipped)", ROWS(spikes_params)},
    {"terraces", HFR_PATTERN_TERRACES, "stepped plateaus: discontinuities, secant refinement's hard case", ROWS(terraces_params)},
    {"rings", HFR_PATTERN_RINGS, "concentric grooves rising in frequency toward the rim: aliasing, under-sampling", ROWS(rings_params)},
    {"flat", HFR_PATTERN_FLAT, "constant height: zero parallax offset everywhere", ROWS(flat_params)},
    {"ledges", HFR_PATTERN_LEDGES, "smooth waves cut by 0.35-high steps on a checker: the bench's deep-relief scene", ROWS(ledges_params)},
};

static const HfrGenParamInfo normal_scale_param = {
    "normal_scale", -1, HFR_GEN_DEFAULT_NORMAL_SCALE, 1e-6f, 100, 0,
    "relief depth / texture width for the normal map (a scene's depth_scale * uv_tiling / size)"};

const HfrGenPatternInfo *hfr_gen_patterns_get(int id)
{
    return id >= 0 && id < HFR_PATTERN_COUNT ? &patterns[id] : NULL;
}

const HfrGenPatternInfo *hfr_gen_patterns_find(const char *name)
{
    for (int i = 0; i < HFR_PATTERN_COUNT; i++)
        if (strcmp(patterns[i].name, name) == 0)
            return &patterns[i];
    return NULL;
}

void hfr_gen_patterns_defaults(int id, int size, hfr_uint seed, HfrGenParams *out)
{
    memset(out, 0, sizeof *out);
    out->pattern = id;
    out->size = size;
    out->seed = seed;
    out->normal_scale = HFR_GEN_DEFAULT_NORMAL_SCALE;
    const HfrGenPatternInfo *info = hfr_gen_patterns_get(id);
    for (int k = 0; info && k < info->param_count; k++)
        out->param[info->params[k].index] = info->params[k].def;
}

/* ---- one --set ---- */

typedef struct SetText {
    char pattern[64]; /* "" when unqualified */
    char name[64];
    const char *value;
} SetText;

static HfrStatus split_set(const char *set, SetText *s, HfrError *err)
{
    const char *eq = strchr(set, '=');
    if (!eq || eq == set)
        return hfr_error_set(err, HFR_ERR_INPUT, "gen: --set %s: expected name=value", set);
    const char *dot = memchr(set, '.', (size_t)(eq - set));
    const char *name = dot ? dot + 1 : set;
    int plen = dot ? (int)(dot - set) : 0, nlen = (int)(eq - name);
    if (plen >= (int)sizeof s->pattern || nlen >= (int)sizeof s->name || nlen == 0)
        return hfr_error_set(err, HFR_ERR_INPUT, "gen: --set %s: malformed parameter name", set);
    snprintf(s->pattern, sizeof s->pattern, "%.*s", plen, set);
    snprintf(s->name, sizeof s->name, "%.*s", nlen, name);
    s->value = eq + 1;
    if (plen && !hfr_gen_patterns_find(s->pattern))
        return hfr_error_set(err, HFR_ERR_INPUT, "gen: --set %s: unknown pattern %s", set, s->pattern);
    return HFR_OK;
}

static const HfrGenParamInfo *find_param(const HfrGenPatternInfo *info, const char *name)
{
    if (strcmp(name, normal_scale_param.name) == 0)
        return &normal_scale_param;
    for (int k = 0; k < info->param_count; k++)
        if (strcmp(info->params[k].name, name) == 0)
            return &info->params[k];
    return NULL;
}

static HfrStatus unknown_param(const char *set, const HfrGenPatternInfo *info, HfrError *err)
{
    char known[512] = "";
    for (int k = 0; k < info->param_count; k++) {
        strncat(known, info->params[k].name, sizeof known - strlen(known) - 1);
        strncat(known, ", ", sizeof known - strlen(known) - 1);
    }
    strncat(known, normal_scale_param.name, sizeof known - strlen(known) - 1);
    return hfr_error_set(err, HFR_ERR_INPUT, "gen: --set %s: unknown parameter for pattern %s (known: %s)",
                         set, info->name, known);
}

/* Parses and range-checks the value of one parameter. */
static HfrStatus parse_value(const char *set, const HfrGenParamInfo *pi, const char *text,
                             float *value, HfrError *err)
{
    char *end;
    double v = strtod(text, &end);
    if (end == text || *end != '\0' || !isfinite(v))
        return hfr_error_set(err, HFR_ERR_INPUT, "gen: --set %s: %s must be a number", set, pi->name);
    if ((pi->integer && v != floor(v)) || v < pi->min || v > pi->max)
        return hfr_error_set(err, HFR_ERR_INPUT, "gen: --set %s: %s must be %s in [%g, %g]", set,
                             pi->name, pi->integer ? "an integer" : "a number", (double)pi->min,
                             (double)pi->max);
    *value = (float)v;
    return HFR_OK;
}

/* Applies one set to one pattern's parameters; *applied says whether it concerned it. With
 * strict, a parameter the pattern lacks is an error. */
static HfrStatus apply_set(const char *set, const SetText *s, HfrGenParams *p, int strict,
                           int *applied, HfrError *err)
{
    const HfrGenPatternInfo *info = hfr_gen_patterns_get(p->pattern);
    *applied = 0;
    if (s->pattern[0] && strcmp(s->pattern, info->name) != 0)
        return HFR_OK;
    const HfrGenParamInfo *pi = find_param(info, s->name);
    if (!pi)
        return strict || s->pattern[0] ? unknown_param(set, info, err) : HFR_OK;
    float v = 0.0f;
    if (parse_value(set, pi, s->value, &v, err) != HFR_OK)
        return err->status;
    if (pi->index < 0)
        p->normal_scale = v;
    else
        p->param[pi->index] = v;
    *applied = 1;
    return HFR_OK;
}

static HfrStatus apply_sets(const char *const *sets, int set_count, HfrGenParams *out, int count,
                            HfrError *err)
{
    for (int k = 0; k < set_count; k++) {
        SetText s;
        if (split_set(sets[k], &s, err) != HFR_OK)
            return err->status;
        int used = 0;
        for (int q = 0; q < count; q++) {
            int applied;
            if (apply_set(sets[k], &s, &out[q], count == 1, &applied, err) != HFR_OK)
                return err->status;
            used |= applied;
        }
        if (!used)
            return hfr_error_set(err, HFR_ERR_INPUT, "gen: --set %s: %s", sets[k],
                                 s.pattern[0] ? "that pattern is not being generated"
                                              : "no pattern has this parameter (see hfr gen --list)");
    }
    return HFR_OK;
}

HfrStatus hfr_gen_patterns_resolve(const char *pattern, int size, hfr_uint seed,
                                   const char *const *sets, int set_count,
                                   HfrGenParams out[HFR_PATTERN_COUNT], int *count, HfrError *err)
{
    *count = 0;
    if (size < HFR_GEN_MIN_SIZE || size > HFR_GEN_MAX_SIZE)
        return hfr_error_set(err, HFR_ERR_INPUT, "gen: --size %d: must be in [%d, %d]", size,
                             HFR_GEN_MIN_SIZE, HFR_GEN_MAX_SIZE);
    int all = strcmp(pattern, "all") == 0;
    const HfrGenPatternInfo *one = all ? NULL : hfr_gen_patterns_find(pattern);
    if (!all && !one)
        return hfr_error_set(err, HFR_ERR_INPUT, "gen: unknown pattern %s (see hfr gen --list)", pattern);
    int n = all ? HFR_PATTERN_COUNT : 1;
    for (int q = 0; q < n; q++)
        hfr_gen_patterns_defaults(all ? q : one->id, size, seed, &out[q]);
    if (apply_sets(sets, set_count, out, n, err) != HFR_OK)
        return err->status;
    for (int q = 0; q < n; q++)
        if (hfr_gen_patterns_check(&out[q], err) != HFR_OK)
            return err->status;
    *count = n;
    return HFR_OK;
}

/* ---- cross-parameter checks ---- */

static HfrStatus check_bricks(const HfrGenParams *p, HfrError *err)
{
    int rows = (int)p->param[HFR_BRICKS_ROWS];
    if (rows % 2)
        return hfr_error_set(err, HFR_ERR_INPUT,
                             "gen: bricks: rows=%d must be even (odd rows shift by half a brick, so only an even count tiles)",
                             rows);
    return HFR_OK;
}

/* Cells of floor(i count / n) are floor(n / count) or one more texels wide. */
static HfrStatus check_tiles(const HfrGenParams *p, HfrError *err)
{
    int count = (int)p->param[HFR_TILES_COUNT], gw = (int)p->param[HFR_TILES_GROUT_WIDTH];
    int cell = p->size / count;
    if (gw >= cell)
        return hfr_error_set(err, HFR_ERR_INPUT,
                             "gen: tiles: grout_width=%d must be below the tile size (%d texels: size %d / count %d)",
                             gw, cell, p->size, count);
    return HFR_OK;
}

static HfrStatus check_sine(const HfrGenParams *p, HfrError *err)
{
    float au = p->param[HFR_SINE_AMP_U], av = p->param[HFR_SINE_AMP_V];
    if (au + av > 1.0f)
        return hfr_error_set(err, HFR_ERR_INPUT,
                             "gen: sine: amp_u + amp_v = %g must be at most 1 (heights stay in [0, 1])",
                             (double)(au + av));
    int fu = (int)p->param[HFR_SINE_FREQ_U], fv = (int)p->param[HFR_SINE_FREQ_V];
    if (2 * fu >= p->size || 2 * fv >= p->size)
        return hfr_error_set(err, HFR_ERR_INPUT,
                             "gen: sine: freq_u=%d, freq_v=%d must be below size / 2 = %d (Nyquist)", fu,
                             fv, p->size / 2);
    return HFR_OK;
}

/* The checker tiles only with an even count (squares alternate across the seam too), and the
 * waves need two texels a period. */
static HfrStatus check_ledges(const HfrGenParams *p, HfrError *err)
{
    int count = (int)p->param[HFR_LEDGES_COUNT], freq = (int)p->param[HFR_LEDGES_FREQ];
    if (count % 2)
        return hfr_error_set(err, HFR_ERR_INPUT,
                             "gen: ledges: count=%d must be even (the checker alternates across the seam)", count);
    if (count > p->size)
        return hfr_error_set(err, HFR_ERR_INPUT, "gen: ledges: count=%d must be at most size %d", count, p->size);
    if (2 * freq >= p->size)
        return hfr_error_set(err, HFR_ERR_INPUT, "gen: ledges: freq=%d must be below size / 2 = %d (Nyquist)",
                             freq, p->size / 2);
    return HFR_OK;
}

/* A needle spans 2 ceil(radius) - 1 texels and keeps its cell's first texel as ground. */
static HfrStatus check_spikes(const HfrGenParams *p, HfrError *err)
{
    int count = (int)p->param[HFR_SPIKES_COUNT];
    float radius = p->param[HFR_SPIKES_RADIUS];
    int need = 2 * (int)ceilf(radius), cell = p->size / count;
    if (cell < need)
        return hfr_error_set(err, HFR_ERR_INPUT,
                             "gen: spikes: radius=%g needs cells of %d texels, count=%d at size %d gives %d",
                             (double)radius, need, count, p->size, cell);
    if (!(p->param[HFR_SPIKES_GROUND] < p->param[HFR_SPIKES_HEIGHT]))
        return hfr_error_set(err, HFR_ERR_INPUT, "gen: spikes: ground=%g must be below height=%g",
                             (double)p->param[HFR_SPIKES_GROUND], (double)p->param[HFR_SPIKES_HEIGHT]);
    return HFR_OK;
}

HfrStatus hfr_gen_patterns_check(const HfrGenParams *p, HfrError *err)
{
    switch (p->pattern) {
    case HFR_PATTERN_BRICKS: return check_bricks(p, err);
    case HFR_PATTERN_TILES: return check_tiles(p, err);
    case HFR_PATTERN_SINE: return check_sine(p, err);
    case HFR_PATTERN_SPIKES: return check_spikes(p, err);
    case HFR_PATTERN_LEDGES: return check_ledges(p, err);
    default: return HFR_OK;
    }
}

/* ---- text ---- */

void hfr_gen_patterns_describe(const HfrGenParams *p, char *buf, size_t size)
{
    const HfrGenPatternInfo *info = hfr_gen_patterns_get(p->pattern);
    int len = snprintf(buf, size, "%s size=%d seed=%u normal_scale=%.7g", info->name, p->size,
                       (unsigned)p->seed, (double)p->normal_scale);
    for (int k = 0; k < info->param_count && len > 0 && (size_t)len < size; k++)
        len += snprintf(buf + len, size - (size_t)len, " %s=%.7g", info->params[k].name,
                        (double)p->param[info->params[k].index]);
}

static void list_param(FILE *out, const HfrGenParamInfo *pi)
{
    char def[96];
    snprintf(def, sizeof def, "%s=%g", pi->name, (double)pi->def);
    fprintf(out, "    %-20s %s [%g, %g]%s\n", def, pi->doc, (double)pi->min, (double)pi->max,
            pi->integer ? ", integer" : "");
}

void hfr_gen_patterns_list(FILE *out)
{
    fprintf(out, "patterns (hfr gen PATTERN|all; --set name=value or pattern.name=value):\n");
    for (int q = 0; q < HFR_PATTERN_COUNT; q++) {
        fprintf(out, "  %-9s %s\n", patterns[q].name, patterns[q].description);
        for (int k = 0; k < patterns[q].param_count; k++)
            list_param(out, &patterns[q].params[k]);
    }
    fprintf(out, "every pattern:\n");
    list_param(out, &normal_scale_param);
}
