#include "scene/scene_warnings.h"

#include <stdio.h>
#include <string.h>

#include "scene/scene_override.h"
#include "scene/technique_params.h"

static const char *refine_kind_name(HfrRefineKind k)
{
    return k == HFR_REFINE_SECANT ? "secant" : (k == HFR_REFINE_BINARY ? "binary" : "none");
}

static void refine_text(HfrRefineKind kind, int steps, char *out, size_t size)
{
    if (kind == HFR_REFINE_NONE)
        snprintf(out, size, "none");
    else
        snprintf(out, size, "%s:%d", refine_kind_name(kind), steps);
}

/* The technique whose preset refinement is of this kind ("pom" for secant), or NULL. */
static const char *preset_of_kind(HfrRefineKind kind)
{
    for (int id = 0; id < HFR_TECHNIQUE_COUNT; id++) {
        HfrRefineKind k;
        int steps;
        hfr_scene_technique_refine_preset((HfrTechniqueId)id, &k, &steps);
        if (k == kind && hfr_technique_has(id, HFR_TRAIT_SEARCHES))
            return hfr_scene_technique_name((HfrTechniqueId)id);
    }
    return NULL;
}

/* steep, pom and relief are presets of one search: a refinement of another kind than the
 * preset's is honoured (the image is what the parameters say), but said, because the
 * technique's name no longer describes the search (decisions.md, "No silent substitution"). */
static void warn_refine_override(const HfrSceneTechnique *t, HfrSceneWarn warn, void *user)
{
    HfrRefineKind preset;
    int preset_steps;
    hfr_scene_technique_refine_preset(t->id, &preset, &preset_steps);
    if (t->refine_kind == preset)
        return;
    char given[32], own[32], line[512];
    refine_text(t->refine_kind, t->refine_steps, given, sizeof given);
    refine_text(preset, preset_steps, own, sizeof own);
    const char *same = preset_of_kind(t->refine_kind);
    int n = snprintf(line, sizeof line, "--refine %s overrides %s's own refinement (%s)", given,
                     t->name, own);
    if (same && n > 0 && (size_t)n < sizeof line)
        snprintf(line + n, sizeof line - (size_t)n, ": this is %s's search, recorded as %s with "
                 "refine %s", same, t->name, given);
    warn(user, line);
}

/* The field under "technique." that an assignment sets, or NULL with *len 0. */
static const char *technique_field(const char *assignment, size_t *len)
{
    const char *key;
    size_t n = hfr_scene_override_key(assignment, &key);
    static const char prefix[] = "technique.";
    *len = 0;
    if (n <= sizeof prefix - 1 || strncmp(key, prefix, sizeof prefix - 1) != 0)
        return NULL;
    *len = n - (sizeof prefix - 1);
    return key + sizeof prefix - 1;
}

void hfr_scene_override_warnings(const HfrScene *scene, const char *const *sets, int count,
                                 HfrSceneWarn warn, void *user)
{
    const HfrSceneTechnique *t = &scene->technique;
    int refine_said = 0; /* --refine and --set technique.refine both given: one line */
    for (int i = 0; i < count; i++) {
        size_t len;
        const char *field = technique_field(sets[i], &len);
        const HfrTechniqueParam *p = field ? hfr_technique_param_by_field(field, len) : NULL;
        if (!p)
            continue;
        if (!hfr_technique_param_used(p, t->id)) {
            char users[128], line[512];
            hfr_technique_param_users(p, users, sizeof users);
            snprintf(line, sizeof line, "%s has no effect on %s (it applies to %s only)", p->flag,
                     t->name, users);
            warn(user, line);
        } else if (strcmp(p->field, "refine") == 0 && !refine_said++) {
            warn_refine_override(t, warn, user);
        }
    }
}
