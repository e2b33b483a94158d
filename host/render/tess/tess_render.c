#include "render/tess/tess_render.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "cl/cl_launch.h"
#include "base/proc_memory.h"
#include "base/progress.h"
#include "render/tess/tess_plan.h"
#include "render/tess/tess_stages.h"
#include "shared/hfr_limits.h"

typedef struct TessDevice {
    HfrTessKernels k;
    HfrRasterBuffers raster;
    cl_mem patches, vertices, indices;
} TessDevice;

static void note(const HfrRenderOptions *opt, int warning, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void note(const HfrRenderOptions *opt, int warning, const char *fmt, ...)
{
    if (!opt->note)
        return;
    char line[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(line, sizeof line, fmt, ap);
    va_end(ap);
    opt->note(opt->note_user, warning, line);
}

/* The micro-geometry's cap: technique.tess_memory, lowered to what the frame's budget leaves
 * (frame_budget.h), so that the chunks fit beside the textures and the frame's buffers. */
static void options(const HfrScene *scene, const HfrClContext *ctx, const HfrRenderOptions *opt,
                    HfrTessOptions *o)
{
    o->level = scene->technique.tess_level;
    o->pixels = scene->technique.tess_pixels;
    o->memory_bytes = (uint64_t)scene->technique.tess_memory_mib << 20;
    if (opt->tess_room && opt->tess_room < o->memory_bytes)
        o->memory_bytes = opt->tess_room;
    o->max_alloc = ctx->device.max_alloc;
    if (o->pixels > 0.0f && o->pixels < HFR_TESS_MIN_PIXELS) {
        note(opt, 1, "%s: technique.tess_pixels %g is finer than a pixel's sample can tell: using %g",
             scene->path, (double)o->pixels, (double)HFR_TESS_MIN_PIXELS);
        o->pixels = HFR_TESS_MIN_PIXELS;
    }
}

/* The plan, before the work: how much micro-geometry the frame will make. */
static void note_plan(const HfrRenderOptions *opt, const HfrTessOptions *o, const HfrTessPlan *plan)
{
    char dicing[64];
    if (o->pixels > 0.0f)
        snprintf(dicing, sizeof dicing, "adaptive, %g px per micro-edge", (double)o->pixels);
    else
        snprintf(dicing, sizeof dicing, "uniform, level %d", o->level);
    note(opt, 0,
         "tessellation plan (%s): %d patches (%d culled), %llu vertices, %llu micro-triangles, "
         "%d chunk(s) of at most %.1f MiB",
         dicing, plan->patch_count, plan->culled, (unsigned long long)plan->vertices,
         (unsigned long long)plan->triangles, plan->chunk_count, (double)plan->chunk_bytes_max / 1048576.0);
}

static HfrStatus allocate(HfrClContext *ctx, const HfrTessPlan *plan, const HfrRenderParams *p,
                          TessDevice *d, HfrError *err)
{
    size_t patches = (size_t)(plan->patch_count > 0 ? plan->patch_count : 1) * sizeof(HfrTessPatch);
    size_t verts = (size_t)(plan->chunk_vertices_max > 0 ? plan->chunk_vertices_max : 1) * sizeof(HfrTessVertex);
    size_t tris = (size_t)(plan->chunk_triangles_max > 0 ? plan->chunk_triangles_max : 1) * 3 * sizeof(cl_uint);
    if (hfr_cl_launch_buffer(ctx->context, CL_MEM_READ_ONLY | (plan->patch_count ? CL_MEM_COPY_HOST_PTR : 0),
                             patches, plan->patch_count ? plan->patches : NULL, "tessellation patches",
                             &d->patches, err) ||
        hfr_cl_launch_buffer(ctx->context, CL_MEM_READ_WRITE, verts, NULL, "micro-vertices", &d->vertices, err) ||
        hfr_cl_launch_buffer(ctx->context, CL_MEM_READ_WRITE, tris, NULL, "micro-triangle indices",
                             &d->indices, err) ||
        hfr_stage_raster_alloc(ctx->context, p->camera.width, p->camera.height, 0, 0,
                               &d->raster, err))
        return err->status;
    return HFR_OK;
}

static void release(TessDevice *d)
{
    hfr_stage_raster_release(&d->raster);
    cl_mem *all[] = {&d->patches, &d->vertices, &d->indices};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        if (*all[i])
            clReleaseMemObject(*all[i]);
    hfr_tess_kernels_release(&d->k);
}

/* One chunk: tessellate, rasterize into the shared visibility buffer, resolve the pixels its
 * triangles won (a later chunk that wins a pixel resolves it again). */
static HfrStatus render_chunk(HfrClContext *ctx, TessDevice *d, const HfrRenderParams *p,
                              const HfrFrameBuffers *b, const HfrTessChunk *c, HfrTessLaunch l[3],
                              HfrError *err)
{
    if (hfr_stage_tessellate_enqueue(&l[0], &d->k, p, c, d->patches, b->height, d->vertices, d->indices, err) ||
        hfr_stage_raster_enqueue(&l[1], &d->k, ctx->context, &p->camera, c->triangle_count, c->first_triangle,
                                 d->vertices, d->indices, &d->raster, err) ||
        hfr_stage_resolve_enqueue(&l[2], &d->k, &p->camera, c, d->raster.vis, d->vertices, d->indices,
                                  b->hits, err))
        return err->status;
    return HFR_OK;
}

static void record(const HfrTessPlan *plan, cl_uint covered, HfrFrame *frame)
{
    HfrTessStats *s = &frame->tess;
    s->patches = plan->patch_count;
    s->culled = plan->culled;
    s->chunks = plan->chunk_count;
    s->vertices = plan->vertices;
    s->triangles = plan->triangles;
    s->bytes = plan->chunk_bytes_max;
    s->covered = covered;
}

static HfrStatus run(HfrClContext *ctx, TessDevice *d, const HfrTessPlan *plan, const HfrRenderParams *p,
                     const HfrFrameBuffers *b, const HfrRenderOptions *opt, HfrFrame *frame,
                     HfrError *err)
{
    HfrTessStats *s = &frame->tess;
    HfrTessLaunch l[3] = {{ctx->queue, 0, {0, 0}, &s->tessellate_ms},
                          {ctx->queue, 0, {0, 0}, &s->raster_ms},
                          {ctx->queue, 0, {0, 0}, &s->resolve_ms}};
    if (hfr_stage_resolve_clear(&l[2], &d->k, &p->camera, b->hits, d->raster.vis, err))
        return err->status;
    /* the chunks' launches wait for their kernels (tess_kernels.c): a chunk done is counted */
    HfrProgress progress;
    hfr_progress_begin(&progress, "tessellate", "tri", (double)plan->triangles, opt->quiet,
                       opt->force_progress);
    double done = 0;
    for (int c = 0; c < plan->chunk_count && err->status == HFR_OK; c++)
        if (render_chunk(ctx, d, p, b, &plan->chunks[c], l, err) == HFR_OK)
            hfr_progress_update(&progress, done += (double)plan->chunks[c].triangle_count);
    hfr_progress_end(&progress);
    if (err->status != HFR_OK)
        return err->status;
    cl_uint covered = 0;
    if (hfr_stage_resolve_fetches(&l[2], &d->k, ctx->context, &p->camera, d->raster.vis, b->hits,
                                  (double)plan->vertices, &covered, err) == HFR_OK)
        record(plan, covered, frame);
    return err->status;
}

HfrStatus hfr_tess_render_hits(HfrClContext *ctx, const HfrScene *scene, const HfrRenderParams *p,
                               const HfrFrameBuffers *b, const HfrRenderOptions *opt, HfrFrame *frame,
                               HfrError *err)
{
    TessDevice d;
    memset(&d, 0, sizeof d);
    HfrTessOptions o;
    options(scene, ctx, opt, &o);
    HfrTessPlan plan;
    if (hfr_tess_kernels_check_device(&ctx->device, err) ||
        hfr_tess_plan_make(p, &o, scene->path, &plan, err))
        return err->status;
    note_plan(opt, &o, &plan);
    if (hfr_tess_kernels_create(ctx, !opt->no_cache, &d.k, &frame->build_seconds, err) == HFR_OK &&
        allocate(ctx, &plan, p, &d, err) == HFR_OK)
        run(ctx, &d, &plan, p, b, opt, frame, err);
    hfr_proc_memory_sample_anon(); /* the micro-geometry and raster buffers beside the frame's */
    release(&d);
    hfr_tess_plan_free(&plan);
    return err->status;
}
