/* The compute rasterizer (kernels/raster.cl) against a host reference on hand-made triangles:
 * coverage with the top-left rule, a mesh whose every inside pixel is covered exactly once
 * (edges and vertices through pixel centres), perspective-correct depth, near-plane clipping,
 * and the scanned and binned paths giving the same visibility buffer bit for bit. */
#include <stdint.h>
#include <stdlib.h>

#include "cl_fixture.h"
#include "render/tess/tess_stages.h"
#include "test_util.h"

enum { W = 40, H = 30 };
#define EMPTY UINT64_MAX

static ClFixture fx;
static HfrTessKernels kernels;
static float near_z = 1e-4f; /* the camera's near plane; check_near_scales changes it */

/* Camera at the origin looking down +z with unit half-extents: clip (a, b, z) = (x, y, z). */
static HfrCameraParams camera(void)
{
    HfrCameraParams c;
    memset(&c, 0, sizeof c);
    c.forward.z = 1.0f;
    c.right.x = 1.0f;
    c.up.y = 1.0f;
    c.width = c.frame_width = W, c.height = c.frame_height = H;
    c.near_z = near_z;
    return c;
}

/* The world point seen at raster (X, Y) (pixel units, y down) at camera depth z. */
static HfrTessVertex at(double X, double Y, double z)
{
    HfrTessVertex v;
    memset(&v, 0, sizeof v);
    v.position.x = (float)((2.0 * X / W - 1.0) * z);
    v.position.y = (float)((1.0 - 2.0 * Y / H) * z);
    v.position.z = (float)z;
    return v;
}

/* Rasterizes n triangles (ids 0..n-1) into vis with the given small-triangle threshold. */
static void raster(const HfrTessVertex *v, int nv, const cl_uint *idx, int n, int small, size_t local,
                   uint64_t *vis)
{
    HfrCameraParams cam = camera();
    HfrRasterBuffers rb;
    HfrError *err = &fx.err;
    cl_mem vb = cl_fixture_buffer(&fx, (size_t)nv * sizeof *v, v);
    cl_mem ib = cl_fixture_buffer(&fx, (size_t)n * 3 * sizeof(cl_uint), idx);
    HfrTessLaunch l = {fx.ctx.queue, local, {0, 0}, NULL};
    cl_ulong empty = EMPTY;
    CHECK(hfr_stage_raster_alloc(fx.ctx.context, W, H, small, 0, &rb, err) == HFR_OK);
    CHECK(clEnqueueFillBuffer(fx.ctx.queue, rb.vis, &empty, sizeof empty, 0, W * H * sizeof empty, 0, NULL,
                              NULL) == CL_SUCCESS);
    CHECK(hfr_stage_raster_enqueue(&l, &kernels, fx.ctx.context, &cam, (cl_uint)n, 0, vb, ib, &rb, err) == HFR_OK);
    CHECK(cl_fixture_read(&fx, rb.vis, W * H * sizeof *vis, vis));
    hfr_stage_raster_release(&rb);
    clReleaseMemObject(vb);
    clReleaseMemObject(ib);
}

/* Reference coverage of pixel centre (px, py) by the screen triangle a, b, c given in 1/256
 * pixel (exactly representable here): strict inside, or on an edge that is a top edge
 * (horizontal, interior below, y down) or a left edge (interior to its right). */
static int ref_inside(const long *x, const long *y, int px, int py)
{
    long cx = px * 256 + 128, cy = py * 256 + 128;
    long area = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
    int sign = area < 0 ? -1 : 1; /* either winding */
    for (int k = 0; k < 3; k++) {
        long ax = x[k], ay = y[k], bx = x[(k + 1) % 3], by = y[(k + 1) % 3];
        long e = sign * ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
        if (e < 0)
            return 0;
        if (e == 0) {
            long dx = sign * (bx - ax), dy = sign * (by - ay); /* direction in positive winding */
            int top = dy == 0 && dx > 0, left = dy < 0;
            if (!top && !left)
                return 0;
        }
    }
    return 1;
}

/* Reference depth: the plane through the three camera-space points along the pixel's ray. */
static double ref_depth(const HfrTessVertex *t, int px, int py)
{
    double d[3] = {2.0 * (px + 0.5) / W - 1.0, 1.0 - 2.0 * (py + 0.5) / H, 1.0};
    double p[3][3];
    for (int k = 0; k < 3; k++)
        p[k][0] = t[k].position.x, p[k][1] = t[k].position.y, p[k][2] = t[k].position.z;
    double e1[3], e2[3], n[3];
    for (int i = 0; i < 3; i++)
        e1[i] = p[1][i] - p[0][i], e2[i] = p[2][i] - p[0][i];
    n[0] = e1[1] * e2[2] - e1[2] * e2[1], n[1] = e1[2] * e2[0] - e1[0] * e2[2], n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    return (n[0] * p[0][0] + n[1] * p[0][1] + n[2] * p[0][2]) / (n[0] * d[0] + n[1] * d[1] + n[2] * d[2]);
}

/* A front-facing (on screen: counter-clockwise seen from the camera, i.e. negative area with y
 * down) mesh over a grid of pixel-centre vertices, each cell split along alternating diagonals,
 * tilted in depth: each triangle alone against the reference, then all together cover each
 * inside pixel once. */
static void check_mesh(void)
{
    enum { NX = 6, NY = 5, N = 2 * NX * NY };
    HfrTessVertex v[(NX + 1) * (NY + 1)];
    cl_uint idx[3 * N];
    long sx[(NX + 1) * (NY + 1)], sy[(NX + 1) * (NY + 1)];
    for (int j = 0; j <= NY; j++)
        for (int i = 0; i <= NX; i++) {
            int k = j * (NX + 1) + i;
            double X = 3.5 + 5.0 * i + (j % 2) * 0.75, Y = 2.5 + 5.0 * j; /* pixel centres and between */
            v[k] = at(X, Y, 2.0 + 0.1 * i + 0.05 * j);
            sx[k] = (long)(X * 256.0), sy[k] = (long)(Y * 256.0);
        }
    int n = 0;
    for (int j = 0; j < NY; j++)
        for (int i = 0; i < NX; i++) {
            cl_uint a = (cl_uint)(j * (NX + 1) + i), b = a + 1, c = a + NX + 2, d = a + NX + 1;
            /* y down: (a, d, c) runs counter-clockwise on screen */
            cl_uint tri[2][3] = {{a, d, c}, {a, c, b}};
            if ((i + j) % 2)
                tri[0][2] = b, tri[1][0] = b, tri[1][1] = d, tri[1][2] = c; /* the other diagonal */
            for (int t = 0; t < 2; t++, n++)
                memcpy(&idx[3 * n], tri[t], sizeof tri[t]);
        }
    int cover[W * H];
    memset(cover, 0, sizeof cover);
    static uint64_t vis[W * H];
    int mismatched = 0, depth_bad = 0;
    for (int t = 0; t < N; t++) {
        raster(v, (NX + 1) * (NY + 1), &idx[3 * t], 1, 0, 0, vis);
        long x[3], y[3];
        HfrTessVertex tv[3];
        for (int k = 0; k < 3; k++)
            x[k] = sx[idx[3 * t + k]], y[k] = sy[idx[3 * t + k]], tv[k] = v[idx[3 * t + k]];
        for (int p = 0; p < W * H; p++) {
            int got = vis[p] != EMPTY, want = ref_inside(x, y, p % W, p / W);
            mismatched += got != want;
            cover[p] += got;
            if (got) {
                float z;
                uint32_t bits = (uint32_t)(vis[p] >> 32);
                memcpy(&z, &bits, sizeof z);
                depth_bad += fabs(z - ref_depth(tv, p % W, p / W)) > 1e-5 * z;
            }
        }
    }
    CHECK(mismatched == 0);
    CHECK(depth_bad == 0);
    int twice = 0, holes = 0;
    for (int p = 0; p < W * H; p++) {
        double X = p % W + 0.5, Y = p / W + 0.5;
        int inside = X > 3.5 + 0.75 && X < 3.5 + 5.0 * NX && Y > 2.5 && Y < 2.5 + 5.0 * NY;
        twice += cover[p] > 1;
        holes += inside && cover[p] == 0;
    }
    CHECK(twice == 0);
    CHECK(holes == 0);
    /* the whole mesh at once: scanned, binned, and with several local sizes, the same bits */
    static uint64_t a[W * H], b[W * H];
    raster(v, (NX + 1) * (NY + 1), idx, N, 0, 0, a);
    raster(v, (NX + 1) * (NY + 1), idx, N, 1, 0, b);
    CHECK(memcmp(a, b, sizeof a) == 0);
    raster(v, (NX + 1) * (NY + 1), idx, N, 1, 7, b);
    CHECK(memcmp(a, b, sizeof a) == 0);
    raster(v, (NX + 1) * (NY + 1), idx, N, 0, 1, b);
    CHECK(memcmp(a, b, sizeof a) == 0);
}

/* Near-plane clipping: one vertex behind the camera. Reference: the pixel's ray meets the
 * triangle (double precision) in front of the near plane; pixels too near an edge to call are
 * skipped. Of the two windings exactly one (the front face) draws. */
static void check_clipping(void)
{
    HfrTessVertex v[3];
    v[0] = at(5.3, 4.2, 1.0), v[1] = at(12.1, 27.7, 1.5);
    v[2].position.x = 0.3f, v[2].position.y = -0.2f, v[2].position.z = -0.5f; /* behind */
    v[2].position.w = 0.0f;
    static uint64_t vis[W * H], back[W * H];
    int covered[2] = {0, 0}, wrong = 0;
    for (int pass = 0; pass < 2; pass++) {
        cl_uint order[3] = {0, pass ? 2u : 1u, pass ? 1u : 2u};
        raster(v, 3, order, 1, 0, 0, pass ? back : vis);
        for (int p = 0; p < W * H; p++)
            covered[pass] += (pass ? back : vis)[p] != EMPTY;
    }
    /* exactly one winding is front-facing; check that one against the reference */
    CHECK((covered[0] > 0) != (covered[1] > 0));
    uint64_t *front = covered[0] ? vis : back;
    for (int p = 0; p < W * H; p++) {
        double d[3] = {2.0 * (p % W + 0.5) / W - 1.0, 1.0 - 2.0 * (p / W + 0.5) / H, 1.0};
        double P[3][3];
        for (int k = 0; k < 3; k++)
            P[k][0] = v[k].position.x, P[k][1] = v[k].position.y, P[k][2] = v[k].position.z;
        /* Moller-Trumbore in double */
        double e1[3], e2[3], pv[3], tv[3], qv[3];
        for (int i = 0; i < 3; i++)
            e1[i] = P[1][i] - P[0][i], e2[i] = P[2][i] - P[0][i], tv[i] = -P[0][i];
        pv[0] = d[1] * e2[2] - d[2] * e2[1], pv[1] = d[2] * e2[0] - d[0] * e2[2], pv[2] = d[0] * e2[1] - d[1] * e2[0];
        double det = e1[0] * pv[0] + e1[1] * pv[1] + e1[2] * pv[2];
        double bu = (tv[0] * pv[0] + tv[1] * pv[1] + tv[2] * pv[2]) / det;
        qv[0] = tv[1] * e1[2] - tv[2] * e1[1], qv[1] = tv[2] * e1[0] - tv[0] * e1[2], qv[2] = tv[0] * e1[1] - tv[1] * e1[0];
        double bv = (d[0] * qv[0] + d[1] * qv[1] + d[2] * qv[2]) / det;
        double t = (e2[0] * qv[0] + e2[1] * qv[1] + e2[2] * qv[2]) / det;
        double margin = fmin(fmin(bu, bv), 1.0 - bu - bv);
        if (fabs(margin) < 0.02)
            continue;
        int want = margin > 0 && t > 1e-3;
        int got = front[p] != EMPTY;
        wrong += want != got;
        if (got && want) {
            float z;
            uint32_t bits = (uint32_t)(front[p] >> 32);
            memcpy(&z, &bits, sizeof z);
            /* clipped vertices are snapped too: 1/512 pixel of a far-off vertex at small depth
             * tilts this steep 1/z plane by up to ~0.5 % (only the visibility order sees it:
             * the resolve intersects the unsnapped triangle) */
            wrong += fabs(z - t) > 1e-2 * t;
        }
    }
    CHECK(wrong == 0);
    CHECK(covered[0] + covered[1] > 50);
}

/* The near plane scales with the scene (HFR_RASTER_NEAR_FRACTION): a triangle and the camera's
 * near plane scaled by 2^-20 (exact in float, so every projection is the same) cover the same
 * pixels; under the old fixed plane (1e-4) the scaled triangle, all of it nearer than 1e-4,
 * covered none. */
static void check_near_scales(void)
{
    const double s = 1.0 / 1048576.0;
    HfrTessVertex v[3] = {at(3.2, 4.7, 1.0), at(28.6, 9.1, 1.25), at(11.4, 30.3, 0.75)};
    HfrTessVertex small[3];
    for (int k = 0; k < 3; k++) {
        small[k] = v[k];
        small[k].position.x = (float)(v[k].position.x * s);
        small[k].position.y = (float)(v[k].position.y * s);
        small[k].position.z = (float)(v[k].position.z * s);
    }
    static uint64_t big[W * H], tiny[W * H];
    int covered = 0, same = 1, fixed_plane = 0;
    for (int pass = 0; pass < 2 && !covered; pass++) { /* the front-facing winding */
        cl_uint order[3] = {0, pass ? 2u : 1u, pass ? 1u : 2u};
        near_z = 1e-4f;
        raster(v, 3, order, 1, 0, 0, big);
        raster(small, 3, order, 1, 0, 0, tiny);
        for (int p = 0; p < W * H; p++)
            fixed_plane += tiny[p] != EMPTY;
        near_z = (float)(1e-4 * s);
        raster(small, 3, order, 1, 0, 0, tiny);
        near_z = 1e-4f;
        covered = 0, same = 1;
        for (int p = 0; p < W * H; p++) {
            covered += big[p] != EMPTY;
            same &= (big[p] != EMPTY) == (tiny[p] != EMPTY);
        }
    }
    CHECK(covered > 50);
    CHECK(same);
    CHECK(fixed_plane == 0);
}

int main(void)
{
    if (!cl_fixture_open(&fx))
        return 1;
    memset(&kernels, 0, sizeof kernels);
    if (hfr_tess_kernels_create(&fx.ctx, 1, &kernels, NULL, &fx.err) != HFR_OK) {
        fprintf(stderr, "%s\n", fx.err.message);
        return 1;
    }
    check_mesh();
    check_clipping();
    check_near_scales();
    hfr_tess_kernels_release(&kernels);
    cl_fixture_close(&fx);
    return test_report("test_raster");
}
