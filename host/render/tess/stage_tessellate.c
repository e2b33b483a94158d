#include "render/tess/tess_stages.h"

#define ARG(x) {sizeof(x), &(x)}

HfrStatus hfr_stage_tessellate_enqueue(const HfrTessLaunch *l, const HfrTessKernels *k,
                                       const HfrRenderParams *p, const HfrTessChunk *chunk,
                                       cl_mem patches, cl_mem height, cl_mem vertices, cl_mem indices,
                                       HfrError *err)
{
    HfrTessArg va[] = {ARG(p->surface), ARG(p->material), ARG(p->technique.reference_plane), ARG(*chunk),
                       ARG(patches), ARG(height), ARG(vertices)};
    HfrTessArg ia[] = {ARG(*chunk), ARG(patches), ARG(indices)};
    if (hfr_tess_launch_args(k->vertices, "hfr_tess_vertices", va, 7, err) ||
        hfr_tess_launch_1d(l, k->vertices, "hfr_tess_vertices", chunk->vertex_count, err) ||
        hfr_tess_launch_args(k->indices, "hfr_tess_indices", ia, 3, err) ||
        hfr_tess_launch_1d(l, k->indices, "hfr_tess_indices", chunk->triangle_count, err))
        return err->status;
    return HFR_OK;
}
