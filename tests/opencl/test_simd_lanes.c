/* The packet kernels' lane helpers against independent answers: hfr_simd_floor equals C's floor
 * bit for bit (signed zeros, infinities, NaNs, halves, integers, values past 2^23 and 2^31), and
 * hfr_simd_any is true exactly when some lane's sign bit is set; the packet kernels' fused base
 * frames are hfr_primary_frame's records to the bit. */
#include <float.h>
#include <stdint.h>

#include "cl_fixture.h"
#include "render/render_params.h"
#include "shared/hfr_march_simd_lanes.h"
#include "shared/hfr_primary.h"
#include "test_util.h"

enum { PACKETS = 64, COUNT = PACKETS * HFR_SIMD_LANES };

static uint32_t bits_of(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return u;
}

/* Edge cases first, then a spread of magnitudes around every integer scale up to 2^40. */
static void floor_inputs(float *v)
{
    const float edges[] = {0.0f, -0.0f, 0.5f, -0.5f, 1.0f, -1.0f, 0.999999940f, -0.999999940f,
                           1.5f, -1.5f, 2.5f, -2.5f, 8388607.5f, -8388607.5f, 8388608.0f,
                           -8388608.0f, 8388609.0f, 16777216.0f, 2147483520.0f, -2147483648.0f,
                           4294967296.0f, -4294967296.0f, 1e30f, -1e30f, FLT_MIN, -FLT_MIN,
                           1e-45f, -1e-45f, INFINITY, -INFINITY, NAN, -NAN};
    int n = (int)(sizeof edges / sizeof edges[0]), i = 0;
    for (; i < n; i++)
        v[i] = edges[i];
    uint32_t state = 12345u;
    for (; i < COUNT; i++) {
        state = state * 1664525u + 1013904223u;
        float unit = (float)(state >> 8) / 16777216.0f;          /* [0, 1) */
        float scale = ldexpf(1.0f, (int)(state % 41u) - 1);      /* 2^-1 .. 2^39 */
        v[i] = (state & 1u ? -1.0f : 1.0f) * unit * scale;
    }
}

/* Runs kernel `name` over `packets` work-items from in to out; 1 when it ran. */
static int run_lanes(ClFixture *fx, cl_program program, const char *name, const void *in,
                     size_t in_bytes, void *out, size_t out_bytes, size_t packets)
{
    cl_int rc;
    cl_kernel k = clCreateKernel(program, name, &rc);
    cl_mem a = cl_fixture_buffer(fx, in_bytes, in), b = cl_fixture_buffer(fx, out_bytes, NULL);
    int ok = rc == CL_SUCCESS && a && b && clSetKernelArg(k, 0, sizeof a, &a) == CL_SUCCESS &&
             clSetKernelArg(k, 1, sizeof b, &b) == CL_SUCCESS &&
             clEnqueueNDRangeKernel(fx->ctx.queue, k, 1, NULL, &packets, NULL, 0, NULL, NULL) == CL_SUCCESS &&
             cl_fixture_read(fx, b, out_bytes, out);
    if (a)
        clReleaseMemObject(a);
    if (b)
        clReleaseMemObject(b);
    if (rc == CL_SUCCESS)
        clReleaseKernel(k);
    return ok;
}

static void check_floor(ClFixture *fx, cl_program program)
{
    static float in[COUNT], out[COUNT];
    floor_inputs(in);
    int ran = run_lanes(fx, program, "test_simd_floor", in, sizeof in, out, sizeof out, PACKETS);
    CHECK(ran);
    int differ = 0;
    for (int i = 0; ran && i < COUNT; i++) {
        float want = floorf(in[i]);
        int same = isnan(want) ? isnan(out[i]) : bits_of(out[i]) == bits_of(want);
        if (!same && differ++ < 5)
            fprintf(stderr, "floor(%.9g) = %.9g, hfr_simd_floor gave %.9g\n", in[i], want, out[i]);
    }
    CHECK(differ == 0);
}

/* Packet p: no lane set, one lane (p % lanes) negative, or mixed positives. */
static void check_any(ClFixture *fx, cl_program program)
{
    static int in[COUNT], out[PACKETS], want[PACKETS];
    for (int p = 0; p < PACKETS; p++) {
        int kind = p % 4;
        for (int k = 0; k < HFR_SIMD_LANES; k++)
            in[p * HFR_SIMD_LANES + k] = kind == 0 ? 0 : (kind == 1 ? 0x7fffffff : k + p);
        if (kind >= 2) /* a mask lane (-1) or just the sign bit, at a lane that moves */
            in[p * HFR_SIMD_LANES + p % HFR_SIMD_LANES] = kind == 2 ? -1 : INT32_MIN;
        want[p] = 0;
        for (int k = 0; k < HFR_SIMD_LANES; k++)
            want[p] |= in[p * HFR_SIMD_LANES + k] < 0;
    }
    int ran = run_lanes(fx, program, "test_simd_any", in, sizeof in, out, sizeof out, PACKETS);
    CHECK(ran);
    for (int p = 0; ran && p < PACKETS; p++)
        CHECK((out[p] != 0) == want[p]);
}

/* A tilted camera over a quad with unequal sizes and tilings, so the image holds hits, misses
 * past the quad's edges and sky: every record of the fused path equals the scalar one (a packet
 * kernel may fuse the primary stage only if it computes exactly the same record, issue 16). */
static void check_primary_frames(ClFixture *fx, cl_program program)
{
    enum { W = 48, H = 32 };
    HfrScene s;
    memset(&s, 0, sizeof s);
    float pos[3] = {0.7f, 1.1f, 2.3f}, up[3] = {0, 1, 0}, at[3] = {0.2f, 0.0f, -0.4f};
    memcpy(s.camera.position, pos, sizeof pos);
    memcpy(s.camera.up, up, sizeof up);
    memcpy(s.camera.look_at, at, sizeof at);
    s.camera.fov_y_deg = 70.0f;
    s.camera.width = W, s.camera.height = H;
    s.surface.size[0] = 5.0f, s.surface.size[1] = 2.5f;
    s.surface.normal[1] = 1.0f, s.surface.tangent[0] = 1.0f, s.surface.tangent[2] = 0.3f;
    s.surface.uv_tiling[0] = 2.0f, s.surface.uv_tiling[1] = 5.0f;
    HfrTextures tex;
    memset(&tex, 0, sizeof tex);
    HfrRenderParams p;
    hfr_render_params_make(&s, &tex, &p);
    cl_int rc;
    cl_kernel k = clCreateKernel(program, "test_simd_primary_frames", &rc);
    CHECK(rc == CL_SUCCESS);
    static HfrBaseFrame got[W * H];
    cl_mem out = cl_fixture_buffer(fx, sizeof got, NULL);
    size_t packets = W * H / HFR_SIMD_LANES;
    CHECK(clSetKernelArg(k, 0, sizeof p.camera, &p.camera) == CL_SUCCESS &&
          clSetKernelArg(k, 1, sizeof p.surface, &p.surface) == CL_SUCCESS &&
          clSetKernelArg(k, 2, sizeof out, &out) == CL_SUCCESS &&
          clEnqueueNDRangeKernel(fx->ctx.queue, k, 1, NULL, &packets, NULL, 0, NULL, NULL) == CL_SUCCESS &&
          cl_fixture_read(fx, out, sizeof got, got));
    int differ = 0, points = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            HfrBaseFrame want = hfr_primary_frame(&p.camera, &p.surface, x, y);
            points += hfr_base_frame_has_point(&want);
            differ += memcmp(&want, &got[y * W + x], sizeof want) != 0;
        }
    fprintf(stderr, "fused base frames: %d of %d pixels on the quad, %d records differ\n", points, W * H, differ);
    CHECK(points > W * H / 4 && points < W * H); /* both kinds of record were compared */
    CHECK(differ == 0);
    clReleaseMemObject(out);
    clReleaseKernel(k);
}

int main(void)
{
    ClFixture fx;
    if (!cl_fixture_open(&fx))
        return 1;
    cl_program program = cl_fixture_build_test_file(&fx, "test_simd_lanes.cl");
    CHECK(program != NULL);
    if (program) {
        check_floor(&fx, program);
        check_any(&fx, program);
        check_primary_frames(&fx, program);
        clReleaseProgram(program);
    }
    cl_fixture_close(&fx);
    return test_report("test_simd_lanes");
}
