/* Shading: turns the hit buffer into linear RGBA, whatever technique produced the hits.
 * Also fills each hit's height (the height-map value at the hit uv). */
#include "shared/hfr_shading.h"
#include "shared/hfr_primary.h"

__kernel void hfr_shade(HfrCameraParams cam, HfrSurfaceParams surf, HfrMaterialParams mat,
                        HfrLightParams light, HfrTechniqueParams tech, float4 background,
                        __global HfrHit *hits, __global const float *height_map,
                        __global const float *albedo_map, __global const float *normal_map,
                        __global float4 *rgba)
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
    if (mat.has_height_map)
        hits[idx].height = hfr_sample1(height_map, mat.height_width, mat.height_height, hit.u,
                                       hit.v, surf.address);
    hfr_float4 n = surf.normal;
    if (tech.id == HFR_TECHNIQUE_NORMAL && mat.has_normal_map)
        n = hfr_tangent_to_world(&surf, hfr_normal_from_map(normal_map, &mat, &surf, hit.u, hit.v));
    else if (tech.id == HFR_TECHNIQUE_NORMAL && mat.has_height_map)
        n = hfr_tangent_to_world(&surf, hfr_normal_from_height(height_map, &mat, &surf, hit.u, hit.v));
    hfr_float4 albedo = mat.albedo_color;
    if (mat.has_albedo_map)
        albedo = hfr_sample4(albedo_map, mat.albedo_width, mat.albedo_height, hit.u, hit.v,
                             surf.address);
    hfr_float4 dir = hfr_primary_direction(&cam, x, y);
    hfr_float4 p = hfr_madd(cam.position, dir, hit.depth);
    hfr_float4 c = hfr_blinn_phong(&light, &mat, &surf, albedo, n, p, cam.position);
    rgba[idx] = (float4)(c.x, c.y, c.z, 1.0f);
}
