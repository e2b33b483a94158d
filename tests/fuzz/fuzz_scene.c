/* Fuzz harness: the scene parser and validator (hfr_scene_load), --set overrides included.
 * Input: the scene file's bytes, then optionally NUL-separated "key.path=value" overrides:
 *   JSON \0 override \0 override ...
 * Errors are expected and fine; a crash, a sanitizer report, a leak or a hang is a finding.
 * See docs/hardening.md. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_util.h"
#include "scene/scene.h"

#define MAX_OVERRIDES 4

/* Files a scene may name, so that paths get past the existence check into the rest of the
 * validation (the loader only checks that textures are regular files). */
static void make_textures(void)
{
    static int done;
    if (done)
        return;
    static const char *const names[] = {"h.png", "a.png", "n.png"};
    char path[512];
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        hfr_fuzz_path(path, sizeof path, names[i]);
        hfr_fuzz_write(path, "x", 1);
    }
    done = 1;
}

/* Splits the tail after the first NUL into at most MAX_OVERRIDES strings (copied into buf,
 * which the caller frees); returns how many. */
static int split_overrides(const uint8_t *tail, size_t size, char **buf, const char *out[])
{
    *buf = NULL;
    if (size == 0)
        return 0;
    *buf = malloc(size + 1);
    if (!*buf)
        abort();
    memcpy(*buf, tail, size);
    (*buf)[size] = '\0';
    int n = 0;
    char *p = *buf, *end = *buf + size;
    while (p <= end && n < MAX_OVERRIDES) {
        out[n++] = p;
        p += strlen(p) + 1;
    }
    return n;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    make_textures();
    const uint8_t *nul = memchr(data, 0, size);
    size_t json_size = nul ? (size_t)(nul - data) : size;
    char scene_path[512];
    hfr_fuzz_path(scene_path, sizeof scene_path, "scene.json");
    hfr_fuzz_write(scene_path, data, json_size);

    char *buf;
    const char *overrides[MAX_OVERRIDES];
    int count = nul ? split_overrides(nul + 1, size - json_size - 1, &buf, overrides) : 0;
    if (!nul)
        buf = NULL;

    /* Heap, not stack: an HfrScene holds several 4 KiB paths. */
    HfrScene *scene = malloc(sizeof *scene);
    if (!scene)
        abort();
    HfrError err;
    hfr_error_clear(&err);
    if (hfr_scene_load(scene_path, overrides, count, scene, &err) == HFR_OK) {
        char line[1024];
        hfr_scene_describe_technique(&scene->technique, line, sizeof line);
    } else if (err.status == HFR_OK || memchr(err.message, '\0', sizeof err.message) == NULL) {
        abort(); /* a failure must leave a status and a terminated message */
    }
    free(scene);
    free(buf);
    return 0;
}
