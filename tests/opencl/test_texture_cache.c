/* The context's texture cache (host/render/texture_cache.c): a second frame of the same files reuses
 * the device textures and renders bit-identically; a file rewritten (new modification time)
 * or removed, --no-cache, and forgetting all load from disk again. Derived maps: a frame that
 * needs the max-mipmap after one that did not makes it from the kept height map (read back),
 * the next keeps it, another address mode does not, and every frame equals a fresh context's. */
#define _POSIX_C_SOURCE 200809L
#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cl_fixture.h"
#include "io/image_io.h"
#include "render/render.h"
#include "scene/scene.h"
#include "test_util.h"
#include "test_temp_dir.h"
#include "render/texture_cache.h"

static char dir[1024];

static void path_in_dir(char *out, size_t size, const char *name)
{
    snprintf(out, size, "%s/%s", dir, name);
}

static void write_scene(void)
{
    char path[2048];
    path_in_dir(path, sizeof path, "scene.json");
    FILE *f = fopen(path, "w");
    fprintf(f, "{\"camera\": {\"position\": [0.4, 1.2, 2.5], \"look_at\": [0, 0, 0],"
               " \"fov_y\": 40, \"width\": 33, \"height\": 25},"
               " \"surface\": {\"size\": [2, 2]},"
               " \"material\": {\"height_map\": \"height.png\", \"depth_scale\": 0.2},"
               " \"technique\": \"relief\"}");
    fclose(f);
}

/* An 8x8 ramp of the given slope; the file's mtime is set to `when` (seconds). */
static void write_height_map(float slope, time_t when)
{
    float texels[64];
    for (int i = 0; i < 64; i++)
        texels[i] = 0.2f + slope * (float)(i % 8) / 8.0f;
    HfrImage img = {8, 8, 1, texels};
    char path[2048];
    path_in_dir(path, sizeof path, "height.png");
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_image_write_png(path, &img, 16, 0, &err) == HFR_OK);
    struct timespec times[2] = {{when, 0}, {when, 0}};
    CHECK(utimensat(AT_FDCWD, path, times, 0) == 0);
}

static int render(ClFixture *fx, const HfrScene *scene, int no_cache, HfrFrame *f)
{
    HfrRenderOptions opt = {.quiet = 1, .no_cache = no_cache};
    hfr_error_clear(&fx->err);
    return hfr_render_frame(&fx->ctx, scene, &opt, f, &fx->err) == HFR_OK;
}

static int same_frame(const HfrFrame *a, const HfrFrame *b)
{
    size_t n = (size_t)a->width * (size_t)a->height;
    return memcmp(a->rgba, b->rgba, n * 4 * sizeof(float)) == 0 &&
           memcmp(a->hits, b->hits, n * sizeof(HfrHit)) == 0;
}

static HfrDerivedOrigin max_mip(const HfrFrame *f) { return f->derived[HFR_DERIVED_MAX_MIP].origin; }

static void load_scene(ClFixture *fx, const char *technique, const char *address, HfrScene *scene)
{
    char path[2048], tech[64], addr[64];
    path_in_dir(path, sizeof path, "scene.json");
    snprintf(tech, sizeof tech, "technique.name=%s", technique);
    snprintf(addr, sizeof addr, "surface.address=%s", address);
    const char *sets[] = {tech, addr};
    CHECK(hfr_scene_load(path, sets, 2, scene, &fx->err) == HFR_OK);
}

/* A frame of scene from a context that kept nothing, to compare with. */
static void fresh_frame(ClFixture *fx, const HfrScene *scene, HfrFrame *f)
{
    hfr_texture_cache_forget(&fx->ctx);
    CHECK(render(fx, scene, 0, f) && !f->textures_kept);
}

static void test_derived(ClFixture *fx)
{
    static HfrScene relief, exact, clamp;
    load_scene(fx, "relief", "wrap", &relief);
    load_scene(fx, "exact", "wrap", &exact);
    load_scene(fx, "exact", "clamp", &clamp);
    HfrFrame want_exact, want_clamp, f;
    fresh_frame(fx, &exact, &want_exact);
    fresh_frame(fx, &clamp, &want_clamp);
    hfr_texture_cache_forget(&fx->ctx);
    CHECK(render(fx, &relief, 0, &f) && max_mip(&f) == HFR_DERIVED_NOT_NEEDED);
    hfr_render_frame_free(&f);
    CHECK(render(fx, &exact, 0, &f) && f.textures_kept); /* from the kept height map */
    CHECK(max_mip(&f) == HFR_DERIVED_BUILT || max_mip(&f) == HFR_DERIVED_LOADED);
    CHECK(same_frame(&f, &want_exact));
    hfr_render_frame_free(&f);
    CHECK(render(fx, &relief, 0, &f) && f.textures_kept && max_mip(&f) == HFR_DERIVED_NOT_NEEDED);
    hfr_render_frame_free(&f);
    CHECK(render(fx, &exact, 0, &f) && f.textures_kept && max_mip(&f) == HFR_DERIVED_KEPT);
    CHECK(same_frame(&f, &want_exact));
    hfr_render_frame_free(&f);
    CHECK(render(fx, &clamp, 0, &f) && f.textures_kept && max_mip(&f) != HFR_DERIVED_KEPT);
    CHECK(same_frame(&f, &want_clamp));
    hfr_render_frame_free(&f);
    hfr_render_frame_free(&want_exact);
    hfr_render_frame_free(&want_clamp);
    hfr_texture_cache_forget(&fx->ctx);
}

int main(void)
{
    CHECK(test_temp_dir_make(dir, sizeof dir, "texture-cache"));
    write_scene();
    write_height_map(0.5f, 1000000000);
    ClFixture fx;
    if (!cl_fixture_open(&fx))
        return 1;
    static HfrScene scene;
    char scene_path[2048];
    path_in_dir(scene_path, sizeof scene_path, "scene.json");
    CHECK(hfr_scene_load(scene_path, NULL, 0, &scene, &fx.err) == HFR_OK);
    HfrFrame first, again, changed, other;
    CHECK(render(&fx, &scene, 0, &first) && !first.textures_kept);
    CHECK(render(&fx, &scene, 0, &again) && again.textures_kept);
    CHECK(same_frame(&first, &again));
    hfr_render_frame_free(&again);
    /* rewritten with other heights: same size, a later mtime */
    write_height_map(0.7f, 1000000001);
    CHECK(render(&fx, &scene, 0, &changed) && !changed.textures_kept);
    CHECK(!same_frame(&first, &changed)); /* the new heights show */
    CHECK(render(&fx, &scene, 1, &other) && !other.textures_kept); /* --no-cache */
    CHECK(same_frame(&changed, &other));
    hfr_render_frame_free(&other);
    hfr_texture_cache_forget(&fx.ctx);
    CHECK(render(&fx, &scene, 0, &other) && !other.textures_kept);
    hfr_render_frame_free(&other);
    test_derived(&fx);
    /* a map removed after a cached frame: the render fails as without a cache */
    char path[2048];
    path_in_dir(path, sizeof path, "height.png");
    CHECK(remove(path) == 0);
    CHECK(!render(&fx, &scene, 0, &other));
    CHECK(strstr(fx.err.message, "height.png") != NULL);
    hfr_render_frame_free(&first);
    hfr_render_frame_free(&changed);
    cl_fixture_close(&fx);
    CHECK(test_temp_dir_remove(dir));
    return test_report("test_texture_cache");
}
