#include "study/compare_applies.h"

#include <stdio.h>

#include "scene/technique_params.h"

static int any_uses(const HfrCompareArgs *a, const HfrTechniqueParam *p)
{
    for (int i = 0; i < a->technique_count; i++)
        if (hfr_technique_param_used(p, a->techniques[i]))
            return 1;
    return 0;
}

static void listed(const HfrCompareArgs *a, char *out, size_t size)
{
    size_t used = 0;
    out[0] = '\0';
    for (int i = 0; i < a->technique_count && used < size; i++) {
        int n = snprintf(out + used, size - used, "%s%s", i ? "," : "",
                         hfr_scene_technique_name(a->techniques[i]));
        used += n > 0 ? (size_t)n : 0;
    }
}

static HfrStatus check(const HfrCompareArgs *a, const char *flag, int given, HfrError *err)
{
    const HfrTechniqueParam *p = hfr_technique_param_by_flag(flag);
    if (!given || !p || any_uses(a, p))
        return HFR_OK;
    char users[128], techniques[512];
    hfr_technique_param_users(p, users, sizeof users);
    listed(a, techniques, sizeof techniques);
    return hfr_error_set(err, HFR_ERR_INPUT,
                         "compare: %s has no effect on --techniques %s: it applies to %s only",
                         flag, techniques, users);
}

HfrStatus hfr_compare_applies_check(const HfrCompareArgs *a, int steps_given, HfrError *err)
{
    if (check(a, "--steps", steps_given, err) || check(a, "--refine", a->refine_count, err) ||
        check(a, "--tess-level", a->tess_level_count, err) ||
        check(a, "--tess-pixels", a->tess_pixels_count, err))
        return err->status;
    return HFR_OK;
}
