/* hfr compare's command line and plan: list parsing and its errors, the configurations a
 * sweep expands to, their keys, and the camera orbit. */
#include <stdlib.h>

#include "study/compare_plan.h"
#include "test_util.h"

static HfrCompareArgs args;

static HfrStatus parse(const char *line, HfrError *err)
{
    static char buf[4096];
    static char *argv[64];
    int argc = 0;
    snprintf(buf, sizeof buf, "%s", line);
    for (char *t = strtok(buf, " "); t && argc < 64; t = strtok(NULL, " "))
        argv[argc++] = t;
    hfr_error_clear(err);
    return hfr_compare_args_parse(argc, argv, &args, err);
}

static void expect_error(const char *line, const char *text)
{
    HfrError err;
    CHECK(parse(line, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, text);
    CHECK(!strchr(err.message, '\n'));
}

static void test_errors(void)
{
    expect_error("s.json -o d --angles 0", "--angles 0: an elevation in degrees in (0, 90]");
    expect_error("s.json -o d --angles 90.5", "(0, 90]");
    expect_error("s.json -o d --angles 30,abc", "--angles abc");
    expect_error("s.json -o d --angles nan", "--angles nan");
    expect_error("s.json -o d --steps 8,,16", "empty item");
    expect_error("s.json -o d --steps 8,", "empty item");
    expect_error("s.json -o d --steps 32:8", "--steps 32:8");
    expect_error("s.json -o d --steps 0", "--steps 0");
    expect_error("s.json -o d --steps 2000", "--steps 2000");
    expect_error("s.json -o d --refine secant:0", "--refine secant:0");
    expect_error("s.json -o d --refine bisect:2", "--refine bisect:2");
    expect_error("s.json -o d --techniques pom,bogus", "unknown technique \"bogus\"");
    expect_error("s.json -o d --maps no_such_map_xyz", "--maps no_such_map_xyz: unknown map");
    expect_error("s.json -o d --width 0", "--width 0");
    expect_error("s.json -o d --frobnicate", "unknown option --frobnicate");
    expect_error("s.json", "-o RESULTS_DIR is required");
    expect_error("-o d", "no scene file given");
    expect_error("s.json -o", "-o needs a value");
    expect_error("s.json -o d --techniques tessellation --tess-level 0",
                 "--tess-level 0: an integer in [1, 4096]");
    expect_error("s.json -o d --techniques tessellation --tess-level 5000", "--tess-level 5000");
    expect_error("s.json -o d --techniques tessellation --tess-level 16,,32", "empty item");
    expect_error("s.json -o d --techniques tessellation --tess-pixels 0",
                 "--tess-pixels 0: pixels per micro-edge");
    expect_error("s.json -o d --techniques tessellation --tess-pixels -1", "--tess-pixels -1");
    expect_error("s.json -o d --techniques tessellation --tess-pixels nan", "--tess-pixels nan");
    expect_error("s.json -o d --tess-level 16",
                 "--tess-level has no effect on --techniques parallax,parallax-limited,steep,pom,"
                 "relief: it applies to tessellation only");
    expect_error("s.json -o d --techniques pom --tess-pixels 1",
                 "--tess-pixels has no effect on --techniques pom: it applies to tessellation only");
    /* no quiet skips: a refinement or steps for techniques that do not search */
    expect_error("s.json -o d --techniques parallax --refine binary:4",
                 "compare: --refine has no effect on --techniques parallax: it applies to steep, "
                 "pom, relief only");
    expect_error("s.json -o d --techniques exact,tessellation --steps 8",
                 "--steps has no effect on --techniques exact,tessellation");
}

static void test_defaults(void)
{
    HfrError err;
    CHECK(parse("a.json b.json -o out", &err) == HFR_OK);
    CHECK(args.scene_count == 2 && args.width == 320 && args.height == 240);
    CHECK(args.technique_count == 5 && args.techniques[0] == HFR_TECHNIQUE_PARALLAX &&
          args.techniques[4] == HFR_TECHNIQUE_RELIEF);
    CHECK(args.steps_count == 4 && args.steps[3].min == 64 && args.steps[3].fixed);
    CHECK(args.refine_count == 0 && args.angle_count == 0 && args.map_count == 0);
    HfrCompareConfig c[HFR_COMPARE_MAX_CONFIGS];
    int n;
    CHECK(hfr_compare_plan_configs(&args, c, &n, &err) == HFR_OK);
    CHECK(n == 2 + 4 * 3); /* parallax, parallax-limited; steep, pom, relief x 4 steps */
    CHECK(c[2].technique == HFR_TECHNIQUE_STEEP && c[2].refine.kind == HFR_REFINE_NONE);
    CHECK(c[6].technique == HFR_TECHNIQUE_POM && c[6].refine.kind == HFR_REFINE_SECANT && c[6].refine.steps == 1);
    CHECK(c[10].technique == HFR_TECHNIQUE_RELIEF && c[10].refine.kind == HFR_REFINE_BINARY && c[10].refine.steps == 6);
}

static void test_configs(void)
{
    HfrError err;
    HfrCompareConfig c[HFR_COMPARE_MAX_CONFIGS];
    int n;
    CHECK(parse("s.json -o d --techniques pom,relief,exact,pom --steps 8,4:16 "
                "--refine secant:2,binary:3,secant:4,none,secant", &err) == HFR_OK);
    CHECK(hfr_compare_plan_configs(&args, c, &n, &err) == HFR_OK);
    /* the cross product: pom and relief each 2 steps x all 5 refinements (secant = secant:1),
     * exact; the repeated pom adds nothing */
    CHECK(n == 10 + 10 + 1);
    CHECK(c[0].technique == HFR_TECHNIQUE_POM && c[0].refine.steps == 2 && c[2].refine.steps == 4);
    CHECK(c[1].technique == HFR_TECHNIQUE_POM && c[1].refine.kind == HFR_REFINE_BINARY &&
          c[1].refine.steps == 3);
    CHECK(c[3].refine.kind == HFR_REFINE_NONE && c[4].refine.steps == 1);
    CHECK(c[5].steps.min == 4 && c[5].steps.max == 16 && !c[5].steps.fixed);
    CHECK(c[10].technique == HFR_TECHNIQUE_RELIEF && c[10].refine.kind == HFR_REFINE_SECANT &&
          c[11].refine.kind == HFR_REFINE_BINARY && c[11].refine.steps == 3);
    CHECK(c[20].technique == HFR_TECHNIQUE_EXACT && !c[20].has_steps && !c[20].has_refine);
    /* the mixed list: parallax (no steps, no refine) one row, steep x every refinement */
    HfrCompareConfig d[HFR_COMPARE_MAX_CONFIGS];
    int m;
    CHECK(parse("s.json -o d --techniques parallax,steep --steps 8 --refine none,binary:4", &err) == HFR_OK);
    CHECK(hfr_compare_plan_configs(&args, d, &m, &err) == HFR_OK);
    CHECK(m == 1 + 2 && d[0].technique == HFR_TECHNIQUE_PARALLAX && !d[0].has_refine);
    CHECK(d[2].technique == HFR_TECHNIQUE_STEEP && d[2].refine.kind == HFR_REFINE_BINARY);
    CHECK(parse("s.json -o d --techniques steep --steps 8", &err) == HFR_OK);
    CHECK(hfr_compare_plan_configs(&args, d, &m, &err) == HFR_OK);
    CHECK(m == 1 && d[0].refine.kind == HFR_REFINE_NONE); /* steep's preset */

    CHECK(parse("s.json -o d --techniques pom,relief,exact --steps 8,4:16 --refine secant:2,none",
                &err) == HFR_OK);
    CHECK(hfr_compare_plan_configs(&args, c, &n, &err) == HFR_OK);
    HfrCompareView v = {"scenes/a.json", "sine", 30.0};
    char key[HFR_COMPARE_KEY_MAX];
    hfr_compare_plan_key(&v, &c[2], 64, 48, key, sizeof key);
    CHECK(strcmp(key, "scenes/a.json|sine|30|pom|4:16|secant:2||64x48") == 0);
    hfr_compare_plan_key(&v, &c[8], 64, 48, key, sizeof key);
    CHECK(strcmp(key, "scenes/a.json|sine|30|exact||||64x48") == 0);
    v.angle_deg = 22.5;
    hfr_compare_plan_key(&v, &c[1], 320, 240, key, sizeof key);
    CHECK(strcmp(key, "scenes/a.json|sine|22.5|pom|8|none||320x240") == 0);
}

/* One tessellation configuration per --tess-level item, then per --tess-pixels item (in that
 * order whatever the options' order), repeats dropped; steps and refine do not apply. */
static void test_tess_configs(void)
{
    HfrError err;
    HfrCompareConfig c[HFR_COMPARE_MAX_CONFIGS];
    int n;
    CHECK(parse("s.json -o d --techniques tessellation,pom --tess-pixels 1,0.5 --steps 8 "
                "--tess-level 16,64,16", &err) == HFR_OK);
    CHECK(hfr_compare_plan_configs(&args, c, &n, &err) == HFR_OK);
    CHECK(n == 2 + 2 + 1);
    CHECK(c[0].technique == HFR_TECHNIQUE_TESSELLATION && c[0].tess.kind == HFR_COMPARE_TESS_LEVEL &&
          c[0].tess.level == 16 && !c[0].has_steps && !c[0].has_refine);
    CHECK(c[1].tess.kind == HFR_COMPARE_TESS_LEVEL && c[1].tess.level == 64);
    CHECK(c[2].tess.kind == HFR_COMPARE_TESS_PIXELS && c[2].tess.pixels == 1.0);
    CHECK(c[3].tess.kind == HFR_COMPARE_TESS_PIXELS && c[3].tess.pixels == 0.5);
    CHECK(c[4].technique == HFR_TECHNIQUE_POM && c[4].tess.kind == HFR_COMPARE_TESS_NONE);

    HfrCompareView v = {"scenes/a.json", "sine", 45.0};
    char key[HFR_COMPARE_KEY_MAX], text[64];
    hfr_compare_plan_key(&v, &c[1], 48, 36, key, sizeof key);
    CHECK(strcmp(key, "scenes/a.json|sine|45|tessellation|||level:64|48x36") == 0);
    hfr_compare_plan_key(&v, &c[3], 48, 36, key, sizeof key);
    CHECK(strcmp(key, "scenes/a.json|sine|45|tessellation|||pixels:0.5|48x36") == 0);
    hfr_compare_plan_tess_text(&c[4], text, sizeof text);
    CHECK(text[0] == '\0');

    /* no list: the scene format's default, adaptive dicing at 1 pixel per micro-edge */
    CHECK(parse("s.json -o d --techniques tessellation", &err) == HFR_OK);
    CHECK(hfr_compare_plan_configs(&args, c, &n, &err) == HFR_OK);
    CHECK(n == 1 && c[0].tess.kind == HFR_COMPARE_TESS_PIXELS && c[0].tess.pixels == 1.0);
    hfr_compare_plan_tess_text(&c[0], text, sizeof text);
    CHECK(strcmp(text, "pixels:1") == 0);
}

static void test_maps(void)
{
    HfrCompareMap m;
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_compare_args_map("sine", &m, &err) == HFR_OK);
    CHECK(strcmp(m.name, "sine") == 0);
    CHECK_STR_CONTAINS(m.path, "/textures/sine_height.png");
    CHECK(m.path[0] == '/');
}

static double len(const double *v) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

static void test_orbit(void)
{
    static HfrScene s;
    memset(&s, 0, sizeof s);
    float pos[3] = {0.0f, 1.5f, 2.598f}, up[3] = {0, 1, 0}, n[3] = {0, 1, 0}, t[3] = {1, 0, 0};
    memcpy(s.camera.position, pos, sizeof pos);
    memcpy(s.camera.up, up, sizeof up);
    memcpy(s.surface.normal, n, sizeof n);
    memcpy(s.surface.tangent, t, sizeof t);
    CHECK_NEAR(hfr_compare_plan_elevation(&s), 30.0, 1e-3);
    double p[3], u[3];
    hfr_compare_plan_orbit(&s, 60.0, p, u);
    CHECK_NEAR(len(p), 3.0, 1e-3); /* distance kept */
    CHECK_NEAR(p[0], 0.0, 1e-9);   /* azimuth kept: +z */
    CHECK_NEAR(p[1], 3.0 * sin(60.0 * 3.14159265358979 / 180.0), 1e-3);
    CHECK(p[2] > 0.0);
    CHECK(u[0] == 0.0 && u[1] == 1.0 && u[2] == 0.0); /* the scene's up */
    hfr_compare_plan_orbit(&s, 90.0, p, u);
    CHECK_NEAR(p[1], 3.0, 1e-3);
    CHECK_NEAR(u[2], -1.0, 1e-9); /* straight down: image-up points away from the old azimuth */
    /* the orbit from straight above keeps a consistent azimuth (opposite the image-up) */
    s.camera.position[0] = 0, s.camera.position[1] = 3, s.camera.position[2] = 0;
    s.camera.up[0] = 0, s.camera.up[1] = 0, s.camera.up[2] = -1;
    hfr_compare_plan_orbit(&s, 45.0, p, u);
    CHECK(p[2] > 0.0);
    CHECK_NEAR(p[1], 3.0 * sqrt(0.5), 1e-3);
}

int main(void)
{
    test_errors();
    test_defaults();
    test_configs();
    test_tess_configs();
    test_maps();
    test_orbit();
    return test_report("test_compare_plan");
}
