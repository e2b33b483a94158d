/* The technique block of scenes: presets, parameters, shorthands through --set, bad values. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <unistd.h>

#include "scene/scene.h"
#include "test_util.h"

static char path[1024];

static HfrStatus load(const char *technique_json, const char *const *sets, int n, HfrScene *s,
                      HfrError *err)
{
    FILE *f = fopen(path, "w");
    fprintf(f, "{\"camera\": {\"position\": [0, 1, 2], \"look_at\": [0, 0, 0]}, \"technique\": %s}\n",
            technique_json);
    fclose(f);
    hfr_error_clear(err);
    return hfr_scene_load(path, sets, n, s, err);
}

static HfrScene scene;

static void test_presets(void)
{
    HfrError err;
    CHECK(load("\"pom\"", NULL, 0, &scene, &err) == HFR_OK);
    CHECK(scene.technique.id == HFR_TECHNIQUE_POM);
    CHECK(scene.technique.refine_kind == HFR_REFINE_SECANT && scene.technique.refine_steps == 1);
    CHECK(scene.technique.min_steps == 8 && scene.technique.max_steps == 32);
    CHECK(scene.technique.shadows == HFR_SHADOWS_HARD);
    CHECK(scene.technique.reference_plane == 1.0f && !scene.technique.silhouettes);
    CHECK(load("\"relief\"", NULL, 0, &scene, &err) == HFR_OK);
    CHECK(scene.technique.refine_kind == HFR_REFINE_BINARY && scene.technique.refine_steps == 6);
    CHECK(load("\"steep\"", NULL, 0, &scene, &err) == HFR_OK);
    CHECK(scene.technique.refine_kind == HFR_REFINE_NONE);
    CHECK(load("\"parallax-limited\"", NULL, 0, &scene, &err) == HFR_OK);
    CHECK(scene.technique.id == HFR_TECHNIQUE_PARALLAX_LIMITED && scene.technique.shadows == HFR_SHADOWS_OFF);
    CHECK(load("\"exact\"", NULL, 0, &scene, &err) == HFR_OK);
    CHECK(scene.technique.shadows == HFR_SHADOWS_HARD);
}

static void test_parameters(void)
{
    HfrError err;
    CHECK(load("{\"name\": \"relief\", \"steps\": [4, 64], \"refine\": \"secant:3\", \"shadows\": \"soft\","
               " \"silhouettes\": true, \"reference_plane\": 0.5, \"shadow_steps\": 40}",
               NULL, 0, &scene, &err) == HFR_OK);
    CHECK(scene.technique.min_steps == 4 && scene.technique.max_steps == 64);
    CHECK(scene.technique.refine_kind == HFR_REFINE_SECANT && scene.technique.refine_steps == 3);
    CHECK(scene.technique.shadows == HFR_SHADOWS_SOFT && scene.technique.silhouettes == 1);
    CHECK(scene.technique.reference_plane == 0.5f && scene.technique.shadow_steps == 40);
    CHECK(load("{\"name\": \"pom\", \"steps\": 16, \"refine\": \"binary\"}", NULL, 0, &scene, &err) == HFR_OK);
    CHECK(scene.technique.min_steps == 16 && scene.technique.max_steps == 16);
    CHECK(scene.technique.refine_kind == HFR_REFINE_BINARY && scene.technique.refine_steps == 6);
    char desc[512];
    hfr_scene_describe_technique(&scene.technique, desc, sizeof desc);
    CHECK_STR_CONTAINS(desc, "technique=pom steps=16:16 refine=binary:6 shadows=hard");
}

/* --technique sets technique.name: the scene's other parameters stay. */
static void test_overrides(void)
{
    HfrError err;
    const char *sets[] = {"technique.name=\"relief\"", "technique.steps=[2, 9]", "technique.refine=\"binary:3\""};
    CHECK(load("{\"name\": \"pom\", \"shadows\": \"soft\"}", sets, 3, &scene, &err) == HFR_OK);
    CHECK(scene.technique.id == HFR_TECHNIQUE_RELIEF && scene.technique.shadows == HFR_SHADOWS_SOFT);
    CHECK(scene.technique.min_steps == 2 && scene.technique.max_steps == 9);
    CHECK(scene.technique.refine_steps == 3);
    CHECK(load("\"steep\"", sets, 1, &scene, &err) == HFR_OK); /* a bare name in the file */
    CHECK(scene.technique.id == HFR_TECHNIQUE_RELIEF && scene.technique.refine_kind == HFR_REFINE_BINARY);
}

static void expect_error(const char *technique, const char *field, const char *problem)
{
    HfrError err;
    CHECK(load(technique, NULL, 0, &scene, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, path);
    CHECK_STR_CONTAINS(err.message, field);
    CHECK_STR_CONTAINS(err.message, problem);
    CHECK(strchr(err.message, '\n') == NULL);
}

static void test_bad_values(void)
{
    expect_error("{\"name\": \"pom\", \"steps\": 0}", "technique.steps", "[1, 1024]");
    expect_error("{\"name\": \"pom\", \"steps\": 5000}", "technique.steps", "[1, 1024]");
    expect_error("{\"name\": \"pom\", \"steps\": [32, 8]}", "technique.steps", "min 32 is above max 8");
    expect_error("{\"name\": \"pom\", \"steps\": [8, 1e999]}", "technique.steps[1]", "finite");
    expect_error("{\"name\": \"pom\", \"refine\": \"newton:2\"}", "technique.refine", "newton:2");
    expect_error("{\"name\": \"pom\", \"refine\": \"secant:0\"}", "technique.refine", "[1, 32]");
    expect_error("{\"name\": \"pom\", \"refine\": \"secant:x\"}", "technique.refine", "[1, 32]");
    expect_error("{\"name\": \"pom\", \"refine\": \"none:2\"}", "technique.refine", "none");
    expect_error("{\"name\": \"pom\", \"shadows\": \"medium\"}", "technique.shadows", "\"medium\"");
    expect_error("{\"name\": \"pom\", \"silhouettes\": \"yes\"}", "technique.silhouettes", "true or false");
    expect_error("{\"name\": \"pom\", \"reference_plane\": 1.5}", "technique.reference_plane", "1.5");
    expect_error("{\"name\": \"pom\", \"stepz\": 3}", "technique.stepz", "did you mean \"steps\"");
    expect_error("{\"steps\": 3}", "technique.name", "required");
}

int main(void)
{
    const char *tmp = getenv("HFR_TEST_TMP");
    snprintf(path, sizeof path, "%s/technique-%d.json", tmp ? tmp : "/tmp", (int)getpid());
    test_presets();
    test_parameters();
    test_overrides();
    test_bad_values();
    remove(path);
    return test_report("test_scene_technique");
}
