/* The techniques, one row each: the one place a technique's identity is written down. Host and
 * kernels generate from it the ids (HfrTechniqueId), the scene names, the presets and the
 * traits, so no code needs to know the order of the ids (docs/decisions.md, "One technique
 * table"). A technique that marches per pixel also needs its case in each march dispatch
 * (hfr_technique_march, hfr_march_simd; in the packet one, packet_fallback until it has packet
 * code): tests/host/test_technique_table.c and tests/opencl/test_technique_dispatch.c fail
 * until it has them. */
#ifndef HFR_TECHNIQUE_TABLE_H
#define HFR_TECHNIQUE_TABLE_H

#include "hfr_compat.h"

/* Traits, OR-ed in the table's last column. */
#define HFR_TRAIT_MARCHES 1u       /* marches the relief from the base frame (march.cl, march_simd.cl) */
#define HFR_TRAIT_RASTERIZED 2u    /* micro-triangles rasterized into the hit buffer (tess_render.c) */
#define HFR_TRAIT_SEARCHES 4u      /* the linear search and its refinement: reads steps and refine */
#define HFR_TRAIT_QUAD_NORMAL 8u   /* shaded with the base quad's normal, not the maps' */
#define HFR_TRAIT_EXACT_SHADOWS 16u /* hard shadows by the exact walk, not the linear search */
#define HFR_TRAIT_NEEDS_PYRAMID 32u /* reads the height map's max-mipmap (hfr_pyramid.h) */
#define HFR_TRAIT_BASE_POINT 64u    /* no relief: the hit is the base point itself (the march stage keeps it) */

/* X(ID, name, min_steps, max_steps, refine, refine_steps, shadows, traits): the enum suffix, the
 * scene and CLI name, and the presets a scene's unset parameters take (steps: linear samples at
 * N.V = 1 and 0; refine: HFR_REFINE_* and its estimates; shadows: HFR_SHADOWS_*). The refine
 * and shadow constants are only needed where those columns are expanded.
 * pom = linear + secant:1 (Brawley & Tatarchuk 2004), relief = linear + binary:6 (Policarpo et
 * al. 2005), steep = linear alone; self-shadowing on for the techniques that find the surface
 * by a search, off for the others. */
/* clang-format off */
#define HFR_TECHNIQUES(X) \
    X(FLAT,             "flat",             8, 32, HFR_REFINE_NONE,   1, HFR_SHADOWS_OFF,  HFR_TRAIT_BASE_POINT | HFR_TRAIT_QUAD_NORMAL) \
    X(NORMAL,           "normal",           8, 32, HFR_REFINE_NONE,   1, HFR_SHADOWS_OFF,  HFR_TRAIT_BASE_POINT) \
    X(PARALLAX,         "parallax",         8, 32, HFR_REFINE_NONE,   1, HFR_SHADOWS_OFF,  HFR_TRAIT_MARCHES) \
    X(PARALLAX_LIMITED, "parallax-limited", 8, 32, HFR_REFINE_NONE,   1, HFR_SHADOWS_OFF,  HFR_TRAIT_MARCHES) \
    X(STEEP,            "steep",            8, 32, HFR_REFINE_NONE,   1, HFR_SHADOWS_HARD, HFR_TRAIT_MARCHES | HFR_TRAIT_SEARCHES) \
    X(POM,              "pom",              8, 32, HFR_REFINE_SECANT, 1, HFR_SHADOWS_HARD, HFR_TRAIT_MARCHES | HFR_TRAIT_SEARCHES) \
    X(RELIEF,           "relief",           8, 32, HFR_REFINE_BINARY, 6, HFR_SHADOWS_HARD, HFR_TRAIT_MARCHES | HFR_TRAIT_SEARCHES) \
    X(EXACT,            "exact",            8, 32, HFR_REFINE_NONE,   1, HFR_SHADOWS_HARD, HFR_TRAIT_MARCHES | HFR_TRAIT_EXACT_SHADOWS | HFR_TRAIT_NEEDS_PYRAMID) \
    X(TESSELLATION,     "tessellation",     8, 32, HFR_REFINE_NONE,   1, HFR_SHADOWS_HARD, HFR_TRAIT_RASTERIZED)
/* clang-format on */

#define HFR_TECHNIQUE_ENUM_(id, name, min_steps, max_steps, refine, refine_steps, shadows, traits) \
    HFR_TECHNIQUE_##id,
typedef enum HfrTechniqueId { HFR_TECHNIQUES(HFR_TECHNIQUE_ENUM_) HFR_TECHNIQUE_COUNT } HfrTechniqueId;
#undef HFR_TECHNIQUE_ENUM_

/* The row's traits; 0 for an id outside the table. */
#define HFR_TECHNIQUE_TRAITS_CASE_(id, name, min_steps, max_steps, refine, refine_steps, shadows, traits) \
    case HFR_TECHNIQUE_##id:                                                                            \
        return (traits);
HFR_INLINE hfr_uint hfr_technique_traits(hfr_int id)
{
    switch (id) {
        HFR_TECHNIQUES(HFR_TECHNIQUE_TRAITS_CASE_)
    }
    return 0u;
}
#undef HFR_TECHNIQUE_TRAITS_CASE_

/* 1 when technique id has every trait in `traits` (HFR_TRAIT_*). */
HFR_INLINE int hfr_technique_has(hfr_int id, hfr_uint traits)
{
    return (hfr_technique_traits(id) & traits) == traits;
}

#endif
