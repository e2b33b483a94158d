/* Cross-field checks of a loaded scene (the per-field tables and readers are in scene.c). */
#include "scene/scene_checks.h"

#include <math.h>

static void sub3(const float *a, const float *b, double *out)
{
    for (int i = 0; i < 3; i++)
        out[i] = (double)a[i] - (double)b[i];
}

static void to3(const float *a, double *out)
{
    for (int i = 0; i < 3; i++)
        out[i] = a[i];
}

static double dot3(const double *a, const double *b)
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static double len3(const double *a)
{
    return sqrt(dot3(a, a));
}

/* |sin| of the angle between two non-zero vectors; ~0 means parallel or anti-parallel. */
static double sin_between(const double *a, const double *b)
{
    double cx = a[1] * b[2] - a[2] * b[1];
    double cy = a[2] * b[0] - a[0] * b[2];
    double cz = a[0] * b[1] - a[1] * b[0];
    return sqrt(cx * cx + cy * cy + cz * cz) / (len3(a) * len3(b));
}

static void store_unit(const double *v, float *out)
{
    double l = len3(v);
    for (int i = 0; i < 3; i++)
        out[i] = (float)(v[i] / l);
}

#define PARALLEL_SIN 1e-4

static HfrStatus check_camera(const HfrSceneContext *c)
{
    const HfrSceneCamera *cam = &c->scene->camera;
    double view[3], up[3];
    sub3(cam->look_at, cam->position, view);
    to3(cam->up, up);
    if (!(len3(view) > 0))
        return hfr_scene_field_error(c, "camera.look_at",
                           "must differ from camera.position (both are [%g, %g, %g])",
                           cam->position[0], cam->position[1], cam->position[2]);
    if (!(len3(up) > 0))
        return hfr_scene_field_error(c, "camera.up", "must be non-zero");
    if (sin_between(view, up) < PARALLEL_SIN)
        return hfr_scene_field_error(
            c, "camera.up",
            "must not be parallel to the view direction (camera.look_at - camera.position)");
    /* Normalised here, in double: the kernels' float cross product of [1e20, 1e20, 1e20] with
     * the view overflows to inf (one constant colour used to be rendered). */
    store_unit(up, c->scene->camera.up);
    return HFR_OK;
}

/* The surface frame must be orthonormal for the tangent-space maths in the kernels. */
static HfrStatus orthonormalise_surface(const HfrSceneContext *c)
{
    HfrSceneSurface *s = &c->scene->surface;
    double n[3], t[3];
    to3(s->normal, n);
    to3(s->tangent, t);
    if (!(len3(n) > 0))
        return hfr_scene_field_error(c, "surface.normal", "must be non-zero");
    if (!(len3(t) > 0))
        return hfr_scene_field_error(c, "surface.tangent", "must be non-zero");
    if (sin_between(n, t) < PARALLEL_SIN)
        return hfr_scene_field_error(c, "surface.tangent", "must not be parallel to surface.normal");
    double nl = len3(n);
    for (int i = 0; i < 3; i++)
        n[i] /= nl;
    double d = dot3(n, t);
    for (int i = 0; i < 3; i++)
        t[i] -= d * n[i];
    store_unit(n, s->normal);
    store_unit(t, s->tangent);
    return HFR_OK;
}

static int light_has_position(const cJSON *root)
{
    const cJSON *light = cJSON_GetObjectItemCaseSensitive(root, "light");
    const cJSON *pos =
        cJSON_IsObject(light) ? cJSON_GetObjectItemCaseSensitive(light, "position") : NULL;
    return pos && !cJSON_IsNull(pos);
}

static HfrStatus check_light(const HfrSceneContext *c)
{
    HfrSceneLight *l = &c->scene->light;
    if (l->type == HFR_LIGHT_POINT_TYPE) {
        if (!light_has_position(c->root))
            return hfr_scene_field_error(c, "light.position",
                               "required field is missing (light.type is \"point\")");
        return HFR_OK;
    }
    double d[3];
    to3(l->direction, d);
    if (!(len3(d) > 0))
        return hfr_scene_field_error(c, "light.direction", "must be non-zero");
    store_unit(d, l->direction);
    return HFR_OK;
}

HfrStatus hfr_scene_checks_run(const HfrSceneContext *c)
{
    if (check_camera(c) != HFR_OK || orthonormalise_surface(c) != HFR_OK || check_light(c) != HFR_OK)
        return c->err->status;
    return HFR_OK;
}
