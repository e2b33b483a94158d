#define _DEFAULT_SOURCE
/* Silhouettes through the whole render path: a constant map at elevation 0 puts the surface
 * on the bottom plane, depth_scale below the quad. With silhouettes on, a pixel hits exactly
 * when its ray crosses the quad (top plane) and then the bottom plane inside the quad's
 * outline too, which a host computation of the two ray-plane crossings gives independently. */
#include <stdlib.h>
#include <unistd.h>

#include "cl_fixture.h"
#include "io/image_io.h"
#include "render/render.h"
#include "scene/scene.h"
#include "test_util.h"
#include "test_temp_dir.h"

enum { W = 80, H = 60 };
static const double cam[3] = {0.0, 0.6, 1.6}, at[3] = {0.3, 0.0, 0.2}, depth = 0.3;

/* Ray through pixel (x, y) of the scene's camera (fov 50, up +y): crossing of the plane y = h
 * in quad coordinates (x along tangent +x, z along bitangent = normal x tangent = -z). */
static int inside_at(int x, int y, double h)
{
    double f[3] = {at[0] - cam[0], at[1] - cam[1], at[2] - cam[2]};
    double n = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (int i = 0; i < 3; i++)
        f[i] /= n;
    double r[3] = {-f[2], 0, f[0]}; /* f x (0,1,0) */
    double rn = sqrt(r[0] * r[0] + r[2] * r[2]);
    r[0] /= rn, r[2] /= rn;
    double u[3] = {r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]};
    double th = tan(25.0 * M_PI / 180.0), sx = (2.0 * (x + 0.5) / W - 1) * th * W / H,
           sy = (1 - 2.0 * (y + 0.5) / H) * th;
    double d[3];
    for (int i = 0; i < 3; i++)
        d[i] = f[i] + sx * r[i] + sy * u[i];
    if (d[1] >= 0)
        return 0;
    double t = (h - cam[1]) / d[1];
    double px = cam[0] + t * d[0], pz = cam[2] + t * d[2];
    return px >= -1 && px <= 1 && pz >= -1 && pz <= 1;
}

int main(void)
{
    char dir[1024], scene_path[1200], map_path[1200];
    CHECK(test_temp_dir_make(dir, sizeof dir, "silhouette"));
    snprintf(scene_path, sizeof scene_path, "%s/scene.json", dir);
    snprintf(map_path, sizeof map_path, "%s/zero.png", dir);
    float zero[16] = {0};
    HfrImage img = {4, 4, 1, zero};
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_image_write_png(map_path, &img, 16, 0, &err) == HFR_OK);
    FILE *f = fopen(scene_path, "w");
    fprintf(f, "{\"camera\": {\"position\": [%g, %g, %g], \"look_at\": [%g, %g, %g], \"fov_y\": 50,"
               " \"width\": %d, \"height\": %d}, \"surface\": {\"size\": [2, 2]},"
               " \"material\": {\"height_map\": \"zero.png\", \"depth_scale\": %g},"
               " \"technique\": {\"name\": \"relief\", \"silhouettes\": true, \"steps\": 64}}\n",
            cam[0], cam[1], cam[2], at[0], at[1], at[2], W, H, depth);
    fclose(f);
    ClFixture fx;
    if (!cl_fixture_open(&fx))
        return 1;
    static HfrScene scene;
    CHECK(hfr_scene_load(scene_path, NULL, 0, &scene, &err) == HFR_OK);
    HfrRenderOptions opt = {.quiet = 1};
    HfrFrame frame;
    CHECK(hfr_render_frame(&fx.ctx, &scene, &opt, &frame, &err) == HFR_OK);
    int wrong = 0, visible = 0, cut = 0;
    for (int y = 0; y < H && frame.hits; y++)
        for (int x = 0; x < W; x++) {
            int top = inside_at(x, y, 0.0), bottom = inside_at(x, y, -depth);
            int want = top && bottom, got = (frame.hits[y * W + x].flags & HFR_HIT_FLAG_HIT) != 0;
            visible += want;
            cut += top && !bottom;
            wrong += want != got;
        }
    fprintf(stderr, "silhouette: %d visible, %d cut by the outline, %d wrong\n", visible, cut, wrong);
    CHECK(visible > 500 && cut > 100); /* the view shows both */
    CHECK(wrong <= W * H / 1000);      /* pixels whose ray grazes the outline edge may round either way */
    if (frame.hits)
        hfr_render_frame_free(&frame);
    cl_fixture_close(&fx);
    CHECK(test_temp_dir_remove(dir));
    return test_report("test_silhouette");
}
