/* Embree 3 as the bench's peer for `exact` (optional: built when CMake finds Debian's
 * libembree-dev). The scene's height map is triangulated, two triangles per cell between texel
 * centres, in world space on the quad (one period instanced per uv tile where the map wraps);
 * Embree builds its BVH, and the bench traces the pixels' primary rays through it in Embree's
 * native packets (16 or 8 rays) on every core. */
#ifndef HFR_BENCH_EMBREE_H
#define HFR_BENCH_EMBREE_H

#include "base/error.h"
#include "scene/scene.h"

typedef struct HfrBenchEmbree {
    void *device, *scene;     /* RTCDevice, RTCScene (the top scene) */
    void *mesh;               /* RTCScene of the triangulated period, when instanced */
    void *params;             /* the scene's HfrRenderParams (camera) */
    int width, height;
    int packet;               /* rays per rtcIntersect call: 16, 8 or 1 */
    double build_ms;          /* triangulation + rtcCommitScene, wall */
    double triangles;         /* in the triangulated period (or chart) */
    int instances;            /* copies of it (uv tiles); 0 when the mesh is the top scene */
} HfrBenchEmbree;

/* 1 when this build has Embree; else 0 and why into why. */
int hfr_bench_embree_available(char *why, size_t size);
/* Loads the scene's height map and builds the triangulated scene and its BVH. */
HfrStatus hfr_bench_embree_open(const HfrScene *scene, HfrBenchEmbree *e, HfrError *err);
/* Traces every pixel's primary ray; *ms the wall time of the trace, *hits the rays that hit.
 * depth (width x height, may be NULL) gets each ray's camera depth (INFINITY: a miss). */
HfrStatus hfr_bench_embree_trace(HfrBenchEmbree *e, double *ms, long *hits, float *depth,
                                 HfrError *err);
void hfr_bench_embree_close(HfrBenchEmbree *e);

#endif
