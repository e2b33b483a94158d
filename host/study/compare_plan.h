/* What `hfr compare` renders: the configurations of a view (technique x steps x refine, and
 * tessellation x level/pixels, per docs/compare.md), their results keys, and the camera orbit
 * that gives each view's angle. */
#ifndef HFR_COMPARE_PLAN_H
#define HFR_COMPARE_PLAN_H

#include <stddef.h>

#include "study/compare_args.h"
#include "scene/scene.h"

#define HFR_COMPARE_MAX_CONFIGS 1024 /* per view */
#define HFR_COMPARE_KEY_MAX 1024

typedef struct HfrCompareConfig {
    HfrTechniqueId technique;
    int has_steps;  /* steep, pom, relief */
    HfrCompareSteps steps;
    int has_refine; /* steep (none), pom (secant), relief (binary) */
    HfrCompareRefine refine;
    HfrCompareTess tess; /* kind NONE but for tessellation */
} HfrCompareConfig;

/* A view: one scene with one height map at one camera elevation. */
typedef struct HfrCompareView {
    const char *scene_label; /* the scene as given on the command line */
    const char *map_label;   /* the --maps item, or the scene's own map's file name */
    double angle_deg;        /* the --angles item, or the scene camera's own elevation */
} HfrCompareView;

/* The configurations every view gets, in order, duplicates dropped. */
HfrStatus hfr_compare_plan_configs(const HfrCompareArgs *a, HfrCompareConfig *out, int *count,
                                   HfrError *err);

/* steps and refine as written in the results: "" where they do not apply. */
void hfr_compare_plan_steps_text(const HfrCompareConfig *c, char *out, size_t size);
void hfr_compare_plan_refine_text(const HfrCompareConfig *c, char *out, size_t size);
/* "level:N" or "pixels:P" for tessellation, "" otherwise. */
void hfr_compare_plan_tess_text(const HfrCompareConfig *c, char *out, size_t size);
/* "%g" of the angle: the key's and the results' angle_deg. */
void hfr_compare_plan_angle_text(double angle_deg, char *out, size_t size);
/* scene|map|angle|technique|steps|refine|tess|WxH */
void hfr_compare_plan_key(const HfrCompareView *v, const HfrCompareConfig *c, int width,
                          int height, char *out, size_t size);

/* The camera's elevation above the surface plane, degrees (negative below it). */
double hfr_compare_plan_elevation(const HfrScene *scene);
/* The camera orbited about look_at to elevation angle_deg, keeping its distance and azimuth.
 * up is the scene's, unless that would be (nearly) parallel to the new view direction: then
 * it is the limit of the camera's own image-up as the elevation approaches the angle. */
void hfr_compare_plan_orbit(const HfrScene *scene, double angle_deg, double position[3],
                            double up[3]);

#endif
