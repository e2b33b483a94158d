/* Primary rays on the device against hand-derived answers. */
#include "cl/cl_build.h"
#include "cl_fixture.h"
#include "render/render_params.h"
#include "shared/hfr_primary.h"
#include "render/stages.h"
#include "test_util.h"

typedef struct Rig {
    ClFixture fx;
    cl_program program;
    cl_kernel kernel;
} Rig;

/* Runs hfr_primary over the whole image through the real stage launcher: the base frames into
 * frames (when not NULL) and their base points' hit records into hits. */
static void run_primary(Rig *rig, const HfrRenderParams *p, HfrHit *hits, HfrBaseFrame *frames)
{
    size_t n = (size_t)p->camera.width * (size_t)p->camera.height;
    HfrFrameBuffers b;
    memset(&b, 0, sizeof b);
    b.frames = cl_fixture_buffer(&rig->fx, n * sizeof(HfrBaseFrame), NULL);
    size_t origin[2] = {0, 0}, size[2] = {(size_t)p->camera.width, (size_t)p->camera.height};
    CHECK(hfr_stage_primary_enqueue(rig->fx.ctx.queue, rig->kernel, p, &b, origin, size, NULL,
                                    &rig->fx.err) == HFR_OK);
    HfrBaseFrame *f = malloc(n * sizeof *f);
    CHECK(cl_fixture_read(&rig->fx, b.frames, n * sizeof *f, f));
    for (size_t i = 0; i < n; i++)
        hits[i] = hfr_primary_hit(&f[i], 1.0f);
    if (frames)
        memcpy(frames, f, n * sizeof *f);
    free(f);
    clReleaseMemObject(b.frames);
}

static void base_scene(HfrScene *s)
{
    memset(s, 0, sizeof *s);
    float pos[3] = {0.3f, 2.0f, 0.1f}, at[3] = {0.3f, 0.0f, 0.1f}, up[3] = {0, 0, -1};
    memcpy(s->camera.position, pos, sizeof pos);
    memcpy(s->camera.look_at, at, sizeof at);
    memcpy(s->camera.up, up, sizeof up);
    s->camera.fov_y_deg = 90.0f;
    s->camera.width = s->camera.height = 5;
    s->surface.size[0] = s->surface.size[1] = 2.0f;
    s->surface.normal[1] = 1.0f;
    s->surface.tangent[0] = 1.0f;
    s->surface.uv_tiling[0] = s->surface.uv_tiling[1] = 1.0f;
}

/* Camera 2 above the quad looking straight down, fov 90, 5x5: pixel (x, y) looks along
 * (sx, -1, -sy) with sx = 2(x+.5)/5 - 1, sy = 1 - 2(y+.5)/5, so it meets the plane at
 * (0.3 + 2 sx, 0, 0.1 - 2 sy); u = X/2 + 1/2 and v = -Z/2 + 1/2 (bitangent = -z). */
static void test_top_down(Rig *rig)
{
    HfrScene s;
    base_scene(&s);
    s.surface.uv_tiling[0] = 2.0f;
    s.surface.uv_tiling[1] = 3.0f;
    HfrTextures tex;
    memset(&tex, 0, sizeof tex);
    HfrRenderParams p;
    hfr_render_params_make(&s, &tex, &p);
    HfrHit hits[25];
    HfrBaseFrame frames[25];
    run_primary(rig, &p, hits, frames);
    for (int y = 0; y < 5; y++)
        for (int x = 0; x < 5; x++) {
            double sx = 2.0 * (x + 0.5) / 5 - 1, sy = 1 - 2.0 * (y + 0.5) / 5;
            double X = 0.3 + 2 * sx, Z = 0.1 - 2 * sy;
            int inside = X >= -1 && X <= 1 && Z >= -1 && Z <= 1;
            const HfrHit *h = &hits[y * 5 + x];
            CHECK((int)(h->flags & HFR_HIT_FLAG_HIT) == inside);
            if (inside) {
                CHECK_NEAR(h->u, 2.0 * (X / 2 + 0.5), 1e-5);
                CHECK_NEAR(h->v, 3.0 * (-Z / 2 + 0.5), 1e-5);
                CHECK_NEAR(h->depth, 2.0, 1e-5);
            } else {
                CHECK(isinf(h->depth));
            }
            CHECK(h->fetches == 0);
            /* the quad's frame at every pixel: T = +x, N = +y (so B = N x T = -z), and the
             * uv per world unit tiling / size along each axis */
            const HfrBaseFrame *f = &frames[y * 5 + x];
            CHECK(f->tx == 1.0f && f->ty == 0.0f && f->tz == 0.0f);
            CHECK(f->nx == 0.0f && f->ny == 1.0f && f->nz == 0.0f);
            CHECK(f->du_dt == 1.0f && f->dv_db == 1.5f && f->du_db == 0.0f);
            hfr_float4 bt = hfr_base_frame_bitangent(f);
            CHECK(bt.x == 0.0f && bt.y == 0.0f && bt.z == -1.0f);
        }
}

/* An oblique camera: the centre pixel of an odd-sized image hits look_at exactly, at the
 * camera's distance from it. */
static void test_oblique_centre(Rig *rig)
{
    HfrScene s;
    base_scene(&s);
    float pos[3] = {0.4f, 1.2f, 2.5f}, at[3] = {-0.25f, 0.0f, 0.35f}, up[3] = {0, 1, 0};
    memcpy(s.camera.position, pos, sizeof pos);
    memcpy(s.camera.look_at, at, sizeof at);
    memcpy(s.camera.up, up, sizeof up);
    s.camera.width = 41;
    s.camera.height = 31;
    s.camera.fov_y_deg = 40.0f;
    HfrTextures tex;
    memset(&tex, 0, sizeof tex);
    HfrRenderParams p;
    hfr_render_params_make(&s, &tex, &p);
    HfrHit *hits = calloc(41 * 31, sizeof *hits);
    run_primary(rig, &p, hits, NULL);
    const HfrHit *c = &hits[15 * 41 + 20];
    double dist = sqrt(0.65 * 0.65 + 1.2 * 1.2 + 2.15 * 2.15);
    CHECK(c->flags & HFR_HIT_FLAG_HIT);
    CHECK_NEAR(c->u, -0.25 / 2 + 0.5, 1e-5);
    CHECK_NEAR(c->v, -0.35 / 2 + 0.5, 1e-5);
    CHECK_NEAR(c->depth, dist, 1e-4);
    free(hits);
}

/* The quad is one-sided: a camera below it sees nothing. */
static void test_back_face(Rig *rig)
{
    HfrScene s;
    base_scene(&s);
    s.camera.position[1] = -2.0f;
    s.camera.up[2] = 1.0f;
    HfrTextures tex;
    memset(&tex, 0, sizeof tex);
    HfrRenderParams p;
    hfr_render_params_make(&s, &tex, &p);
    HfrHit hits[25];
    run_primary(rig, &p, hits, NULL);
    int any = 0;
    for (int i = 0; i < 25; i++)
        any |= (int)(hits[i].flags & HFR_HIT_FLAG_HIT);
    CHECK(!any);
}

int main(void)
{
    Rig rig;
    if (!cl_fixture_open(&rig.fx))
        return 1;
    const char *files[] = {"primary.cl"};
    HfrBuildInfo info;
    CHECK(hfr_cl_build_program(&rig.fx.ctx, files, 1, NULL, 1, &rig.program, &info, &rig.fx.err) == HFR_OK);
    CHECK(hfr_cl_build_kernel(rig.program, "hfr_primary", &rig.kernel, &rig.fx.err) == HFR_OK);
    test_top_down(&rig);
    test_oblique_centre(&rig);
    test_back_face(&rig);
    clReleaseKernel(rig.kernel);
    clReleaseProgram(rig.program);
    cl_fixture_close(&rig.fx);
    return test_report("test_primary_kernel");
}
