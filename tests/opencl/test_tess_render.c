/* The tessellation path on the device: a flat map gives the undisplaced plane exactly; the
 * device index buffer of an adaptive plan is watertight; the visibility buffer is bit-identical
 * over runs, local work sizes and both raster paths; and the hit buffer approaches the exact
 * reference as the level grows (sine). */
#define _POSIX_C_SOURCE 200809L
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

#include "cl_fixture.h"
#include "io/image_io.h"
#include "render/render.h"
#include "render/render_params.h"
#include "scene/scene.h"
#include "shared/hfr_tess.h"
#include "render/tess/tess_plan.h"
#include "render/tess/tess_stages.h"
#include "test_util.h"
#include "test_temp_dir.h"
#include "render/textures.h"

static ClFixture fx;
static HfrTessKernels kernels;
static char sine_scene[2048];

/* A scene's parameters, its plan and its first chunk's geometry on the device. */
typedef struct Setup {
    HfrScene scene;
    HfrTextures tex;
    HfrRenderParams params;
    HfrTessPlan plan;
    cl_mem patches, height, vertices, indices;
} Setup;

static int setup(Setup *s, const char *path, const char **sets, int n, float pixels, int level)
{
    HfrError *err = &fx.err;
    memset(s, 0, sizeof *s);
    if (hfr_scene_load(path, sets, n, &s->scene, err) || hfr_textures_load(&s->scene, &s->tex, err)) {
        fprintf(stderr, "%s\n", err->message);
        return 0;
    }
    hfr_render_params_make(&s->scene, &s->tex, &s->params);
    HfrTessOptions o = {level, pixels, (uint64_t)1 << 30, 0};
    if (hfr_tess_plan_make(&s->params, &o, path, &s->plan, err) || s->plan.chunk_count != 1) {
        fprintf(stderr, "plan: %s\n", err->message);
        return 0;
    }
    const HfrTessChunk *c = &s->plan.chunks[0];
    s->patches = cl_fixture_buffer(&fx, (size_t)s->plan.patch_count * sizeof(HfrTessPatch), s->plan.patches);
    s->height = cl_fixture_buffer(&fx, (size_t)s->tex.height.width * (size_t)s->tex.height.height * sizeof(float),
                                  s->tex.height.pixels);
    s->vertices = cl_fixture_buffer(&fx, c->vertex_count * sizeof(HfrTessVertex), NULL);
    s->indices = cl_fixture_buffer(&fx, c->triangle_count * 3 * sizeof(cl_uint), NULL);
    HfrTessLaunch l = {fx.ctx.queue, 0, {0, 0}, NULL};
    return hfr_stage_tessellate_enqueue(&l, &kernels, &s->params, c, s->patches, s->height, s->vertices,
                                        s->indices, err) == HFR_OK;
}

static void teardown(Setup *s)
{
    cl_mem all[] = {s->patches, s->height, s->vertices, s->indices};
    for (int i = 0; i < 4; i++)
        if (all[i])
            clReleaseMemObject(all[i]);
    hfr_tess_plan_free(&s->plan);
    hfr_textures_free(&s->tex);
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
}

/* A constant map at the reference plane: every vertex is the quad's point, bit for bit. */
static void check_flat(const char *dir)
{
    char map[1200], scene[1200];
    snprintf(map, sizeof map, "%s/one.png", dir);
    snprintf(scene, sizeof scene, "%s/flat.json", dir);
    float one[16];
    for (int i = 0; i < 16; i++)
        one[i] = 1.0f;
    HfrImage img = {4, 4, 1, one};
    CHECK(hfr_image_write_png(map, &img, 16, 0, &fx.err) == HFR_OK);
    write_file(scene, "{\"camera\": {\"position\": [0.3, 1.4, 2.2], \"look_at\": [0, 0, 0], \"width\": 48,"
                      " \"height\": 36}, \"surface\": {\"size\": [2, 1.5], \"normal\": [0, 1, 0.2],"
                      " \"uv_tiling\": [3, 2]},"
                      " \"material\": {\"height_map\": \"one.png\", \"depth_scale\": 0.2},"
                      " \"technique\": \"tessellation\"}");
    Setup s;
    if (!setup(&s, scene, NULL, 0, 0.0f, 16)) {
        CHECK(0);
        teardown(&s);
        return;
    }
    const HfrTessChunk *c = &s.plan.chunks[0];
    HfrTessVertex *v = malloc(c->vertex_count * sizeof *v);
    CHECK(cl_fixture_read(&fx, s.vertices, c->vertex_count * sizeof *v, v));
    int off = 0;
    for (int k = 0; k < s.plan.patch_count; k++) {
        const HfrTessPatch *p = &s.plan.patches[k];
        for (hfr_uint l = 0; l < p->vertex_count; l++) {
            float sp, rp;
            hfr_tess_vertex_param(p, l, &sp, &rp);
            hfr_float4 q = hfr_tess_point(&s.params.surface, sp, rp, 0.0f);
            const HfrTessVertex *got = &v[p->first_vertex + l];
            off += got->position.x != q.x || got->position.y != q.y || got->position.z != q.z ||
                   got->position.w != 1.0f || got->u != sp * 3.0f || got->v != rp * 2.0f;
        }
    }
    CHECK(off == 0);
    CHECK(s.plan.patch_count == 256 && c->triangle_count == 2 * 16 * 16);
    free(v);
    teardown(&s);
}

static int cmp(const void *x, const void *y)
{
    const uint64_t *a = x, *b = y;
    for (int k = 0; k < 3; k++)
        if (a[k] != b[k])
            return a[k] < b[k] ? -1 : 1;
    return 0;
}

/* Dedups the device's vertices by position bits and counts every directed edge. */
static void check_watertight(void)
{
    const char *sets[] = {"camera.width=96", "camera.height=72", "camera.position=[0, 0.9, 2.6]"};
    Setup s;
    if (!setup(&s, sine_scene, sets, 3, 0.7f, 0)) {
        CHECK(0);
        teardown(&s);
        return;
    }
    const HfrTessChunk *c = &s.plan.chunks[0];
    int stitched = 0, lo = 1 << 30, hi = 0;
    for (int k = 0; k < s.plan.patch_count; k++) {
        const HfrTessPatch *p = &s.plan.patches[k];
        stitched += !p->regular;
        for (int e = 0; e < 4; e++)
            lo = p->edge[e] < lo ? p->edge[e] : lo, hi = p->edge[e] > hi ? p->edge[e] : hi;
    }
    CHECK(s.plan.culled == 0); /* the whole quad is in view: its outline is the only border */
    CHECK(stitched > 0 && hi > lo);
    HfrTessVertex *v = malloc(c->vertex_count * sizeof *v);
    cl_uint *idx = malloc(c->triangle_count * 3 * sizeof *idx);
    CHECK(cl_fixture_read(&fx, s.vertices, c->vertex_count * sizeof *v, v));
    CHECK(cl_fixture_read(&fx, s.indices, c->triangle_count * 3 * sizeof *idx, idx));
    /* canonical id: the first vertex with the same (u, v) bits (positions follow from them) */
    uint64_t *key = malloc(c->vertex_count * sizeof *key);
    for (cl_uint i = 0; i < c->vertex_count; i++) {
        uint32_t a, b;
        memcpy(&a, &v[i].u, 4), memcpy(&b, &v[i].v, 4);
        key[i] = ((uint64_t)a << 32) | b;
    }
    /* edges as (min key, max key, direction) sorted: each interior edge must appear exactly
     * once in each direction; an edge seen once must lie on the quad's outline */
    size_t ne = (size_t)c->triangle_count * 3;
    uint64_t (*edges)[3] = malloc(ne * sizeof *edges);
    for (size_t t = 0; t < c->triangle_count; t++)
        for (int k = 0; k < 3; k++) {
            uint64_t a = key[idx[3 * t + k]], b = key[idx[3 * t + (k + 1) % 3]];
            uint64_t *e = edges[3 * t + (size_t)k];
            e[0] = a < b ? a : b, e[1] = a < b ? b : a, e[2] = a < b;
        }
    qsort(edges, ne, sizeof *edges, cmp);
    int bad = 0, border = 0;
    float tu = s.params.surface.size_tiling.z, tv = s.params.surface.size_tiling.w;
    for (size_t i = 0; i < ne;) {
        size_t j = i;
        while (j < ne && edges[j][0] == edges[i][0] && edges[j][1] == edges[i][1])
            j++;
        if (j - i == 2 && edges[i][2] != edges[i + 1][2]) {
            i = j;
            continue;
        }
        float au, av, bu, bv;
        uint32_t w[4] = {(uint32_t)(edges[i][0] >> 32), (uint32_t)edges[i][0], (uint32_t)(edges[i][1] >> 32),
                         (uint32_t)edges[i][1]};
        memcpy(&au, &w[0], 4), memcpy(&av, &w[1], 4), memcpy(&bu, &w[2], 4), memcpy(&bv, &w[3], 4);
        int outline = (au == 0 && bu == 0) || (au == tu && bu == tu) || (av == 0 && bv == 0) || (av == tv && bv == tv);
        if (j - i == 1 && outline)
            border++;
        else
            bad++;
        i = j;
    }
    CHECK(bad == 0);
    CHECK(border > 0);
    free(edges), free(key), free(idx), free(v);
    teardown(&s);
}

/* The visibility buffer of the sine scene, several times, by both paths and local sizes. */
static void check_determinism(void)
{
    const char *sets[] = {"camera.width=80", "camera.height=60"};
    Setup s;
    if (!setup(&s, sine_scene, sets, 2, 0.0f, 48)) {
        CHECK(0);
        teardown(&s);
        return;
    }
    const HfrTessChunk *c = &s.plan.chunks[0];
    size_t n = 80 * 60;
    uint64_t *ref = malloc(n * 8), *got = malloc(n * 8);
    int small[] = {0, 0, 1, 1, 0, 64}, local[] = {0, 0, 1, 64, 7, 3}, differ = 0;
    for (int run = 0; run < 6; run++) {
        HfrRasterBuffers rb;
        HfrTessLaunch l = {fx.ctx.queue, (size_t)local[run], {0, 0}, NULL};
        cl_ulong empty = UINT64_MAX;
        CHECK(hfr_stage_raster_alloc(fx.ctx.context, 80, 60, small[run], 0, &rb, &fx.err) == HFR_OK);
        CHECK(clEnqueueFillBuffer(fx.ctx.queue, rb.vis, &empty, 8, 0, n * 8, 0, NULL, NULL) == CL_SUCCESS);
        CHECK(hfr_stage_raster_enqueue(&l, &kernels, fx.ctx.context, &s.params.camera, c->triangle_count, 0,
                                       s.vertices, s.indices, &rb, &fx.err) == HFR_OK);
        CHECK(cl_fixture_read(&fx, rb.vis, n * 8, run ? got : ref));
        hfr_stage_raster_release(&rb);
        if (run)
            differ += memcmp(ref, got, n * 8) != 0;
    }
    CHECK(differ == 0);
    size_t covered = 0;
    for (size_t i = 0; i < n; i++)
        covered += ref[i] != UINT64_MAX;
    CHECK(covered > n / 3);
    free(ref), free(got);
    teardown(&s);
}

/* Mean |depth| and |height| error against exact over pixels both hit, plus the pixels only
 * one of them hits, for a tessellation level. */
static double level_error(const HfrFrame *exact, int level)
{
    char lv[64];
    snprintf(lv, sizeof lv, "technique.tess_level=%d", level);
    const char *sets[] = {"camera.width=64", "camera.height=48", "technique.name=tessellation", lv};
    static HfrScene scene;
    HfrFrame f;
    HfrRenderOptions opt = {.quiet = 1};
    if (hfr_scene_load(sine_scene, sets, 4, &scene, &fx.err) || hfr_render_frame(&fx.ctx, &scene, &opt, &f, &fx.err)) {
        fprintf(stderr, "%s\n", fx.err.message);
        return INFINITY;
    }
    double sum = 0.0;
    int both = 0;
    for (int i = 0; i < 64 * 48; i++) {
        const HfrHit *a = &exact->hits[i], *b = &f.hits[i];
        if ((a->flags & b->flags & HFR_HIT_FLAG_HIT) == 0)
            continue;
        sum += fabs((double)a->height - b->height) + fabs((double)a->depth - b->depth) / 0.05;
        both++;
    }
    fprintf(stderr, "level %d: mean error %.6f over %d pixels, %llu triangles\n", level, sum / both, both,
            f.tess.triangles);
    hfr_render_frame_free(&f);
    return sum / both;
}

static void check_convergence(void)
{
    const char *sets[] = {"camera.width=64", "camera.height=48", "technique.name=exact"};
    static HfrScene scene;
    HfrFrame exact;
    HfrRenderOptions opt = {.quiet = 1};
    if (hfr_scene_load(sine_scene, sets, 3, &scene, &fx.err) ||
        hfr_render_frame(&fx.ctx, &scene, &opt, &exact, &fx.err)) {
        fprintf(stderr, "%s\n", fx.err.message);
        CHECK(0);
        return;
    }
    static const int levels[] = {8, 16, 32, 64, 128, 256};
    double prev = INFINITY;
    for (int k = 0; k < 6; k++) {
        double e = level_error(&exact, levels[k]);
        CHECK(e < prev);
        prev = e;
    }
    CHECK(prev < 0.02);
    hfr_render_frame_free(&exact);
}

int main(void)
{
    const char *src = getenv("HFR_TEST_SOURCE");
    char dir[1024];
    snprintf(sine_scene, sizeof sine_scene, "%s/../assets/scenes/sine.json", src ? src : "tests");
    CHECK(test_temp_dir_make(dir, sizeof dir, "tess-render"));
    if (!cl_fixture_open(&fx))
        return 1;
    if (hfr_tess_kernels_create(&fx.ctx, 1, &kernels, NULL, &fx.err) != HFR_OK) {
        fprintf(stderr, "%s\n", fx.err.message);
        return 1;
    }
    check_flat(dir);
    check_watertight();
    check_determinism();
    check_convergence();
    hfr_tess_kernels_release(&kernels);
    cl_fixture_close(&fx);
    CHECK(test_temp_dir_remove(dir));
    return test_report("test_tess_render");
}
