/* Every id of the technique table (kernels/shared/hfr_technique_table.h) through both march
 * kernels on the device: the per-pixel one (hfr_march, after hfr_primary) and the packet one
 * (hfr_march_simd). A per-pixel technique must reach its path in each (its algorithm, or for
 * flat and normal the base point); a rasterized one, or a row added without its case in
 * hfr_technique_march or hfr_march_simd, comes back as misses marked HFR_HIT_NO_PATH, never as
 * another technique's search. */
#define _DEFAULT_SOURCE
#include <stdlib.h>

#include "cl/cl_build.h"
#include "cl_fixture.h"
#include "render/height_pyramid.h"
#include "render/render_params.h"
#include "simd_test_scene.h"
#include "render/stages.h"
#include "test_util.h"

enum { W = 37, H = 29, MAP = 32 };

typedef struct Kernels {
    cl_kernel primary, plain, simd;
} Kernels;

typedef struct Setup {
    float height[MAP * MAP];
    HfrHeightPyramid pyramid;
    HfrFrameBuffers b;
} Setup;

static void setup_open(ClFixture *fx, Setup *s)
{
    for (int j = 0; j < MAP; j++)
        for (int i = 0; i < MAP; i++)
            s->height[j * MAP + i] = simd_test_height(i, j, MAP, MAP);
    CHECK(hfr_height_pyramid_build(s->height, MAP, MAP, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT,
                                   &s->pyramid, &fx->err) == HFR_OK);
    memset(&s->b, 0, sizeof s->b);
    s->b.frames = cl_fixture_buffer(fx, sizeof(HfrBaseFrame) * W * H, NULL);
    s->b.hits = cl_fixture_buffer(fx, sizeof(HfrHit) * W * H, NULL);
    s->b.height = cl_fixture_buffer(fx, sizeof s->height, s->height);
    s->b.pyramid = cl_fixture_buffer(fx, (size_t)s->pyramid.params.total * sizeof(float), s->pyramid.values);
}

static void setup_close(Setup *s)
{
    clReleaseMemObject(s->b.frames);
    clReleaseMemObject(s->b.hits);
    clReleaseMemObject(s->b.height);
    clReleaseMemObject(s->b.pyramid);
    hfr_height_pyramid_free(&s->pyramid);
}

static void params_of(const Setup *s, int id, HfrRenderParams *p)
{
    HfrScene scene;
    simd_test_scene(&scene, W, H, 0.8f, 1.9f, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT);
    scene.technique.id = (HfrTechniqueId)id;
    scene.technique.min_steps = 8;
    scene.technique.max_steps = 32;
    scene.technique.refine_kind = HFR_REFINE_BINARY;
    scene.technique.refine_steps = 6;
    scene.technique.reference_plane = 1.0f;
    scene.technique.parallax_min_cos = 0.1f;
    HfrTextures tex;
    memset(&tex, 0, sizeof tex);
    tex.height = (HfrImage){MAP, MAP, 1, (float *)s->height};
    tex.has_height = 1;
    tex.albedo = tex.normal = (HfrImage){1, 1, 4, NULL};
    tex.pyramid = s->pyramid;
    hfr_render_params_make(&scene, &tex, p);
}

/* Marches the frame with one kernel (primary first unless NULL) and counts the pixels hit and
 * those marked as having no path. */
static void march(ClFixture *fx, cl_kernel primary, cl_kernel kernel, const HfrRenderParams *p,
                  const Setup *s, int *hits, int *no_path)
{
    size_t origin[2] = {0, 0}, size[2] = {W, H};
    if (primary)
        CHECK(hfr_stage_primary_enqueue(fx->ctx.queue, primary, p, &s->b, origin, size, NULL, &fx->err) == HFR_OK);
    CHECK(hfr_stage_march_enqueue(fx->ctx.queue, kernel, p, &s->b, origin, size, NULL, &fx->err) == HFR_OK);
    static HfrHit out[W * H];
    CHECK(cl_fixture_read(fx, s->b.hits, sizeof out, out));
    *hits = *no_path = 0;
    for (int i = 0; i < W * H; i++) {
        *hits += (out[i].flags & HFR_HIT_FLAG_HIT) != 0u;
        *no_path += out[i].iterations == HFR_HIT_NO_PATH;
    }
}

static void check_id(ClFixture *fx, const Kernels *k, const Setup *s, int id)
{
    HfrRenderParams p;
    params_of(s, id, &p);
    int marches = hfr_technique_has(id, HFR_TRAIT_MARCHES), hits[2], no_path[2];
    march(fx, k->primary, k->plain, &p, s, &hits[0], &no_path[0]);
    march(fx, NULL, k->simd, &p, s, &hits[1], &no_path[1]);
    fprintf(stderr, "technique %d (%s, marches %d): plain %d hits %d no path, packet %d hits %d no path\n",
            id, hfr_scene_technique_name(id), marches, hits[0], no_path[0], hits[1], no_path[1]);
    /* flat and normal do not march but keep the base point, which is a hit; only a rasterized
     * technique (or an id nobody wired) has no path through the march stage */
    int per_pixel = !hfr_technique_has(id, HFR_TRAIT_RASTERIZED);
    for (int v = 0; v < 2; v++) {
        CHECK(per_pixel ? (no_path[v] == 0 && hits[v] > W * H / 8) : (no_path[v] > 0 && hits[v] == 0));
    }
}

int main(void)
{
    ClFixture fx;
    if (!cl_fixture_open(&fx))
        return 1;
    const char *files[] = {"primary.cl", "march.cl", "march_simd.cl"};
    cl_program program = NULL;
    Kernels k = {NULL, NULL, NULL};
    HfrBuildInfo info;
    CHECK(hfr_cl_build_program(&fx.ctx, files, 3, NULL, 1, &program, &info, &fx.err) == HFR_OK);
    CHECK(hfr_cl_build_kernel(program, "hfr_primary", &k.primary, &fx.err) == HFR_OK);
    CHECK(hfr_cl_build_kernel(program, "hfr_march", &k.plain, &fx.err) == HFR_OK);
    CHECK(hfr_cl_build_kernel(program, "hfr_march_simd", &k.simd, &fx.err) == HFR_OK);
    Setup *s = malloc(sizeof *s);
    setup_open(&fx, s);
    for (int id = 0; id < HFR_TECHNIQUE_COUNT; id++)
        check_id(&fx, &k, s, id);
    setup_close(s);
    free(s);
    clReleaseKernel(k.primary);
    clReleaseKernel(k.plain);
    clReleaseKernel(k.simd);
    clReleaseProgram(program);
    cl_fixture_close(&fx);
    return test_report("test_technique_dispatch");
}
