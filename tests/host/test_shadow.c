/* Self-shadowing (kernels/shared/hfr_shadow.h) on a known occluder: a wall of elevation 1
 * for texels i >= 40 on a ground of elevation 0, a point on the ground at texel x = 30
 * (9 texels before the wall's foot). With depth scale D on a 1 x 1 quad of 64 texels, a
 * light at elevation angle a is blocked when its ray, rising tan(a) per unit of world
 * distance, is still below the wall top at x = 40: 10/64 * tan(a) < D. */
#define _DEFAULT_SOURCE
#include "shared/hfr_shadow.h"
#include "test_util.h"

enum { N = 64 };
static float texels[N * N];

static float visibility(float angle_deg, float azimuth_sign, int soft)
{
    HfrBaseFrame f = {0}; /* the 1 x 1 quad: T = x, B = N x T = y, N = z, one uv unit a world unit */
    f.tx = 1, f.nz = 1;
    f.du_dt = f.dv_db = 1.0f;
    HfrMaterialParams mat = {0};
    mat.depth_scale = 0.5f;
    HfrHeightField hf = {texels, N, N, HFR_ADDRESS_CLAMP_MODE, HFR_CONVENTION_HEIGHT};
    float a = angle_deg * (float)M_PI / 180.0f;
    hfr_float4 to_light = hfr_vec3(azimuth_sign * cosf(a), 0, sinf(a));
    float u = (30 + 0.5f) / N, v = 0.5f;
    HfrReliefRay r;
    CHECK(hfr_shadow_ray(&f, &mat, to_light, u, v, 1.0f, &r));
    hfr_uint fetches = 0;
    float vis = soft ? hfr_shadow_soft(&hf, &r, 1.0f, 64, 4.0f, &fetches)
                     : hfr_shadow_hard(&hf, &r, 1.0f, 64, &fetches);
    CHECK(fetches <= 64);
    CHECK(vis < 1.0f || fetches == 64); /* a hard shadow stops at the first blocker */
    return vis;
}

int main(void)
{
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++)
            texels[j * N + i] = i >= 40 ? 1.0f : 0.0f;
    /* the wall top is reached at tan(a) = D * 64 / 10 = 3.2, a = 72.6 degrees */
    CHECK(visibility(45, 1, 0) == 0.0f);
    CHECK(visibility(70, 1, 0) == 0.0f);
    CHECK(visibility(76, 1, 0) == 1.0f);
    CHECK(visibility(45, -1, 0) == 1.0f); /* light from the open side */
    /* soft shadows: dark behind the wall, lit from the open side, lighter as the light rises */
    float s45 = visibility(45, 1, 1), s65 = visibility(65, 1, 1);
    CHECK(s45 < 0.05f);
    CHECK(s65 >= s45);
    CHECK(visibility(45, -1, 1) == 1.0f);
    CHECK(visibility(85, 1, 1) == 1.0f);
    /* a light below the horizon gives no shadow ray */
    HfrBaseFrame f = {0};
    f.nz = 1;
    HfrMaterialParams mat = {0};
    HfrReliefRay r;
    CHECK(!hfr_shadow_ray(&f, &mat, hfr_vec3(1, 0, -0.1f), 0.5f, 0.5f, 1.0f, &r));
    return test_report("test_shadow");
}
