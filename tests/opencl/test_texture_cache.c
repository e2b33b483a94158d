/* The context's texture cache (host/texture_cache.c): a second frame of the same files reuses
 * the device textures and renders bit-identically; a file rewritten (new modification time)
 * or removed, --no-cache, and forgetting all load from disk again. */
#define _POSIX_C_SOURCE 200809L
#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cl_fixture.h"
#include "image_io.h"
#include "render.h"
#include "scene.h"
#include "test_util.h"
#include "test_temp_dir.h"
#include "texture_cache.h"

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
