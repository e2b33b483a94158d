#include "study/compare_plan.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const double pi = 3.14159265358979323846;

/* Compared as written: two --tess-pixels values that print alike would share a key. */
static int same_tess(const HfrCompareTess *a, const HfrCompareTess *b)
{
    char ta[64], tb[64];
    hfr_compare_args_tess_text(a, ta, sizeof ta);
    hfr_compare_args_tess_text(b, tb, sizeof tb);
    return a->kind == b->kind && strcmp(ta, tb) == 0;
}

static int same_config(const HfrCompareConfig *a, const HfrCompareConfig *b)
{
    return same_tess(&a->tess, &b->tess) && a->technique == b->technique && a->has_steps == b->has_steps &&
           (!a->has_steps || (a->steps.min == b->steps.min && a->steps.max == b->steps.max &&
                              a->steps.fixed == b->steps.fixed)) &&
           a->has_refine == b->has_refine &&
           (!a->has_refine || (a->refine.kind == b->refine.kind && a->refine.steps == b->refine.steps));
}

static HfrStatus add(const HfrCompareConfig *c, HfrCompareConfig *out, int *count, HfrError *err)
{
    for (int i = 0; i < *count; i++)
        if (same_config(&out[i], c))
            return HFR_OK;
    if (*count >= HFR_COMPARE_MAX_CONFIGS)
        return hfr_error_set(err, HFR_ERR_INPUT, "compare: more than %d configurations per view",
                             HFR_COMPARE_MAX_CONFIGS);
    out[(*count)++] = *c;
    return HFR_OK;
}

/* The --refine items, every one of them, for every technique that searches (the sweep is their
 * cross product: pom with binary:4 is pom with binary:4); the technique's preset (steep none,
 * pom secant:1, relief binary:6) when --refine is not given. */
static HfrStatus add_searches(const HfrCompareArgs *a, HfrTechniqueId t, HfrCompareConfig *out,
                              int *count, HfrError *err)
{
    HfrCompareRefine preset;
    hfr_scene_technique_refine_preset(t, &preset.kind, &preset.steps);
    if (preset.kind == HFR_REFINE_NONE)
        preset.steps = 0;
    const HfrCompareRefine *refine = a->refine_count ? a->refine : &preset;
    int n = a->refine_count ? a->refine_count : 1;
    for (int s = 0; s < a->steps_count; s++)
        for (int r = 0; r < n; r++) {
            HfrCompareConfig c = {t, 1, a->steps[s], 1, refine[r], {HFR_COMPARE_TESS_NONE, 0, 0.0}};
            if (add(&c, out, count, err) != HFR_OK)
                return err->status;
        }
    return HFR_OK;
}

/* One configuration per --tess-level item, then per --tess-pixels item; the scene format's
 * default (pixels:1, adaptive) when neither is given. */
static HfrStatus add_tessellations(const HfrCompareArgs *a, HfrCompareConfig *out, int *count,
                                   HfrError *err)
{
    HfrCompareConfig c = {HFR_TECHNIQUE_TESSELLATION, 0, {0, 0, 0}, 0, {HFR_REFINE_NONE, 0},
                          {HFR_COMPARE_TESS_PIXELS, 0, 1.0}};
    if (!a->tess_level_count && !a->tess_pixels_count)
        return add(&c, out, count, err);
    for (int i = 0; i < a->tess_level_count && err->status == HFR_OK; i++) {
        c.tess = a->tess_levels[i];
        add(&c, out, count, err);
    }
    for (int i = 0; i < a->tess_pixels_count && err->status == HFR_OK; i++) {
        c.tess = a->tess_pixels[i];
        add(&c, out, count, err);
    }
    return err->status;
}

HfrStatus hfr_compare_plan_configs(const HfrCompareArgs *a, HfrCompareConfig *out, int *count,
                                   HfrError *err)
{
    *count = 0;
    for (int i = 0; i < a->technique_count && err->status == HFR_OK; i++) {
        HfrTechniqueId t = a->techniques[i];
        if (hfr_technique_has(t, HFR_TRAIT_SEARCHES)) {
            add_searches(a, t, out, count, err);
        } else if (hfr_technique_has(t, HFR_TRAIT_RASTERIZED)) {
            add_tessellations(a, out, count, err);
        } else {
            HfrCompareConfig c = {t, 0, {0, 0, 0}, 0, {HFR_REFINE_NONE, 0},
                                  {HFR_COMPARE_TESS_NONE, 0, 0.0}};
            add(&c, out, count, err);
        }
    }
    return err->status;
}

void hfr_compare_plan_steps_text(const HfrCompareConfig *c, char *out, size_t size)
{
    if (c->has_steps)
        hfr_compare_args_steps_text(&c->steps, out, size);
    else if (size)
        out[0] = '\0';
}

void hfr_compare_plan_refine_text(const HfrCompareConfig *c, char *out, size_t size)
{
    if (c->has_refine)
        hfr_compare_args_refine_text(&c->refine, out, size);
    else if (size)
        out[0] = '\0';
}

void hfr_compare_plan_tess_text(const HfrCompareConfig *c, char *out, size_t size)
{
    hfr_compare_args_tess_text(&c->tess, out, size);
}

void hfr_compare_plan_angle_text(double angle_deg, char *out, size_t size)
{
    snprintf(out, size, "%g", angle_deg);
}

void hfr_compare_plan_key(const HfrCompareView *v, const HfrCompareConfig *c, int width,
                          int height, char *out, size_t size)
{
    char angle[64], steps[64], refine[64], tess[64];
    hfr_compare_plan_angle_text(v->angle_deg, angle, sizeof angle);
    hfr_compare_plan_steps_text(c, steps, sizeof steps);
    hfr_compare_plan_refine_text(c, refine, sizeof refine);
    hfr_compare_plan_tess_text(c, tess, sizeof tess);
    snprintf(out, size, "%s|%s|%s|%s|%s|%s|%s|%dx%d", v->scene_label, v->map_label, angle,
             hfr_scene_technique_name(c->technique), steps, refine, tess, width, height);
}

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static void cross3(const double *a, const double *b, double *out)
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* v minus its component along unit n, normalised; 0 when that leaves (almost) nothing. */
static int in_plane_unit(const double *v, const double *n, double *out)
{
    double d = dot3(v, n), len;
    for (int i = 0; i < 3; i++)
        out[i] = v[i] - d * n[i];
    len = sqrt(dot3(out, out));
    if (!(len > 1e-6 * sqrt(dot3(v, v))))
        return 0;
    for (int i = 0; i < 3; i++)
        out[i] /= len;
    return 1;
}

static void to_double(const float *f, double *d)
{
    for (int i = 0; i < 3; i++)
        d[i] = (double)f[i];
}

double hfr_compare_plan_elevation(const HfrScene *scene)
{
    double n[3], p[3], l[3], d[3];
    to_double(scene->surface.normal, n);
    to_double(scene->camera.position, p);
    to_double(scene->camera.look_at, l);
    for (int i = 0; i < 3; i++)
        d[i] = p[i] - l[i];
    double s = dot3(d, n) / sqrt(dot3(d, d));
    return asin(s < -1.0 ? -1.0 : (s > 1.0 ? 1.0 : s)) * 180.0 / pi;
}

/* The camera's azimuth: the in-plane direction from look_at towards the camera. A camera
 * straight above has none; then the one its image-up implies (up points away from it), and
 * failing that the surface bitangent. */
static void azimuth(const HfrScene *scene, const double *n, const double *d, double *a)
{
    double up[3], t[3];
    to_double(scene->camera.up, up);
    for (int i = 0; i < 3; i++)
        up[i] = -up[i];
    if (in_plane_unit(d, n, a) || in_plane_unit(up, n, a))
        return;
    to_double(scene->surface.tangent, t);
    cross3(n, t, a);
}

void hfr_compare_plan_orbit(const HfrScene *scene, double angle_deg, double position[3],
                            double up[3])
{
    double n[3], p[3], l[3], d[3], a[3], dir[3], c[3];
    to_double(scene->surface.normal, n);
    to_double(scene->camera.position, p);
    to_double(scene->camera.look_at, l);
    for (int i = 0; i < 3; i++)
        d[i] = p[i] - l[i];
    double dist = sqrt(dot3(d, d)), e = angle_deg * pi / 180.0;
    azimuth(scene, n, d, a);
    for (int i = 0; i < 3; i++) {
        dir[i] = cos(e) * a[i] + sin(e) * n[i]; /* from look_at to the camera */
        position[i] = l[i] + dist * dir[i];
    }
    to_double(scene->camera.up, up);
    cross3(up, dir, c);
    /* the scene validator rejects an up parallel to the view (sin < 1e-4): keep well clear */
    if (sqrt(dot3(c, c)) < 1e-2 * sqrt(dot3(up, up)))
        for (int i = 0; i < 3; i++)
            up[i] = cos(e) * n[i] - sin(e) * a[i];
}
