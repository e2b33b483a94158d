/* A whole frame through render + EXR output, read back through OpenEXR's C API: channel
 * values at pixels with known answers, and the header attributes. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <unistd.h>

#include "cl_fixture.h"
#include "io/image_io.h"
#include "render/render.h"
#include "render/render_output.h"
#include "scene/scene.h"
#include "test_util.h"
#include "test_temp_dir.h"

static char dir[1024];

static void write_scene(const char *technique)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/scene.json", dir);
    FILE *f = fopen(path, "w");
    fprintf(f, "{\"camera\": {\"position\": [0.4, 1.2, 2.5], \"look_at\": [-0.25, 0.0, 0.35],"
               " \"fov_y\": 40, \"width\": 33, \"height\": 25},"
               " \"surface\": {\"size\": [2, 2]},"
               " \"material\": {\"albedo\": [0.5, 0.5, 0.5], \"height_map\": \"height.png\"},"
               " \"technique\": \"%s\"}", technique);
    fclose(f);
}

static void write_height_map(void)
{
    float texels[16];
    for (int i = 0; i < 16; i++)
        texels[i] = 26214.0f / 65535.0f;
    HfrImage img = {4, 4, 1, texels};
    char path[2048];
    snprintf(path, sizeof path, "%s/height.png", dir);
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_image_write_png(path, &img, 16, 0, &err) == HFR_OK);
}

static void check_exr(const char *path, const char *technique)
{
    HfrExrImage exr;
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_exr_read(path, &exr, &err) == HFR_OK);
    if (err.status != HFR_OK)
        return;
    CHECK(exr.width == 33 && exr.height == 25);
    const char *names[] = {"R", "G", "B", "A", "Z", "uv.U", "uv.V", "height.Y", "fetches.Y"};
    for (int i = 0; i < 9; i++)
        CHECK(hfr_exr_channel(&exr, names[i]) != NULL);
    int centre = 12 * 33 + 16, corner = 0;
    /* the centre pixel looks at look_at: uv of (-0.25, 0, 0.35) on the 2x2 quad, Z = distance */
    CHECK_NEAR(hfr_exr_channel(&exr, "uv.U")[centre], -0.25 / 2 + 0.5, 1e-5);
    CHECK_NEAR(hfr_exr_channel(&exr, "uv.V")[centre], -0.35 / 2 + 0.5, 1e-5);
    CHECK_NEAR(hfr_exr_channel(&exr, "Z")[centre], sqrt(0.65 * 0.65 + 1.2 * 1.2 + 2.15 * 2.15), 1e-4);
    /* flat and normal see the quad itself, which sits at the top of the relief */
    CHECK_NEAR(hfr_exr_channel(&exr, "height.Y")[centre], 1.0, 1e-6);
    CHECK(hfr_exr_channel(&exr, "A")[centre] == 1.0f);
    CHECK(hfr_exr_channel(&exr, "fetches.Y")[centre] == 0.0f);
    /* the top-left corner looks over the quad's far edge: a miss */
    CHECK(hfr_exr_channel(&exr, "A")[corner] == 0.0f);
    CHECK(isinf(hfr_exr_channel(&exr, "Z")[corner]));
    const char *sw = hfr_exr_attr(&exr, "software");
    CHECK(sw && strncmp(sw, "hfr ", 4) == 0);
    CHECK(hfr_exr_attr(&exr, "hfr.technique") && strcmp(hfr_exr_attr(&exr, "hfr.technique"), technique) == 0);
    CHECK(hfr_exr_attr(&exr, "hfr.commandLine") && strcmp(hfr_exr_attr(&exr, "hfr.commandLine"), "hfr render test") == 0);
    CHECK(hfr_exr_attr(&exr, "hfr.device") && strlen(hfr_exr_attr(&exr, "hfr.device")) > 0);
    CHECK(hfr_exr_attr(&exr, "hfr.driverVersion") != NULL);
    CHECK(hfr_exr_attr(&exr, "hfr.renderTime") && atof(hfr_exr_attr(&exr, "hfr.renderTime")) > 0.0);
    CHECK(hfr_exr_attr(&exr, "capDate") && strlen(hfr_exr_attr(&exr, "capDate")) == 19);
    CHECK(hfr_exr_attr(&exr, "hfr.techniqueParams") != NULL);
    hfr_exr_free(&exr);
}

/* Every channel at every pixel against the frame it was written from: the EXR is encoded from
 * the frame chunk by chunk (16 rows with ZIP; this frame has 25), so rows must land in place. */
static void check_exr_matches_frame(const char *path, const HfrFrame *f)
{
    HfrExrImage exr;
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_exr_read(path, &exr, &err) == HFR_OK);
    if (err.status != HFR_OK)
        return;
    const char *rgba[4] = {"R", "G", "B", "A"};
    const char *aov[6] = {"Z", "uv.U", "uv.V", "height.Y", "fetches.Y", "iterations.Y"};
    const float *ch[10];
    for (int c = 0; c < 10; c++) {
        ch[c] = hfr_exr_channel(&exr, c < 4 ? rgba[c] : aov[c - 4]);
        CHECK(ch[c] != NULL);
        if (!ch[c]) {
            hfr_exr_free(&exr);
            return;
        }
    }
    int mismatches = 0;
    for (int i = 0; i < f->width * f->height; i++) {
        const HfrHit *h = &f->hits[i];
        int hit = (h->flags & HFR_HIT_FLAG_HIT) != 0;
        float want[10] = {f->rgba[4 * i], f->rgba[4 * i + 1], f->rgba[4 * i + 2], f->rgba[4 * i + 3],
                          hit ? h->depth : INFINITY, hit ? h->u : 0.0f, hit ? h->v : 0.0f,
                          hit ? h->height : 0.0f, (float)h->fetches, (float)h->iterations};
        for (int c = 0; c < 10; c++)
            mismatches += memcmp(&ch[c][i], &want[c], sizeof(float)) != 0;
    }
    CHECK(mismatches == 0);
    hfr_exr_free(&exr);
}

/* known: the technique sees the quad itself (flat, normal), so the centre pixel's answers hold. */
static void render_and_check(ClFixture *fx, const char *technique, int known)
{
    write_scene(technique);
    char scene_path[2048], exr_path[2048];
    snprintf(scene_path, sizeof scene_path, "%s/scene.json", dir);
    snprintf(exr_path, sizeof exr_path, "%s/out-%s.exr", dir, technique);
    static HfrScene scene;
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_scene_load(scene_path, NULL, 0, &scene, &err) == HFR_OK);
    HfrRenderOptions opt = {.quiet = 1, .tile_size = 8}; /* small tiles: several per frame */
    HfrFrame frame;
    CHECK(hfr_render_frame(&fx->ctx, &scene, &opt, &frame, &err) == HFR_OK);
    if (err.status != HFR_OK) {
        fprintf(stderr, "%s\n", err.message);
        return;
    }
    HfrOutputMeta meta = {"hfr render test", &fx->ctx.device};
    CHECK(hfr_render_output_exr(exr_path, &frame, &scene, &meta, &err) == HFR_OK);
    check_exr_matches_frame(exr_path, &frame);
    hfr_render_frame_free(&frame);
    if (known)
        check_exr(exr_path, technique);
}

int main(void)
{
    CHECK(test_temp_dir_make(dir, sizeof dir, "render-exr"));
    write_height_map();
    ClFixture fx;
    if (!cl_fixture_open(&fx))
        return 1;
    render_and_check(&fx, "flat", 1);
    render_and_check(&fx, "normal", 1);
    render_and_check(&fx, "relief", 0); /* marched: fetches and iterations vary per pixel */
    cl_fixture_close(&fx);
    CHECK(test_temp_dir_remove(dir));
    return test_report("test_render_exr");
}
