#include "bench/bench_run.h"

#include "cl/cl_build.h"
#include "base/clock.h"
#include "render/texture_cache.h"

#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/native_render.h"
#include "render/render.h"

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

double hfr_bench_run_median(const double *v, int n)
{
    double sorted[HFR_BENCH_MAX_RUNS];
    if (n < 1)
        return 0.0;
    if (n > HFR_BENCH_MAX_RUNS)
        n = HFR_BENCH_MAX_RUNS;
    memcpy(sorted, v, (size_t)n * sizeof *v);
    qsort(sorted, (size_t)n, sizeof *sorted, compare_doubles);
    return n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
}

double hfr_bench_setup_march_ms(const HfrBenchSample *s) { return s->primary_ms + s->march_ms; }
double hfr_bench_kernels_ms(const HfrBenchSample *s) { return s->kernels_ms; }
double hfr_bench_wall_ms(const HfrBenchSample *s) { return s->wall_ms; }

double hfr_bench_run_paired_ratio(const HfrBenchMeasure *num, const HfrBenchMeasure *den, HfrBenchQuantity q)
{
    double ratios[HFR_BENCH_MAX_RUNS];
    int n = 0;
    for (int i = 0; i < num->runs && i < den->runs; i++)
        if (q(&den->samples[i]) > 0.0)
            ratios[n++] = q(&num->samples[i]) / q(&den->samples[i]);
    return n > 0 ? hfr_bench_run_median(ratios, n) : 0.0;
}

HfrBenchSample hfr_bench_run_sample_of(const HfrFrame *f)
{
    HfrBenchSample s;
    memset(&s, 0, sizeof s);
    s.primary_ms = f->primary_ms;
    s.march_ms = f->march_ms;
    s.shade_ms = f->shade_ms;
    s.march_shade_ms = f->march_shade_ms;
    s.tessellate_ms = f->tess.tessellate_ms;
    s.raster_ms = f->tess.raster_ms;
    s.resolve_ms = f->tess.resolve_ms;
    s.kernels_ms = s.primary_ms + s.march_ms + s.shade_ms + s.march_shade_ms + s.tessellate_ms + s.raster_ms + s.resolve_ms;
    s.build_ms = 1e3 * f->build_seconds;
    s.wall_ms = 1e3 * f->seconds;
    s.host_ms = s.wall_ms - s.kernels_ms - s.build_ms;
    s.build_from_cache = f->build_from_cache;
    return s;
}

/* The fields of HfrBenchSample that are summarised (every double in it). */
static const size_t sample_fields[] = {
    offsetof(HfrBenchSample, primary_ms),    offsetof(HfrBenchSample, march_ms),
    offsetof(HfrBenchSample, shade_ms),      offsetof(HfrBenchSample, march_shade_ms),
    offsetof(HfrBenchSample, tessellate_ms),
    offsetof(HfrBenchSample, raster_ms),     offsetof(HfrBenchSample, resolve_ms),
    offsetof(HfrBenchSample, kernels_ms),    offsetof(HfrBenchSample, build_ms),
    offsetof(HfrBenchSample, host_ms),       offsetof(HfrBenchSample, wall_ms)};

static double *field(HfrBenchSample *s, size_t offset) { return (double *)((char *)s + offset); }

void hfr_bench_run_summarise(HfrBenchMeasure *m)
{
    double v[HFR_BENCH_MAX_RUNS];
    for (size_t f = 0; f < sizeof sample_fields / sizeof sample_fields[0]; f++) {
        double least = 0.0, sum = 0.0;
        for (int i = 0; i < m->runs; i++) {
            v[i] = *field(&m->samples[i], sample_fields[f]);
            least = i == 0 || v[i] < least ? v[i] : least;
            sum += v[i];
        }
        *field(&m->median, sample_fields[f]) = hfr_bench_run_median(v, m->runs);
        *field(&m->mean, sample_fields[f]) = m->runs > 0 ? sum / m->runs : 0.0;
        *field(&m->fastest, sample_fields[f]) = least;
    }
    int all_from_cache = 1;
    for (int i = 0; i < m->runs; i++)
        all_from_cache &= m->samples[i].build_from_cache;
    m->median.build_from_cache = m->mean.build_from_cache = m->fastest.build_from_cache = all_from_cache;
}

static double fetch_sum(const HfrFrame *f)
{
    double sum = 0.0;
    for (size_t i = 0, n = (size_t)f->width * (size_t)f->height; i < n; i++)
        sum += f->hits[i].fetches;
    return sum;
}

/* What every run gives alike: fetches, micro-triangles, device memory. */
static void take_counts(HfrBenchMeasure *m, const HfrFrame *f)
{
    m->fetches = fetch_sum(f);
    m->micro_triangles = (double)f->tess.triangles;
    m->device_bytes = (double)f->device_bytes + (double)f->tess.bytes;
}

static int clamp_runs(int runs) { return runs < 1 ? 1 : runs > HFR_BENCH_MAX_RUNS ? HFR_BENCH_MAX_RUNS : runs; }

/* Each frame loads its textures and builds its programs as a new process would: what the
 * context kept from an earlier frame (programs, cl_build.c; textures, texture_cache.c) is
 * forgotten first, so build_ms measures the warm disk cache and every frame's wall time
 * includes loading its textures. */
static HfrStatus opencl_frame(HfrClContext *ctx, const HfrScene *scene, unsigned long long cap,
                              int fuse, HfrFrame *f, HfrError *err)
{
    /* the cache on, as users run it; the stages apart unless fuse (to time each) */
    HfrRenderOptions opt = {.quiet = 1, .memory_cap = cap, .fuse_shading = fuse};
    hfr_cl_build_forget(ctx);
    hfr_texture_cache_forget(ctx);
    return hfr_render_frame(ctx, scene, &opt, f, err);
}

/* A tessellation frame that fails leaves its row "not available" instead of ending the bench:
 * the path is younger than the per-pixel ones and may be missing from a build. */
static HfrStatus not_available(HfrBenchMeasure *m, const HfrScene *scene, HfrError *err)
{
    if (!hfr_technique_has(scene->technique.id, HFR_TRAIT_RASTERIZED))
        return err->status;
    m->available = 0;
    snprintf(m->note, sizeof m->note, "not available: %.200s", err->message);
    hfr_error_clear(err);
    return HFR_OK;
}

/* One measured OpenCL frame into m->samples[i] (i = -1: the warm-up, which absorbs the program
 * build on a cache miss and the driver's compilation at the first enqueue of each kernel and
 * work size). */
static HfrStatus opencl_sample(HfrClContext *ctx, const HfrScene *scene, unsigned long long cap,
                               int fuse, HfrBenchMeasure *m, int i, HfrError *err)
{
    HfrFrame f;
    double start = hfr_clock_seconds();
    if (opencl_frame(ctx, scene, cap, fuse, &f, err) != HFR_OK)
        return err->status;
    if (i >= 0) {
        m->samples[i] = hfr_bench_run_sample_of(&f);
        m->samples[i].start_s = start;
    }
    if (i == 0)
        take_counts(m, &f);
    hfr_render_frame_free(&f);
    return HFR_OK;
}

/* The same for the native renderer (its warm-up: OpenMP's thread pool, the textures' page cache),
 * its portable x86-64 copy: the build every x86-64 machine runs (the copy for this CPU is a
 * baseline of its own, bench_baselines.c). */
static HfrStatus native_sample(const HfrScene *scene, unsigned long long cap, HfrBenchMeasure *m,
                               int i, HfrError *err)
{
    HfrFrame f;
    double start = hfr_clock_seconds();
    HfrRenderOptions opt = {.quiet = 1, .memory_cap = cap}; /* the disk cache on, as opencl_frame's */
    if (hfr_native_render_frame_isa(scene, &opt, "portable", &f, err) != HFR_OK)
        return err->status;
    if (i >= 0) {
        m->samples[i] = hfr_bench_run_sample_of(&f);
        m->samples[i].start_s = start;
    }
    if (i == 0)
        m->fetches = fetch_sum(&f);
    hfr_render_frame_free(&f);
    return HFR_OK;
}

static void measure_begin(HfrBenchMeasure *m, int runs)
{
    memset(m, 0, sizeof *m);
    m->runs = clamp_runs(runs);
}

static void measure_end(HfrBenchMeasure *m)
{
    m->available = 1;
    hfr_bench_run_summarise(m);
}

/* Job j's frames of run i (OpenCL, native, peer, adjacent); a tessellation failure leaves
 * the job unavailable (not_available), any other ends the rotation. */
static HfrStatus job_sample(HfrClContext *ctx, const HfrBenchJob *j, int i, HfrError *err)
{
    if (opencl_sample(ctx, j->scene, j->memory_cap, 0, j->cl, i, err) != HFR_OK) {
        j->cl->runs = 0; /* dropped from the rotation */
        return not_available(j->cl, j->scene, err);
    }
    if ((j->native && native_sample(j->scene, j->memory_cap, j->native, i, err) != HFR_OK) ||
        (j->extra && j->extra(ctx, j->extra_state, i, err) != HFR_OK) ||
        (j->fused && opencl_sample(ctx, j->scene, j->memory_cap, 1, j->fused, i, err) != HFR_OK) ||
        (j->peer_scene && opencl_sample(ctx, j->peer_scene, j->memory_cap, 0, j->peer, i, err) != HFR_OK))
        return err->status;
    return HFR_OK;
}

HfrStatus hfr_bench_run_rotation(HfrClContext *ctx, const HfrBenchJob *jobs, int count, int runs,
                                 HfrError *err)
{
    for (int k = 0; k < count; k++) {
        measure_begin(jobs[k].cl, runs);
        if (jobs[k].native)
            measure_begin(jobs[k].native, runs);
        measure_begin(jobs[k].peer, runs); /* left unavailable without a peer scene */
        if (jobs[k].fused)
            measure_begin(jobs[k].fused, runs);
    }
    int measured = clamp_runs(runs);
    for (int i = -1; i < measured; i++)
        for (int n = 0; n < count; n++) {
            int k = (n + (i > 0 ? i : 0)) % count; /* run i starts at job i: each job leads a round */
            if (jobs[k].cl->runs > 0 && job_sample(ctx, &jobs[k], i, err) != HFR_OK)
                return err->status;
        }
    for (int k = 0; k < count; k++) {
        if (jobs[k].cl->runs == 0)
            continue; /* not available: its note says why */
        measure_end(jobs[k].cl);
        if (jobs[k].native)
            measure_end(jobs[k].native);
        if (jobs[k].peer_scene)
            measure_end(jobs[k].peer);
        if (jobs[k].fused)
            measure_end(jobs[k].fused);
    }
    return HFR_OK;
}
