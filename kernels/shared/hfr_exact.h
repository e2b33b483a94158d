/* The exact intersector: the ground truth every technique is measured against.
 *
 * It returns the first intersection of a relief ray (hfr_relief.h: depth d in [0, 1] below the
 * top plane, uv(d) = uv0 + d * delta) with the bilinearly interpolated height field, the very
 * surface hfr_sample1 evaluates. The field is a mesh of bilinear patches, one per texel CELL
 * (texel coordinates x = u w - 0.5, y = v h - 0.5; cell (i, j) = [i, i+1] x [j, j+1] with the
 * texels (i, j) .. (i+1, j+1) at its corners, indices wrapped or clamped like hfr_sample1).
 * The ray walks the cells it crosses, skipping empty space with the max-mipmap of
 * hfr_pyramid.h (Tevs, Ihrke & Seidel 2008, "Maximum mipmaps for fast, accurate, and scalable
 * dynamic height field rendering", sec. 4), and in each cell solves the ray-patch equation,
 * a quadratic in d, in closed form.
 *
 * Precision (floats on the device): the ray is kept in texel units relative to the integer
 * cell of its start, x(d) = ox + (fx + d dx) with fx in [0, 1), so positions carry an absolute
 * error of about ulp(ray length in texels) (2.4e-4 texel at 2048 texels) rather than
 * ulp(u w); every cell is solved in its own local coordinates about its entry depth. Cell
 * crossings are tracked as integers, never re-derived from d, so consecutive cells share their
 * end points exactly and no crossing can fall between two cells.
 *
 * Limits: every loop is bounded. One traversal step (a node test, a descent, a cell solve) is
 * a visit; after HFR_EXACT_MAX_VISITS the best answer so far is returned, flagged. Texel
 * coordinates of the ray's start (u0 w, v0 h) must stay within +-2^29. */
#ifndef HFR_EXACT_H
#define HFR_EXACT_H

#include "hfr_pyramid.h"
#include "hfr_relief.h"

/* A ray crossing n cells needs about 1.5 n visits plus 2 per level of descent; 16384 serves
 * rays over ~10000 cells (a 5 degree ray over 0.1 of a 1024 map's width in depth is ~1200). */
#ifndef HFR_EXACT_MAX_VISITS /* overridable at build time, e.g. -D for a test */
#define HFR_EXACT_MAX_VISITS 16384
#endif

#define HFR_EXACT_FLAG_LIMIT 1u /* stopped after HFR_EXACT_MAX_VISITS; d: hit-free up to here */
#define HFR_EXACT_FLAG_MISS 2u  /* reached d = 1 above the surface (elevations below 0) */

typedef struct HfrExactResult {
    float d;          /* depth of the first intersection (found), else the depth reached */
    hfr_uint found;   /* 1 when d is the first intersection */
    hfr_uint fetches; /* height texels (4 per solved cell) + pyramid nodes read */
    hfr_uint visits;  /* traversal steps */
    hfr_uint flags;   /* HFR_EXACT_FLAG_* */
    hfr_uint pad0, pad1, pad2;
} HfrExactResult;

/* The ray in texel units: x(d) = ox + fx + d dx, y(d) = oy + fy + d dy. */
typedef struct HfrExactRay {
    int ox, oy;
    float fx, fy, dx, dy;
} HfrExactRay;

/* A quadtree node: its footprint in unwrapped cell indices [xlo, xhi) x [ylo, yhi) and the
 * buffer index of its max elevation. */
typedef struct HfrExactNode {
    int xlo, xhi, ylo, yhi, index;
} HfrExactNode;

/* Internal helpers (prefixed: this header is included by many translation units). */

HFR_INLINE HfrExactRay hfr_exact_ray_setup(const HfrReliefRay *ray, int w, int h)
{
    HfrExactRay r;
    /* the same float expression as hfr_bilinear_setup, so d = 0 is the sampled point */
    float x0 = ray->u0 * (float)w - 0.5f, y0 = ray->v0 * (float)h - 0.5f;
    float fx = hfr_floor(x0), fy = hfr_floor(y0);
    r.ox = (int)fx;
    r.oy = (int)fy;
    r.fx = x0 - fx; /* exact: x0 and floor(x0) share their leading bits */
    r.fy = y0 - fy;
    r.dx = ray->du * (float)w;
    r.dy = ray->dv * (float)h;
    /* a direction below 1e-20 texel per depth never leaves its cell within d <= 1 */
    if (hfr_fabs(r.dx) < 1e-20f)
        r.dx = 0.0f;
    if (hfr_fabs(r.dy) < 1e-20f)
        r.dy = 0.0f;
    return r;
}

HFR_INLINE int hfr_exact_floor_div(int a, int n) { return a >= 0 ? a / n : -((-a - 1) / n) - 1; }

HFR_INLINE int hfr_exact_clampi(int c, int lo, int hi) { return c < lo ? lo : (c > hi ? hi : c); }

/* The cell the ray occupies on one axis just after depth d: on a border, the one it enters. */
HFR_INLINE int hfr_exact_cell_at(int o, float f, float dir, float d)
{
    float x = f + d * dir;
    float c = hfr_floor(x);
    if (dir < 0.0f && x == c)
        c -= 1.0f;
    /* keep the int conversion defined for absurd rays (the walk cannot get that far anyway:
     * 16384 visits of at most 32768 cells each stay below 2^29) */
    return o + (int)hfr_clamp(c, -536870912.0f, 536870912.0f);
}

/* Re-locates the ray's cell on one axis at depth d inside the footprint [lo, hi), never moving
 * against the direction of travel (rounding must not send the walk backwards). */
HFR_INLINE int hfr_exact_follow(int old, int lo, int hi, int o, float f, float dir, float d)
{
    int c = hfr_exact_clampi(hfr_exact_cell_at(o, f, dir, d), lo, hi - 1);
    if (dir > 0.0f && c < old)
        c = old;
    if (dir < 0.0f && c > old)
        c = old;
    return c;
}

/* First cell of the level-`level` node holding cell c on an axis of n cells. Nodes never
 * straddle a tile (a copy of the map under wrap): tile t holds cells [t n, t n + n). */
HFR_INLINE int hfr_exact_node_start(int c, int n, int level)
{
    int base = hfr_exact_floor_div(c, n) * n;
    return base + (((c - base) >> level) << level);
}

/* One axis of the node holding cell c: footprint [*lo, *hi) and its index in the level.
 * Clamp: tiles other than tile 0 lie beyond the map, where patches repeat the edge texels;
 * the edge node's max covers them (conservative: it also holds inner cells). */
HFR_INLINE int hfr_exact_node_axis(int c, int n, int level, int level_size, int address,
                                   int *lo, int *hi)
{
    int tile = hfr_exact_floor_div(c, n);
    int base = tile * n;
    int k = (c - base) >> level;
    *lo = base + (k << level);
    *hi = *lo + (1 << level) < base + n ? *lo + (1 << level) : base + n;
    if (address == HFR_ADDRESS_CLAMP_MODE && tile != 0)
        k = tile < 0 ? 0 : level_size - 1;
    return k;
}

HFR_INLINE HfrExactNode hfr_exact_node(const HfrPyramidParams *pp, int level, int cx, int cy,
                                       int w, int h, int address)
{
    HfrExactNode n;
    int kx = hfr_exact_node_axis(cx, w, level, pp->width[level], address, &n.xlo, &n.xhi);
    int ky = hfr_exact_node_axis(cy, h, level, pp->height[level], address, &n.ylo, &n.yhi);
    n.index = hfr_pyramid_index(pp, level, kx, ky);
    return n;
}

/* Depth at which the ray leaves [lo, hi] on one axis (2: never within d <= 1). Boundaries are
 * taken relative to the start cell so the subtraction is exact in integers. */
HFR_INLINE float hfr_exact_exit(int lo, int hi, int o, float f, float dir)
{
    if (dir > 0.0f)
        return ((float)(hi - o) - f) / dir;
    if (dir < 0.0f)
        return ((float)(lo - o) - f) / dir;
    return 2.0f;
}

/* Smallest tau in [0, tau_max] where g(tau) = g0 + g1 tau + g2 tau^2 goes from < 0 to >= 0,
 * or -1. Numerically stable roots (no cancellation, no division by a tiny g2):
 *   g0 >= 0: already at/below the surface, tau = 0.
 *   g0 < 0, disc = g1^2 - 4 g2 g0:
 *     g1 >= 0: the smaller positive root is 2 (-g0) / (g1 + sqrt(disc)) whatever the sign of
 *              g2 (g2 > 0: the only positive root; g2 < 0: roots of equal sign, this is the
 *              nearer; g2 -> 0: tends to the linear root -g0 / g1);
 *     g1 < 0:  only a convex g (g2 > 0, then disc > g1^2) turns up again, at
 *              (sqrt(disc) - g1) / (2 g2); a concave or flat g keeps falling.
 * A root that rounding pushed a hair past the exit is recovered by the sign at the exit: the
 * next cell would start at/below the surface and could not see this crossing. */
HFR_INLINE float hfr_exact_first_root(float g0, float g1, float g2, float tau_max)
{
    if (g0 >= 0.0f)
        return 0.0f;
    float root = -1.0f;
    float disc = g1 * g1 - 4.0f * g2 * g0;
    if (disc >= 0.0f) {
        float sq = hfr_sqrt(disc);
        if (g1 >= 0.0f) {
            if (g1 + sq > 0.0f)
                root = -2.0f * g0 / (g1 + sq);
        } else if (g2 > 0.0f) {
            float q = 0.5f * (sq - g1);
            if (q <= 2.0f * g2 * tau_max) /* else beyond the cell; avoids overflow */
                root = q / g2;
        }
    }
    if (root >= 0.0f && root <= tau_max)
        return root;
    float g_end = g0 + tau_max * (g1 + tau_max * g2);
    return g_end >= 0.0f ? tau_max : -1.0f;
}

/* a + (b - a) t evaluated from the nearer end, so t = 0 gives a and t = 1 gives b exactly:
 * the patch then reproduces its corner texels and its edges exactly, as hfr_sample1 does at
 * texel centres, and two cells agree bit for bit on the edge they share. */
HFR_INLINE float hfr_exact_lerp(float a, float b, float t)
{
    return t < 0.5f ? a + (b - a) * t : b - (b - a) * (1.0f - t);
}

HFR_INLINE float hfr_exact_corner(const HfrHeightField *hf, int i, int j)
{
    int x = hfr_texel_index(i, hf->width, hf->address);
    int y = hfr_texel_index(j, hf->height, hf->address);
    return hfr_elevation(hf->texels[y * hf->width + x], hf->convention);
}

/* Solves cell (cx, cy) over depths [d_in, d_out]; returns tau = d - d_in of the first
 * intersection, or -1.
 * Derivation: with local coordinates s = x - cx, t = y - cy and corner elevations a (cx, cy),
 * b (cx+1, cy), c (cx, cy+1), e (cx+1, cy+1), the patch is
 *   E(s, t) = a + B s + C t + D s t,  B = b - a, C = c - a, D = a - b - c + e,
 * identical to hfr_sample1's mix(mix(a, b, s), mix(c, e, s), t). Along the ray, from the
 * entry (s_in, t_in) at depth d_in, s = s_in + tau dx, t = t_in + tau dy, so
 *   E = E_in + tau (dx (B + D t_in) + dy (C + D s_in)) + tau^2 D dx dy.
 * The surface lies at depth 1 - E and the ray at d_in + tau, so the gap (ray depth minus
 * surface depth, < 0 above) is the quadratic
 *   g(tau) = (d_in - 1 + E_in) + tau (1 + dx (B + D t_in) + dy (C + D s_in)) + tau^2 D dx dy.
 * Expanding about the entry keeps every term of the size of one cell. E_in, which decides a
 * hit at the entry, is evaluated as nested lerps exact at the corners (a ray starting on a
 * texel of elevation 1 must hit at d = 0 whichever way it leaves). */
HFR_INLINE float hfr_exact_cell_root(const HfrHeightField *hf, const HfrExactRay *r, int cx,
                                     int cy, float d_in, float d_out, hfr_uint *fetches)
{
    float a = hfr_exact_corner(hf, cx, cy), b = hfr_exact_corner(hf, cx + 1, cy);
    float c = hfr_exact_corner(hf, cx, cy + 1), e = hfr_exact_corner(hf, cx + 1, cy + 1);
    *fetches += 4u;
    float bb = b - a, cc = c - a, dd = (a - b) + (e - c);
    float s = (r->fx + d_in * r->dx) - (float)(cx - r->ox);
    float t = (r->fy + d_in * r->dy) - (float)(cy - r->oy);
    float e_in = hfr_exact_lerp(hfr_exact_lerp(a, b, s), hfr_exact_lerp(c, e, s), t);
    float g0 = (d_in - 1.0f) + e_in;
    float g1 = 1.0f + r->dx * (bb + dd * t) + r->dy * (cc + dd * s);
    float g2 = dd * r->dx * r->dy;
    return hfr_exact_first_root(g0, g1, g2, d_out - d_in);
}

HFR_INLINE HfrExactResult hfr_exact_result(float d, hfr_uint found, hfr_uint flags,
                                           hfr_uint fetches, hfr_uint visits)
{
    HfrExactResult res;
    res.d = d;
    res.found = found;
    res.fetches = fetches;
    res.visits = visits;
    res.flags = flags;
    res.pad0 = res.pad1 = res.pad2 = 0u;
    return res;
}

/* Steps the cell into the neighbouring node(s) through the face(s) crossed at d_out: the
 * crossed axis by an integer step, the other re-located inside the footprint. */
HFR_INLINE void hfr_exact_step(const HfrExactRay *r, const HfrExactNode *n, float ex, float ey,
                               float d_out, int *cx, int *cy)
{
    if (ex <= ey)
        *cx = r->dx > 0.0f ? n->xhi : n->xlo - 1;
    else
        *cx = hfr_exact_follow(*cx, n->xlo, n->xhi, r->ox, r->fx, r->dx, d_out);
    if (ey <= ex)
        *cy = r->dy > 0.0f ? n->yhi : n->ylo - 1;
    else
        *cy = hfr_exact_follow(*cy, n->ylo, n->yhi, r->oy, r->fy, r->dy, d_out);
}

/* Whether two cells lie in the same node of `level`. */
HFR_INLINE int hfr_exact_same_node(int ax, int ay, int bx, int by, int w, int h, int level)
{
    return hfr_exact_node_start(ax, w, level) == hfr_exact_node_start(bx, w, level) &&
           hfr_exact_node_start(ay, h, level) == hfr_exact_node_start(by, h, level);
}

/* The first intersection of `ray` with the height field `hf`, whose max-mipmap is `pyramid`
 * laid out by `pp` (host/render/height_pyramid.c). Quadtree descent along the ray (Tevs et al. 2008,
 * sec. 4): at a node, if the ray's depth where it leaves the node's footprint is still less
 * than the node's minimum surface depth (1 - max elevation), no hit is possible there and the
 * whole node is skipped; otherwise the ray first advances to that minimum depth (no hit can
 * come earlier) and descends; at level 0 the cell is solved exactly. After leaving a node the
 * walk climbs one level when it also left the parent. A ray whose start is at/below the
 * surface (elevation 1) hits at d = 0. The caller turns d into uv with hfr_relief_u/v. */
HFR_INLINE HfrExactResult hfr_exact_intersect(const HfrHeightField *hf,
                                              const HFR_GLOBAL float *pyramid,
                                              const HfrPyramidParams *pp,
                                              const HfrReliefRay *ray)
{
    int w = hf->width, h = hf->height, top = pp->level_count - 1, level = top;
    HfrExactRay r = hfr_exact_ray_setup(ray, w, h);
    int cx = hfr_exact_cell_at(r.ox, r.fx, r.dx, 0.0f);
    int cy = hfr_exact_cell_at(r.oy, r.fy, r.dy, 0.0f);
    float d = 0.0f;
    hfr_uint fetches = 0u, visits = 0u;
    while (visits < HFR_EXACT_MAX_VISITS) {
        visits++;
        HfrExactNode n = hfr_exact_node(pp, level, cx, cy, w, h, hf->address);
        float ex = hfr_exact_exit(n.xlo, n.xhi, r.ox, r.fx, r.dx);
        float ey = hfr_exact_exit(n.ylo, n.yhi, r.oy, r.fy, r.dy);
        float d_out = hfr_max(hfr_min(hfr_min(ex, ey), 1.0f), d);
        float min_depth = 1.0f - pyramid[n.index];
        fetches += 1u;
        if (d_out >= min_depth) {
            if (level > 0) {
                if (d < min_depth) { /* nothing to hit above the node's highest point */
                    d = min_depth;
                    cx = hfr_exact_follow(cx, n.xlo, n.xhi, r.ox, r.fx, r.dx, d);
                    cy = hfr_exact_follow(cy, n.ylo, n.yhi, r.oy, r.fy, r.dy, d);
                }
                level--;
                continue;
            }
            float tau = hfr_exact_cell_root(hf, &r, cx, cy, d, d_out, &fetches);
            if (tau >= 0.0f)
                return hfr_exact_result(hfr_min(d + tau, d_out), 1u, 0u, fetches, visits);
        }
        if (d_out >= 1.0f)
            return hfr_exact_result(1.0f, 0u, HFR_EXACT_FLAG_MISS, fetches, visits);
        int ocx = cx, ocy = cy;
        hfr_exact_step(&r, &n, ex, ey, d_out, &cx, &cy);
        d = d_out;
        if (level < top && !hfr_exact_same_node(ocx, ocy, cx, cy, w, h, level + 1))
            level++;
    }
    return hfr_exact_result(d, 0u, HFR_EXACT_FLAG_LIMIT, fetches, visits);
}

#endif
