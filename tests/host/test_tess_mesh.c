/* Dicing and stitching (kernels/shared/hfr_tess.h) compiled as C: for patches whose edge
 * factors differ from their inner grids and from their neighbours', the mesh is watertight
 * (every edge shared by exactly two triangles, or on the border of the quad), every triangle
 * is counter-clockwise, and the triangles tile each patch (areas sum to the patch's). */
#include <stdlib.h>

#include "shared/hfr_tess.h"
#include "test_util.h"

typedef struct Mesh {
    float *s, *r;      /* per vertex, after dedup by bits */
    int vertex_count;
    int *tri;          /* 3 per triangle, deduped vertex ids */
    int triangle_count;
} Mesh;

static int find_or_add(Mesh *m, float s, float r)
{
    for (int i = 0; i < m->vertex_count; i++)
        if (m->s[i] == s && m->r[i] == r) /* the same bits: shared-edge vertices must agree */
            return i;
    m->s[m->vertex_count] = s;
    m->r[m->vertex_count] = r;
    return m->vertex_count++;
}

/* A G x G grid of patches over [0, 1]^2; edge factors from a deterministic function of the
 * edge itself, so shared edges agree, as the adaptive planner guarantees. */
static int edge_factor(int seed, int s0, int r0, int s1, int r1)
{
    unsigned h = (unsigned)(seed * 7919 + s0 * 131 + r0 * 313 + s1 * 1009 + r1 * 2003);
    h ^= h >> 7;
    h *= 2654435761u;
    return 1 + (int)((h >> 9) % 9u);
}

static void make_patch(int seed, int g, int i, int j, HfrTessPatch *p)
{
    memset(p, 0, sizeof *p);
    p->den = g, p->s0 = i, p->s1 = i + 1, p->r0 = j, p->r1 = j + 1;
    p->edge[0] = edge_factor(seed, i, j, i + 1, j);
    p->edge[1] = edge_factor(seed, i + 1, j, i + 1, j + 1);
    p->edge[2] = edge_factor(seed, i, j + 1, i + 1, j + 1);
    p->edge[3] = edge_factor(seed, i, j, i, j + 1);
    p->regular = p->edge[0] == p->edge[2] && p->edge[1] == p->edge[3];
    p->nu = p->edge[0] > p->edge[2] ? p->edge[0] : p->edge[2];
    p->nv = p->edge[1] > p->edge[3] ? p->edge[1] : p->edge[3];
    if (!p->regular) {
        p->nu = p->nu < 2 ? 2 : p->nu;
        p->nv = p->nv < 2 ? 2 : p->nv;
    }
    p->vertex_count = hfr_tess_vertex_total(p->nu, p->nv, p->edge, p->regular);
    p->triangle_count = hfr_tess_triangle_total(p->nu, p->nv, p->edge, p->regular);
}

/* Adds one patch's triangles; checks orientation and that they tile the patch. */
static void add_patch(Mesh *m, const HfrTessPatch *p)
{
    double area = 0.0;
    for (hfr_uint t = 0; t < p->triangle_count; t++) {
        hfr_uint idx[3];
        hfr_tess_triangle(p, t, idx);
        float s[3], r[3];
        for (int k = 0; k < 3; k++) {
            CHECK(idx[k] < p->vertex_count);
            hfr_tess_vertex_param(p, idx[k], &s[k], &r[k]);
            m->tri[3 * m->triangle_count + k] = find_or_add(m, s[k], r[k]);
        }
        double a = 0.5 * ((double)(s[1] - s[0]) * (r[2] - r[0]) - (double)(r[1] - r[0]) * (s[2] - s[0]));
        CHECK(a > 0.0);
        area += a;
        m->triangle_count++;
    }
    double want = (double)(p->s1 - p->s0) * (p->r1 - p->r0) / ((double)p->den * p->den);
    CHECK_NEAR(area, want, 1e-6 * want);
}

static int on_border(const Mesh *m, int a, int b)
{
    return (m->s[a] == 0.0f && m->s[b] == 0.0f) || (m->s[a] == 1.0f && m->s[b] == 1.0f) ||
           (m->r[a] == 0.0f && m->r[b] == 0.0f) || (m->r[a] == 1.0f && m->r[b] == 1.0f);
}

/* Every undirected edge: used by two triangles in opposite directions, or by one on the border. */
static void check_edges(const Mesh *m)
{
    int bad = 0;
    for (int t = 0; t < m->triangle_count; t++)
        for (int k = 0; k < 3; k++) {
            int a = m->tri[3 * t + k], b = m->tri[3 * t + (k + 1) % 3], same = 0, opposite = 0;
            for (int u = 0; u < m->triangle_count; u++)
                for (int q = 0; q < 3; q++) {
                    int c = m->tri[3 * u + q], d = m->tri[3 * u + (q + 1) % 3];
                    same += c == a && d == b;
                    opposite += c == b && d == a;
                }
            if (!(same == 1 && (opposite == 1 || (opposite == 0 && on_border(m, a, b)))))
                bad++;
        }
    CHECK(bad == 0);
}

static void check_grid(int seed, int g)
{
    HfrTessPatch patches[16];
    int verts = 0, tris = 0, stitched = 0;
    for (int k = 0; k < g * g; k++) {
        make_patch(seed, g, k % g, k / g, &patches[k]);
        verts += (int)patches[k].vertex_count;
        tris += (int)patches[k].triangle_count;
        stitched += !patches[k].regular;
    }
    Mesh m = {malloc((size_t)verts * sizeof(float)), malloc((size_t)verts * sizeof(float)), 0,
              malloc((size_t)tris * 3 * sizeof(int)), 0};
    for (int k = 0; k < g * g; k++)
        add_patch(&m, &patches[k]);
    check_edges(&m);
    CHECK(stitched > 0);
    free(m.s), free(m.r), free(m.tri);
}

/* A regular patch next to a stitched one, and the smallest stitched patch (factors 1). */
static void check_extremes(void)
{
    HfrTessPatch p;
    memset(&p, 0, sizeof p);
    p.den = 1, p.s1 = 1, p.r1 = 1, p.nu = 2, p.nv = 2;
    p.edge[0] = p.edge[1] = p.edge[2] = 1, p.edge[3] = 2;
    p.vertex_count = hfr_tess_vertex_total(2, 2, p.edge, 0);
    p.triangle_count = hfr_tess_triangle_total(2, 2, p.edge, 0);
    CHECK(p.vertex_count == 6 && p.triangle_count == 5);
    float *s = malloc(64 * sizeof(float)), *r = malloc(64 * sizeof(float));
    int *tri = malloc(64 * 3 * sizeof(int));
    Mesh m = {s, r, 0, tri, 0};
    add_patch(&m, &p);
    check_edges(&m);
    free(s), free(r), free(tri);
}

int main(void)
{
    for (int seed = 0; seed < 12; seed++)
        check_grid(seed, seed % 2 ? 3 : 4);
    check_extremes();
    /* a ratio of integers is rounded once: both patches of an edge get the same bits */
    CHECK(hfr_tess_ratio(1, 2, 3, 3, 4) == hfr_tess_ratio(2, 3, 0, 7, 4));
    CHECK(hfr_tess_ratio(0, 3, 7, 7, 10) == hfr_tess_ratio(3, 4, 0, 5, 10));
    return test_report("test_tess_mesh");
}
