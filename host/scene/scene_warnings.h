/* What a render says about the parameters it was given on the command line (--set and the
 * shorthands --steps, --refine, --tess-*) that do not do what their name suggests: a parameter
 * the technique does not read, and a refinement that replaces the named preset's own. Only the
 * command line's: a scene file may carry parameters for the techniques it is switched to. */
#ifndef HFR_SCENE_WARNINGS_H
#define HFR_SCENE_WARNINGS_H

#include "scene/scene.h"

typedef void (*HfrSceneWarn)(void *user, const char *line);

/* Calls warn once per such override of sets[0..count), in order, with a one-line message. */
void hfr_scene_override_warnings(const HfrScene *scene, const char *const *sets, int count,
                                 HfrSceneWarn warn, void *user);

#endif
