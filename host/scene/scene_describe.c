/* The resolved technique parameters in words: printed with --verbose, stored in the EXR. */
#include <stdio.h>

#include "scene/scene.h"

static const char *refine_name(HfrRefineKind k)
{
    return k == HFR_REFINE_SECANT ? "secant" : k == HFR_REFINE_BINARY ? "binary" : "none";
}

static const char *shadow_name(HfrShadowMode m)
{
    return m == HFR_SHADOWS_HARD ? "hard" : m == HFR_SHADOWS_SOFT ? "soft" : "off";
}

void hfr_scene_describe_technique(const HfrSceneTechnique *t, char *out, size_t size)
{
    char refine[32];
    if (t->refine_kind == HFR_REFINE_NONE)
        snprintf(refine, sizeof refine, "none");
    else
        snprintf(refine, sizeof refine, "%s:%d", refine_name(t->refine_kind), t->refine_steps);
    snprintf(out, size,
             "technique=%s steps=%d:%d refine=%s shadows=%s shadow_steps=%d shadow_softness=%g "
             "silhouettes=%s reference_plane=%g parallax_min_cos=%g tess_level=%d tess_pixels=%g "
             "tess_memory=%d",
             t->name, t->min_steps, t->max_steps, refine, shadow_name(t->shadows), t->shadow_steps,
             (double)t->shadow_softness, t->silhouettes ? "on" : "off", (double)t->reference_plane,
             (double)t->parallax_min_cos, t->tess_level, (double)t->tess_pixels, t->tess_memory_mib);
}
