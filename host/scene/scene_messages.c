/* Scene error messages: one line naming file, field path and problem, and the did-you-mean
 * hints and key lists that go with them. */
#define _POSIX_C_SOURCE 200809L
#include "scene/scene_messages.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "scene/scene_override.h"

#define PATH_BUF HFR_SCENE_PATH_BUF

/* ---- Errors ------------------------------------------------------------------------------ */



#define PATH_BUF HFR_SCENE_PATH_BUF

/* True when field path p was set, or lies under a key set, by --set; p is "a.b[1]" style. */
static int path_from_override(const HfrSceneContext *c, const char *p)
{
    for (int i = 0; i < c->override_count; i++) {
        const char *key;
        size_t n = hfr_scene_override_key(c->overrides[i], &key);
        size_t plen = strlen(p);
        if (n <= plen && strncmp(p, key, n) == 0 && (p[n] == '\0' || p[n] == '.' || p[n] == '['))
            return 1;
        if (plen < n && strncmp(p, key, plen) == 0 && key[plen] == '.')
            return 1;
    }
    return 0;
}

/* Messages must stay on one line even when keys or values hold control characters. */
static void flatten_line(char *s)
{
    for (; *s; s++)
        if ((unsigned char)*s < 0x20 || *s == 0x7f)
            *s = '?';
}

static HfrStatus field_error(const HfrSceneContext *c, HfrStatus status, const char *path,
                             const char *fmt, va_list args)
{
    char problem[1024], line[sizeof c->err->message];
    vsnprintf(problem, sizeof problem, fmt, args);
    snprintf(line, sizeof line, "%s: %s: %s%s", c->file, path, problem,
             path_from_override(c, path) ? " (from the command line)" : "");
    flatten_line(line);
    return hfr_error_set(c->err, status, "%s", line);
}

HfrStatus hfr_scene_field_error(const HfrSceneContext *c, const char *path, const char *fmt, ...)
{
    va_list args;
    va_start(args, fmt);
    HfrStatus status = field_error(c, HFR_ERR_INPUT, path, fmt, args);
    va_end(args);
    return status;
}

HfrStatus hfr_scene_field_io_error(const HfrSceneContext *c, const char *path, const char *fmt, ...)
{
    va_list args;
    va_start(args, fmt);
    HfrStatus status = field_error(c, HFR_ERR_IO, path, fmt, args);
    va_end(args);
    return status;
}

const char *hfr_scene_json_kind(const cJSON *item)
{
    if (cJSON_IsObject(item))
        return "an object";
    if (cJSON_IsArray(item))
        return "an array";
    if (cJSON_IsString(item))
        return "a string";
    if (cJSON_IsNumber(item))
        return "a number";
    if (cJSON_IsBool(item))
        return "a boolean";
    return "null";
}

HfrStatus hfr_scene_type_error(const HfrSceneContext *c, const char *path, const char *expected, const cJSON *item)
{
    return hfr_scene_field_error(c, path, "expected %s, got %s", expected, hfr_scene_json_kind(item));
}

HfrStatus hfr_scene_no_memory(const HfrSceneContext *c)
{
    return hfr_error_set(c->err, HFR_ERR_INTERNAL, "%s: out of memory", c->file);
}

/* ---- Did-you-mean ------------------------------------------------------------------------ */

#define HINT_MAX_LEN 64

static int levenshtein(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > HINT_MAX_LEN || lb > HINT_MAX_LEN)
        return HINT_MAX_LEN;
    int row[HINT_MAX_LEN + 1];
    for (size_t j = 0; j <= lb; j++)
        row[j] = (int)j;
    for (size_t i = 1; i <= la; i++) {
        int diag = row[0];
        row[0] = (int)i;
        for (size_t j = 1; j <= lb; j++) {
            int up = row[j];
            int best = diag + (a[i - 1] != b[j - 1]);
            best = up + 1 < best ? up + 1 : best;
            best = row[j - 1] + 1 < best ? row[j - 1] + 1 : best;
            row[j] = best;
            diag = up;
        }
    }
    return row[lb];
}

/* Keeps cand as *best when it is the closest so far and close enough to be a likely typo:
 * short names allow fewer edits, so "x" is not "corrected" to "up". */
static void consider(const char *word, const char *cand, int *best_d, const char **best)
{
    int d = levenshtein(word, cand);
    int limit = (int)strlen(cand) / 2 < 2 ? (int)strlen(cand) / 2 : 2;
    if (d <= limit && d < *best_d) {
        *best_d = d;
        *best = cand;
    }
}

/* Writes " (did you mean "x"?)" or "" into buf. */
const char *hfr_scene_hint_names(const char *word, const char *const *names, char *buf, size_t n)
{
    int best_d = HINT_MAX_LEN;
    const char *best = NULL;
    for (int i = 0; names[i]; i++)
        consider(word, names[i], &best_d, &best);
    snprintf(buf, n, best ? " (did you mean \"%s\"?)" : "%s", best ? best : "");
    return buf;
}

const char *hfr_scene_hint_fields(const char *word, const HfrSceneField *fields, char *buf, size_t n)
{
    int best_d = HINT_MAX_LEN;
    const char *best = NULL;
    for (int i = 0; fields[i].key; i++)
        consider(word, fields[i].key, &best_d, &best);
    snprintf(buf, n, best ? " (did you mean \"%s\"?)" : "%s", best ? best : "");
    return buf;
}

/* "\"a\", \"b\" or \"c\"" for messages listing the allowed values. */
const char *hfr_scene_join_names(const char *const *names, char *buf, size_t n)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; names[i] && used < n; i++) {
        const char *sep = i == 0 ? "" : names[i + 1] ? ", " : " or ";
        int w = snprintf(buf + used, n - used, "%s\"%s\"", sep, names[i]);
        used += w > 0 ? (size_t)w : 0;
    }
    return buf;
}

const char *hfr_scene_join_fields(const HfrSceneField *fields, char *buf, size_t n)
{
    const char *names[16];
    int count = 0;
    for (; fields[count].key && count < 15; count++)
        names[count] = fields[count].key;
    names[count] = NULL;
    return hfr_scene_join_names(names, buf, n);
}
