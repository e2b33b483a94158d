/* Scene loading internals shared by scene.c and scene_checks.c: the loading context and the
 * one-line field error. Not part of the public scene API (scene.h). */
#ifndef HFR_SCENE_CHECKS_H
#define HFR_SCENE_CHECKS_H

#include <cjson/cJSON.h>

#include "scene/scene.h"

typedef struct HfrSceneContext {
    const char *file; /* the scene path as given, first in every message */
    const char *const *overrides;
    int override_count;
    const cJSON *root;
    HfrScene *scene;
    HfrError *err;
} HfrSceneContext;

/* "<file>: <field path>: <problem>", one line, status HFR_ERR_INPUT (scene.c). */
HfrStatus hfr_scene_field_error(const HfrSceneContext *c, const char *path, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* The same line with status HFR_ERR_IO: the field is right, the system refused the file. */
HfrStatus hfr_scene_field_io_error(const HfrSceneContext *c, const char *path, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* The checks that span fields, after every field is read: a usable camera, an orthonormal
 * surface frame, a light with what its type needs (normalised in place). */
HfrStatus hfr_scene_checks_run(const HfrSceneContext *c);

#endif
