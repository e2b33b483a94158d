/* Shading on the device against closed-form Blinn-Phong values: flat, normal map, and the
 * normal derived from a linear ramp height map (height and depth conventions). */
#include "cl/cl_build.h"
#include "cl_fixture.h"
#include "render/render_params.h"
#include "shared/hfr_primary.h"
#include "render/stages.h"
#include "test_util.h"

enum { W = 5, H = 5 };

typedef struct Rig {
    ClFixture fx;
    cl_program program;
    cl_kernel kernel;
} Rig;

static cl_mem upload(Rig *rig, const HfrImage *img)
{
    return cl_fixture_buffer(&rig->fx, (size_t)img->width * (size_t)img->height *
                                           (size_t)img->channels * sizeof(float), img->pixels);
}

/* Shades a W x H hit buffer whose every pixel hits (u, v) at depth 2. */
static void run_shade(Rig *rig, const HfrRenderParams *p, const HfrTextures *tex, float u, float v,
                      float rgba[W * H][4], HfrHit out_hits[W * H])
{
    HfrHit hits[W * H];
    memset(hits, 0, sizeof hits);
    for (int i = 0; i < W * H; i++) {
        hits[i].u = u;
        hits[i].v = v;
        hits[i].depth = 2.0f;
        hits[i].flags = i == 0 ? 0u : HFR_HIT_FLAG_HIT; /* pixel 0 misses */
    }
    HfrBaseFrame frames[W * H]; /* the quad's frame at every pixel */
    for (int i = 0; i < W * H; i++)
        frames[i] = hfr_primary_quad_frame(&p->surface);
    HfrFrameBuffers b;
    memset(&b, 0, sizeof b); /* no pyramid: these scenes never use the exact technique */
    b.frames = cl_fixture_buffer(&rig->fx, sizeof frames, frames);
    b.hits = cl_fixture_buffer(&rig->fx, sizeof hits, hits);
    b.rgba = cl_fixture_buffer(&rig->fx, sizeof(float) * 4 * W * H, NULL);
    b.height = upload(rig, &tex->height);
    b.albedo = upload(rig, &tex->albedo);
    b.normal = upload(rig, &tex->normal);
    size_t origin[2] = {0, 0}, size[2] = {W, H};
    CHECK(hfr_stage_shade_enqueue(rig->fx.ctx.queue, rig->kernel, p, &b, origin, size, NULL,
                                  &rig->fx.err) == HFR_OK);
    CHECK(cl_fixture_read(&rig->fx, b.rgba, sizeof(float) * 4 * W * H, rgba));
    CHECK(cl_fixture_read(&rig->fx, b.hits, sizeof hits, out_hits));
    cl_mem all[] = {b.frames, b.hits, b.rgba, b.height, b.albedo, b.normal};
    for (int i = 0; i < 6; i++)
        clReleaseMemObject(all[i]);
}

static float one_texel[4];

static void flat_textures(HfrTextures *t)
{
    memset(t, 0, sizeof *t);
    HfrImage one = {1, 1, 4, one_texel};
    t->height = t->albedo = t->normal = one;
    t->height.channels = 1;
}

/* Camera straight above (0,2,0), quad y-up of size 2, light straight down, radiance 2. */
static void base_scene(HfrScene *s)
{
    memset(s, 0, sizeof *s);
    s->camera.position[1] = 2.0f;
    s->camera.up[2] = -1.0f;
    s->camera.fov_y_deg = 60.0f;
    s->camera.width = W;
    s->camera.height = H;
    s->surface.size[0] = s->surface.size[1] = 2.0f;
    s->surface.normal[1] = 1.0f;
    s->surface.tangent[0] = 1.0f;
    s->surface.uv_tiling[0] = s->surface.uv_tiling[1] = 1.0f;
    s->surface.address = HFR_ADDRESS_CLAMP_MODE;
    float albedo[3] = {0.5f, 0.25f, 1.0f};
    memcpy(s->material.albedo_color, albedo, sizeof albedo);
    s->material.depth_scale = 0.2f;
    s->material.shininess = 8.0f;
    s->light.direction[1] = -1.0f;
    s->light.color[0] = s->light.color[1] = s->light.color[2] = 1.0f;
    s->light.intensity = 2.0f;
    s->light.ambient = 0.1f;
    s->background[0] = 0.25f;
    s->technique.id = HFR_TECHNIQUE_FLAT;
}

static void check_rgb(const float c[4], double r, double g, double b, double tol)
{
    CHECK_NEAR(c[0], r, tol);
    CHECK_NEAR(c[1], g, tol);
    CHECK_NEAR(c[2], b, tol);
}

static void test_flat(Rig *rig)
{
    HfrScene s;
    base_scene(&s);
    HfrTextures t;
    flat_textures(&t);
    HfrRenderParams p;
    hfr_render_params_make(&s, &t, &p);
    float rgba[W * H][4];
    HfrHit hits[W * H];
    run_shade(rig, &p, &t, 0.5f, 0.5f, rgba, hits);
    check_rgb(rgba[0], 0.25, 0, 0, 0); /* a miss: background, alpha 0 */
    CHECK(rgba[0][3] == 0.0f);
    /* N.L = 1: albedo (0.1 + 2) */
    check_rgb(rgba[12], 0.5 * 2.1, 0.25 * 2.1, 1.0 * 2.1, 1e-5);
    CHECK(rgba[12][3] == 1.0f);
    /* specular 0.5 seen from the reflection direction at the centre: N.H = 1 */
    s.material.specular = 0.5f;
    hfr_render_params_make(&s, &t, &p);
    run_shade(rig, &p, &t, 0.5f, 0.5f, rgba, hits);
    check_rgb(rgba[12], 0.5 * 2.1 + 1.0, 0.25 * 2.1 + 1.0, 2.1 + 1.0, 1e-5);
}

/* A constant normal map (0.6, 0, 0.8): N.L = 0.8 under the overhead light. */
static void test_normal_map(Rig *rig)
{
    HfrScene s;
    base_scene(&s);
    s.technique.id = HFR_TECHNIQUE_NORMAL;
    HfrTextures t;
    flat_textures(&t);
    float texels[4 * 4];
    for (int i = 0; i < 4; i++) {
        texels[4 * i + 0] = 0.8f;
        texels[4 * i + 1] = 0.5f;
        texels[4 * i + 2] = 0.9f;
        texels[4 * i + 3] = 1.0f;
    }
    t.normal = (HfrImage){2, 2, 4, texels};
    t.has_normal = 1;
    HfrRenderParams p;
    hfr_render_params_make(&s, &t, &p);
    float rgba[W * H][4];
    HfrHit hits[W * H];
    run_shade(rig, &p, &t, 0.3f, 0.7f, rgba, hits);
    check_rgb(rgba[7], 0.5 * (0.1 + 1.6), 0.25 * (0.1 + 1.6), 0.1 + 1.6, 1e-5);
}

/* Height texel (i, j) = 0.1 i on an 8 x 4 map: inside, the bilinear surface is linear with
 * slope 0.1 per texel, so the central difference is exact: world gradient
 * g = depth_scale * 0.1 / texel_width = 0.2 * 0.1 / 0.25 = 0.08 and the normal is
 * (-g, 0, 1) / sqrt(1 + g^2). Light travelling along (-0.6, -0.8, 0) comes from
 * tangent-space direction (0.6, 0, 0.8): N.L = (0.8 - 0.6 g) / sqrt(1 + g^2); a depth map
 * flips g. */
static void test_height_ramp(Rig *rig, HfrHeightConvention convention)
{
    HfrScene s;
    base_scene(&s);
    s.technique.id = HFR_TECHNIQUE_NORMAL;
    s.material.convention = convention;
    s.light.direction[0] = -0.6f;
    s.light.direction[1] = -0.8f;
    HfrTextures t;
    flat_textures(&t);
    float texels[8 * 4];
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 8; i++)
            texels[j * 8 + i] = 0.1f * (float)i;
    t.height = (HfrImage){8, 4, 1, texels};
    t.has_height = 1;
    HfrRenderParams p;
    hfr_render_params_make(&s, &t, &p);
    float rgba[W * H][4];
    HfrHit hits[W * H];
    float u = 0.45f, v = 0.5f;
    run_shade(rig, &p, &t, u, v, rgba, hits);
    double g = (convention == HFR_CONVENTION_DEPTH ? -1 : 1) * 0.08;
    double n_dot_l = (0.8 - 0.6 * g) / sqrt(1 + g * g);
    check_rgb(rgba[6], 0.5 * (0.1 + 2 * n_dot_l), 0.25 * (0.1 + 2 * n_dot_l), 0.1 + 2 * n_dot_l, 1e-5);
}

int main(void)
{
    Rig rig;
    if (!cl_fixture_open(&rig.fx))
        return 1;
    const char *files[] = {"shade.cl"};
    HfrBuildInfo info;
    CHECK(hfr_cl_build_program(&rig.fx.ctx, files, 1, NULL, 1, &rig.program, &info, &rig.fx.err) == HFR_OK);
    CHECK(hfr_cl_build_kernel(rig.program, "hfr_shade", &rig.kernel, &rig.fx.err) == HFR_OK);
    test_flat(&rig);
    test_normal_map(&rig);
    test_height_ramp(&rig, HFR_CONVENTION_HEIGHT);
    test_height_ramp(&rig, HFR_CONVENTION_DEPTH);
    clReleaseKernel(rig.kernel);
    clReleaseProgram(rig.program);
    cl_fixture_close(&rig.fx);
    return test_report("test_shade_kernel");
}
