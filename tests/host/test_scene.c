/* Scene loader tests: every field and default of the good scenes, path resolution, --set
 * overrides, and each class of bad input (driven by tests/data/scenes/bad/cases.tsv). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene/scene.h"
#include "test_util.h"

static char data_dir[2048];
static HfrScene scene; /* large: keep it off the stack */

static const char *data_path(const char *rel, char *buf, size_t n)
{
    snprintf(buf, n, "%s/scenes/%s", data_dir, rel);
    return buf;
}

static HfrStatus load(const char *rel, const char *const *overrides, int count, HfrError *err)
{
    char path[4096];
    hfr_error_clear(err);
    return hfr_scene_load(data_path(rel, path, sizeof path), overrides, count, &scene, err);
}

#define CHECK_VEC3(v, x, y, z)       \
    do {                             \
        CHECK_NEAR((v)[0], x, 1e-6); \
        CHECK_NEAR((v)[1], y, 1e-6); \
        CHECK_NEAR((v)[2], z, 1e-6); \
    } while (0)

/* Checks the load failed as bad input, on one line, naming the file and the problem. */
static void check_input_error(HfrStatus st, const HfrError *err, const char *file,
                              const char *expect)
{
    CHECK(st == HFR_ERR_INPUT);
    CHECK(err->status == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err->message, file);
    CHECK_STR_CONTAINS(err->message, expect);
    CHECK(strchr(err->message, '\n') == NULL);
}

static void test_full_scene(void)
{
    HfrError err;
    CHECK(load("good/full.json", NULL, 0, &err) == HFR_OK);
    CHECK_STR_CONTAINS(scene.path, "good/full.json");
    CHECK_VEC3(scene.camera.position, 0, 3, 4);
    CHECK_VEC3(scene.camera.look_at, 0, 0, 0.5);
    CHECK_VEC3(scene.camera.up, 0, 0, 1);
    CHECK_NEAR(scene.camera.fov_y_deg, 60, 0);
    CHECK(scene.camera.width == 320 && scene.camera.height == 200);
    CHECK_NEAR(scene.surface.size[0], 4, 0);
    CHECK_NEAR(scene.surface.size[1], 3, 0);
    CHECK_VEC3(scene.surface.center, 0.5, -1, 2);
    CHECK_VEC3(scene.surface.normal, 0, 1, 0);  /* normalised */
    CHECK_VEC3(scene.surface.tangent, 1, 0, 0); /* (1,1,0) made orthogonal to the normal */
    CHECK_NEAR(scene.surface.uv_tiling[0], 2, 0);
    CHECK_NEAR(scene.surface.uv_tiling[1], 3, 0);
    CHECK(scene.surface.address == HFR_ADDRESS_CLAMP_MODE);
    CHECK(scene.material.convention == HFR_CONVENTION_DEPTH);
    CHECK_NEAR(scene.material.depth_scale, 0.25, 0);
    CHECK_NEAR(scene.material.specular, 0.5, 0);
    CHECK_NEAR(scene.material.shininess, 64, 0);
    CHECK(scene.light.type == HFR_LIGHT_POINT_TYPE);
    CHECK_VEC3(scene.light.position, 1, 5, 2);
    CHECK_VEC3(scene.light.color, 1, 0.9, 0.8);
    CHECK_NEAR(scene.light.intensity, 3, 0);
    CHECK_NEAR(scene.light.ambient, 0.05, 1e-7);
    CHECK(scene.technique.id == HFR_TECHNIQUE_NORMAL);
    CHECK(strcmp(scene.technique.name, "normal") == 0);
    CHECK_VEC3(scene.background, 0.1, 0.2, 0.3);
}

/* Paths resolve against the scene file's folder, not the working directory. */
static void test_relative_paths(void)
{
    HfrError err;
    char want[4096];
    CHECK(load("good/full.json", NULL, 0, &err) == HFR_OK);
    CHECK(strcmp(scene.material.albedo_map,
                 data_path("good/textures/albedo.png", want, sizeof want)) == 0);
    CHECK(strcmp(scene.material.height_map,
                 data_path("good/textures/height.png", want, sizeof want)) == 0);
    CHECK(strcmp(scene.material.normal_map,
                 data_path("good/textures/normal.png", want, sizeof want)) == 0);
    CHECK(strcmp(scene.output.png, data_path("good/out/full.png", want, sizeof want)) == 0);
    CHECK(strcmp(scene.output.exr, data_path("good/out/full.exr", want, sizeof want)) == 0);

    /* An absolute path is kept as it is. */
    char set[4200];
    snprintf(set, sizeof set, "material.height_map=%s",
             data_path("bad/textures/tiny.png", want, sizeof want));
    const char *overrides[] = {set};
    CHECK(load("good/minimal.json", overrides, 1, &err) == HFR_OK);
    CHECK(strcmp(scene.material.height_map, want) == 0);
}

static void test_defaults(void)
{
    HfrError err;
    CHECK(load("good/minimal.json", NULL, 0, &err) == HFR_OK);
    CHECK_VEC3(scene.camera.up, 0, 1, 0);
    CHECK_NEAR(scene.camera.fov_y_deg, 45, 0);
    CHECK(scene.camera.width == 640 && scene.camera.height == 480);
    CHECK_NEAR(scene.surface.size[0], 2, 0);
    CHECK_NEAR(scene.surface.size[1], 2, 0);
    CHECK_VEC3(scene.surface.center, 0, 0, 0);
    CHECK_VEC3(scene.surface.normal, 0, 1, 0);
    CHECK_VEC3(scene.surface.tangent, 1, 0, 0);
    CHECK_NEAR(scene.surface.uv_tiling[0], 1, 0);
    CHECK_NEAR(scene.surface.uv_tiling[1], 1, 0);
    CHECK(scene.surface.address == HFR_ADDRESS_WRAP_MODE);
    CHECK(scene.material.albedo_map[0] == '\0');
    CHECK_VEC3(scene.material.albedo_color, 0.8, 0.8, 0.8);
    CHECK(scene.material.height_map[0] == '\0' && scene.material.normal_map[0] == '\0');
    CHECK_NEAR(scene.material.depth_scale, 0.1, 1e-7);
    CHECK(scene.material.convention == HFR_CONVENTION_HEIGHT);
    CHECK_NEAR(scene.material.specular, 0.2, 1e-7);
    CHECK_NEAR(scene.material.shininess, 32, 0);
    CHECK(scene.light.type == HFR_LIGHT_DIRECTIONAL_TYPE);
    double l = sqrt(0.25 + 1 + 0.09); /* the default direction, normalised */
    CHECK_VEC3(scene.light.direction, -0.5 / l, -1 / l, -0.3 / l);
    CHECK_VEC3(scene.light.color, 1, 1, 1);
    CHECK_NEAR(scene.light.intensity, 1, 0);
    CHECK_NEAR(scene.light.ambient, 0.1, 1e-7);
    CHECK(scene.technique.id == HFR_TECHNIQUE_FLAT);
    CHECK(strcmp(scene.technique.name, "flat") == 0);
    CHECK(scene.output.png[0] == '\0' && scene.output.exr[0] == '\0');
    CHECK_VEC3(scene.background, 0, 0, 0);
}

static void test_colour_albedo(void)
{
    HfrError err;
    CHECK(load("good/colour_albedo.json", NULL, 0, &err) == HFR_OK);
    CHECK(scene.material.albedo_map[0] == '\0');
    CHECK_VEC3(scene.material.albedo_color, 0.5, 0.25, 0);
    CHECK_VEC3(scene.light.direction, 0, -1, 0);
    CHECK(scene.technique.id == HFR_TECHNIQUE_FLAT);
}

static void test_overrides(void)
{
    HfrError err;
    const char *overrides[] = {
        "camera.fov_y=60",               /* number */
        "camera.up=[0, 0, -1]",          /* array */
        "surface.address=clamp",         /* raw string */
        "material.convention=\"depth\"", /* quoted string */
        "technique=normal",
        "light.type=point", /* new nested object */
        "light.position=[1,2,3]",
        " output.png = a/b.png", /* blanks around the key are ignored */
        "material.albedo=textures/albedo.png",
        "material.albedo=null", /* later wins; null restores the default */
    };
    CHECK(load("good/minimal.json", overrides, 10, &err) == HFR_OK);
    CHECK_NEAR(scene.camera.fov_y_deg, 60, 0);
    CHECK_VEC3(scene.camera.up, 0, 0, -1);
    CHECK(scene.surface.address == HFR_ADDRESS_CLAMP_MODE);
    CHECK(scene.material.convention == HFR_CONVENTION_DEPTH);
    CHECK(scene.technique.id == HFR_TECHNIQUE_NORMAL);
    CHECK(scene.light.type == HFR_LIGHT_POINT_TYPE);
    CHECK_VEC3(scene.light.position, 1, 2, 3);
    char want[4096];
    CHECK(strcmp(scene.output.png, data_path("good/a/b.png", want, sizeof want)) == 0);
    CHECK(scene.material.albedo_map[0] == '\0');

    const char *tex[] = {"material.albedo=textures/albedo.png", "technique.name=flat"};
    CHECK(load("good/full.json", tex, 2, &err) == HFR_OK);
    CHECK(strcmp(scene.material.albedo_map,
                 data_path("good/textures/albedo.png", want, sizeof want)) == 0);
    CHECK(scene.technique.id == HFR_TECHNIQUE_FLAT);
}

static void check_bad_override(const char *assignment, const char *expect)
{
    HfrError err;
    const char *overrides[] = {"camera.fov_y=50", assignment};
    HfrStatus st = load("good/minimal.json", overrides, 2, &err);
    CHECK(st == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, expect);
}

static void test_malformed_overrides(void)
{
    check_bad_override("camera.width", "--set camera.width: missing '='");
    check_bad_override("=5", "--set =5: empty key");
    check_bad_override(
        "camera.position.x=5",
        "--set camera.position.x=5: path goes through \"position\", which is an array");
    check_bad_override("camera.fov_y.deg=5", "which is a number, not an object");
    check_bad_override("camera..x=1", "--set camera..x=1: empty path segment");
    check_bad_override("camera.=1", "empty path segment");
}

/* Overridden values are validated like file values, and the message says where they came from. */
static void test_override_validation(void)
{
    const char *file = "good/minimal.json";
    check_bad_override("camera.width=0",
                       "camera.width: must be an integer in [1, 16384], got 0 (from the command line)");
    check_bad_override("camera.fov_y=1e999",
                       "camera.fov_y: must be a finite number in [0.01, 179.99], got inf (from the command line)");
    check_bad_override("camera.fov_y=nan",
                       "camera.fov_y: expected a number, got a string (from the command line)");
    check_bad_override("camra.width=5",
                       "camra: unknown key (did you mean \"camera\"?) (from the command line)");
    check_bad_override("camera.up=[0,1]",
                       "camera.up: expected an array of 3 numbers, got 2 elements (from the command line)");
    check_bad_override("camera.up=[0,\"a\",0]",
                       "camera.up[1]: expected a number, got a string (from the command line)");
    check_bad_override("material.height_map=nope.png",
                       "material.height_map: cannot read \"nope.png\"");
    check_bad_override("technique=flatt",
                       "technique: unknown technique \"flatt\" (did you mean \"flat\"?)");
    check_bad_override("camera=null", "camera: expected an object, got null (from the command line)");
    HfrError err;
    const char *ok[] = {"camera.width=100"};
    CHECK(load(file, ok, 1, &err) == HFR_OK);
    CHECK(scene.camera.width == 100);
}

/* Exact messages for a few cases, so the full "<file>: <field>: <problem>" shape is pinned. */
static void test_exact_messages(void)
{
    HfrError err;
    char path[4096], want[4608];
    data_path("bad/malformed_json.json", path, sizeof path);
    CHECK(load("bad/malformed_json.json", NULL, 0, &err) == HFR_ERR_INPUT);
    snprintf(want, sizeof want, "%s: line 3 column 30: malformed JSON", path);
    CHECK(strcmp(err.message, want) == 0);

    data_path("bad/unknown_key.json", path, sizeof path);
    CHECK(load("bad/unknown_key.json", NULL, 0, &err) == HFR_ERR_INPUT);
    snprintf(want, sizeof want, "%s: camra: unknown key (did you mean \"camera\"?)", path);
    CHECK(strcmp(err.message, want) == 0);

    data_path("bad/width_zero.json", path, sizeof path);
    CHECK(load("bad/width_zero.json", NULL, 0, &err) == HFR_ERR_INPUT);
    snprintf(want, sizeof want, "%s: camera.width: must be an integer in [1, 16384], got 0", path);
    CHECK(strcmp(err.message, want) == 0);

    /* A key far from every known one lists the choices instead of guessing. */
    const char *far[] = {"camera.zzzzzzzz=1"};
    CHECK(load("good/minimal.json", far, 1, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "camera.zzzzzzzz: unknown key (expected one of \"position\"");
}

static void test_unreadable_scene(void)
{
    HfrError err;
    CHECK(load("no_such_scene.json", NULL, 0, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message,
                       "no_such_scene.json: cannot read scene: No such file or directory");
    CHECK(load("bad/scene_is_dir.json", NULL, 0, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "bad/scene_is_dir.json: cannot read scene: is a directory");
}

/* Embedded newlines in keys must not break the one-line message rule. */
static void test_one_line_messages(void)
{
    HfrError err;
    const char *overrides[] = {"camera.a\nb=1"};
    CHECK(load("good/minimal.json", overrides, 1, &err) == HFR_ERR_INPUT);
    CHECK(strchr(err.message, '\n') == NULL);
}

/* Every bad scene listed in cases.tsv fails as bad input with its expected message. */
static void test_bad_cases(void)
{
    char tsv[4096], line[1024];
    FILE *f = fopen(data_path("bad/cases.tsv", tsv, sizeof tsv), "r");
    CHECK(f != NULL);
    int cases = 0;
    while (f && fgets(line, sizeof line, f)) {
        line[strcspn(line, "\r\n")] = '\0';
        char *tab = strchr(line, '\t');
        if (!tab)
            continue;
        *tab = '\0';
        char rel[1100];
        snprintf(rel, sizeof rel, "bad/%s", line);
        HfrError err;
        HfrStatus st = load(rel, NULL, 0, &err);
        if (st != HFR_ERR_INPUT || !strstr(err.message, tab + 1))
            fprintf(stderr, "case %s: status %d, message: %s\n", line, (int)st, err.message);
        check_input_error(st, &err, rel, tab + 1);
        cases++;
    }
    if (f)
        fclose(f);
    CHECK(cases >= 20);
}

static void test_technique_lookup(void)
{
    CHECK(hfr_scene_technique_find("flat") == HFR_TECHNIQUE_FLAT);
    CHECK(hfr_scene_technique_find("normal") == HFR_TECHNIQUE_NORMAL);
    CHECK(hfr_scene_technique_find("Normal") == HFR_TECHNIQUE_COUNT);
    CHECK(hfr_scene_technique_find(NULL) == HFR_TECHNIQUE_COUNT);
    CHECK(strcmp(hfr_scene_technique_name(HFR_TECHNIQUE_FLAT), "flat") == 0);
    CHECK(strcmp(hfr_scene_technique_name(HFR_TECHNIQUE_NORMAL), "normal") == 0);
    CHECK(strcmp(hfr_scene_technique_name(HFR_TECHNIQUE_COUNT), "unknown") == 0);
}

int main(void)
{
    const char *data = getenv("HFR_TEST_DATA");
    if (!data) {
        fprintf(stderr, "HFR_TEST_DATA is not set\n");
        return 1;
    }
    snprintf(data_dir, sizeof data_dir, "%s", data);
    test_full_scene();
    test_relative_paths();
    test_defaults();
    test_colour_albedo();
    test_overrides();
    test_malformed_overrides();
    test_override_validation();
    test_exact_messages();
    test_unreadable_scene();
    test_one_line_messages();
    test_bad_cases();
    test_technique_lookup();
    return test_report("test_scene");
}
