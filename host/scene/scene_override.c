#include "scene/scene_override.h"
#include "scene/scene_messages.h"

#include <stdlib.h>
#include <string.h>

static int is_blank(char ch)
{
    return ch == ' ' || ch == '\t';
}

size_t hfr_scene_override_key(const char *assignment, const char **key_start)
{
    const char *eq = strchr(assignment, '=');
    const char *begin = assignment;
    const char *end = eq ? eq : assignment + strlen(assignment);
    while (begin < end && is_blank(*begin))
        begin++;
    while (end > begin && is_blank(end[-1]))
        end--;
    *key_start = begin;
    return (size_t)(end - begin);
}

static HfrStatus fail(HfrError *err, const char *assignment, const char *problem)
{
    return hfr_error_set(err, HFR_ERR_INPUT, "--set %s: %s", assignment, problem);
}

/* Finds or creates the object named seg under parent; a non-object in the way is an error
 * rather than silently replaced, since that would discard part of the user's scene. */
static cJSON *descend(cJSON *parent, const char *seg, const char *assignment, HfrError *err)
{
    cJSON *child = cJSON_GetObjectItemCaseSensitive(parent, seg);
    if (!child) {
        child = cJSON_AddObjectToObject(parent, seg);
        if (!child)
            hfr_error_set(err, HFR_ERR_INTERNAL, "--set %s: out of memory", assignment);
        return child;
    }
    if (cJSON_IsObject(child))
        return child;
    hfr_error_set(err, HFR_ERR_INPUT,
                  "--set %s: path goes through \"%s\", which is %s, not an object", assignment, seg,
                  hfr_scene_json_kind(child));
    return NULL;
}

/* Raw strings drop surrounding blanks, as JSON values do, so "a = b" sets "b". */
static cJSON *raw_string(const char *text)
{
    while (is_blank(*text))
        text++;
    size_t n = strlen(text);
    while (n > 0 && is_blank(text[n - 1]))
        n--;
    char *copy = malloc(n + 1);
    if (!copy)
        return NULL;
    memcpy(copy, text, n);
    copy[n] = '\0';
    cJSON *value = cJSON_CreateString(copy);
    free(copy);
    return value;
}

static cJSON *parse_value(const char *text)
{
    const char *end = NULL;
    cJSON *value = cJSON_ParseWithOpts(text, &end, 1);
    return value ? value : raw_string(text);
}

static HfrStatus set_member(cJSON *parent, const char *seg, const char *text,
                            const char *assignment, HfrError *err)
{
    cJSON *value = parse_value(text);
    if (!value)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "--set %s: out of memory", assignment);
    int ok = cJSON_GetObjectItemCaseSensitive(parent, seg)
                 ? cJSON_ReplaceItemInObjectCaseSensitive(parent, seg, value)
                 : cJSON_AddItemToObject(parent, seg, value);
    if (!ok) {
        cJSON_Delete(value);
        return hfr_error_set(err, HFR_ERR_INTERNAL, "--set %s: out of memory", assignment);
    }
    return HFR_OK;
}

/* Walks the '.'-separated segments of key (modified in place), then assigns the value. */
static HfrStatus assign_path(cJSON *root, char *key, const char *text, const char *assignment,
                             HfrError *err)
{
    cJSON *parent = root;
    char *seg = key;
    for (char *dot = strchr(seg, '.'); dot; dot = strchr(seg, '.')) {
        *dot = '\0';
        if (*seg == '\0')
            return fail(err, assignment, "empty path segment in the key");
        parent = descend(parent, seg, assignment, err);
        if (!parent)
            return err->status;
        seg = dot + 1;
    }
    if (*seg == '\0')
        return fail(err, assignment, "empty path segment in the key");
    return set_member(parent, seg, text, assignment, err);
}

HfrStatus hfr_scene_override_apply(cJSON *root, const char *assignment, HfrError *err)
{
    const char *eq = strchr(assignment, '=');
    if (!eq)
        return fail(err, assignment, "missing '=' (expected key.path=value)");
    const char *key_start;
    size_t key_len = hfr_scene_override_key(assignment, &key_start);
    if (key_len == 0)
        return fail(err, assignment, "empty key (expected key.path=value)");
    if (!cJSON_IsObject(root))
        return fail(err, assignment, "the scene's top level is not an object");
    char *key = malloc(key_len + 1);
    if (!key)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "--set %s: out of memory", assignment);
    memcpy(key, key_start, key_len);
    key[key_len] = '\0';
    HfrStatus status = assign_path(root, key, eq + 1, assignment, err);
    free(key);
    return status;
}
