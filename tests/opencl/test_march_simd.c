/* The SIMD march (hfr_march_simd, march_simd.cl) against the per-pixel kernel (hfr_march) on
 * the same device: for every technique, over scenes with odd image sizes and odd tiles (so
 * packets have partial tails and start at any column), wrapped and clamped maps, power-of-two
 * and other map sizes, height and depth conventions, silhouettes on and off, the hits must
 * agree in flags and fetch counts and to 1e-5 texel in uv (they are in fact bit-identical:
 * the worst difference is printed). The packet march runs without the primary kernel, on a
 * buffer of garbage: it computes the base-quad hits itself and writes every pixel. Also checks the variant choice and its override. */
#define _DEFAULT_SOURCE
#include <stdlib.h>

#include "cl/cl_build.h"
#include "cl_fixture.h"
#include "render/height_pyramid.h"
#include "cl/kernel_variant.h"
#include "render/render_params.h"
#include "simd_test_scene.h"
#include "render/stages.h"
#include "shared/hfr_march_simd_lanes.h"
#include "test_util.h"

typedef struct Case {
    int width, height; /* image */
    int tex_w, tex_h;  /* height map */
    int tile_w, tile_h;
    int address, convention, silhouettes;
    float cam_y, cam_z;
} Case;

static const Case cases[] = {
    {97, 61, 64, 64, 40, 24, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT, 1, 0.8f, 1.9f},
    {97, 61, 64, 64, 97, 61, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT, 0, 0.8f, 1.9f},
    {83, 45, 60, 44, 33, 45, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_DEPTH, 1, 0.5f, 1.6f},
    {71, 53, 60, 44, 256, 256, HFR_ADDRESS_CLAMP_MODE, HFR_CONVENTION_HEIGHT, 0, 0.4f, 1.5f},
    {129, 37, 32, 48, 17, 19, HFR_ADDRESS_CLAMP_MODE, HFR_CONVENTION_DEPTH, 1, 1.6f, 0.9f},
    {89, 57, 128, 32, 29, 57, HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT, 1, 0.7f, 1.7f}, /* powers of two, not square */
};

/* The packet march's build under test: its lanes and blocks per work-item (what render.c sets in
 * HfrFrameBuffers for the program it built); 0: the header's defaults (no options). */
static int packet_lanes, packet_item_blocks;

typedef struct Maps {
    int w, h;
    float *height;
    HfrHeightPyramid pyramid;
} Maps;

/* The height pattern of simd_test_scene.h and its max-mipmap. */
static void make_maps(Maps *m, int w, int h, int address, int convention)
{
    m->w = w;
    m->h = h;
    m->height = malloc(sizeof(float) * (size_t)(w * h));
    for (int j = 0; j < h; j++)
        for (int i = 0; i < w; i++)
            m->height[j * w + i] = simd_test_height(i, j, w, h);
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_height_pyramid_build(m->height, w, h, address, convention, &m->pyramid, &err) == HFR_OK);
}

static void make_scene(HfrScene *s, const Case *c, int technique)
{
    simd_test_scene(s, c->width, c->height, c->cam_y, c->cam_z, c->address, c->convention);
    s->technique.id = (HfrTechniqueId)technique;
    s->technique.min_steps = 8;
    s->technique.max_steps = 32;
    s->technique.refine_kind = technique == HFR_TECHNIQUE_POM ? HFR_REFINE_SECANT
                             : technique == HFR_TECHNIQUE_RELIEF ? HFR_REFINE_BINARY : HFR_REFINE_NONE;
    s->technique.refine_steps = technique == HFR_TECHNIQUE_RELIEF ? 6 : (technique == HFR_TECHNIQUE_POM ? 3 : 1);
    s->technique.reference_plane = 0.9f;
    s->technique.parallax_min_cos = 0.1f;
    s->technique.silhouettes = c->silhouettes;
}

/* Runs primary + one march kernel over the image in tiles; reads the hits into out. */
static void run(ClFixture *fx, cl_kernel primary, cl_kernel march, const HfrRenderParams *p,
                const HfrFrameBuffers *b, const Case *c, HfrHit *out)
{
    for (int ty = 0; ty < c->height; ty += c->tile_h)
        for (int tx = 0; tx < c->width; tx += c->tile_w) {
            size_t origin[2] = {(size_t)tx, (size_t)ty};
            size_t size[2] = {(size_t)(c->width - tx < c->tile_w ? c->width - tx : c->tile_w),
                              (size_t)(c->height - ty < c->tile_h ? c->height - ty : c->tile_h)};
            if (primary) /* the packet march computes the base frames itself */
                CHECK(hfr_stage_primary_enqueue(fx->ctx.queue, primary, p, b, origin, size, NULL, &fx->err) == HFR_OK);
            CHECK(hfr_stage_march_enqueue(fx->ctx.queue, march, p, b, origin, size, NULL, &fx->err) == HFR_OK);
        }
    CHECK(cl_fixture_read(fx, b->hits, sizeof(HfrHit) * (size_t)(c->width * c->height), out));
}

static void compare(ClFixture *fx, cl_kernel primary, cl_kernel plain, cl_kernel simd,
                    const Case *c, const Maps *m, int technique)
{
    HfrScene s;
    make_scene(&s, c, technique);
    HfrTextures tex;
    memset(&tex, 0, sizeof tex);
    tex.height = (HfrImage){m->w, m->h, 1, m->height};
    tex.has_height = 1;
    tex.albedo = tex.normal = (HfrImage){1, 1, 4, NULL};
    tex.pyramid = m->pyramid;
    HfrRenderParams p;
    hfr_render_params_make(&s, &tex, &p);
    HfrFrameBuffers b;
    memset(&b, 0, sizeof b);
    b.simd_lanes = packet_lanes;
    b.simd_item_blocks = packet_item_blocks;
    size_t n = (size_t)(c->width * c->height);
    b.frames = cl_fixture_buffer(fx, sizeof(HfrBaseFrame) * n, NULL);
    b.hits = cl_fixture_buffer(fx, sizeof(HfrHit) * n, NULL);
    b.height = cl_fixture_buffer(fx, sizeof(float) * (size_t)(m->w * m->h), m->height);
    b.pyramid = cl_fixture_buffer(fx, (size_t)m->pyramid.params.total * sizeof(float), m->pyramid.values);
    HfrHit *a = malloc(sizeof(HfrHit) * n), *v = malloc(sizeof(HfrHit) * n);
    run(fx, primary, plain, &p, &b, c, a);
    /* garbage in the buffer first: the packet march must write every pixel itself */
    memset(v, 0xA5, sizeof(HfrHit) * n);
    CHECK(clEnqueueWriteBuffer(fx->ctx.queue, b.hits, CL_TRUE, 0, sizeof(HfrHit) * n, v, 0, NULL, NULL) == CL_SUCCESS);
    run(fx, NULL, simd, &p, &b, c, v);
    int hits = 0, bad = 0, identical = 0;
    double worst = 0;
    for (size_t i = 0; i < n; i++) {
        identical += memcmp(&a[i], &v[i], sizeof(HfrHit)) == 0;
        if (a[i].flags != v[i].flags || a[i].fetches != v[i].fetches || a[i].iterations != v[i].iterations) {
            bad++;
            continue;
        }
        if (!(a[i].flags & HFR_HIT_FLAG_HIT)) { /* a miss record: every field as hfr_march's */
            bad += memcmp(&a[i], &v[i], sizeof(HfrHit)) != 0;
            continue;
        }
        hits++;
        double e = fmax(fabs(a[i].u - v[i].u) * m->w, fabs(a[i].v - v[i].v) * m->h);
        worst = fmax(worst, e);
        bad += e > 1e-5;
    }
    fprintf(stderr, "%dx%d map %dx%d tiles %dx%d technique %d: %d hits, %d disagree, %zu of %zu bit-identical, worst %.3g texel\n",
            c->width, c->height, m->w, m->h, c->tile_w, c->tile_h, technique, hits, bad, (size_t)identical, n, worst);
    CHECK(hits > (int)n / 8);
    CHECK(bad == 0);
    CHECK(identical == (int)n); /* to the bit, misses and hits */
    free(a);
    free(v);
    clReleaseMemObject(b.frames);
    clReleaseMemObject(b.hits);
    clReleaseMemObject(b.height);
    clReleaseMemObject(b.pyramid);
}

/* The three kernels of one march program, built with `options` (NULL: none). */
typedef struct MarchKernels {
    cl_program program;
    cl_kernel primary, plain, simd;
} MarchKernels;

static void kernels_build(ClFixture *fx, const char *options, MarchKernels *k)
{
    const char *files[] = {"primary.cl", "march.cl", "march_simd.cl"};
    HfrBuildInfo info;
    memset(k, 0, sizeof *k);
    CHECK(hfr_cl_build_program(&fx->ctx, files, 3, options, 1, &k->program, &info, &fx->err) == HFR_OK);
    CHECK(hfr_cl_build_kernel(k->program, "hfr_primary", &k->primary, &fx->err) == HFR_OK);
    CHECK(hfr_cl_build_kernel(k->program, "hfr_march", &k->plain, &fx->err) == HFR_OK);
    CHECK(hfr_cl_build_kernel(k->program, "hfr_march_simd", &k->simd, &fx->err) == HFR_OK);
}

static void kernels_release(MarchKernels *k)
{
    clReleaseKernel(k->primary);
    clReleaseKernel(k->plain);
    clReleaseKernel(k->simd);
    clReleaseProgram(k->program);
}

/* march_simd.cl built with technique id forced through packet_fallback, against hfr_march. */
static void check_fallback(ClFixture *fx, int id)
{
    char options[64];
    snprintf(options, sizeof options, "-DHFR_PACKET_FALLBACK_ID=%d", id);
    MarchKernels k;
    kernels_build(fx, options, &k);
    Maps m;
    make_maps(&m, cases[0].tex_w, cases[0].tex_h, cases[0].address, cases[0].convention);
    fprintf(stderr, "fallback: ");
    compare(fx, k.primary, k.plain, k.simd, &cases[0], &m, id);
    hfr_height_pyramid_free(&m.pyramid);
    free(m.height);
    kernels_release(&k);
}

static void check_choice(void)
{
    HfrError err;
    hfr_error_clear(&err);
    HfrKernelVariant v;
    unsetenv("HFR_KERNEL_VARIANT");
    CHECK(hfr_kernel_variant_choose(CL_DEVICE_TYPE_CPU, &v, &err) == HFR_OK && v == HFR_KERNEL_VARIANT_SIMD);
    CHECK(hfr_kernel_variant_choose(CL_DEVICE_TYPE_GPU, &v, &err) == HFR_OK && v == HFR_KERNEL_VARIANT_PLAIN);
    setenv("HFR_KERNEL_VARIANT", "simd", 1);
    CHECK(hfr_kernel_variant_choose(CL_DEVICE_TYPE_GPU, &v, &err) == HFR_OK && v == HFR_KERNEL_VARIANT_SIMD);
    setenv("HFR_KERNEL_VARIANT", "plain", 1);
    CHECK(hfr_kernel_variant_choose(CL_DEVICE_TYPE_CPU, &v, &err) == HFR_OK && v == HFR_KERNEL_VARIANT_PLAIN);
    setenv("HFR_KERNEL_VARIANT", "vector", 1);
    CHECK(hfr_kernel_variant_choose(CL_DEVICE_TYPE_CPU, &v, &err) == HFR_ERR_INPUT);
    CHECK(strstr(err.message, "HFR_KERNEL_VARIANT") != NULL);
    unsetenv("HFR_KERNEL_VARIANT");
}

/* The packets sized to the device and lane refill (host/cl/simd_width.c): the 8-lane build, and
 * both widths with refill (a work-item's queue of HFR_SIMD_QUEUE_BLOCKS blocks, each lane taking
 * the queue's next pixel), give hfr_march's hits bit for bit on every case and technique. */
static void check_builds(ClFixture *fx)
{
    static const struct { int lanes, refill; } builds[] = {{8, 0}, {16, 1}, {8, 1}};
    const int ids[] = {HFR_TECHNIQUE_PARALLAX, HFR_TECHNIQUE_STEEP, HFR_TECHNIQUE_POM,
                       HFR_TECHNIQUE_RELIEF, HFR_TECHNIQUE_EXACT, HFR_TECHNIQUE_NORMAL};
    for (size_t i = 0; i < sizeof builds / sizeof builds[0]; i++) {
        char options[96];
        snprintf(options, sizeof options, "-DHFR_SIMD_LANES=%d -DHFR_SIMD_REFILL=%d", builds[i].lanes,
                 builds[i].refill);
        MarchKernels k;
        kernels_build(fx, options, &k);
        packet_lanes = builds[i].lanes;
        packet_item_blocks = builds[i].refill ? HFR_SIMD_QUEUE_BLOCKS : 1;
        for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
            Maps m;
            make_maps(&m, cases[c].tex_w, cases[c].tex_h, cases[c].address, cases[c].convention);
            fprintf(stderr, "%s: ", options);
            for (int t = 0; t < (int)(sizeof ids / sizeof ids[0]); t++)
                compare(fx, k.primary, k.plain, k.simd, &cases[c], &m, ids[t]);
            hfr_height_pyramid_free(&m.pyramid);
            free(m.height);
        }
        kernels_release(&k);
    }
    packet_lanes = packet_item_blocks = 0;
}

int main(void)
{
    check_choice();
    ClFixture fx;
    if (!cl_fixture_open(&fx))
        return 1;
    MarchKernels k;
    kernels_build(&fx, NULL, &k);
    CHECK(hfr_kernel_variant_of(k.plain) == HFR_KERNEL_VARIANT_PLAIN);
    CHECK(hfr_kernel_variant_of(k.simd) == HFR_KERNEL_VARIANT_SIMD);
    /* flat and normal: the base points, which the packet kernel computes from the quad itself */
    const int ids[] = {HFR_TECHNIQUE_FLAT, HFR_TECHNIQUE_NORMAL, HFR_TECHNIQUE_PARALLAX,
                       HFR_TECHNIQUE_PARALLAX_LIMITED, HFR_TECHNIQUE_STEEP, HFR_TECHNIQUE_POM,
                       HFR_TECHNIQUE_RELIEF, HFR_TECHNIQUE_EXACT};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        Maps m;
        make_maps(&m, cases[c].tex_w, cases[c].tex_h, cases[c].address, cases[c].convention);
        for (int i = 0; i < (int)(sizeof ids / sizeof ids[0]); i++)
            compare(&fx, k.primary, k.plain, k.simd, &cases[c], &m, ids[i]);
        hfr_height_pyramid_free(&m.pyramid);
        free(m.height);
    }
    kernels_release(&k);
    /* the per-lane fallback of a technique with no packet code: pom (a search) and exact (the
     * max-mipmap's buffers and params) forced through it give the per-pixel kernel's hits */
    const int forced[] = {HFR_TECHNIQUE_POM, HFR_TECHNIQUE_EXACT};
    for (int i = 0; i < 2; i++)
        check_fallback(&fx, forced[i]);
    check_builds(&fx);
    cl_fixture_close(&fx);
    return test_report("test_march_simd");
}
