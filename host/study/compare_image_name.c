/* Image names of hfr compare --images, from the config key's fields (docs/compare.md). */
#include "study/compare_images.h"

#include "scene/scene_fields.h"

#include <stdio.h>
#include <string.h>

enum { F_SCENE, F_MAP, F_ANGLE, F_TECHNIQUE, F_STEPS, F_REFINE, F_TESS, F_SIZE, F_COUNT };

typedef struct Name {
    char *out;
    size_t size, len;
    int lossy; /* the readable part does not tell this key from every other one */
} Name;

/* FNV-1a, 64 bits, of the whole key: what tells apart keys whose readable parts agree. */
static unsigned long long fnv1a(const char *s)
{
    unsigned long long h = 1469598103934665603ull;
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 1099511628211ull;
    return h;
}

static int is_word(unsigned char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }

static void put(Name *n, char c)
{
    if (n->len >= HFR_COMPARE_SLUG_MAX - 13 || n->len + 1 >= n->size) {
        n->lossy = 1; /* cut: the hash carries the rest */
        return;
    }
    n->out[n->len++] = c;
    n->out[n->len] = '\0';
}

/* A field's bytes, each one but an ASCII letter or digit written as '_' (which makes it lossy:
 * '_' itself is kept and lossless, so "a_b" and "a b" differ by the hash alone). Numbers'
 * '.' is 'p' and ':' is dropped by the callers before, which keeps those fields lossless. */
static void put_text(Name *n, const char *s, size_t len)
{
    for (size_t i = 0; i < len; i++) {
        unsigned char c = (unsigned char)s[i];
        n->lossy |= !is_word(c) && c != '_';
        put(n, is_word(c) ? (char)c : '_');
    }
}

/* The file name without its folder and its last extension: the folder and the extension are
 * dropped, so a label that had them is lossy (two folders may hold the same stem). */
static void put_stem(Name *n, const char *s, size_t len, const char *ext)
{
    size_t start = len;
    while (start > 0 && s[start - 1] != '/')
        start--;
    size_t end = len;
    size_t ext_len = strlen(ext);
    if (len - start > ext_len && memcmp(s + len - ext_len, ext, ext_len) == 0)
        end = len - ext_len;
    else if (ext_len)
        n->lossy = 1; /* a scene not named *.json, or a map item with an extension */
    for (size_t i = end; !ext_len && i > start; i--)
        if (s[i - 1] == '.') {
            end = i - 1;
            n->lossy = 1;
            break;
        }
    n->lossy |= start > 0;
    put_text(n, s + start, end - start);
}

/* Fixed-format fields ("secant:1", "8:32", "7.5", "pixels:0.5"): '.' as 'p', '-' as 'm' and
 * ':' as colon (dropped, or '_' between MIN:MAX steps), which keeps distinct values of these
 * formats distinct; prefix tells the field apart. */
static void put_number(Name *n, const char *prefix, const char *s, size_t len, const char *colon)
{
    if (!len)
        return;
    put(n, '-');
    for (; *prefix; prefix++)
        put(n, *prefix);
    for (size_t i = 0; i < len; i++) {
        char c = s[i];
        if (c == ':')
            for (const char *p = colon; *p; p++)
                put(n, *p);
        else if (c == '.' || c == '-')
            put(n, c == '.' ? 'p' : 'm');
        else if (is_word((unsigned char)c))
            put(n, c);
        else
            put(n, '_'), n->lossy = 1;
    }
}

/* A technique's own name, '-' kept (parallax-limited); any other text is lossy. */
static void put_technique(Name *n, const char *s, size_t len)
{
    for (int i = 0; hfr_scene_technique_names[i]; i++)
        if (strlen(hfr_scene_technique_names[i]) == len && memcmp(hfr_scene_technique_names[i], s, len) == 0) {
            for (size_t k = 0; k < len; k++)
                put(n, s[k]);
            return;
        }
    put_text(n, s, len);
    n->lossy = 1;
}

/* Splits the key at '|': eight fields, or schema 1's seven (no tess, docs/compare.md); a key
 * with other fields is named by its hash alone. */
static int split(const char *key, const char *start[F_COUNT], size_t len[F_COUNT])
{
    int f = 0;
    start[0] = key;
    for (const char *p = key;; p++)
        if (*p == '|' || *p == '\0') {
            len[f] = (size_t)(p - start[f]);
            if (!*p || ++f == F_COUNT)
                break;
            start[f] = p + 1;
        }
    if (f == F_TESS) { /* schema 1: the size came where tess is now */
        start[F_SIZE] = start[F_TESS], len[F_SIZE] = len[F_TESS];
        start[F_TESS] = "", len[F_TESS] = 0;
        f = F_SIZE;
    }
    return f == F_SIZE;
}

void hfr_compare_images_slug(const char *key, char *out, size_t size)
{
    const char *s[F_COUNT];
    size_t l[F_COUNT];
    Name n = {out, size, 0, 0};
    if (size)
        out[0] = '\0';
    if (split(key, s, l)) {
        put_stem(&n, s[F_SCENE], l[F_SCENE], ".json");
        put(&n, '-');
        put_stem(&n, s[F_MAP], l[F_MAP], "");
        put(&n, '-');
        put_technique(&n, s[F_TECHNIQUE], l[F_TECHNIQUE]);
        put_number(&n, "", s[F_REFINE], l[F_REFINE], "");
        put_number(&n, "s", s[F_STEPS], l[F_STEPS], "_");
        put_number(&n, "", s[F_TESS], l[F_TESS], "");
        put_number(&n, "a", s[F_ANGLE], l[F_ANGLE], "");
        put(&n, '-');
        put_text(&n, s[F_SIZE], l[F_SIZE]);
    } else {
        n.lossy = 1;
    }
    if (n.lossy && n.len + 14 <= size)
        snprintf(out + n.len, size - n.len, "%s%012llx", n.len ? "-" : "", fnv1a(key) >> 16);
}
