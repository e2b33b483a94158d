/* hfr compare's image names: readable (the scene file's stem, the map, technique, refinement,
 * steps, angle and size), within the file-name limit, and distinct for distinct config keys,
 * including keys the readable part maps alike (issue 17: maps m-1.png and m_1.png gave the same
 * names, one configuration's images overwriting another's; issue 19: names were the mangled
 * absolute scene path). */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "study/compare_images.h"
#include "test_util.h"

/* A name whose readable part may be another key's ends in '-' and 12 lowercase hex digits. */
static int hashed(const char *slug)
{
    const char *dash = strrchr(slug, '-');
    if (!dash || strlen(dash + 1) != 12)
        return 0;
    for (const char *p = dash + 1; *p; p++)
        if (!isxdigit((unsigned char)*p) || isupper((unsigned char)*p))
            return 0;
    return 1;
}

static void name(const char *key, char *out) { hfr_compare_images_slug(key, out, 1100); }

static void test_readable(void)
{
    char a[1100];
    name("scene.json|sine|30|pom|8|secant:1||64x48", a);
    CHECK(strcmp(a, "scene-sine-pom-secant1-s8-a30-64x48") == 0); /* docs/compare.md */
    name("s_1.json|bricks|7.5|parallax-limited||||320x240", a);
    CHECK(strcmp(a, "s_1-bricks-parallax-limited-a7p5-320x240") == 0);
    name("s.json|sine|45|steep|8:32|binary:4||64x48", a);
    CHECK(strcmp(a, "s-sine-steep-binary4-s8_32-a45-64x48") == 0);
    name("s.json|sine|45|tessellation|||pixels:0.5|64x48", a);
    CHECK(strcmp(a, "s-sine-tessellation-pixels0p5-a45-64x48") == 0);
    name("s.json|sine|45|pom|8|secant:1|64x48", a); /* schema 1: no tess field */
    CHECK(strcmp(a, "s-sine-pom-secant1-s8-a45-64x48") == 0);
}

/* Folders, extensions and replaced bytes are dropped from the readable part: a hash follows. */
static void test_lossy_keys_hashed(void)
{
    char a[1100], b[1100];
    name("/home/u/scenes/s.json|sine|30|pom|8|secant:1||64x48", a);
    name("/tmp/other/s.json|sine|30|pom|8|secant:1||64x48", b);
    CHECK(strncmp(a, "s-sine-pom-secant1-s8-a30-64x48-", 32) == 0 && hashed(a));
    CHECK(strncmp(b, "s-sine-pom-secant1-s8-a30-64x48-", 32) == 0 && hashed(b));
    CHECK(strcmp(a, b) != 0);
    name("s.json|m-1.png|30|steep|8|none||64x48", a);
    name("s.json|m_1.png|30|steep|8|none||64x48", b);
    CHECK(strncmp(a, "s-m_1-steep-none-s8-a30-64x48-", 30) == 0 && hashed(a));
    CHECK(strncmp(b, "s-m_1-steep-none-s8-a30-64x48-", 30) == 0 && hashed(b));
    CHECK(strcmp(a, b) != 0);
    name("s.json|m_1|30|steep|8|none||64x48", a); /* lossless: no hash */
    CHECK(strcmp(a, "s-m_1-steep-none-s8-a30-64x48") == 0);
    name("s.json|m\xc3\xa9|30|||||64x48", a); /* bytewise */
    CHECK(strncmp(a, "s-m__--a30-64x48-", 17) == 0 && hashed(a)); /* no technique: lossy */
    name("not a key", a);
    CHECK(strlen(a) == 12 && strspn(a, "0123456789abcdef") == 12);
}

static void test_same_key_same_name(void)
{
    char a[1100], b[1100];
    name("x/y.json|y|45|pom|16|secant:1||32x24", a);
    name("x/y.json|y|45|pom|16|secant:1||32x24", b);
    CHECK(strcmp(a, b) == 0); /* a resumed run and hfr report find the same images */
}

/* Long keys with a common prefix: cut to HFR_COMPARE_SLUG_MAX, still distinct. */
static void test_long_keys(void)
{
    char key[600], a[1100], b[1100];
    memset(key, 'k', 500);
    strcpy(key + 500, ".json|m|30|pom|8|secant:1||64x48");
    name(key, a);
    key[0] = 'j';
    name(key, b);
    CHECK(strlen(a) == HFR_COMPARE_SLUG_MAX && strlen(b) == HFR_COMPARE_SLUG_MAX);
    CHECK(strlen(a) + strlen("_render.png") <= 255);
    CHECK(hashed(a) && hashed(b) && strcmp(a, b) != 0);
}

int main(void)
{
    test_readable();
    test_lossy_keys_hashed();
    test_same_key_same_name();
    test_long_keys();
    return test_report("test_compare_images");
}
