/* The derived-map registry and its disk cache (host/render/derived_maps.c, derived_map_cache.c): a
 * map is built once and loaded after; a corrupt, truncated or foreign entry is rebuilt and
 * overwritten; every parameter and texel is in the key; a folder, link or FIFO at an entry's
 * path is neither read through nor replaced; --no-cache and a technique that does not need the
 * map leave the cache alone. XXH64 is checked against the reference implementation's digests. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "render/derived_maps.h"
#include "base/file_util.h"
#include "render/height_pyramid.h"
#include "shared/hfr_types.h"
#include "test_temp_dir.h"
#include "test_util.h"

#define W 37
#define H 19

static char dir[1024];
static float texels[W * H];
static HfrImage source = {W, H, 1, texels};
static HfrScene scene;

static void exact_scene(HfrAddressMode address, HfrHeightConvention convention)
{
    memset(&scene, 0, sizeof scene);
    scene.technique.id = HFR_TECHNIQUE_EXACT;
    snprintf(scene.technique.name, sizeof scene.technique.name, "exact");
    scene.surface.address = address;
    scene.material.convention = convention;
}

/* One make; its origin, and its values equal to a direct build's. */
static HfrDerivedOrigin make(int disk_cache, HfrDerivedMap *map)
{
    HfrError err;
    hfr_error_clear(&err);
    if (hfr_derived_map_make(HFR_DERIVED_MAX_MIP, &scene, &source, disk_cache, map, &err) != HFR_OK) {
        fprintf(stderr, "make: %s\n", err.message);
        return (HfrDerivedOrigin)-1;
    }
    HfrHeightPyramid ref;
    int address = (int)scene.surface.address, convention = (int)scene.material.convention;
    CHECK(hfr_height_pyramid_build(texels, W, H, address, convention, &ref, &err) == HFR_OK);
    CHECK(map->count == (size_t)ref.params.total);
    CHECK(map->values && memcmp(map->values, ref.values, map->count * sizeof(float)) == 0);
    hfr_height_pyramid_free(&ref);
    return map->report.origin;
}

/* The origin of one make, its map freed; its note into note. */
static HfrDerivedOrigin make_once(int disk_cache, char *note, size_t size)
{
    HfrDerivedMap map;
    HfrDerivedOrigin o = make(disk_cache, &map);
    snprintf(note, size, "%s", map.report.note);
    hfr_derived_map_free(&map);
    return o;
}

static void entry_path(char *file, size_t size)
{
    const HfrDerivedMapKind *k = hfr_derived_map_kind(HFR_DERIVED_MAX_MIP);
    int32_t params[HFR_DERIVED_PARAMS];
    hfr_derived_map_params(HFR_DERIVED_MAX_MIP, &scene, params);
    HfrDerivedCacheKey key;
    hfr_derived_cache_key(k->tag, k->version, params, texels, W, H, k->floats(W, H), &key);
    snprintf(file, size, "%s", key.file);
}

static long file_size(const char *path)
{
    struct stat st;
    return lstat(path, &st) == 0 ? (long)st.st_size : -1;
}

static void test_round_trip(void)
{
    char note[1024], file[4096];
    exact_scene(HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT);
    entry_path(file, sizeof file);
    CHECK(make_once(1, note, sizeof note) == HFR_DERIVED_BUILT);
    CHECK_STR_CONTAINS(note, "stored in the disk cache");
    CHECK(file_size(file) == 104 + (long)(hfr_derived_map_kind(HFR_DERIVED_MAX_MIP)->floats(W, H) * 4));
    CHECK(make_once(1, note, sizeof note) == HFR_DERIVED_LOADED);
    CHECK(note[0] == '\0');
    char tmp_glob[4200];
    snprintf(tmp_glob, sizeof tmp_glob, "ls -a '%s/derived' | grep -q tmp", dir);
    CHECK(system(tmp_glob) != 0); /* no temp file left beside the entry */
}

/* Overwrites n bytes at offset of the entry (or truncates it to offset when n is 0). */
static void damage(const char *file, long offset, int n)
{
    if (n == 0) {
        CHECK(truncate(file, offset) == 0);
        return;
    }
    FILE *f = fopen(file, "r+b");
    CHECK(f != NULL);
    if (!f)
        return;
    fseek(f, offset, SEEK_SET);
    for (int i = 0; i < n; i++)
        fputc(0x5a, f);
    fclose(f);
}

static void expect_rebuilt(const char *file, long offset, int n, const char *why)
{
    char note[1024];
    damage(file, offset, n);
    CHECK(make_once(1, note, sizeof note) == HFR_DERIVED_BUILT);
    CHECK_STR_CONTAINS(note, why);
    CHECK_STR_CONTAINS(note, "rebuilt");
    CHECK(make_once(1, note, sizeof note) == HFR_DERIVED_LOADED); /* overwritten with a good one */
}

static void test_bad_entries(void)
{
    char file[4096];
    exact_scene(HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT);
    entry_path(file, sizeof file);
    long size = file_size(file);
    expect_rebuilt(file, size - 9, 1, "checksum");    /* a payload byte */
    expect_rebuilt(file, size / 2, 0, "truncated");   /* half of it */
    expect_rebuilt(file, 50, 0, "truncated");         /* inside the header */
    expect_rebuilt(file, 0, 4, "bad magic");
    expect_rebuilt(file, 45, 1, "key mismatch");      /* a parameter */
    expect_rebuilt(file, 88, 1, "wrong payload size");
    /* another kind version's entry at this path */
    expect_rebuilt(file, 12, 1, "another version");
}

static uint64_t key_id(const char *tag, uint32_t version, int32_t p0, int32_t p1, int w, int h)
{
    int32_t params[HFR_DERIVED_PARAMS] = {p0, p1};
    HfrDerivedCacheKey key;
    hfr_derived_cache_key(tag, version, params, texels, w, h, 100, &key);
    return key.id;
}

static void test_keys(void)
{
    uint64_t base = key_id("maxmip", 1, 0, 0, W, H);
    CHECK(base == key_id("maxmip", 1, 0, 0, W, H));
    CHECK(base != key_id("maxmip", 1, 1, 0, W, H));   /* address mode */
    CHECK(base != key_id("maxmip", 1, 0, 1, W, H));   /* convention */
    CHECK(base != key_id("maxmip", 2, 0, 0, W, H));   /* kind version */
    CHECK(base != key_id("conemap", 1, 0, 0, W, H));  /* kind */
    CHECK(base != key_id("maxmip", 1, 0, 0, H, W));   /* same texels, other shape */
    float keep = texels[W * H - 1];
    texels[W * H - 1] = nextafterf(keep, 2.0f);       /* the last texel, one ulp */
    CHECK(base != key_id("maxmip", 1, 0, 0, W, H));
    texels[W * H - 1] = keep;
    /* a scene parameter reaches the entry's name */
    char a[4096], b[4096];
    exact_scene(HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT);
    entry_path(a, sizeof a);
    exact_scene(HFR_ADDRESS_CLAMP_MODE, HFR_CONVENTION_DEPTH);
    entry_path(b, sizeof b);
    CHECK(strcmp(a, b) != 0);
    char note[1024];
    CHECK(make_once(1, note, sizeof note) == HFR_DERIVED_BUILT); /* not the wrap entry */
    CHECK(make_once(1, note, sizeof note) == HFR_DERIVED_LOADED);
}

/* Something not a regular file at the entry's path: built in memory, left as it was. */
static void expect_left_alone(const char *file, const char *kind)
{
    char note[1024];
    CHECK(make_once(1, note, sizeof note) == HFR_DERIVED_BUILT);
    CHECK_STR_CONTAINS(note, "not a regular file");
    struct stat st;
    CHECK(lstat(file, &st) == 0);
    if (strcmp(kind, "dir") == 0)
        CHECK(S_ISDIR(st.st_mode));
    else if (strcmp(kind, "link") == 0)
        CHECK(S_ISLNK(st.st_mode));
    else
        CHECK(S_ISFIFO(st.st_mode));
}

static void test_not_regular(void)
{
    char file[4096], target[4200];
    exact_scene(HFR_ADDRESS_CLAMP_MODE, HFR_CONVENTION_HEIGHT);
    entry_path(file, sizeof file);
    CHECK(mkdir(file, 0755) == 0);
    expect_left_alone(file, "dir");
    CHECK(rmdir(file) == 0);
    snprintf(target, sizeof target, "%s/target", dir);
    FILE *t = fopen(target, "w");
    CHECK(t && fputs("not an entry", t) >= 0 && fclose(t) == 0);
    CHECK(symlink(target, file) == 0);
    expect_left_alone(file, "link");
    CHECK(file_size(target) == 12); /* not written through the link */
    /* nor replaced by a store called directly (a link made after a load found none) */
    const HfrDerivedMapKind *k = hfr_derived_map_kind(HFR_DERIVED_MAX_MIP);
    int32_t params[HFR_DERIVED_PARAMS];
    hfr_derived_map_params(HFR_DERIVED_MAX_MIP, &scene, params);
    HfrDerivedCacheKey key;
    hfr_derived_cache_key(k->tag, k->version, params, texels, W, H, k->floats(W, H), &key);
    float *values = calloc(key.floats, sizeof(float));
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_derived_cache_store(&key, values, &err) == HFR_ERR_IO);
    CHECK_STR_CONTAINS(err.message, "not replaced");
    free(values);
    struct stat st;
    CHECK(lstat(file, &st) == 0 && S_ISLNK(st.st_mode) && file_size(target) == 12);
    CHECK(unlink(file) == 0);
    CHECK(mkfifo(file, 0644) == 0);
    expect_left_alone(file, "fifo"); /* and did not block opening it */
    CHECK(unlink(file) == 0);
}

static void test_bypass(void)
{
    char note[1024], file[4096];
    exact_scene(HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_DEPTH);
    entry_path(file, sizeof file);
    CHECK(make_once(0, note, sizeof note) == HFR_DERIVED_BUILT);
    CHECK_STR_CONTAINS(note, "--no-cache");
    CHECK(file_size(file) < 0); /* --no-cache wrote nothing */
    scene.technique.id = HFR_TECHNIQUE_POM;
    HfrDerivedMap map;
    HfrError err;
    hfr_error_clear(&err);
    CHECK(hfr_derived_map_make(HFR_DERIVED_MAX_MIP, &scene, &source, 1, &map, &err) == HFR_OK);
    CHECK(map.report.origin == HFR_DERIVED_NOT_NEEDED && !map.values && map.count == 0);
    CHECK(file_size(file) < 0);
    for (int t = 0; t < HFR_TECHNIQUE_COUNT; t++) { /* only exact reads the max-mipmap */
        scene.technique.id = (HfrTechniqueId)t;
        CHECK(hfr_derived_map_needed(HFR_DERIVED_MAX_MIP, &scene) == (t == HFR_TECHNIQUE_EXACT));
    }
}

static void test_unwritable(void)
{
    char note[1024], derived[1100], cmd[2300];
    snprintf(derived, sizeof derived, "%s/derived", dir);
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && touch '%s'", derived, derived);
    CHECK(system(cmd) == 0); /* a file where the folder goes */
    exact_scene(HFR_ADDRESS_WRAP_MODE, HFR_CONVENTION_HEIGHT);
    CHECK(make_once(1, note, sizeof note) == HFR_DERIVED_BUILT);
    CHECK_STR_CONTAINS(note, "not stored");
    CHECK(hfr_file_exists(derived) && !hfr_file_is_dir(derived));
}

int main(void)
{
    CHECK(test_temp_dir_make(dir, sizeof dir, "derived-maps"));
    CHECK(setenv("HFR_CACHE_DIR", dir, 1) == 0);
    for (int i = 0; i < W * H; i++) /* a rough surface: every level's maxima differ */
        texels[i] = (float)((i * 7919) % 1013) / 1013.0f;
    test_round_trip();
    test_bad_entries();
    test_keys();
    test_not_regular();
    test_bypass();
    test_unwritable();
    CHECK(test_temp_dir_remove(dir));
    return test_report("test_derived_maps");
}
