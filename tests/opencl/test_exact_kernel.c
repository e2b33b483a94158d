/* Compiler parity of the exact intersector: the same rays through kernels/shared/hfr_exact.h
 * compiled as OpenCL C (PoCL) and as host C give the same hit depth within 1e-5 texel, and the
 * device lays out HfrPyramidParams / HfrExactResult as the host does. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>

#include "cl_fixture.h"
#include "render/height_pyramid.h"
#include "shared/hfr_exact.h"
#include "test_util.h"

enum { W = 48, H = 40, RAYS = 2000 };

static unsigned rng_state = 777u;
static double rnd(void)
{
    rng_state = rng_state * 1664525u + 1013904223u;
    return (double)(rng_state >> 8) / 16777216.0;
}

static void check_layout(ClFixture *fx, cl_program program)
{
    const unsigned want[6] = {sizeof(HfrPyramidParams), offsetof(HfrPyramidParams, offset),
                              offsetof(HfrPyramidParams, width), offsetof(HfrPyramidParams, height),
                              sizeof(HfrExactResult), offsetof(HfrExactResult, visits)};
    unsigned got[6] = {0};
    cl_int rc;
    cl_kernel k = clCreateKernel(program, "test_exact_layout", &rc);
    cl_mem out = cl_fixture_buffer(fx, sizeof got, NULL);
    size_t one = 1;
    CHECK(rc == CL_SUCCESS && out);
    CHECK(clSetKernelArg(k, 0, sizeof out, &out) == CL_SUCCESS);
    CHECK(clEnqueueNDRangeKernel(fx->ctx.queue, k, 1, NULL, &one, NULL, 0, NULL, NULL) ==
          CL_SUCCESS);
    CHECK(cl_fixture_read(fx, out, sizeof got, got));
    for (int i = 0; i < 6; i++) {
        if (got[i] != want[i])
            fprintf(stderr, "layout entry %d: device %u, host %u\n", i, got[i], want[i]);
        CHECK(got[i] == want[i]);
    }
    clReleaseMemObject(out);
    clReleaseKernel(k);
}

/* Sums of sines with a few spikes and a terrace: smooth parts, creases and walls. */
static void make_map(float *t)
{
    for (int j = 0; j < H; j++)
        for (int i = 0; i < W; i++) {
            double x = 6.2831853 * i / W, y = 6.2831853 * j / H;
            double e = 0.45 + 0.25 * sin(2 * x) * cos(3 * y) + 0.1 * sin(7 * x + 5 * y);
            if (i > 30 && i < 38)
                e = floor(e * 4) / 4;
            t[j * W + i] = (float)(e < 0 ? 0 : (e > 1 ? 1 : e));
        }
    for (int k = 0; k < 12; k++)
        t[(int)(rnd() * W * H)] = 1.0f;
}

static void make_rays(float rays[RAYS][4])
{
    for (int i = 0; i < RAYS; i++) {
        double el = (5 + 80 * rnd()) * 3.14159265 / 180, az = 6.2831853 * rnd();
        double len = (4 + 20 * rnd()) / tan(el);
        rays[i][0] = (float)rnd();
        rays[i][1] = (float)rnd();
        rays[i][2] = (float)(len * cos(az) / W);
        rays[i][3] = (float)(len * sin(az) / H);
    }
}

static int run_batch(ClFixture *fx, cl_program program, const float *texels,
                     const HfrHeightPyramid *pyr, int address, float rays[RAYS][4],
                     HfrExactResult *out)
{
    cl_int rc;
    cl_kernel k = clCreateKernel(program, "test_exact_batch", &rc);
    cl_mem tex = cl_fixture_buffer(fx, sizeof(float) * W * H, texels);
    cl_mem pm = cl_fixture_buffer(fx, sizeof(float) * (size_t)pyr->params.total, pyr->values);
    cl_mem rb = cl_fixture_buffer(fx, sizeof(float) * 4 * RAYS, rays);
    cl_mem ob = cl_fixture_buffer(fx, sizeof(HfrExactResult) * RAYS, NULL);
    int ok = rc == CL_SUCCESS && tex && pm && rb && ob;
    cl_int w = W, h = H, addr = address, conv = HFR_CONVENTION_HEIGHT, count = RAYS;
    if (ok) {
        rc = clSetKernelArg(k, 0, sizeof tex, &tex);
        rc |= clSetKernelArg(k, 1, sizeof w, &w);
        rc |= clSetKernelArg(k, 2, sizeof h, &h);
        rc |= clSetKernelArg(k, 3, sizeof addr, &addr);
        rc |= clSetKernelArg(k, 4, sizeof conv, &conv);
        rc |= clSetKernelArg(k, 5, sizeof pm, &pm);
        rc |= clSetKernelArg(k, 6, sizeof pyr->params, &pyr->params);
        rc |= clSetKernelArg(k, 7, sizeof rb, &rb);
        rc |= clSetKernelArg(k, 8, sizeof ob, &ob);
        rc |= clSetKernelArg(k, 9, sizeof count, &count);
        size_t global = RAYS;
        ok = rc == CL_SUCCESS &&
             clEnqueueNDRangeKernel(fx->ctx.queue, k, 1, NULL, &global, NULL, 0, NULL, NULL) ==
                 CL_SUCCESS &&
             cl_fixture_read(fx, ob, sizeof(HfrExactResult) * RAYS, out);
    }
    cl_mem all[] = {tex, pm, rb, ob};
    for (int i = 0; i < 4; i++)
        if (all[i])
            clReleaseMemObject(all[i]);
    if (k)
        clReleaseKernel(k);
    return ok;
}

static void check_parity(ClFixture *fx, cl_program program, int address)
{
    static float texels[W * H], rays[RAYS][4];
    static HfrExactResult dev[RAYS];
    make_map(texels);
    make_rays(rays);
    HfrHeightPyramid pyr;
    CHECK(hfr_height_pyramid_build(texels, W, H, address, HFR_CONVENTION_HEIGHT, &pyr,
                                   &fx->err) == HFR_OK);
    CHECK(run_batch(fx, program, texels, &pyr, address, rays, dev));
    HfrHeightField hf = {texels, W, H, address, HFR_CONVENTION_HEIGHT};
    double max_err = 0;
    int bad = 0, same_visits = 0;
    for (int i = 0; i < RAYS; i++) {
        HfrReliefRay r;
        memset(&r, 0, sizeof r);
        r.u0 = rays[i][0];
        r.v0 = rays[i][1];
        r.du = rays[i][2];
        r.dv = rays[i][3];
        HfrExactResult host = hfr_exact_intersect(&hf, pyr.values, &pyr.params, &r);
        /* depth difference as a distance along the map, in texels */
        double err = fabs((double)host.d - dev[i].d) *
                     fmax(fabs(r.du) * W, fabs(r.dv) * H);
        max_err = fmax(max_err, err);
        same_visits += host.visits == dev[i].visits;
        if (err > 1e-5 || host.found != dev[i].found || !dev[i].found) {
            if (bad++ < 5)
                fprintf(stderr, "ray %d: host d %.9g (found %u), device d %.9g (found %u)\n", i,
                        host.d, host.found, dev[i].d, dev[i].found);
        }
    }
    fprintf(stderr, "%s: %d rays, max host/device difference %.2e texel, same visits %d\n",
            address ? "clamp" : "wrap", RAYS, max_err, same_visits);
    CHECK(bad == 0);
    hfr_height_pyramid_free(&pyr);
}

int main(void)
{
    ClFixture fx;
    if (!cl_fixture_open(&fx))
        return 1;
    cl_program program = cl_fixture_build_test_file(&fx, "test_exact_kernel.cl");
    CHECK(program != NULL);
    if (program) {
        check_layout(&fx, program);
        check_parity(&fx, program, HFR_ADDRESS_WRAP_MODE);
        check_parity(&fx, program, HFR_ADDRESS_CLAMP_MODE);
        clReleaseProgram(program);
    }
    cl_fixture_close(&fx);
    return test_report("test_exact_kernel");
}
