/* The bench's Embree peer for exact (host/bench/bench_embree.c): its triangulated height map
 * traced by Embree against answers it shares no code with.
 *  - A flat field: each ray's depth is where it meets that plane (test_flat_field.h); the
 *    triangles lie in it exactly, on both sides of every period seam (instances, wrap) and
 *    over the whole chart (clamp).
 *  - hfr's exact (the native renderer) on the reference scene: the same rays hit, at nearly
 *    the same depth (two triangles a cell against exact's bilinear patches), where exact's
 *    hit lies on the quad's chart.
 * Without Embree in the build, the bench says so (the only check then). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>

#include "bench/bench_embree.h"
#include "render/native_render.h"
#include "test_flat_field.h"
#include "test_temp_dir.h"
#include "test_util.h"

static HfrStatus load(const char *path, const char *map, const char *address, int w, int h,
                      HfrScene *s, HfrError *err)
{
    char sets[5][4200];
    snprintf(sets[0], sizeof sets[0], "technique.name=\"exact\"");
    snprintf(sets[1], sizeof sets[1], "camera.width=%d", w);
    snprintf(sets[2], sizeof sets[2], "camera.height=%d", h);
    snprintf(sets[3], sizeof sets[3], "surface.address=\"%s\"", address);
    snprintf(sets[4], sizeof sets[4], "material.height_map=\"%s\"", map ? map : "");
    const char *p[5] = {sets[0], sets[1], sets[2], sets[3], sets[4]};
    return hfr_scene_load(path, p, map ? 5 : 4, s, err);
}

static float *embree_depths(const HfrScene *s, long *hits, HfrBenchEmbree *info)
{
    HfrError err = {0};
    double ms = 0.0;
    float *depth = malloc(sizeof(float) * (size_t)s->camera.width * (size_t)s->camera.height);
    if (!depth || hfr_bench_embree_open(s, info, &err) != HFR_OK ||
        hfr_bench_embree_trace(info, &ms, hits, depth, &err) != HFR_OK) {
        fprintf(stderr, "embree: %s\n", err.message);
        free(depth);
        depth = NULL;
    }
    fprintf(stderr, "embree: %.0f triangles x %d instances, %d-ray packets, build %.1f ms, trace %.1f ms\n",
            info->triangles, info->instances, info->packet, info->build_ms, ms);
    hfr_bench_embree_close(info);
    return depth;
}

static void test_flat(const char *scene_path, const char *address)
{
    char dir[4096], png[4200];
    CHECK(test_temp_dir_make(dir, sizeof dir, "test_bench_embree"));
    CHECK(test_flat_field_png(dir, png, sizeof png));
    HfrScene s;
    HfrError err = {0};
    HfrRenderParams p;
    CHECK(load(scene_path, png, address, 64, 48, &s, &err) == HFR_OK);
    CHECK(test_flat_field_params(&s, &p));
    long hits = 0, on_quad = 0;
    HfrBenchEmbree info;
    float *depth = embree_depths(&s, &hits, &info);
    CHECK(depth != NULL);
    for (int y = 0; depth && y < s.camera.height; y++)
        for (int x = 0; x < s.camera.width; x++) {
            double want[3];
            test_flat_field_hit(&p, x, y, TEST_FLAT_FIELD_ELEVATION, want);
            /* where the plane point lies on the quad's chart, the mesh covers it */
            if (want[0] > 0.0 && want[1] >= 0.0 && want[1] <= p.surface.size_tiling.z &&
                want[2] >= 0.0 && want[2] <= p.surface.size_tiling.w) {
                on_quad++;
                CHECK_NEAR(depth[y * s.camera.width + x], want[0], 2e-6 * want[0]);
            }
        }
    CHECK(on_quad > 100 && hits >= on_quad);
    free(depth);
    test_temp_dir_remove(dir);
}

static void test_against_exact(const char *scene_path)
{
    HfrScene s;
    HfrError err = {0};
    CHECK(load(scene_path, NULL, "wrap", 160, 120, &s, &err) == HFR_OK);
    HfrRenderOptions opt = {.quiet = 1, .no_cache = 1};
    HfrFrame f;
    CHECK(hfr_native_render_frame(&s, &opt, &f, &err) == HFR_OK);
    long hits = 0, both = 0, near = 0, exact_hits = 0;
    HfrBenchEmbree info;
    float *depth = embree_depths(&s, &hits, &info);
    CHECK(depth != NULL);
    double tol = 0.1 * s.material.depth_scale; /* a tenth of the relief's depth */
    for (int i = 0; depth && i < f.width * f.height; i++) {
        const HfrHit *h = &f.hits[i];
        /* exact's relief goes on past the quad's edge (no silhouettes), the mesh stops there */
        if (!(h->flags & HFR_HIT_FLAG_HIT) || h->u < 0.0f || h->u > s.surface.uv_tiling[0] ||
            h->v < 0.0f || h->v > s.surface.uv_tiling[1])
            continue;
        exact_hits++;
        both += isfinite(depth[i]);
        near += fabs(depth[i] - f.hits[i].depth) <= tol;
    }
    fprintf(stderr, "exact: %ld hits on the chart, Embree hits %ld of them, %ld within %.3g of exact's depth "
            "(Embree %ld hits in all)\n", exact_hits, both, near, tol, hits);
    /* Embree's default (not RTC_SCENE_FLAG_ROBUST) traversal is not watertight: a row of rays
     * through a mesh edge can slip through it (16 of 5417 pixels here) */
    CHECK(exact_hits > 0 && both >= exact_hits * 99 / 100);
    CHECK(near >= exact_hits * 99 / 100);
    free(depth);
    hfr_render_frame_free(&f);
}

int main(void)
{
    char why[256];
    if (!hfr_bench_embree_available(why, sizeof why)) {
        CHECK_STR_CONTAINS(why, "not available: hfr was built without Embree");
        return test_report("test_bench_embree");
    }
    const char *data = getenv("HFR_TEST_DATA");
    char scene[4096];
    snprintf(scene, sizeof scene, "%s/reference/default_scene.json", data ? data : "tests/data");
    test_flat(scene, "wrap");
    test_flat(scene, "clamp");
    test_against_exact(scene);
    return test_report("test_bench_embree");
}
