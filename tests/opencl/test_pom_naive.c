/* The bench's naive pom baseline (kernels/baseline/pom_naive.cl) against two answers it does
 * not share code with:
 *  - a flat height field at elevation E: every ray's hit is where it meets the plane E of the
 *    relief, worked out here in double from the camera and the quad (the secant is exact on a
 *    plane, so the only error is float rounding);
 *  - hfr's own pom + secant:1 (the native renderer, bit-identical to PoCL's: cli_native) on a
 *    real scene: the same hits, pixel for pixel, within float rounding of the different
 *    expressions. A sample that lands within rounding of the surface may stop one step apart
 *    in the two; those are counted and must stay rare.
 *   test_pom_naive [SCENE WIDTH HEIGHT]   (tests/oclgrind runs it on its tiny fixture) */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>

#include "bench/bench_pom_naive.h"
#include "cl_fixture.h"
#include "render/native_render.h"
#include "test_flat_field.h"
#include "test_temp_dir.h"
#include "test_util.h"

static HfrStatus load(const char *path, const char *map, int w, int h, HfrScene *s, HfrError *err)
{
    char sets[6][4200];
    snprintf(sets[0], sizeof sets[0], "technique.name=\"pom\"");
    snprintf(sets[1], sizeof sets[1], "technique.steps=32");
    snprintf(sets[2], sizeof sets[2], "camera.width=%d", w);
    snprintf(sets[3], sizeof sets[3], "camera.height=%d", h);
    snprintf(sets[4], sizeof sets[4], "technique.refine=\"secant:1\"");
    snprintf(sets[5], sizeof sets[5], "material.height_map=\"%s\"", map ? map : "");
    const char *p[6] = {sets[0], sets[1], sets[2], sets[3], sets[4], sets[5]};
    return hfr_scene_load(path, p, map ? 6 : 5, s, err);
}

static HfrHit *naive_hits(ClFixture *fx, const HfrScene *s)
{
    HfrPomNaive pn;
    HfrHit *hits = malloc(sizeof(HfrHit) * (size_t)s->camera.width * (size_t)s->camera.height);
    double ms = 0.0;
    if (!hits || hfr_pom_naive_open(&fx->ctx, s, &pn, &fx->err) != HFR_OK) {
        fprintf(stderr, "naive pom: %s\n", fx->err.message);
        free(hits);
        return NULL;
    }
    if (hfr_pom_naive_run(&fx->ctx, &pn, &ms, hits, &fx->err) != HFR_OK) {
        fprintf(stderr, "naive pom: %s\n", fx->err.message);
        free(hits);
        hits = NULL;
    }
    hfr_pom_naive_close(&pn);
    return hits;
}

static void test_flat(ClFixture *fx, const char *scene_path)
{
    char dir[4096], png[4200];
    CHECK(test_temp_dir_make(dir, sizeof dir, "test_pom_naive"));
    CHECK(test_flat_field_png(dir, png, sizeof png));
    HfrScene s;
    HfrError err = {0};
    CHECK(load(scene_path, png, 48, 36, &s, &err) == HFR_OK);
    HfrRenderParams p;
    CHECK(test_flat_field_params(&s, &p));
    HfrHit *hits = naive_hits(fx, &s);
    CHECK(hits != NULL);
    int hit_count = 0;
    for (int y = 0; hits && y < s.camera.height; y++)
        for (int x = 0; x < s.camera.width; x++) {
            const HfrHit *h = &hits[y * s.camera.width + x];
            if (!(h->flags & HFR_HIT_FLAG_HIT))
                continue;
            double want[3];
            test_flat_field_hit(&p, x, y, TEST_FLAT_FIELD_ELEVATION, want);
            hit_count++;
            CHECK_NEAR(h->height, TEST_FLAT_FIELD_ELEVATION, 1e-6);
            CHECK_NEAR(h->depth, want[0], 2e-6 * want[0]);
            CHECK_NEAR(h->u, want[1], 2e-6);
            CHECK_NEAR(h->v, want[2], 2e-6);
        }
    CHECK(hit_count > s.camera.width * s.camera.height / 4);
    free(hits);
    test_temp_dir_remove(dir);
}

/* Pixel by pixel against hfr's pom; returns the pixels whose searches stopped a step apart. */
static void test_against_hfr(ClFixture *fx, const char *scene_path, int w, int h)
{
    HfrScene s;
    HfrError err = {0};
    CHECK(load(scene_path, NULL, w, h, &s, &err) == HFR_OK);
    HfrRenderOptions opt = {.quiet = 1, .no_cache = 1};
    HfrFrame f;
    CHECK(hfr_native_render_frame(&s, &opt, &f, &err) == HFR_OK);
    HfrHit *hits = naive_hits(fx, &s);
    CHECK(hits != NULL);
    int hit_count = 0, apart = 0, n = w * h;
    double worst = 0.0;
    for (int i = 0; hits && i < n; i++) {
        const HfrHit *a = &hits[i], *b = &f.hits[i];
        CHECK(a->flags == b->flags);
        if (!(a->flags & HFR_HIT_FLAG_HIT))
            continue;
        hit_count++;
        if (a->fetches != b->fetches) {
            apart++;
            continue;
        }
        double du = fabs(a->u - b->u), dv = fabs(a->v - b->v), dh = fabs(a->height - b->height);
        double dz = fabs(a->depth - b->depth) / b->depth;
        double d = fmax(fmax(du, dv), fmax(dh, dz));
        worst = d > worst ? d : worst;
    }
    fprintf(stderr, "%s %dx%d: %d hits, %d a step apart, largest difference %.3g\n", scene_path, w,
            h, hit_count, apart, worst);
    CHECK(hit_count > 0);
    CHECK(worst <= 1e-6);
    CHECK(apart <= hit_count / 500); /* at most 0.2 % */
    free(hits);
    hfr_render_frame_free(&f);
}

int main(int argc, char **argv)
{
    ClFixture fx;
    if (!cl_fixture_open(&fx))
        return 1;
    fprintf(stderr, "device: %s\n", fx.ctx.device.name);
    const char *data = getenv("HFR_TEST_DATA");
    char scene[4096];
    snprintf(scene, sizeof scene, "%s/reference/default_scene.json", data ? data : "tests/data");
    if (argc == 4) { /* one given scene at a given size (Oclgrind: tiny) */
        test_flat(&fx, argv[1]);
        test_against_hfr(&fx, argv[1], atoi(argv[2]), atoi(argv[3]));
    } else {
        test_flat(&fx, scene);
        test_against_hfr(&fx, scene, 160, 120);
    }
    cl_fixture_close(&fx);
    return test_report("test_pom_naive");
}
