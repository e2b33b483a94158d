/* Tessellation planning on the host: the quad's patches (dicing factors, frustum culling),
 * their vertex and triangle offsets, and the chunks that keep micro-geometry under the cap. */
#ifndef HFR_TESS_PLAN_H
#define HFR_TESS_PLAN_H

#include <stddef.h>
#include <stdint.h>

#include "base/error.h"
#include "render/render_params.h"
#include "shared/hfr_tess_types.h"

/* Bytes of micro-geometry per vertex and per triangle on the device. */
#define HFR_TESS_VERTEX_BYTES ((uint64_t)sizeof(HfrTessVertex))
#define HFR_TESS_TRIANGLE_BYTES ((uint64_t)(3 * sizeof(uint32_t)))

typedef struct HfrTessOptions {
    int level;             /* uniform: level x level micro-quads over the quad */
    float pixels;          /* adaptive: target pixels per micro-edge; 0: uniform */
    uint64_t memory_bytes; /* cap on vertex + index bytes held at once */
    uint64_t max_alloc;    /* the device's largest buffer (0: no limit) */
} HfrTessOptions;

typedef struct HfrTessPlan {
    HfrTessPatch *patches; /* the patches kept, in grid order */
    int patch_count, culled;
    HfrTessChunk *chunks;
    int chunk_count;
    uint64_t vertices, triangles;    /* over all patches kept */
    uint32_t chunk_vertices_max, chunk_triangles_max;
    uint64_t chunk_bytes_max;        /* the most micro-geometry held at once */
} HfrTessPlan;

/* Fills *plan (free with hfr_tess_plan_free); errors: a patch over the memory cap, a frame
 * beyond 2^32 - 1 micro-triangles, no host memory. `what` names the source of the cap in
 * messages (the scene file). */
HfrStatus hfr_tess_plan_make(const HfrRenderParams *p, const HfrTessOptions *opt, const char *what,
                             HfrTessPlan *plan, HfrError *err);
void hfr_tess_plan_free(HfrTessPlan *plan);

/* Adaptive dicing factor of the edge (s0, r0) - (s1, r1) of the quad's [0, 1]^2 (in units
 * of 1/den): ceil(projected length / pixels), clamped to [1, HFR_TESS_MAX_EDGE_FACTOR]. A
 * function of the edge alone, so both patches sharing it agree. */
int hfr_tess_plan_edge_factor(const HfrRenderParams *p, int s0, int r0, int s1, int r1, int den,
                              float pixels);

#endif
