/* --set overrides: "key.path=value" assignments applied to a scene's cJSON tree before
 * validation, so an overridden field is checked exactly like one written in the file. */
#ifndef HFR_SCENE_OVERRIDE_H
#define HFR_SCENE_OVERRIDE_H

#include <cjson/cJSON.h>

#include "base/error.h"

/* The most `--set key=value` overrides a command takes (render's and compare's alike). */
#define HFR_SCENE_MAX_SETS 64

/* Sets root[seg1][seg2]...[segN] = value, creating missing objects on the way. value is parsed
 * as JSON when the whole text is valid JSON (numbers, arrays, true/false, "quoted"), else kept
 * as a raw string. A malformed assignment fails with HFR_ERR_INPUT and
 * "--set <assignment>: <problem>". */
HfrStatus hfr_scene_override_apply(cJSON *root, const char *assignment, HfrError *err);

/* Length of the key part of an assignment ("a.b" in " a.b =1") after trimming blanks, and
 * where it starts; lets the validator tell which fields came from --set. */
size_t hfr_scene_override_key(const char *assignment, const char **key_start);

#endif
