#include "render/tess/tess_plan.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shared/hfr_raster.h"
#include "shared/hfr_tess.h"

/* World lifts of the relief's bottom (elevation 0) and top (1) surfaces over the quad. */
static void relief_lifts(const HfrRenderParams *p, float lift[2])
{
    lift[0] = (0.0f - p->technique.reference_plane) * p->material.depth_scale;
    lift[1] = (1.0f - p->technique.reference_plane) * p->material.depth_scale;
}

/* Raster position of a point; 0 when it lies behind the near plane. */
static int project(const HfrRenderParams *p, hfr_float4 world, float xy[2])
{
    hfr_float4 c = hfr_raster_clip_coords(&p->camera, world);
    if (!(c.z > p->camera.near_z))
        return 0;
    xy[0] = (c.x / c.z + 1.0f) * 0.5f * (float)p->camera.frame_width; /* a crop dices as its frame */
    xy[1] = (1.0f - c.y / c.z) * 0.5f * (float)p->camera.frame_height;
    return 1;
}

/* Reyes-style dicing rate (Cook et al. 1987): the edge's longest projection over the relief's
 * top and bottom surfaces, over the target micro-edge length. An edge reaching behind the
 * camera gets the most segments. */
int hfr_tess_plan_edge_factor(const HfrRenderParams *p, int s0, int r0, int s1, int r1, int den,
                              float pixels)
{
    float lift[2], longest = 0.0f;
    relief_lifts(p, lift);
    for (int k = 0; k < 2; k++) {
        float a[2], b[2];
        if (!project(p, hfr_tess_point(&p->surface, (float)s0 / (float)den, (float)r0 / (float)den, lift[k]), a) ||
            !project(p, hfr_tess_point(&p->surface, (float)s1 / (float)den, (float)r1 / (float)den, lift[k]), b))
            return HFR_TESS_MAX_EDGE_FACTOR;
        longest = fmaxf(longest, hypotf(b[0] - a[0], b[1] - a[1]));
    }
    double f = ceil((double)longest / (double)pixels);
    return f < 1.0 ? 1 : (f > HFR_TESS_MAX_EDGE_FACTOR ? HFR_TESS_MAX_EDGE_FACTOR : (int)f);
}

/* Frustum culling: the patch's relief lies in the box over its rectangle between the bottom
 * and top lifts; it is culled when all 8 corners are outside one plane of the view volume
 * (the screen's four sides and the near plane). */
static int culled(const HfrRenderParams *p, const HfrTessPatch *t)
{
    float lift[2];
    relief_lifts(p, lift);
    int outside[5] = {0, 0, 0, 0, 0};
    for (int k = 0; k < 8; k++) {
        float s = (float)((k & 1) ? t->s1 : t->s0) / (float)t->den;
        float r = (float)((k & 2) ? t->r1 : t->r0) / (float)t->den;
        hfr_float4 c = hfr_raster_clip_coords(&p->camera, hfr_tess_point(&p->surface, s, r, lift[k >> 2]));
        float plane[5] = {c.z - p->camera.near_z, c.z - c.x, c.z + c.x, c.z - c.y, c.z + c.y};
        for (int q = 0; q < 5; q++)
            outside[q] += plane[q] < 0.0f;
    }
    for (int q = 0; q < 5; q++)
        if (outside[q] == 8)
            return 1;
    return 0;
}

/* Uniform dicing: the level x level grid over the quad, cut into at most HFR_TESS_PATCH_GRID
 * patches a side along its own lines, so every patch is a regular grid matching its
 * neighbours. Adaptive: a HFR_TESS_PATCH_GRID^2 grid of patches with per-edge factors, the inner
 * grid as fine as the finer of its opposite edges, stitched where an edge differs. */
static void patch_shape(const HfrRenderParams *p, const HfrTessOptions *opt, int i, int j, int grid,
                        HfrTessPatch *t)
{
    memset(t, 0, sizeof *t);
    if (opt->pixels <= 0.0f) {
        int n = opt->level;
        t->den = n;
        t->s0 = i * n / grid, t->s1 = (i + 1) * n / grid;
        t->r0 = j * n / grid, t->r1 = (j + 1) * n / grid;
        t->nu = t->edge[0] = t->edge[2] = t->s1 - t->s0;
        t->nv = t->edge[1] = t->edge[3] = t->r1 - t->r0;
        t->regular = 1;
        return;
    }
    t->den = grid;
    t->s0 = i, t->s1 = i + 1, t->r0 = j, t->r1 = j + 1;
    t->edge[0] = hfr_tess_plan_edge_factor(p, i, j, i + 1, j, grid, opt->pixels);
    t->edge[1] = hfr_tess_plan_edge_factor(p, i + 1, j, i + 1, j + 1, grid, opt->pixels);
    t->edge[2] = hfr_tess_plan_edge_factor(p, i, j + 1, i + 1, j + 1, grid, opt->pixels);
    t->edge[3] = hfr_tess_plan_edge_factor(p, i, j, i, j + 1, grid, opt->pixels);
    t->regular = t->edge[0] == t->edge[2] && t->edge[1] == t->edge[3];
    t->nu = t->edge[0] > t->edge[2] ? t->edge[0] : t->edge[2];
    t->nv = t->edge[1] > t->edge[3] ? t->edge[1] : t->edge[3];
    if (!t->regular) { /* a stitched patch needs an inner row on every side */
        t->nu = t->nu < 2 ? 2 : t->nu;
        t->nv = t->nv < 2 ? 2 : t->nv;
    }
}

static uint64_t patch_bytes(const HfrTessPatch *t)
{
    return (uint64_t)t->vertex_count * HFR_TESS_VERTEX_BYTES +
           (uint64_t)t->triangle_count * HFR_TESS_TRIANGLE_BYTES;
}

/* Keeps the visible patches with their counts and frame-wide offsets. */
static HfrStatus make_patches(const HfrRenderParams *p, const HfrTessOptions *opt, HfrTessPlan *plan,
                              HfrError *err)
{
    int grid = opt->pixels <= 0.0f && opt->level < HFR_TESS_PATCH_GRID ? opt->level : HFR_TESS_PATCH_GRID;
    plan->patches = malloc((size_t)grid * (size_t)grid * sizeof(HfrTessPatch));
    if (!plan->patches)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "tessellation: out of host memory");
    for (int j = 0; j < grid; j++)
        for (int i = 0; i < grid; i++) {
            HfrTessPatch *t = &plan->patches[plan->patch_count];
            patch_shape(p, opt, i, j, grid, t);
            if (culled(p, t)) {
                plan->culled++;
                continue;
            }
            t->vertex_count = hfr_tess_vertex_total(t->nu, t->nv, t->edge, t->regular);
            t->triangle_count = hfr_tess_triangle_total(t->nu, t->nv, t->edge, t->regular);
            if (plan->triangles + t->triangle_count >= UINT32_MAX || plan->vertices + t->vertex_count >= UINT32_MAX)
                return hfr_error_set(err, HFR_ERR_INPUT,
                                     "tessellation: more than 2^32 - 1 micro-triangles in one frame; "
                                     "raise technique.tess_pixels or lower technique.tess_level");
            t->first_vertex = (uint32_t)plan->vertices;
            t->first_triangle = (uint32_t)plan->triangles;
            plan->vertices += t->vertex_count;
            plan->triangles += t->triangle_count;
            plan->patch_count++;
        }
    return HFR_OK;
}

static void chunk_close(HfrTessPlan *plan, HfrTessChunk *c, uint64_t bytes)
{
    if (c->vertex_count > plan->chunk_vertices_max)
        plan->chunk_vertices_max = c->vertex_count;
    if (c->triangle_count > plan->chunk_triangles_max)
        plan->chunk_triangles_max = c->triangle_count;
    if (bytes > plan->chunk_bytes_max)
        plan->chunk_bytes_max = bytes;
    plan->chunk_count++;
}

static int fits(const HfrTessOptions *opt, const HfrTessChunk *c, const HfrTessPatch *t, uint64_t bytes)
{
    uint64_t v = ((uint64_t)c->vertex_count + t->vertex_count) * HFR_TESS_VERTEX_BYTES;
    uint64_t i = ((uint64_t)c->triangle_count + t->triangle_count) * HFR_TESS_TRIANGLE_BYTES;
    return bytes + patch_bytes(t) <= opt->memory_bytes &&
           (opt->max_alloc == 0 || (v <= opt->max_alloc && i <= opt->max_alloc));
}

/* Consecutive patches while their geometry fits the cap (and the device's largest buffer). */
static HfrStatus make_chunks(const HfrTessOptions *opt, const char *what, HfrTessPlan *plan, HfrError *err)
{
    plan->chunks = calloc((size_t)(plan->patch_count > 0 ? plan->patch_count : 1), sizeof(HfrTessChunk));
    if (!plan->chunks)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "tessellation: out of host memory");
    HfrTessChunk *c = NULL;
    uint64_t bytes = 0;
    for (int k = 0; k < plan->patch_count; k++) {
        const HfrTessPatch *t = &plan->patches[k];
        if (c && !fits(opt, c, t, bytes)) {
            chunk_close(plan, c, bytes);
            c = NULL;
        }
        if (!c) {
            HfrTessChunk empty = {(uint32_t)k, 0, t->first_vertex, 0, t->first_triangle, 0, 0, 0};
            c = &plan->chunks[plan->chunk_count];
            *c = empty;
            bytes = 0;
            if (!fits(opt, c, t, 0))
                return hfr_error_set(err, HFR_ERR_INPUT,
                                     "%s: technique.tess_memory: one patch needs %.1f MiB of micro-geometry, "
                                     "more than the %.1f MiB allowed (cap or device buffer limit); raise "
                                     "technique.tess_memory, or lower technique.tess_level / raise tess_pixels",
                                     what, (double)patch_bytes(t) / 1048576.0,
                                     (double)(opt->max_alloc && opt->max_alloc < opt->memory_bytes ? opt->max_alloc
                                                                                                 : opt->memory_bytes) /
                                         1048576.0);
        }
        c->patch_count++;
        c->vertex_count += t->vertex_count;
        c->triangle_count += t->triangle_count;
        bytes += patch_bytes(t);
    }
    if (c)
        chunk_close(plan, c, bytes);
    return HFR_OK;
}

HfrStatus hfr_tess_plan_make(const HfrRenderParams *p, const HfrTessOptions *opt, const char *what,
                             HfrTessPlan *plan, HfrError *err)
{
    memset(plan, 0, sizeof *plan);
    if (make_patches(p, opt, plan, err) != HFR_OK || make_chunks(opt, what, plan, err) != HFR_OK) {
        hfr_tess_plan_free(plan);
        return err->status;
    }
    return HFR_OK;
}

void hfr_tess_plan_free(HfrTessPlan *plan)
{
    free(plan->patches);
    free(plan->chunks);
    plan->patches = NULL;
    plan->chunks = NULL;
}
