/* The shared kernel math compiled as host C, against closed-form answers. */
#include "shared/hfr_primary.h"
#include "shared/hfr_shading.h"
#include "test_util.h"

static void test_texel_index(void)
{
    CHECK(hfr_texel_index(-1, 4, HFR_ADDRESS_WRAP_MODE) == 3);
    CHECK(hfr_texel_index(4, 4, HFR_ADDRESS_WRAP_MODE) == 0);
    CHECK(hfr_texel_index(-9, 4, HFR_ADDRESS_WRAP_MODE) == 3);
    CHECK(hfr_texel_index(-1, 4, HFR_ADDRESS_CLAMP_MODE) == 0);
    CHECK(hfr_texel_index(7, 4, HFR_ADDRESS_CLAMP_MODE) == 3);
}

/* On a 2x2 map the bilinear surface between the texel centres (uv 0.25 .. 0.75) is
 * a + (b - a) s + (c - a) t + (a - b - c + d) s t with s, t = 2 (uv - 0.25). */
static void test_bilinear(void)
{
    const float tex[4] = {0.1f, 0.5f, 0.3f, 0.9f}; /* a b / c d */
    for (int k = 0; k <= 10; k++) {
        float u = 0.25f + 0.05f * (float)k, v = 0.75f - 0.04f * (float)k;
        double s = 2 * (u - 0.25), t = 2 * (v - 0.25);
        double want = 0.1 + 0.4 * s + 0.2 * t + (0.1 - 0.5 - 0.3 + 0.9) * s * t;
        CHECK_NEAR(hfr_sample1(tex, 2, 2, u, v, HFR_ADDRESS_CLAMP_MODE), want, 1e-6);
    }
    /* exactly at a texel centre: the texel */
    CHECK_NEAR(hfr_sample1(tex, 2, 2, 0.75f, 0.25f, HFR_ADDRESS_WRAP_MODE), 0.5, 1e-7);
    /* wrap: half-way between the last and first column */
    CHECK_NEAR(hfr_sample1(tex, 2, 2, 0.0f, 0.25f, HFR_ADDRESS_WRAP_MODE), 0.3, 1e-6);
    /* clamp: beyond the edge keeps the edge texel */
    CHECK_NEAR(hfr_sample1(tex, 2, 2, 0.0f, 0.25f, HFR_ADDRESS_CLAMP_MODE), 0.1, 1e-7);
    float rgba[16];
    for (int i = 0; i < 16; i++)
        rgba[i] = (float)i;
    hfr_float4 c = hfr_sample4(rgba, 2, 2, 0.5f, 0.5f, HFR_ADDRESS_CLAMP_MODE);
    CHECK_NEAR(c.x, (0 + 4 + 8 + 12) / 4.0, 1e-6);
    CHECK_NEAR(c.w, (3 + 7 + 11 + 15) / 4.0, 1e-6);
}

static void test_elevation(void)
{
    CHECK(hfr_elevation(0.25f, HFR_CONVENTION_HEIGHT) == 0.25f);
    CHECK(hfr_elevation(0.25f, HFR_CONVENTION_DEPTH) == 0.75f);
}

/* A quadratic bump h = x^2 / 2 (x in texels) has slope exactly x under central differences
 * one texel apart: ((x+1)^2 - (x-1)^2) / 4 = x. */
static void test_normal_from_height(void)
{
    enum { W = 16 };
    float tex[W * 2];
    for (int j = 0; j < 2; j++)
        for (int i = 0; i < W; i++)
            tex[j * W + i] = 0.002f * (float)(i * i) / 2.0f;
    HfrMaterialParams mat = {0};
    mat.height_width = W;
    mat.height_height = 2;
    mat.depth_scale = 0.5f;
    mat.address = HFR_ADDRESS_CLAMP_MODE;
    HfrBaseFrame f = {0};
    f.du_dt = 1.0f / 4.0f; /* a quad 4 wide tiled once: texel = 0.25 world units */
    f.dv_db = 1.0f;
    float x = 6.0f; /* texel-space position: u = (x + 0.5) / W */
    hfr_float4 n = hfr_normal_from_height(tex, &mat, &f, (x + 0.5f) / W, 0.5f);
    double g = 0.5 * 0.002 * x / 0.25; /* depth_scale * dh/dx per texel / texel width */
    CHECK_NEAR(n.x, -g / sqrt(1 + g * g), 1e-5);
    CHECK_NEAR(n.y, 0.0, 1e-6);
    CHECK_NEAR(n.z, 1 / sqrt(1 + g * g), 1e-5);
}

/* A plane e = a u + b v under a skewed, mirrored frame (u changes along B too, v runs along
 * -B): the world gradient is dH/dT = s a du/dT, dH/dB = s (a du/dB + b dv/dB), exactly, since
 * central differences and bilinear taps are exact on a plane. */
static void test_normal_from_height_skewed(void)
{
    enum { W = 32, H = 16 };
    const double a = 0.25, b = -0.5, scale = 0.2;
    float tex[W * H];
    for (int j = 0; j < H; j++)
        for (int i = 0; i < W; i++)
            tex[j * W + i] = (float)(0.5 + a * (i + 0.5) / W + b * (j + 0.5) / H);
    HfrMaterialParams mat = {0};
    mat.height_width = W;
    mat.height_height = H;
    mat.depth_scale = (float)scale;
    mat.address = HFR_ADDRESS_CLAMP_MODE;
    HfrBaseFrame f = {0};
    f.du_dt = 0.5f, f.du_db = 0.125f, f.dv_db = -0.75f;
    hfr_float4 n = hfr_normal_from_height(tex, &mat, &f, 0.4f, 0.6f);
    double gx = scale * a * 0.5, gy = scale * (a * 0.125 + b * -0.75);
    double len = sqrt(1 + gx * gx + gy * gy);
    CHECK_NEAR(n.x, -gx / len, 1e-5);
    CHECK_NEAR(n.y, -gy / len, 1e-5);
    CHECK_NEAR(n.z, 1 / len, 1e-5);
}

/* The frame maps tangent-space axes onto T, B = N x T and N. */
static void test_base_frame_to_world(void)
{
    HfrBaseFrame f = {0};
    f.tx = 1, f.ny = 1; /* T = +x, N = +y, so B = N x T = -z */
    f.dv_db = 1.0f;
    hfr_float4 b = hfr_base_frame_bitangent(&f);
    CHECK(b.x == 0.0f && b.y == 0.0f && b.z == -1.0f);
    hfr_float4 w = hfr_base_frame_to_world(&f, hfr_vec3(0.6f, 0.0f, 0.8f));
    CHECK_NEAR(w.x, 0.6, 1e-6);
    CHECK_NEAR(w.y, 0.8, 1e-6);
    w = hfr_base_frame_to_world(&f, hfr_vec3(0.0f, 1.0f, 0.0f));
    CHECK_NEAR(w.z, -1.0, 1e-6);
    CHECK(hfr_base_frame_handedness(&f) == 1.0f);
    f.dv_db = -1.0f; /* mirrored: +v along -B */
    CHECK(hfr_base_frame_handedness(&f) == -1.0f);
    /* uv steps: du = along_t du/dT + along_b du/dB, dv = along_b dv/dB */
    f.du_dt = 2.0f, f.du_db = 0.5f, f.dv_db = 3.0f;
    CHECK(hfr_base_frame_du(&f, 1.0f, 4.0f) == 4.0f);
    CHECK(hfr_base_frame_dv(&f, 4.0f) == 12.0f);
}

/* Blinn-Phong with a point light at distance 2 straight above: E / 4 and N.H = 1 seen from
 * above. */
static void test_blinn_phong_point(void)
{
    HfrLightParams light = {0};
    light.type = HFR_LIGHT_POINT_TYPE;
    light.position = hfr_vec3(0, 2, 0);
    light.radiance = hfr_vec3(4, 4, 4);
    light.ambient = 0.0f;
    HfrMaterialParams mat = {0};
    mat.specular = 0.25f;
    mat.shininess = 16.0f;
    HfrBaseFrame f = {0};
    f.tx = 1, f.ny = 1;
    hfr_float4 up = hfr_base_frame_normal(&f);
    hfr_float4 c = hfr_blinn_phong(&light, &mat, &f, hfr_vec3(0.5f, 0.5f, 0.5f), up,
                                   hfr_vec3(0, 0, 0), hfr_vec3(0, 3, 0), 1.0f);
    CHECK_NEAR(c.x, 0.5 * 1.0 + 0.25 * 1.0, 1e-6);
    /* light below the surface: ambient only */
    light.position = hfr_vec3(0, -2, 0);
    light.ambient = 0.1f;
    c = hfr_blinn_phong(&light, &mat, &f, hfr_vec3(0.5f, 0.5f, 0.5f), up,
                        hfr_vec3(0, 0, 0), hfr_vec3(0, 3, 0), 1.0f);
    CHECK_NEAR(c.x, 0.05, 1e-7);
}

/* The ray parameter equals camera depth: a camera 3 above looking down at fov 90 on a
 * 3x3 image sees the centre at depth 3 and uv (0.5, 0.5). */
static void test_primary_host(void)
{
    HfrCameraParams cam = {0};
    cam.position = hfr_vec3(0, 3, 0);
    cam.forward = hfr_vec3(0, -1, 0);
    cam.right = hfr_vec3(1, 0, 0);
    cam.up = hfr_vec3(0, 0, -1);
    cam.width = cam.height = cam.frame_width = cam.frame_height = 3;
    HfrSurfaceParams surf = {0};
    surf.tangent = hfr_vec3(1, 0, 0);
    surf.bitangent = hfr_vec3(0, 0, -1);
    surf.normal = hfr_vec3(0, 1, 0);
    surf.size_tiling = (hfr_float4){8, 8, 2, 1};
    HfrBaseFrame f = hfr_primary_frame(&cam, &surf, 1, 1);
    HfrHit h = hfr_primary_hit(&f, 1.0f);
    CHECK(h.flags == HFR_HIT_FLAG_HIT);
    CHECK_NEAR(h.depth, 3.0, 1e-6);
    CHECK_NEAR(h.u, 2 * 0.5, 1e-7);
    CHECK_NEAR(h.v, 0.5, 1e-7);
    /* the quad's frame: its axes, uv per world = tiling / size, no skew, right-handed */
    CHECK(f.tx == 1.0f && f.ty == 0.0f && f.tz == 0.0f && f.nx == 0.0f && f.ny == 1.0f && f.nz == 0.0f);
    CHECK(f.du_dt == 0.25f && f.dv_db == 0.125f && f.du_db == 0.0f);
    /* pixel (2, 1): direction (2/3, -1, 0) meets y = 0 at x = 2 */
    f = hfr_primary_frame(&cam, &surf, 2, 1);
    h = hfr_primary_hit(&f, 1.0f);
    CHECK_NEAR(h.u, 2 * (2.0 / 8 + 0.5), 1e-6);
    CHECK_NEAR(h.depth, 3.0, 1e-6);
    /* looking away from the quad: no point, and a miss record */
    cam.forward = hfr_vec3(0, 1, 0);
    f = hfr_primary_frame(&cam, &surf, 1, 1);
    CHECK(!hfr_base_frame_has_point(&f));
    h = hfr_primary_hit(&f, 1.0f);
    CHECK(h.flags == 0u && isinf(h.depth));
}

/* hfr_unit_pow against double-precision pow over the specular domain: x from the smallest
 * subnormal to 1, s from 1/64 to 4096. Its error is that of exp2 (a couple of ulp) plus the
 * error of s log2 x carried into the exponent: |s log2 x| times float's epsilon, so the bound
 * grows with |log2 result|. Results below 2^-126 are flushed to 0 by design. */
static void test_unit_pow(void)
{
    const float shininess[] = {1.0f / 64, 0.5f, 1.0f, 2.0f, 7.3f, 24.0f, 128.0f, 1000.0f, 4096.0f};
    double worst = 0.0;
    for (size_t k = 0; k < sizeof shininess / sizeof shininess[0]; k++) {
        float s = shininess[k];
        for (float x = 1e-45f; x <= 1.0f; x = x < 1e-3f ? fmaxf(x * 1.37f, nextafterf(x, 1.0f)) : x + (1.0f - x) * 0.01f + 1e-6f) {
            double want = pow((double)x, (double)s);
            float got = hfr_unit_pow(x, s);
            if (want < 0x1p-126) {
                CHECK(got == 0.0f || fabs(got - want) <= 0x1p-126);
                continue;
            }
            double rel = fabs(got - want) / want;
            double bound = (4.0 + 2.0 * fabs(log2(want))) * 0x1p-24;
            worst = rel / bound > worst ? rel / bound : worst;
            CHECK(rel <= bound);
        }
        CHECK(hfr_unit_pow(1.0f, s) == 1.0f);
    }
    printf("unit_pow: worst error %.3f of its bound\n", worst);
    CHECK(hfr_unit_pow(0.0f, 3.0f) == 0.0f);
    CHECK(hfr_unit_pow(-0.5f, 3.0f) == 0.0f);
    CHECK(hfr_unit_pow(0.5f, 1.0f) == 0.5f);
    CHECK(hfr_unit_pow(0.25f, 0.5f) == 0.5f);
}

int main(void)
{
    test_texel_index();
    test_unit_pow();
    test_bilinear();
    test_elevation();
    test_normal_from_height();
    test_normal_from_height_skewed();
    test_base_frame_to_world();
    test_blinn_phong_point();
    test_primary_host();
    return test_report("test_shared_math");
}
