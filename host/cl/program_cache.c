#define _POSIX_C_SOURCE 200809L
#include "cl/program_cache.h"

#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "base/file_util.h"

#define MAGIC "HFRPCB1\n"

static uint64_t fnv1a64(const void *data, size_t size, uint64_t h)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < size; i++) {
        h ^= p[i];
        h *= 0x100000001b3ull;
    }
    return h;
}

void hfr_program_cache_hash(const void *data, size_t size, char hex[33])
{
    /* Two FNV-1a lanes with different offset bases: 128 bits make an accidental collision
     * between two sources negligible. Not a defence against crafted input. */
    uint64_t a = fnv1a64(data, size, 0xcbf29ce484222325ull);
    uint64_t b = fnv1a64(data, size, 0x84222325cbf29ce4ull ^ (uint64_t)size);
    snprintf(hex, 33, "%016llx%016llx", (unsigned long long)a, (unsigned long long)b);
}

void hfr_program_cache_dir(char *dir, size_t size)
{
    const char *env = getenv("HFR_CACHE_DIR");
    const char *xdg = getenv("XDG_CACHE_HOME");
    const char *home = getenv("HOME");
    if (env && *env)
        snprintf(dir, size, "%s", env);
    else if (xdg && *xdg)
        snprintf(dir, size, "%s/hfr", xdg);
    else
        snprintf(dir, size, "%s/.cache/hfr", home && *home ? home : "/tmp");
}

void hfr_program_cache_key(const HfrClDevice *device, const char *options, const char *source,
                           HfrProgramCacheKey *key)
{
    char source_hash[33], key_hash[33], dir[2048];
    hfr_program_cache_hash(source, strlen(source), source_hash);
    snprintf(key->text, sizeof key->text, "vendor=%s\ndevice=%s\ndevice_version=%s\ndriver=%s\n"
             "options=%s\nsource=%s\n", device->platform_vendor, device->name, device->version,
             device->driver_version, options, source_hash);
    hfr_program_cache_hash(key->text, strlen(key->text), key_hash);
    hfr_program_cache_dir(dir, sizeof dir);
    snprintf(key->file, sizeof key->file, "%s/%s.bin", dir, key_hash);
}

/* Entry: MAGIC, u32 key length, key text, u64 binary size, binary, 32 hex digits of its hash. */
static int read_exact(FILE *f, void *buf, size_t n) { return fread(buf, 1, n, f) == n; }

int hfr_program_cache_load(const HfrProgramCacheKey *key, unsigned char **binary, size_t *size)
{
    *binary = NULL;
    *size = 0;
    FILE *f = hfr_file_open_regular(key->file, NULL); /* a FIFO there must not hang the render */
    if (!f)
        return 0;
    char magic[8], key_text[sizeof key->text], stored_hash[33] = {0}, hash[33];
    uint32_t key_len = 0;
    uint64_t bin_size = 0;
    unsigned char *bin = NULL;
    int ok = read_exact(f, magic, 8) && memcmp(magic, MAGIC, 8) == 0 &&
             read_exact(f, &key_len, 4) && key_len < sizeof key_text &&
             read_exact(f, key_text, key_len) && (key_text[key_len] = '\0', 1) &&
             strcmp(key_text, key->text) == 0 && read_exact(f, &bin_size, 8) &&
             bin_size > 0 && bin_size < (1ull << 31) && (bin = malloc(bin_size)) != NULL &&
             read_exact(f, bin, bin_size) && read_exact(f, stored_hash, 32);
    fclose(f);
    if (ok) {
        hfr_program_cache_hash(bin, bin_size, hash);
        ok = memcmp(hash, stored_hash, 32) == 0;
    }
    if (!ok) {
        free(bin);
        return 0;
    }
    *binary = bin;
    *size = bin_size;
    return 1;
}

HfrStatus hfr_program_cache_store(const HfrProgramCacheKey *key, const unsigned char *binary,
                                  size_t size, HfrError *err)
{
    char dir[4096], hash[33];
    hfr_program_cache_dir(dir, sizeof dir);
    if (!hfr_file_make_dirs(dir))
        return hfr_error_set(err, HFR_ERR_IO, "%s: cannot create cache folder: %s", dir, strerror(errno));
    uint32_t key_len = (uint32_t)strlen(key->text);
    uint64_t bin_size = size;
    size_t total = 8 + 4 + key_len + 8 + size + 32;
    unsigned char *entry = malloc(total), *p = entry;
    if (!entry)
        return hfr_error_set(err, HFR_ERR_INTERNAL, "out of host memory writing the program cache");
    hfr_program_cache_hash(binary, size, hash);
    memcpy(p, MAGIC, 8), p += 8;
    memcpy(p, &key_len, 4), p += 4;
    memcpy(p, key->text, key_len), p += key_len;
    memcpy(p, &bin_size, 8), p += 8;
    memcpy(p, binary, size), p += size;
    memcpy(p, hash, 32);
    HfrStatus st = hfr_file_write_atomic(key->file, entry, total, err);
    free(entry);
    return st;
}
