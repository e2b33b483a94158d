/* Compiler parity: every technique gives the same hit uv on the PoCL device and in the host
 * build of the same shared code, within 1e-5 texel (this checks compilers, not correctness). */
#define _DEFAULT_SOURCE
#include <stdlib.h>

#include "cl/cl_build.h"
#include "cl_fixture.h"
#include "render/height_pyramid.h"
#include "render/render_params.h"
#include "shared/hfr_primary.h"
#include "shared/hfr_technique.h"
#include "render/stages.h"
#include "test_util.h"

enum { W = 96, H = 64, TEX = 64 };

static float height[TEX * TEX];
static HfrHeightPyramid pyramid;

/* Smooth waves plus a step: both the refinements' easy and hard cases. */
static void make_height(void)
{
    for (int j = 0; j < TEX; j++)
        for (int i = 0; i < TEX; i++)
            height[j * TEX + i] = (float)(0.45 + 0.2 * sin(2 * M_PI * i / TEX) * cos(4 * M_PI * j / TEX) +
                                          ((i / 8 + j / 8) % 2 ? 0.3 : 0.0));
}

static void make_scene(HfrScene *s, int technique)
{
    memset(s, 0, sizeof *s);
    float pos[3] = {0.3f, 0.8f, 1.9f}, up[3] = {0, 1, 0};
    memcpy(s->camera.position, pos, sizeof pos);
    memcpy(s->camera.up, up, sizeof up);
    s->camera.fov_y_deg = 50.0f;
    s->camera.width = W;
    s->camera.height = H;
    s->surface.size[0] = s->surface.size[1] = 2.0f;
    s->surface.normal[1] = 1.0f;
    s->surface.tangent[0] = 1.0f;
    s->surface.uv_tiling[0] = s->surface.uv_tiling[1] = 2.0f;
    s->material.depth_scale = 0.15f;
    s->technique.id = (HfrTechniqueId)technique;
    s->technique.min_steps = 8;
    s->technique.max_steps = 32;
    s->technique.refine_kind = technique == HFR_TECHNIQUE_POM ? HFR_REFINE_SECANT
                             : technique == HFR_TECHNIQUE_RELIEF ? HFR_REFINE_BINARY : HFR_REFINE_NONE;
    s->technique.refine_steps = technique == HFR_TECHNIQUE_RELIEF ? 6 : 1;
    s->technique.reference_plane = 1.0f;
    s->technique.parallax_min_cos = 0.1f;
    s->technique.silhouettes = 1;
}

static HfrHit host_hit(const HfrRenderParams *p, const HfrBaseFrame *f, int x, int y)
{
    HfrHit base = hfr_primary_hit(f, p->technique.reference_plane);
    if (!(base.flags & HFR_HIT_FLAG_HIT))
        return base;
    HfrHeightField hf = {height, TEX, TEX, p->material.address, p->material.convention};
    HfrReliefRay ray = hfr_relief_ray(f, &p->material, &p->camera, hfr_primary_direction(&p->camera, x, y),
                                      p->technique.reference_plane);
    HfrMarchResult res = hfr_technique_march(&hf, pyramid.values, &pyramid.params, &ray, &p->technique);
    return hfr_technique_hit(&ray, &res, &p->material, &p->technique);
}

static void compare(ClFixture *fx, cl_kernel primary, cl_kernel march, int technique)
{
    HfrScene s;
    make_scene(&s, technique);
    HfrTextures tex;
    memset(&tex, 0, sizeof tex);
    tex.height = (HfrImage){TEX, TEX, 1, height};
    tex.has_height = 1;
    tex.albedo = tex.normal = (HfrImage){1, 1, 4, NULL};
    HfrRenderParams p;
    tex.pyramid = pyramid;
    hfr_render_params_make(&s, &tex, &p);
    HfrFrameBuffers b;
    memset(&b, 0, sizeof b);
    b.frames = cl_fixture_buffer(fx, sizeof(HfrBaseFrame) * W * H, NULL);
    b.hits = cl_fixture_buffer(fx, sizeof(HfrHit) * W * H, NULL);
    b.height = cl_fixture_buffer(fx, sizeof height, height);
    b.pyramid = cl_fixture_buffer(fx, (size_t)pyramid.params.total * sizeof(float), pyramid.values);
    size_t origin[2] = {0, 0}, size[2] = {W, H};
    CHECK(hfr_stage_primary_enqueue(fx->ctx.queue, primary, &p, &b, origin, size, NULL, &fx->err) == HFR_OK);
    CHECK(hfr_stage_march_enqueue(fx->ctx.queue, march, &p, &b, origin, size, NULL, &fx->err) == HFR_OK);
    static HfrHit dev[W * H];
    static HfrBaseFrame frames[W * H];
    CHECK(cl_fixture_read(fx, b.hits, sizeof dev, dev));
    CHECK(cl_fixture_read(fx, b.frames, sizeof frames, frames));
    int hits = 0, bad = 0, frames_differ = 0;
    double worst = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            /* the base frame: the same record from both compilers, to the bit */
            HfrBaseFrame f = hfr_primary_frame(&p.camera, &p.surface, x, y);
            frames_differ += memcmp(&f, &frames[y * W + x], sizeof f) != 0;
            HfrHit h = host_hit(&p, &f, x, y), d = dev[y * W + x];
            if (h.flags != d.flags) {
                bad++;
                continue;
            }
            if (!(h.flags & HFR_HIT_FLAG_HIT))
                continue;
            hits++;
            double e = fmax(fabs(h.u - d.u), fabs(h.v - d.v)) * TEX;
            worst = fmax(worst, e);
            bad += e > 1e-5 || h.fetches != d.fetches;
        }
    fprintf(stderr, "technique %d: %d hits, %d disagree, worst %.3g texel\n", technique, hits, bad, worst);
    CHECK(hits > W * H / 4);
    CHECK(bad == 0);
    CHECK(frames_differ == 0);
    clReleaseMemObject(b.frames);
    clReleaseMemObject(b.hits);
    clReleaseMemObject(b.height);
    clReleaseMemObject(b.pyramid);
}

int main(void)
{
    make_height();
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_height_pyramid_build(height, TEX, TEX, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT,
                                   &pyramid, &err) == HFR_OK);
    ClFixture fx;
    if (!cl_fixture_open(&fx))
        return 1;
    const char *files[] = {"primary.cl", "march.cl"};
    cl_program program = NULL;
    cl_kernel primary = NULL, march = NULL;
    HfrBuildInfo info;
    CHECK(hfr_cl_build_program(&fx.ctx, files, 2, NULL, 1, &program, &info, &fx.err) == HFR_OK);
    CHECK(hfr_cl_build_kernel(program, "hfr_primary", &primary, &fx.err) == HFR_OK);
    CHECK(hfr_cl_build_kernel(program, "hfr_march", &march, &fx.err) == HFR_OK);
    const int ids[] = {HFR_TECHNIQUE_PARALLAX, HFR_TECHNIQUE_PARALLAX_LIMITED, HFR_TECHNIQUE_STEEP, HFR_TECHNIQUE_POM,
                       HFR_TECHNIQUE_RELIEF, HFR_TECHNIQUE_EXACT};
    for (int i = 0; i < 6; i++)
        compare(&fx, primary, march, ids[i]);
    clReleaseKernel(primary);
    clReleaseKernel(march);
    clReleaseProgram(program);
    cl_fixture_close(&fx);
    hfr_height_pyramid_free(&pyramid);
    return test_report("test_march_parity");
}
