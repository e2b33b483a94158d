#define _POSIX_C_SOURCE 200809L
#include "cl/kernel_assembly.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/file_util.h"
#include "cl/kernel_sources.h"

#define MAX_INCLUDED 128
#define MAX_DEPTH 16

typedef struct Assembly {
    char *text;
    size_t length, capacity;
    const char *kernel_dir; /* NULL: embedded */
    char included[MAX_INCLUDED][512];
    int included_count;
} Assembly;

static int append(Assembly *a, const char *s, size_t n)
{
    if (a->length + n + 1 > a->capacity) {
        size_t cap = a->capacity ? a->capacity : 4096;
        while (cap < a->length + n + 1)
            cap *= 2;
        char *grown = realloc(a->text, cap);
        if (!grown)
            return 0;
        a->text = grown;
        a->capacity = cap;
    }
    memcpy(a->text + a->length, s, n);
    a->length += n;
    a->text[a->length] = '\0';
    return 1;
}

static int append_line_marker(Assembly *a, int line, const char *rel)
{
    char marker[512];
    int n = snprintf(marker, sizeof marker, "#line %d \"%s%s%s\"\n", line,
                     a->kernel_dir ? a->kernel_dir : "kernels", "/", rel);
    return n > 0 && (size_t)n < sizeof marker && append(a, marker, (size_t)n);
}

/* Loads a kernel file's text: malloc'd copy, or NULL when it does not exist. */
static char *load_file(const Assembly *a, const char *rel)
{
    if (a->kernel_dir) {
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", a->kernel_dir, rel);
        if (!hfr_file_exists(path))
            return NULL;
        HfrError ignored;
        hfr_error_clear(&ignored);
        char *data = NULL;
        hfr_file_read_all(path, &data, NULL, &ignored);
        return data;
    }
    for (int i = 0; i < hfr_kernel_file_count; i++)
        if (strcmp(hfr_kernel_files[i].path, rel) == 0)
            return strdup(hfr_kernel_files[i].data);
    return NULL;
}

static int already_included(Assembly *a, const char *rel)
{
    for (int i = 0; i < a->included_count; i++)
        if (strcmp(a->included[i], rel) == 0)
            return 1;
    if (a->included_count < MAX_INCLUDED)
        snprintf(a->included[a->included_count++], sizeof a->included[0], "%s", rel);
    return 0;
}

/* Returns the quoted name of an `#include "name"` line, or 0. */
static int parse_include(const char *line, size_t len, char *name, size_t name_size)
{
    const char *p = line, *end = line + len;
    while (p < end && (*p == ' ' || *p == '\t'))
        p++;
    if (p >= end || *p != '#')
        return 0;
    p++;
    while (p < end && (*p == ' ' || *p == '\t'))
        p++;
    if ((size_t)(end - p) < 8 || strncmp(p, "include", 7) != 0)
        return 0;
    const char *q1 = memchr(p, '"', (size_t)(end - p));
    const char *q2 = q1 ? memchr(q1 + 1, '"', (size_t)(end - q1 - 1)) : NULL;
    if (!q2 || (size_t)(q2 - q1 - 1) >= name_size)
        return 0;
    memcpy(name, q1 + 1, (size_t)(q2 - q1 - 1));
    name[q2 - q1 - 1] = '\0';
    return 1;
}

static HfrStatus add_file(Assembly *a, const char *rel, const char *from, int depth, HfrError *err);

/* Includes resolve against the including file's folder, then against kernels/; a file found in
 * neither is reported by the first (the path the includer meant). */
static HfrStatus add_include(Assembly *a, const char *includer, const char *name, int depth,
                             HfrError *err)
{
    char rel[512];
    const char *slash = strrchr(includer, '/');
    snprintf(rel, sizeof rel, "%.*s%s", slash ? (int)(slash - includer) + 1 : 0, includer, name);
    char *probe = load_file(a, rel);
    if (!probe && (probe = load_file(a, name)) != NULL)
        snprintf(rel, sizeof rel, "%s", name);
    free(probe);
    if (already_included(a, rel))
        return HFR_OK;
    return add_file(a, rel, includer, depth + 1, err);
}

static HfrStatus add_file(Assembly *a, const char *rel, const char *from, int depth, HfrError *err)
{
    if (depth > MAX_DEPTH)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "kernels/%s: includes nested too deeply", rel);
    char *text = load_file(a, rel);
    if (!text)
        return hfr_error_set(err, HFR_ERR_OPENCL, "%s/%s: kernel file not found%s%s",
                             a->kernel_dir ? a->kernel_dir : "kernels", rel,
                             from ? ", included from " : "", from ? from : "");
    int line = 1, ok = append_line_marker(a, 1, rel);
    for (const char *p = text; *p && ok && err->status == HFR_OK; line++) {
        const char *nl = strchr(p, '\n');
        size_t len = nl ? (size_t)(nl - p) : strlen(p);
        char name[256];
        if (parse_include(p, len, name, sizeof name)) {
            add_include(a, rel, name, depth, err);
            ok = append_line_marker(a, line + 1, rel);
        } else {
            ok = append(a, p, len) && append(a, "\n", 1);
        }
        p += len + (nl ? 1 : 0);
    }
    free(text);
    if (!ok)
        hfr_error_set(err, HFR_ERR_INTERNAL, "out of host memory assembling kernels");
    return err->status;
}

HfrStatus hfr_kernel_assembly_build(const char *const *files, int file_count, char **source,
                                    HfrError *err)
{
    Assembly a;
    memset(&a, 0, sizeof a);
    const char *dir = getenv("HFR_KERNEL_DIR");
    a.kernel_dir = (dir && *dir) ? dir : NULL;
    *source = NULL;
    for (int i = 0; i < file_count && err->status == HFR_OK; i++)
        if (!already_included(&a, files[i]))
            add_file(&a, files[i], NULL, 0, err);
    if (err->status != HFR_OK) {
        free(a.text);
        return err->status;
    }
    *source = a.text;
    return HFR_OK;
}
