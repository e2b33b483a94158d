/* Scene error messages and hints (scene_messages.c), shared by the loader and its checks. */
#ifndef HFR_SCENE_MESSAGES_H
#define HFR_SCENE_MESSAGES_H

#include <cjson/cJSON.h>

#include "scene/scene_checks.h"
#include "scene/scene_fields.h"

#define HFR_SCENE_PATH_BUF 512 /* field paths such as "technique.steps[1]" */

/* "<path>: expected <expected>, got <the JSON kind of item>". */
HfrStatus hfr_scene_type_error(const HfrSceneContext *c, const char *path, const char *expected,
                               const cJSON *item);
HfrStatus hfr_scene_no_memory(const HfrSceneContext *c);
/* " (did you mean \"x\"?)" for the closest name within a small edit distance, else "". */
const char *hfr_scene_hint_names(const char *word, const char *const *names, char *buf, size_t n);
const char *hfr_scene_hint_fields(const char *word, const HfrSceneField *fields, char *buf, size_t n);
/* "\"a\", \"b\" or \"c\"". */
const char *hfr_scene_join_names(const char *const *names, char *buf, size_t n);
const char *hfr_scene_join_fields(const HfrSceneField *fields, char *buf, size_t n);

/* "an object", "an array", "a string", "a number", "a boolean" or "null": what a JSON value
 * is, in messages that say what was expected instead. */
const char *hfr_scene_json_kind(const cJSON *item);

#endif
