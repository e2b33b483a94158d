/* hfr compare's image names: readable, within the file-name limit, and distinct for distinct
 * config keys, including keys the readable part maps alike (issue 17: maps m-1.png and m_1.png
 * gave the same names, one configuration's images overwriting another's). */
#include <ctype.h>
#include <stdio.h>
#include <string.h>

#include "study/compare_images.h"
#include "test_util.h"

/* The name's shape: readable part, '-', 16 lowercase hex digits. */
static int well_formed(const char *slug)
{
    const char *dash = strrchr(slug, '-');
    if (!dash || strlen(dash + 1) != 16 || strchr(slug, '-') != dash)
        return 0;
    for (const char *p = dash + 1; *p; p++)
        if (!isxdigit((unsigned char)*p) || isupper((unsigned char)*p))
            return 0;
    return 1;
}

static void test_alike_keys(void)
{
    char a[1100], b[1100];
    hfr_compare_images_slug("s.json|m-1.png|30|steep|8|none||64x48", a, sizeof a);
    hfr_compare_images_slug("s.json|m_1.png|30|steep|8|none||64x48", b, sizeof b);
    CHECK(strncmp(a, "s_json_m_1_png_30_steep_8_none__64x48-", 38) == 0);
    CHECK(strncmp(b, "s_json_m_1_png_30_steep_8_none__64x48-", 38) == 0);
    CHECK(well_formed(a) && well_formed(b));
    CHECK(strcmp(a, b) != 0);
    hfr_compare_images_slug("s.json|m\xc3\xa9|30|||||64x48", a, sizeof a); /* bytewise */
    CHECK(strncmp(a, "s_json_m___30_____64x48-", 24) == 0 && well_formed(a));
}

static void test_same_key_same_name(void)
{
    char a[1100], b[1100];
    hfr_compare_images_slug("s.json|m-1.png|30|steep|8|none||64x48", a, sizeof a);
    CHECK(strcmp(a, "s_json_m_1_png_30_steep_8_none__64x48-3652393ce7a18ca0") == 0); /* docs/compare.md */
    hfr_compare_images_slug("x|y|45|pom|16|secant:1||32x24", a, sizeof a);
    hfr_compare_images_slug("x|y|45|pom|16|secant:1||32x24", b, sizeof b);
    CHECK(strcmp(a, b) == 0); /* a resumed run finds (and replaces) its own images */
}

/* Long keys with a common prefix: cut to HFR_COMPARE_SLUG_MAX, still distinct. */
static void test_long_keys(void)
{
    char key[600], a[1100], b[1100];
    memset(key, 'k', 500);
    strcpy(key + 500, "|one");
    hfr_compare_images_slug(key, a, sizeof a);
    strcpy(key + 500, "|two");
    hfr_compare_images_slug(key, b, sizeof b);
    CHECK(strlen(a) == HFR_COMPARE_SLUG_MAX && strlen(b) == HFR_COMPARE_SLUG_MAX);
    CHECK(strlen(a) + strlen("_render.png") <= 255);
    CHECK(well_formed(a) && well_formed(b) && strcmp(a, b) != 0);
}

int main(void)
{
    test_alike_keys();
    test_same_key_same_name();
    test_long_keys();
    return test_report("test_compare_images");
}
