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
    HfrSurfaceParams surf = {0};
    surf.size_tiling = (hfr_float4){4.0f, 1.0f, 1.0f, 1.0f}; /* texel = 0.25 world units */
    surf.address = HFR_ADDRESS_CLAMP_MODE;
    float x = 6.0f; /* texel-space position: u = (x + 0.5) / W */
    hfr_float4 n = hfr_normal_from_height(tex, &mat, &surf, (x + 0.5f) / W, 0.5f);
    double g = 0.5 * 0.002 * x / 0.25; /* depth_scale * dh/dx per texel / texel width */
    CHECK_NEAR(n.x, -g / sqrt(1 + g * g), 1e-5);
    CHECK_NEAR(n.y, 0.0, 1e-6);
    CHECK_NEAR(n.z, 1 / sqrt(1 + g * g), 1e-5);
}

/* The frame maps tangent-space axes onto tangent, bitangent and normal. */
static void test_tangent_to_world(void)
{
    HfrSurfaceParams surf = {0};
    surf.tangent = hfr_vec3(1, 0, 0);
    surf.bitangent = hfr_vec3(0, 0, -1);
    surf.normal = hfr_vec3(0, 1, 0);
    hfr_float4 w = hfr_tangent_to_world(&surf, hfr_vec3(0.6f, 0.0f, 0.8f));
    CHECK_NEAR(w.x, 0.6, 1e-6);
    CHECK_NEAR(w.y, 0.8, 1e-6);
    w = hfr_tangent_to_world(&surf, hfr_vec3(0.0f, 1.0f, 0.0f));
    CHECK_NEAR(w.z, -1.0, 1e-6);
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
    HfrSurfaceParams surf = {0};
    surf.normal = hfr_vec3(0, 1, 0);
    hfr_float4 c = hfr_blinn_phong(&light, &mat, &surf, hfr_vec3(0.5f, 0.5f, 0.5f), surf.normal,
                                   hfr_vec3(0, 0, 0), hfr_vec3(0, 3, 0), 1.0f);
    CHECK_NEAR(c.x, 0.5 * 1.0 + 0.25 * 1.0, 1e-6);
    /* light below the surface: ambient only */
    light.position = hfr_vec3(0, -2, 0);
    light.ambient = 0.1f;
    c = hfr_blinn_phong(&light, &mat, &surf, hfr_vec3(0.5f, 0.5f, 0.5f), surf.normal,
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
    cam.width = cam.height = 3;
    HfrSurfaceParams surf = {0};
    surf.tangent = hfr_vec3(1, 0, 0);
    surf.bitangent = hfr_vec3(0, 0, -1);
    surf.normal = hfr_vec3(0, 1, 0);
    surf.size_tiling = (hfr_float4){8, 8, 1, 1};
    HfrHit h = hfr_primary_hit(&cam, &surf, 1.0f, 1, 1);
    CHECK(h.flags == HFR_HIT_FLAG_HIT);
    CHECK_NEAR(h.depth, 3.0, 1e-6);
    CHECK_NEAR(h.u, 0.5, 1e-7);
    CHECK_NEAR(h.v, 0.5, 1e-7);
    /* pixel (2, 1): direction (2/3, -1, 0) meets y = 0 at x = 2 */
    h = hfr_primary_hit(&cam, &surf, 1.0f, 2, 1);
    CHECK_NEAR(h.u, 2.0 / 8 + 0.5, 1e-6);
    CHECK_NEAR(h.depth, 3.0, 1e-6);
}

int main(void)
{
    test_texel_index();
    test_bilinear();
    test_elevation();
    test_normal_from_height();
    test_tangent_to_world();
    test_blinn_phong_point();
    test_primary_host();
    return test_report("test_shared_math");
}
