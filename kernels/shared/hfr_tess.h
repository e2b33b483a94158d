/* Dicing a patch of the base quad into micro-triangles (Cook, Carpenter & Catmull 1987, Reyes:
 * dice each patch into a grid of micro-polygons at a rate set per edge), and displacing their
 * vertices by the height map. Compiled by the host (planning, tests) and OpenCL C (kernels).
 *
 * Crack-free stitching (Fisher et al. 2009, DiagSplit): each patch edge has its own factor,
 * computed from the edge alone, so both patches sharing an edge place the same vertices on it.
 * The inner nu x nv grid keeps its interior; each border strip between an edge (e + 1 vertices)
 * and the first inner row (n - 1 vertices) is zipped closed by one triangle per edge segment
 * and one per inner segment. Vertex coordinates are ratios of integers below 2^24 divided once
 * in float: correctly rounded, so the same point gets the same bits from either patch. */
#ifndef HFR_TESS_H
#define HFR_TESS_H

#include "hfr_limits.h"
#include "hfr_sample.h"
#include "hfr_shading.h"
#include "hfr_tess_types.h"
#include "hfr_vec.h"

/* (lo * n + k * (hi - lo)) / (den * n): the k-th of n steps from lo / den to hi / den. */
HFR_INLINE float hfr_tess_ratio(int lo, int hi, int k, int n, int den)
{
    return (float)(lo * n + k * (hi - lo)) / (float)(den * n);
}

HFR_INLINE hfr_uint hfr_tess_vertex_total(int nu, int nv, const hfr_int e[4], int regular)
{
    if (regular)
        return (hfr_uint)((nu + 1) * (nv + 1));
    return (hfr_uint)((nu - 1) * (nv - 1) + e[0] + e[1] + e[2] + e[3]);
}

/* Regular: 2 nu nv. Stitched: 2 (nu - 2)(nv - 2) inner, and e + n - 2 per border strip. */
HFR_INLINE hfr_uint hfr_tess_triangle_total(int nu, int nv, const hfr_int e[4], int regular)
{
    if (regular)
        return (hfr_uint)(2 * nu * nv);
    return (hfr_uint)(2 * (nu - 2) * (nv - 2) + e[0] + e[1] + e[2] + e[3] + 2 * (nu - 2) +
                      2 * (nv - 2));
}

/* Inner-grid steps along an edge's direction: nu along the bottom and top, nv on the sides. */
HFR_INLINE int hfr_tess_edge_steps(const HfrTessPatch *p, int edge)
{
    return (edge & 1) ? p->nv : p->nu;
}

/* (s, r) in the quad's [0, 1]^2 of grid point (i / nu, j / nv) of the patch. */
HFR_INLINE void hfr_tess_grid_point(const HfrTessPatch *p, int i, int j, float *s, float *r)
{
    *s = hfr_tess_ratio(p->s0, p->s1, i, p->nu, p->den);
    *r = hfr_tess_ratio(p->r0, p->r1, j, p->nv, p->den);
}

/* (s, r) of vertex k (0 .. e, increasing s or r) of an edge: from the edge's own factor and
 * ends only, so the neighbour across it computes the same bits. */
HFR_INLINE void hfr_tess_edge_point(const HfrTessPatch *p, int edge, int k, float *s, float *r)
{
    int e = p->edge[edge];
    if (edge == 0 || edge == 2) {
        *s = hfr_tess_ratio(p->s0, p->s1, k, e, p->den);
        *r = (float)(edge == 0 ? p->r0 : p->r1) / (float)p->den;
    } else {
        *s = (float)(edge == 1 ? p->s1 : p->s0) / (float)p->den;
        *r = hfr_tess_ratio(p->r0, p->r1, k, e, p->den);
    }
}

/* Stitched patches number their vertices inner grid first (row by row), then the boundary
 * ring counter-clockwise from the (s0, r0) corner; corners belong to the ring once. */
HFR_INLINE hfr_uint hfr_tess_inner_id(const HfrTessPatch *p, int i, int j)
{
    return (hfr_uint)((j - 1) * (p->nu - 1) + (i - 1));
}

HFR_INLINE hfr_uint hfr_tess_ring_id(const HfrTessPatch *p, int edge, int k)
{
    const hfr_int *e = p->edge;
    int ring = e[0] + e[1] + e[2] + e[3];
    int q = edge == 0 ? k : edge == 1 ? e[0] + k : edge == 2 ? e[0] + e[1] + (e[2] - k)
                                                             : e[0] + e[1] + e[2] + (e[3] - k);
    return (hfr_uint)((p->nu - 1) * (p->nv - 1) + q % ring);
}

/* (s, r) of patch-local vertex l. */
HFR_INLINE void hfr_tess_vertex_param(const HfrTessPatch *p, hfr_uint l, float *s, float *r)
{
    if (p->regular) {
        int i = (int)(l % (hfr_uint)(p->nu + 1)), j = (int)(l / (hfr_uint)(p->nu + 1));
        hfr_tess_grid_point(p, i, j, s, r);
        return;
    }
    hfr_uint inner = (hfr_uint)((p->nu - 1) * (p->nv - 1));
    if (l < inner) {
        hfr_uint row = (hfr_uint)(p->nu - 1);
        hfr_tess_grid_point(p, 1 + (int)(l % row), 1 + (int)(l / row), s, r);
        return;
    }
    const hfr_int *e = p->edge;
    int q = (int)(l - inner);
    if (q < e[0])
        hfr_tess_edge_point(p, 0, q, s, r);
    else if (q < e[0] + e[1])
        hfr_tess_edge_point(p, 1, q - e[0], s, r);
    else if (q < e[0] + e[1] + e[2])
        hfr_tess_edge_point(p, 2, e[2] - (q - e[0] - e[1]), s, r);
    else
        hfr_tess_edge_point(p, 3, e[3] - (q - e[0] - e[1] - e[2]), s, r);
}

/* The j-th vertex (0 .. n - 2) of the inner row facing an edge, in increasing s or r. */
HFR_INLINE hfr_uint hfr_tess_row_id(const HfrTessPatch *p, int edge, int j)
{
    switch (edge) {
    case 0: return hfr_tess_inner_id(p, 1 + j, 1);
    case 1: return hfr_tess_inner_id(p, p->nu - 1, 1 + j);
    case 2: return hfr_tess_inner_id(p, 1 + j, p->nv - 1);
    default: return hfr_tess_inner_id(p, 1, 1 + j);
    }
}

/* The inner-row vertex an edge segment k of an e-segment edge connects to: the row vertex
 * (at (j + 1) / n) nearest the segment's midpoint (k + 1/2) / e, in integers. Monotone in k. */
HFR_INLINE int hfr_tess_zip_row(int k, int e, int n)
{
    int j = ((2 * k + 1) * n + e) / (2 * e) - 1;
    return j < 0 ? 0 : (j > n - 2 ? n - 2 : j);
}

/* The edge vertex an inner segment j connects to: the number of edge segments zipped to row
 * vertices at or before j (binary search over the monotone hfr_tess_zip_row). Edge and inner
 * triangles then tile the strip without gaps or overlaps. */
HFR_INLINE int hfr_tess_zip_edge(int j, int e, int n)
{
    int lo = 0, hi = e;
    for (int it = 0; it < HFR_TESS_SEARCH_STEPS && lo < hi; it++) {
        int mid = (lo + hi) / 2;
        if (hfr_tess_zip_row(mid, e, n) > j)
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo;
}

/* Triangle t of the border strip along an edge: e edge-segment triangles, then n - 2 inner. */
HFR_INLINE void hfr_tess_strip_triangle(const HfrTessPatch *p, int edge, int t, hfr_uint idx[3])
{
    int e = p->edge[edge], n = hfr_tess_edge_steps(p, edge);
    if (t < e) {
        idx[0] = hfr_tess_ring_id(p, edge, t);
        idx[1] = hfr_tess_ring_id(p, edge, t + 1);
        idx[2] = hfr_tess_row_id(p, edge, hfr_tess_zip_row(t, e, n));
    } else {
        int j = t - e;
        idx[0] = hfr_tess_row_id(p, edge, j);
        idx[1] = hfr_tess_row_id(p, edge, j + 1);
        idx[2] = hfr_tess_ring_id(p, edge, hfr_tess_zip_edge(j, e, n));
    }
}

/* Quad (i, j) of a grid, as two triangles (a, b, c) and (a, c, d) counter-clockwise in (s, r). */
HFR_INLINE void hfr_tess_quad_triangle(hfr_uint a, hfr_uint b, hfr_uint c, hfr_uint d, int second,
                                       hfr_uint idx[3])
{
    idx[0] = a;
    idx[1] = second ? c : b;
    idx[2] = second ? d : c;
}

/* Patch-local vertex ids of patch-local triangle t, before the orientation fix below. */
HFR_INLINE void hfr_tess_triangle_raw(const HfrTessPatch *p, hfr_uint t, hfr_uint idx[3])
{
    if (p->regular) {
        int q = (int)(t / 2u), i = q % p->nu, j = q / p->nu, w = p->nu + 1;
        hfr_uint a = (hfr_uint)(j * w + i);
        hfr_tess_quad_triangle(a, a + 1u, a + 1u + (hfr_uint)w, a + (hfr_uint)w, (int)(t & 1u), idx);
        return;
    }
    hfr_uint inner = (hfr_uint)(2 * (p->nu - 2) * (p->nv - 2));
    if (t < inner) {
        int q = (int)(t / 2u), i = 1 + q % (p->nu - 2), j = 1 + q / (p->nu - 2);
        hfr_tess_quad_triangle(hfr_tess_inner_id(p, i, j), hfr_tess_inner_id(p, i + 1, j),
                               hfr_tess_inner_id(p, i + 1, j + 1), hfr_tess_inner_id(p, i, j + 1),
                               (int)(t & 1u), idx);
        return;
    }
    int rest = (int)(t - inner);
    for (int edge = 0; edge < 4; edge++) {
        int count = p->edge[edge] + hfr_tess_edge_steps(p, edge) - 2;
        if (rest < count || edge == 3) {
            hfr_tess_strip_triangle(p, edge, rest, idx);
            return;
        }
        rest -= count;
    }
}

/* Patch-local triangle t, counter-clockwise in (s, r): front-facing seen from the normal's
 * side, (tangent, bitangent, normal) being right-handed. Strips are made in edge order, so the
 * winding is fixed here once from the signed area rather than case by case. */
HFR_INLINE void hfr_tess_triangle(const HfrTessPatch *p, hfr_uint t, hfr_uint idx[3])
{
    hfr_tess_triangle_raw(p, t, idx);
    float s0, r0, s1, r1, s2, r2;
    hfr_tess_vertex_param(p, idx[0], &s0, &r0);
    hfr_tess_vertex_param(p, idx[1], &s1, &r1);
    hfr_tess_vertex_param(p, idx[2], &s2, &r2);
    if ((s1 - s0) * (r2 - r0) - (r1 - r0) * (s2 - s0) < 0.0f) {
        hfr_uint tmp = idx[1];
        idx[1] = idx[2];
        idx[2] = tmp;
    }
}

/* World point over (s, r) of the quad, lifted `lift` world units along its normal. */
HFR_INLINE hfr_float4 hfr_tess_point(const HfrSurfaceParams *surf, float s, float r, float lift)
{
    hfr_float4 p = hfr_madd(surf->center, surf->tangent, (s - 0.5f) * surf->size_tiling.x);
    p = hfr_madd(p, surf->bitangent, (r - 0.5f) * surf->size_tiling.y);
    return hfr_madd(p, surf->normal, lift);
}

/* The displaced vertex at (s, r): the same bilinear height field the per-pixel techniques and
 * the exact intersector see (hfr_relief.h: elevation e lies at depth 1 - e below the top plane,
 * which is (1 - reference_plane) depth_scale above the quad), so it sits (e - reference_plane)
 * depth_scale along the normal. One height fetch. */
HFR_INLINE HfrTessVertex hfr_tess_vertex(const HfrSurfaceParams *surf, const HfrMaterialParams *mat,
                                         float reference_plane, const HFR_GLOBAL float *height_map,
                                         float s, float r)
{
    HfrTessVertex v;
    v.u = s * surf->size_tiling.z;
    v.v = r * surf->size_tiling.w;
    float e = hfr_elevation(hfr_sample1(height_map, mat->height_width, mat->height_height, v.u, v.v,
                                        mat->address),
                            mat->convention);
    v.position = hfr_tess_point(surf, s, r, (e - reference_plane) * mat->depth_scale);
    v.position.w = e;
    v.pad0 = v.pad1 = 0.0f;
    return v;
}

/* Index of the patch holding item `item` (a vertex or triangle id over the chunk's patches):
 * the last patch in [first, first + count) whose start is <= item. `starts_triangles` picks
 * first_triangle over first_vertex. */
HFR_INLINE hfr_uint hfr_tess_find_patch(const HFR_GLOBAL HfrTessPatch *patches, hfr_uint first,
                                        hfr_uint count, hfr_uint item, int starts_triangles)
{
    hfr_uint lo = first, hi = first + count - 1u;
    for (int it = 0; it < HFR_TESS_SEARCH_STEPS && lo < hi; it++) {
        hfr_uint mid = lo + (hi - lo + 1u) / 2u;
        hfr_uint start = starts_triangles ? patches[mid].first_triangle : patches[mid].first_vertex;
        if (start <= item)
            lo = mid;
        else
            hi = mid - 1u;
    }
    return lo;
}

#endif
