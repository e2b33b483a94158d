/* The shipped `flat` map (constant height at the reference plane): every technique hits
 * exactly where the base quad is hit, at every view angle, through the whole render path. */
#include <stdlib.h>

#include "cl_fixture.h"
#include "render/render.h"
#include "scene/scene.h"
#include "test_util.h"

static HfrStatus render(ClFixture *fx, const char *technique, const char *position, HfrFrame *f)
{
    char scene_path[4096], name[96], pos[128];
    snprintf(scene_path, sizeof scene_path, "%s/../assets/scenes/flat.json", getenv("HFR_TEST_SOURCE"));
    snprintf(name, sizeof name, "technique.name=\"%s\"", technique);
    snprintf(pos, sizeof pos, "camera.position=%s", position);
    const char *sets[] = {name, pos, "camera.width=48", "camera.height=36"};
    static HfrScene scene;
    hfr_error_clear(&fx->err);
    if (hfr_scene_load(scene_path, sets, 4, &scene, &fx->err) != HFR_OK)
        return fx->err.status;
    HfrRenderOptions opt = {.quiet = 1};
    return hfr_render_frame(&fx->ctx, &scene, &opt, f, &fx->err);
}

int main(void)
{
    ClFixture fx;
    if (!cl_fixture_open(&fx))
        return 1;
    const char *techniques[] = {"parallax", "parallax-limited", "steep", "pom", "relief", "exact"};
    const char *positions[] = {"[0, 2.5, 0.3]", "[0, 1.0, 2.0]", "[0.5, 0.25, 2.5]"}; /* 83, 26, 5.6 deg */
    for (int p = 0; p < 3; p++) {
        HfrFrame base;
        CHECK(render(&fx, "flat", positions[p], &base) == HFR_OK);
        if (fx.err.status != HFR_OK) {
            fprintf(stderr, "%s\n", fx.err.message);
            break;
        }
        for (int t = 0; t < 6; t++) {
            HfrFrame f;
            CHECK(render(&fx, techniques[t], positions[p], &f) == HFR_OK);
            if (fx.err.status != HFR_OK)
                break;
            double worst = 0;
            int hits = 0;
            for (int i = 0; i < 48 * 36; i++) {
                CHECK(f.hits[i].flags == base.hits[i].flags);
                if (!(base.hits[i].flags & HFR_HIT_FLAG_HIT))
                    continue;
                hits++;
                worst = fmax(worst, fmax(fabs(f.hits[i].u - base.hits[i].u), fabs(f.hits[i].v - base.hits[i].v)));
            }
            CHECK(hits > 100);
            if (worst > 1e-6)
                fprintf(stderr, "%s from %s: offset %.3g uv\n", techniques[t], positions[p], worst);
            CHECK(worst <= 1e-6);
            hfr_render_frame_free(&f);
        }
        hfr_render_frame_free(&base);
    }
    cl_fixture_close(&fx);
    return test_report("test_flat_offset");
}
