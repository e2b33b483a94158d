/* Tessellation: one work-item per micro-vertex displaces it by the height map, one per
 * micro-triangle writes its three vertex indices (kernels/shared/hfr_tess.h). The patches of a
 * chunk own consecutive vertex and triangle ranges; each item finds its patch by binary search,
 * so the output does not depend on the local work size. Indices are chunk-local. */
#pragma OPENCL FP_CONTRACT OFF

#include "shared/hfr_tess.h"

__kernel void hfr_tess_vertices(HfrSurfaceParams surf, HfrMaterialParams mat, float reference_plane,
                                HfrTessChunk chunk, __global const HfrTessPatch *patches,
                                __global const float *height_map, __global HfrTessVertex *vertices)
{
    uint i = (uint)get_global_id(0);
    if (i >= chunk.vertex_count)
        return;
    uint item = chunk.first_vertex + i;
    HfrTessPatch p = patches[hfr_tess_find_patch(patches, chunk.first_patch, chunk.patch_count, item, 0)];
    float s, r;
    hfr_tess_vertex_param(&p, item - p.first_vertex, &s, &r);
    vertices[i] = hfr_tess_vertex(&surf, &mat, reference_plane, height_map, s, r);
}

__kernel void hfr_tess_indices(HfrTessChunk chunk, __global const HfrTessPatch *patches,
                               __global uint *indices)
{
    uint i = (uint)get_global_id(0);
    if (i >= chunk.triangle_count)
        return;
    uint item = chunk.first_triangle + i;
    HfrTessPatch p = patches[hfr_tess_find_patch(patches, chunk.first_patch, chunk.patch_count, item, 1)];
    uint idx[3];
    hfr_tess_triangle(&p, item - p.first_triangle, idx);
    uint base = p.first_vertex - chunk.first_vertex;
    indices[3u * i] = base + idx[0];
    indices[3u * i + 1u] = base + idx[1];
    indices[3u * i + 2u] = base + idx[2];
}
