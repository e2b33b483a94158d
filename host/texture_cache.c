#define _POSIX_C_SOURCE 200809L
#include "texture_cache.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define KEY_SIZE (3 * HFR_SCENE_PATH_MAX + 256)

struct HfrTextureCache {
    char key[KEY_SIZE];
    HfrTextures meta;
    cl_mem height, albedo, normal, pyramid;
};

/* path|bytes|mtime of one map ("-" for none); 0 when it cannot be stat'ed. */
static int file_identity(const char *path, char *out, size_t size)
{
    if (!path[0])
        return snprintf(out, size, "-|") >= 0;
    struct stat st;
    if (stat(path, &st) != 0)
        return 0;
    int n = snprintf(out, size, "%s|%lld|%lld.%09ld|", path, (long long)st.st_size,
                     (long long)st.st_mtim.tv_sec, (long)st.st_mtim.tv_nsec);
    return n > 0 && (size_t)n < size;
}

int hfr_texture_cache_key(const HfrScene *scene, char *key, size_t size)
{
    const HfrSceneMaterial *m = &scene->material;
    char parts[3][HFR_SCENE_PATH_MAX + 64];
    if (!file_identity(m->height_map, parts[0], sizeof parts[0]) ||
        !file_identity(m->albedo_map, parts[1], sizeof parts[1]) ||
        !file_identity(m->normal_map, parts[2], sizeof parts[2]))
        return 0;
    int n = snprintf(key, size, "%s%s%saddress=%d convention=%d", parts[0], parts[1], parts[2],
                     (int)scene->surface.address, (int)m->convention);
    return n > 0 && (size_t)n < size;
}

static void retain_into(cl_mem from, cl_mem *to)
{
    if (from)
        clRetainMemObject(from);
    *to = from;
}

int hfr_texture_cache_get(HfrClContext *ctx, const char *key, HfrTextures *meta, HfrFrameBuffers *b)
{
    const struct HfrTextureCache *c = ctx->textures;
    if (!c || strcmp(c->key, key) != 0)
        return 0;
    *meta = c->meta;
    retain_into(c->height, &b->height);
    retain_into(c->albedo, &b->albedo);
    retain_into(c->normal, &b->normal);
    retain_into(c->pyramid, &b->pyramid);
    return 1;
}

void hfr_texture_cache_forget(HfrClContext *ctx)
{
    struct HfrTextureCache *c = ctx->textures;
    if (!c)
        return;
    cl_mem mems[] = {c->height, c->albedo, c->normal, c->pyramid};
    for (size_t i = 0; i < sizeof mems / sizeof mems[0]; i++)
        if (mems[i])
            clReleaseMemObject(mems[i]);
    free(c);
    ctx->textures = NULL;
}

void hfr_texture_cache_put(HfrClContext *ctx, const char *key, const HfrTextures *meta,
                           const HfrFrameBuffers *b)
{
    hfr_texture_cache_forget(ctx);
    struct HfrTextureCache *c = calloc(1, sizeof *c);
    if (!c || strlen(key) >= sizeof c->key) { /* caching is an optimisation: skip it */
        free(c);
        return;
    }
    snprintf(c->key, sizeof c->key, "%s", key);
    c->meta = *meta;
    c->meta.height.pixels = c->meta.albedo.pixels = c->meta.normal.pixels = NULL;
    c->meta.pyramid.values = NULL;
    retain_into(b->height, &c->height);
    retain_into(b->albedo, &c->albedo);
    retain_into(b->normal, &c->normal);
    retain_into(b->pyramid, &c->pyramid);
    ctx->textures = c;
}
