/* hfr_quad_bounds (host/quad_bounds.c) against brute force: every pixel whose primary ray meets
 * the quad (hfr_primary_hit, the kernels' own function compiled as C) lies in the box, and the
 * box is no more than its margin wider than those pixels; a quad reaching behind the camera
 * gives no box. Cameras: oblique, straight down with a rolled up vector, close and wide. */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "quad_bounds.h"
#include "render_params.h"
#include "shared/hfr_primary.h"
#include "test_util.h"

static void make_params(const float pos[3], const float look[3], const float up[3], float fov,
                        int w, int h, HfrRenderParams *p)
{
    static HfrScene s;
    memset(&s, 0, sizeof s);
    memcpy(s.camera.position, pos, sizeof s.camera.position);
    memcpy(s.camera.look_at, look, sizeof s.camera.look_at);
    memcpy(s.camera.up, up, sizeof s.camera.up);
    s.camera.fov_y_deg = fov;
    s.camera.width = w;
    s.camera.height = h;
    s.surface.size[0] = 2.0f, s.surface.size[1] = 1.5f;
    s.surface.center[0] = 0.3f;
    s.surface.normal[1] = 1.0f;
    s.surface.tangent[0] = 1.0f;
    s.surface.uv_tiling[0] = s.surface.uv_tiling[1] = 1.0f;
    HfrTextures tex;
    memset(&tex, 0, sizeof tex);
    tex.height = tex.albedo = tex.normal = (HfrImage){1, 1, 1, NULL};
    hfr_render_params_make(&s, &tex, p);
}

/* Returns the number of hit pixels; checks containment and tightness. */
static int check_box(const HfrRenderParams *p)
{
    cl_int box[4];
    hfr_quad_bounds(&p->camera, &p->surface, box);
    int x0 = INT_MAX, x1 = INT_MIN, y0 = INT_MAX, y1 = INT_MIN, hits = 0;
    for (int y = 0; y < p->camera.height; y++)
        for (int x = 0; x < p->camera.width; x++) {
            HfrHit hit = hfr_primary_hit(&p->camera, &p->surface, 1.0f, x, y);
            if (!(hit.flags & HFR_HIT_FLAG_HIT))
                continue;
            hits++;
            x0 = x < x0 ? x : x0, x1 = x > x1 ? x : x1, y0 = y < y0 ? y : y0, y1 = y > y1 ? y : y1;
        }
    CHECK(hits > 0);
    fprintf(stderr, "%dx%d: box x %d..%d y %d..%d, hit pixels x %d..%d y %d..%d (%d)\n", p->camera.width,
            p->camera.height, box[0], box[1], box[2], box[3], x0, x1, y0, y1, hits);
    CHECK(box[0] <= x0 && x1 <= box[1] && box[2] <= y0 && y1 <= box[3]); /* contains */
    /* tight unless clipped by the frame's edge: the 2-pixel margin plus the centre rounding */
    if (x0 > 0)
        CHECK(x0 - box[0] <= 4);
    if (x1 < p->camera.width - 1)
        CHECK(box[1] - x1 <= 4);
    if (y0 > 0)
        CHECK(y0 - box[2] <= 4);
    if (y1 < p->camera.height - 1)
        CHECK(box[3] - y1 <= 4);
    return hits;
}

int main(void)
{
    HfrRenderParams p;
    const float up[3] = {0, 1, 0}, origin[3] = {0, 0, 0};
    const float oblique[3] = {0.4f, 1.5f, 2.6f};
    make_params(oblique, origin, up, 45.0f, 193, 121, &p);
    CHECK(check_box(&p) > 1000);
    const float above[3] = {0.2f, 3.0f, 0.1f}, rolled[3] = {0.6f, 0, 0.8f};
    make_params(above, origin, rolled, 60.0f, 160, 90, &p);
    CHECK(check_box(&p) > 1000);
    const float close[3] = {0.9f, 1.0f, 1.2f}, target[3] = {0.0f, 0.0f, 0.0f};
    make_params(close, target, up, 90.0f, 120, 80, &p); /* the quad fills much of the frame */
    CHECK(check_box(&p) > 1000);
    /* standing on the quad looking along it: corners behind the camera, no box */
    const float low[3] = {0.3f, 0.05f, 0.0f}, ahead[3] = {0.3f, 0.0f, -5.0f};
    make_params(low, ahead, up, 60.0f, 64, 48, &p);
    cl_int box[4];
    hfr_quad_bounds(&p.camera, &p.surface, box);
    CHECK(box[0] <= INT_MIN / 2 && box[1] >= INT_MAX / 2 && box[2] <= INT_MIN / 2 && box[3] >= INT_MAX / 2);
    return test_report("test_quad_bounds");
}
