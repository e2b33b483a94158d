/* Host tier: resolution of `hfr gen` PATTERN / --size / --seed / --set into parameters, and
 * its one-line errors (docs/gen.md). */
#include "gen/gen_patterns.h"
#include "test_util.h"

static HfrGenParams out[HFR_PATTERN_COUNT];
static int count;
static HfrError err;

static HfrStatus resolve(const char *pattern, int size, const char *const *sets, int n)
{
    hfr_error_clear(&err);
    return hfr_gen_patterns_resolve(pattern, size, 1u, sets, n, out, &count, &err);
}

static void expect_error(const char *pattern, int size, const char *set, const char *text)
{
    const char *sets[1] = {set};
    HfrStatus st = resolve(pattern, size, sets, set ? 1 : 0);
    CHECK(st == HFR_ERR_INPUT);
    CHECK(count == 0);
    CHECK_STR_CONTAINS(err.message, text);
    CHECK(strchr(err.message, '\n') == NULL); /* one line */
}

static void test_defaults(void)
{
    CHECK(resolve("all", 512, NULL, 0) == HFR_OK);
    CHECK(count == HFR_PATTERN_COUNT);
    for (int q = 0; q < HFR_PATTERN_COUNT; q++) {
        CHECK(out[q].pattern == q);
        CHECK(out[q].size == 512);
        CHECK(out[q].normal_scale == HFR_GEN_DEFAULT_NORMAL_SCALE);
        CHECK(hfr_gen_patterns_find(hfr_gen_patterns_get(q)->name) == hfr_gen_patterns_get(q));
    }
    CHECK(resolve("bricks", 64, NULL, 0) == HFR_OK);
    CHECK(count == 1 && out[0].param[HFR_BRICKS_ROWS] == 8.0f);
    char text[512];
    hfr_gen_patterns_describe(&out[0], text, sizeof text);
    CHECK_STR_CONTAINS(text, "bricks size=64 seed=1 normal_scale=0.05 rows=8 cols=4 mortar=0.06");
}

static void test_sets_apply(void)
{
    const char *sets[] = {"rows=12", "bricks.cols=6", "normal_scale=0.1"};
    CHECK(resolve("bricks", 256, sets, 3) == HFR_OK);
    CHECK(out[0].param[HFR_BRICKS_ROWS] == 12.0f);
    CHECK(out[0].param[HFR_BRICKS_COLS] == 6.0f);
    CHECK(out[0].normal_scale == 0.1f);
    /* with all: "count" reaches tiles and spikes, a qualified name one pattern only */
    const char *all_sets[] = {"count=4", "spikes.radius=2", "normal_scale=0.2"};
    CHECK(resolve("all", 256, all_sets, 3) == HFR_OK);
    CHECK(out[HFR_PATTERN_TILES].param[HFR_TILES_COUNT] == 4.0f);
    CHECK(out[HFR_PATTERN_SPIKES].param[HFR_SPIKES_COUNT] == 4.0f);
    CHECK(out[HFR_PATTERN_SPIKES].param[HFR_SPIKES_RADIUS] == 2.0f);
    CHECK(out[HFR_PATTERN_FLAT].normal_scale == 0.2f);
    CHECK(out[HFR_PATTERN_BRICKS].param[HFR_BRICKS_ROWS] == 8.0f);
}

static void test_errors(void)
{
    expect_error("bricks", 512, "foo=1",
                 "gen: --set foo=1: unknown parameter for pattern bricks (known: rows, cols, mortar, "
                 "bevel, jitter, mortar_height, normal_scale)");
    expect_error("tiles", 512, "rows=8", "unknown parameter for pattern tiles");
    expect_error("all", 512, "foo=1", "gen: --set foo=1: no pattern has this parameter");
    expect_error("all", 512, "bricks.count=3", "unknown parameter for pattern bricks");
    expect_error("tiles", 512, "bricks.rows=8", "that pattern is not being generated");
    expect_error("bricks", 512, "nosuch.rows=8", "unknown pattern nosuch");
    expect_error("bricks", 512, "rows", "expected name=value");
    expect_error("bricks", 512, "rows=abc", "gen: --set rows=abc: rows must be a number");
    expect_error("bricks", 512, "rows=2.5", "rows must be an integer in [2, 256]");
    expect_error("bricks", 512, "rows=0", "rows must be an integer in [2, 256]");
    expect_error("bricks", 512, "jitter=nan", "jitter must be a number");
    expect_error("bricks", 512, "rows=7", "rows=7 must be even");
    expect_error("tiles", 128, "grout_width=16", "grout_width=16 must be below the tile size (16 texels");
    expect_error("sine", 512, "amp_u=0.8", "amp_u + amp_v = 1.3 must be at most 1");
    expect_error("sine", 64, "freq_u=32", "must be below size / 2 = 32");
    expect_error("spikes", 64, "radius=5", "radius=5 needs cells of 10 texels, count=8 at size 64 gives 8");
    expect_error("spikes", 512, "ground=1", "ground=1 must be below height=1");
    expect_error("stripes", 512, NULL, "gen: unknown pattern stripes");
    expect_error("flat", 4, NULL, "gen: --size 4: must be in [8, 8192]");
}

int main(void)
{
    test_defaults();
    test_sets_apply();
    test_errors();
    return test_report("test_gen_params");
}
