#include "bench/bench_embree.h"

#include <stdio.h>
#include <string.h>

#ifndef HFR_HAVE_EMBREE

int hfr_bench_embree_available(char *why, size_t size)
{
    snprintf(why, size, "not available: hfr was built without Embree 3 (Debian libembree-dev, "
             "found at configure time)");
    return 0;
}

HfrStatus hfr_bench_embree_open(const HfrScene *scene, HfrBenchEmbree *e, HfrError *err)
{
    memset(e, 0, sizeof *e);
    return hfr_error_set(err, HFR_ERR_INPUT, "%s: Embree: not in this build", scene->path);
}

HfrStatus hfr_bench_embree_trace(HfrBenchEmbree *e, double *ms, long *hits, float *depth, HfrError *err)
{
    (void)e, (void)ms, (void)hits, (void)depth;
    return hfr_error_set(err, HFR_ERR_INTERNAL, "Embree: not in this build");
}

void hfr_bench_embree_close(HfrBenchEmbree *e) { memset(e, 0, sizeof *e); }

#else

#include <embree3/rtcore.h>
#include <math.h>
#include <omp.h>
#include <stdlib.h>

#include "base/cpu_affinity.h"
#include "render/render_params.h"
#include "render/textures.h"
#include "shared/hfr_primary.h"
#include "shared/hfr_sample.h"
#include "shared/hfr_shading.h"

int hfr_bench_embree_available(char *why, size_t size)
{
    snprintf(why, size, "Embree %s", RTC_VERSION_STRING);
    return 1;
}

/* The texel-centre vertices [i0, i1] x [j0, j1] of the height map (indices outside the map
 * addressed as the sampler does: wrap or clamp) on the quad, and the triangles between them. */
typedef struct Grid {
    int i0, i1, j0, j1;
} Grid;

static HfrStatus embree_fail(RTCDevice device, const char *what, HfrError *err)
{
    return hfr_error_set(err, HFR_ERR_INTERNAL, "Embree: %s failed (error %d)", what,
                         (int)rtcGetDeviceError(device));
}

/* World position of texel centre (i, j) raised to its elevation, as hfr's surface: the quad
 * point of tiled uv ((i + 0.5) / w, (j + 0.5) / h) moved (elevation - reference_plane) x
 * depth_scale along N (primary.h maps uv to the quad; hfr_relief.h the relief onto it). */
static void vertex(const HfrRenderParams *p, const HfrImage *map, int i, int j, float *out)
{
    const HfrSurfaceParams *q = &p->surface;
    int w = map->width, h = map->height, a = p->material.address;
    float e = hfr_elevation(map->pixels[hfr_texel_index(j, h, a) * w + hfr_texel_index(i, w, a)],
                            p->material.convention);
    float s = ((float)i + 0.5f) / (float)w / q->size_tiling.z - 0.5f;
    float r = ((float)j + 0.5f) / (float)h / q->size_tiling.w - 0.5f;
    float lift = (e - p->technique.reference_plane) * p->material.depth_scale;
    const hfr_float4 *c = &q->center, *t = &q->tangent, *b = &q->bitangent, *n = &q->normal;
    out[0] = c->x + t->x * (s * q->size_tiling.x) + b->x * (r * q->size_tiling.y) + n->x * lift;
    out[1] = c->y + t->y * (s * q->size_tiling.x) + b->y * (r * q->size_tiling.y) + n->y * lift;
    out[2] = c->z + t->z * (s * q->size_tiling.x) + b->z * (r * q->size_tiling.y) + n->z * lift;
}

static HfrStatus mesh(RTCDevice device, RTCScene into, const HfrRenderParams *p, const HfrImage *map,
                      Grid g, double *triangles, HfrError *err)
{
    int nx = g.i1 - g.i0 + 1, ny = g.j1 - g.j0 + 1;
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    float *v = geom ? rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                              3 * sizeof(float), (size_t)nx * (size_t)ny) : NULL;
    unsigned *idx = geom ? rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                   3 * sizeof(unsigned), 2 * (size_t)(nx - 1) * (size_t)(ny - 1)) : NULL;
    if (!v || !idx) {
        if (geom)
            rtcReleaseGeometry(geom);
        return embree_fail(device, "the height map's triangle buffers", err);
    }
#pragma omp parallel for schedule(static)
    for (int y = 0; y < ny; y++)
        for (int x = 0; x < nx; x++) {
            vertex(p, map, g.i0 + x, g.j0 + y, v + 3 * ((size_t)y * nx + x));
            if (x + 1 >= nx || y + 1 >= ny)
                continue;
            unsigned a = (unsigned)(y * nx + x), b = a + 1, c = a + (unsigned)nx, d = c + 1;
            unsigned *tri = idx + 6 * ((size_t)y * (nx - 1) + x);
            tri[0] = a, tri[1] = b, tri[2] = d, tri[3] = a, tri[4] = d, tri[5] = c;
        }
    rtcCommitGeometry(geom);
    rtcAttachGeometry(into, geom);
    rtcReleaseGeometry(geom);
    *triangles = 2.0 * (nx - 1) * (double)(ny - 1);
    return HFR_OK;
}

/* One copy of the period scene, moved by (k, l) uv periods along the quad. */
static void instance(RTCDevice device, RTCScene top, RTCScene period, const HfrSurfaceParams *q,
                     int k, int l)
{
    float du = q->size_tiling.x / q->size_tiling.z * (float)k, dv = q->size_tiling.y / q->size_tiling.w * (float)l;
    float xfm[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, /* columns, then the translation */
                     q->tangent.x * du + q->bitangent.x * dv, q->tangent.y * du + q->bitangent.y * dv,
                     q->tangent.z * du + q->bitangent.z * dv};
    RTCGeometry inst = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(inst, period);
    rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    rtcCommitGeometry(inst);
    rtcAttachGeometry(top, inst);
    rtcReleaseGeometry(inst);
}

/* A wrapping map: one period and a cell (texel centres -1..w, from half a texel before the
 * period to half a texel after it), instanced over every uv tile the quad touches, so that
 * neighbouring copies overlap by one cell (1/w of the triangles) and no seam is left open. A
 * clamped map does not repeat: one mesh over the whole chart. */
static HfrStatus build(HfrBenchEmbree *e, const HfrRenderParams *p, const HfrImage *map, HfrError *err)
{
    RTCDevice device = e->device;
    const HfrSurfaceParams *q = &p->surface;
    int tu = (int)ceilf(q->size_tiling.z), tv = (int)ceilf(q->size_tiling.w);
    e->scene = rtcNewScene(device);
    if (p->material.address == HFR_ADDRESS_CLAMP_MODE) {
        Grid g = {-1, (int)ceilf(q->size_tiling.z * map->width), -1, (int)ceilf(q->size_tiling.w * map->height)};
        return mesh(device, e->scene, p, map, g, &e->triangles, err);
    }
    e->mesh = rtcNewScene(device);
    Grid g = {-1, map->width, -1, map->height};
    if (mesh(device, e->mesh, p, map, g, &e->triangles, err) != HFR_OK)
        return err->status;
    rtcCommitScene(e->mesh);
    for (int l = 0; l < tv; l++)
        for (int k = 0; k < tu; k++, e->instances++)
            instance(device, e->scene, e->mesh, q, k, l);
    return HFR_OK;
}

HfrStatus hfr_bench_embree_open(const HfrScene *scene, HfrBenchEmbree *e, HfrError *err)
{
    memset(e, 0, sizeof *e);
    HfrTextures tex;
    if (hfr_textures_load_images(scene, &tex, err) != HFR_OK)
        return err->status;
    HfrRenderParams *p = calloc(1, sizeof *p);
    e->params = p;
    e->width = scene->camera.width;
    e->height = scene->camera.height;
    double t0 = omp_get_wtime();
    e->device = rtcNewDevice(NULL);
    if (!p || !e->device)
        hfr_error_set(err, HFR_ERR_INTERNAL, "Embree: rtcNewDevice failed (error %d)",
                      (int)rtcGetDeviceError(NULL));
    else {
        hfr_render_params_make(scene, &tex, p);
        if (build(e, p, &tex.height, err) == HFR_OK) {
            rtcCommitScene(e->scene);
            if (rtcGetDeviceError(e->device) != RTC_ERROR_NONE)
                embree_fail(e->device, "building the BVH", err);
        }
        e->packet = rtcGetDeviceProperty(e->device, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED) ? 16 : 8;
    }
    e->build_ms = 1e3 * (omp_get_wtime() - t0);
    hfr_textures_free(&tex);
    if (err->status != HFR_OK)
        hfr_bench_embree_close(e);
    return err->status;
}

/* A packet of N rays over a BW-wide block of pixels at (bx, by): Embree's packet call, the
 * coherent flag set (neighbouring primary rays). Returns the rays that hit. */
#define HFR_EMBREE_PACKET(N, BW)                                                                 \
    static long trace##N(const HfrBenchEmbree *e, const HfrCameraParams *cam, int bx, int by,   \
                         float *depth)                                                          \
    {                                                                                           \
        struct RTCRayHit##N rh;                                                                 \
        /* Embree reads the mask with aligned vector loads: N ints on a 4N-byte boundary (an  \
         * ASan stack's layout left it unaligned: SEGV inside rtcIntersect16) */               \
        _Alignas(4 * N) int valid[N];                                                           \
        for (int k = 0; k < N; k++) {                                                           \
            int x = bx + k % BW, y = by + k / BW;                                               \
            hfr_float4 d = hfr_primary_direction(cam, x, y);                                    \
            valid[k] = x < e->width && y < e->height ? -1 : 0;                                  \
            rh.ray.org_x[k] = cam->position.x, rh.ray.org_y[k] = cam->position.y;               \
            rh.ray.org_z[k] = cam->position.z, rh.ray.tnear[k] = 0.0f;                          \
            rh.ray.dir_x[k] = d.x, rh.ray.dir_y[k] = d.y, rh.ray.dir_z[k] = d.z;                \
            rh.ray.time[k] = 0.0f, rh.ray.tfar[k] = INFINITY, rh.ray.mask[k] = ~0u;             \
            rh.ray.id[k] = (unsigned)k, rh.ray.flags[k] = 0u;                                   \
            rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;                                         \
            rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;                                      \
        }                                                                                       \
        struct RTCIntersectContext ctx;                                                         \
        rtcInitIntersectContext(&ctx);                                                          \
        ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;                                        \
        rtcIntersect##N(valid, (RTCScene)e->scene, &ctx, &rh);                                  \
        long hits = 0;                                                                          \
        for (int k = 0; k < N; k++) {                                                           \
            int x = bx + k % BW, y = by + k / BW, hit = rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID; \
            if (!valid[k])                                                                      \
                continue;                                                                       \
            hits += hit;                                                                        \
            if (depth) /* the rays' forward component is 1: t is camera depth */                \
                depth[(size_t)y * (size_t)e->width + (size_t)x] = hit ? rh.ray.tfar[k] : INFINITY; \
        }                                                                                       \
        return hits;                                                                            \
    }
HFR_EMBREE_PACKET(8, 4)
HFR_EMBREE_PACKET(16, 4)

HfrStatus hfr_bench_embree_trace(HfrBenchEmbree *e, double *ms, long *hits, float *depth, HfrError *err)
{
    const HfrCameraParams *cam = &((const HfrRenderParams *)e->params)->camera;
    int bh = e->packet / 4, cols = (e->width + 3) / 4, rows = (e->height + bh - 1) / bh;
    long count = 0;
    hfr_cpu_affinity_openmp_begin(); /* thread i on CPU i, as the native renderer's */
    double t0 = omp_get_wtime();
#pragma omp parallel for schedule(dynamic, 4) reduction(+ : count)
    for (int r = 0; r < rows; r++)
        for (int c = 0; c < cols; c++)
            count += e->packet == 16 ? trace16(e, cam, 4 * c, bh * r, depth) : trace8(e, cam, 4 * c, bh * r, depth);
    *ms = 1e3 * (omp_get_wtime() - t0);
    hfr_cpu_affinity_openmp_end();
    *hits = count;
    if (rtcGetDeviceError(e->device) != RTC_ERROR_NONE)
        return embree_fail(e->device, "rtcIntersect", err);
    return HFR_OK;
}

void hfr_bench_embree_close(HfrBenchEmbree *e)
{
    if (e->scene)
        rtcReleaseScene(e->scene);
    if (e->mesh)
        rtcReleaseScene(e->mesh);
    if (e->device)
        rtcReleaseDevice(e->device);
    free(e->params);
    memset(e, 0, sizeof *e);
}

#endif
