/* Shading: turns the hit buffer into linear RGBA, whatever technique produced the hits. */
#include "shared/hfr_primary.h"
#include "shared/hfr_shading.h"
#include "shared/hfr_shadow.h"

/* Shading normal: the quad's for flat; otherwise the normal map, or the height map's central
 * differences, at the (displaced) hit coordinates. */
static hfr_float4 shading_normal(const HfrSurfaceParams *surf, const HfrMaterialParams *mat,
                                 const HfrTechniqueParams *tech, __global const float *height_map,
                                 __global const float *normal_map, float u, float v)
{
    if (tech->id == HFR_TECHNIQUE_FLAT)
        return surf->normal;
    if (mat->has_normal_map)
        return hfr_tangent_to_world(surf, hfr_normal_from_map(normal_map, mat, surf, u, v));
    if (mat->has_height_map)
        return hfr_tangent_to_world(surf, hfr_normal_from_height(height_map, mat, surf, u, v));
    return surf->normal;
}

static float light_visibility(const HfrSurfaceParams *surf, const HfrMaterialParams *mat,
                              const HfrTechniqueParams *tech, const HfrLightParams *light,
                              __global const float *height_map, __global const float *pyramid,
                              const HfrPyramidParams *pp, HfrHit hit, hfr_float4 p)
{
    if (tech->shadows == HFR_SHADOWS_OFF || !mat->has_height_map)
        return 1.0f;
    HfrHeightField hf = {height_map, mat->height_width, mat->height_height, surf->address,
                         mat->convention};
    HfrReliefRay r;
    hfr_uint fetches = 0u; /* shadow fetches are not the technique's: not counted */
    /* Start on the surface under the hit: a linear search's hit lies up to a step below it,
     * and would shadow itself. */
    float d_hit = hfr_relief_depth(&hf, hit.u, hit.v, &fetches);
    if (!hfr_shadow_ray(surf, mat, hfr_to_light(light, p), hit.u, hit.v, d_hit, &r))
        return 0.0f;
    if (tech->shadows == HFR_SHADOWS_SOFT)
        return hfr_shadow_soft(&hf, &r, d_hit, tech->shadow_steps, tech->shadow_softness, &fetches);
    if (tech->id == HFR_TECHNIQUE_EXACT)
        return hfr_shadow_exact(&hf, pyramid, pp, &r, d_hit, &fetches);
    return hfr_shadow_hard(&hf, &r, d_hit, tech->shadow_steps, &fetches);
}

__kernel void hfr_shade(HfrCameraParams cam, HfrSurfaceParams surf, HfrMaterialParams mat,
                        HfrLightParams light, HfrTechniqueParams tech,
                        HfrPyramidParams pyramid_params, float4 background,
                        __global const HfrHit *hits, __global const float *height_map,
                        __global const float *albedo_map, __global const float *normal_map,
                        __global const float *pyramid, __global float4 *rgba)
{
    int x = (int)get_global_id(0), y = (int)get_global_id(1);
    if (x >= cam.width || y >= cam.height)
        return;
    int idx = y * cam.width + x;
    HfrHit hit = hits[idx];
    if (!(hit.flags & HFR_HIT_FLAG_HIT)) {
        rgba[idx] = (float4)(background.xyz, 0.0f);
        return;
    }
    hfr_float4 n = shading_normal(&surf, &mat, &tech, height_map, normal_map, hit.u, hit.v);
    hfr_float4 albedo = mat.albedo_color;
    if (mat.has_albedo_map)
        albedo = hfr_sample4(albedo_map, mat.albedo_width, mat.albedo_height, hit.u, hit.v,
                             surf.address);
    hfr_float4 p = hfr_madd(cam.position, hfr_primary_direction(&cam, x, y), hit.depth);
    float visibility = light_visibility(&surf, &mat, &tech, &light, height_map, pyramid,
                                        &pyramid_params, hit, p);
    hfr_float4 c = hfr_blinn_phong(&light, &mat, &surf, albedo, n, p, cam.position, visibility);
    rgba[idx] = (float4)(c.x, c.y, c.z, 1.0f);
}
