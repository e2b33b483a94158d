/* The technique table (kernels/shared/hfr_technique_table.h) against the code that dispatches
 * on it, compiled as host C: every id of the table through hfr_technique_march, the dispatch
 * hfr_pixel_march runs for march.cl and the native renderer, must reach an algorithm exactly
 * when its row says it marches (a row nobody wired comes back marked HFR_HIT_NO_PATH instead of
 * running another technique's search); names round-trip; the traits are consistent. */
#include "render/height_pyramid.h"
#include "scene/scene.h"
#include "shared/hfr_technique.h"
#include "test_util.h"

enum { N = 16 };
static float texels[N * N];

/* A ray straight down a flat map at elevation 0.5, entering at uv (0.5, 0.5). */
static HfrMarchResult march(int id, const HfrHeightPyramid *pyramid)
{
    HfrHeightField hf = {texels, N, N, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT};
    HfrReliefRay ray = {0.5f, 0.5f, 0.0f, 0.0f, 1.0f, 1.0f, 1.0f, 0.0f};
    HfrTechniqueParams t = {0};
    t.id = id;
    t.min_steps = 8;
    t.max_steps = 32;
    t.refine_kind = HFR_REFINE_BINARY;
    t.refine_steps = 6;
    t.reference_plane = 1.0f;
    t.parallax_min_cos = 0.1f;
    return hfr_technique_march(&hf, pyramid->values, &pyramid->params, &ray, &t);
}

static void test_every_id_has_its_path(void)
{
    for (int i = 0; i < N * N; i++)
        texels[i] = 0.5f;
    HfrHeightPyramid pyramid;
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_height_pyramid_build(texels, N, N, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT, &pyramid,
                                   &err) == HFR_OK);
    for (int id = 0; id < HFR_TECHNIQUE_COUNT; id++) {
        HfrMarchResult r = march(id, &pyramid);
        int marches = hfr_technique_has(id, HFR_TRAIT_MARCHES);
        if (marches != (r.steps != HFR_HIT_NO_PATH))
            fprintf(stderr, "technique %s: marches %d, dispatch %s\n", hfr_scene_technique_name(id),
                    marches, r.steps == HFR_HIT_NO_PATH ? "has no path" : "ran an algorithm");
        CHECK(marches == (r.steps != HFR_HIT_NO_PATH));
        if (marches) /* every march finds the plane half way down, within a search step */
            CHECK(r.found && fabsf(r.d - 0.5f) <= 0.125f);
        else
            CHECK(!r.found);
    }
    /* past the table: no path, not the linear search a `default:` used to run */
    CHECK(march(HFR_TECHNIQUE_COUNT, &pyramid).steps == HFR_HIT_NO_PATH);
    CHECK(march(-1, &pyramid).steps == HFR_HIT_NO_PATH);
    hfr_height_pyramid_free(&pyramid);
}

static void test_names_round_trip(void)
{
    for (int id = 0; id < HFR_TECHNIQUE_COUNT; id++) {
        const char *name = hfr_scene_technique_name(id);
        CHECK(strcmp(name, "unknown") != 0);
        CHECK(hfr_scene_technique_find(name) == (HfrTechniqueId)id); /* and so no two alike */
    }
    CHECK(strcmp(hfr_scene_technique_name(HFR_TECHNIQUE_COUNT), "unknown") == 0);
}

static void test_traits_consistent(void)
{
    int marching = 0;
    for (int id = 0; id < HFR_TECHNIQUE_COUNT; id++) {
        marching += hfr_technique_has(id, HFR_TRAIT_MARCHES);
        /* hits come from exactly one place: the base point, a march or the rasterizer */
        int sources = hfr_technique_has(id, HFR_TRAIT_BASE_POINT) + hfr_technique_has(id, HFR_TRAIT_MARCHES) +
                      hfr_technique_has(id, HFR_TRAIT_RASTERIZED);
        CHECK(sources == 1);
        if (hfr_technique_has(id, HFR_TRAIT_SEARCHES))
            CHECK(hfr_technique_has(id, HFR_TRAIT_MARCHES));
        if (hfr_technique_has(id, HFR_TRAIT_EXACT_SHADOWS))
            CHECK(hfr_technique_has(id, HFR_TRAIT_NEEDS_PYRAMID));
        HfrRefineKind kind;
        int steps;
        hfr_scene_technique_refine_preset(id, &kind, &steps);
        if (kind != HFR_REFINE_NONE) /* refinement refines a search */
            CHECK(hfr_technique_has(id, HFR_TRAIT_SEARCHES));
    }
    CHECK(marching > 0);
    CHECK(hfr_technique_traits(HFR_TECHNIQUE_COUNT) == 0u);
}

int main(void)
{
    test_every_id_has_its_path();
    test_names_round_trip();
    test_traits_consistent();
    return test_report("test_technique_table");
}
