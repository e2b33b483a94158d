#include "scene/technique_params.h"

#include <stdio.h>
#include <string.h>

/* The parameters that belong to one kind of technique; the others (shadows, reference plane...)
 * apply to every technique that has a relief to shade. The trait is what makes a technique
 * read the field: a new technique gets the right warnings from its row alone. */
static const HfrTechniqueParam params[] = {
    {"steps", "--steps", HFR_TRAIT_SEARCHES},
    {"refine", "--refine", HFR_TRAIT_SEARCHES},
    {"tess_level", "--tess-level", HFR_TRAIT_RASTERIZED},
    {"tess_pixels", "--tess-pixels", HFR_TRAIT_RASTERIZED},
    {"tess_memory", "--tess-memory", HFR_TRAIT_RASTERIZED},
};
#define PARAM_COUNT (sizeof params / sizeof params[0])

const HfrTechniqueParam *hfr_technique_param_by_field(const char *field, size_t len)
{
    for (size_t i = 0; i < PARAM_COUNT; i++)
        if (strlen(params[i].field) == len && strncmp(params[i].field, field, len) == 0)
            return &params[i];
    return NULL;
}

const HfrTechniqueParam *hfr_technique_param_by_flag(const char *flag)
{
    for (size_t i = 0; i < PARAM_COUNT; i++)
        if (strcmp(params[i].flag, flag) == 0)
            return &params[i];
    return NULL;
}

int hfr_technique_param_used(const HfrTechniqueParam *p, HfrTechniqueId id)
{
    return hfr_technique_has(id, p->trait);
}

void hfr_technique_param_users(const HfrTechniqueParam *p, char *out, size_t size)
{
    size_t used = 0;
    if (size)
        out[0] = '\0';
    for (int id = 0; id < HFR_TECHNIQUE_COUNT && used < size; id++)
        if (hfr_technique_param_used(p, (HfrTechniqueId)id)) {
            int n = snprintf(out + used, size - used, "%s%s", used ? ", " : "",
                             hfr_scene_technique_name((HfrTechniqueId)id));
            used += n > 0 ? (size_t)n : 0;
        }
}
