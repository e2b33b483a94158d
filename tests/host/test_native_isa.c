/* The native renderer's loops compiled for newer x86-64 levels (render/native_isa.h) give the
 * portable copy's bits: every hit and every colour, for searches, exact and shadows. Each copy
 * is built with -ffp-contract=off; were FMA contraction allowed, products summed into one
 * rounding would move hits and colours (the mutation check of docs/hardening.md). Also: the
 * choice by name and $HFR_NATIVE_ISA, and its errors. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <string.h>

#include "render/native_isa.h"
#include "render/native_render.h"
#include "test_util.h"

static const char *const techniques[] = {"pom", "relief", "steep", "exact", "parallax"};

static int render(const char *scene_path, const char *technique, const char *isa, HfrFrame *f)
{
    char set[64];
    snprintf(set, sizeof set, "technique.name=\"%s\"", technique);
    const char *sets[] = {set, "camera.width=96", "camera.height=72", "technique.shadows=\"hard\""};
    HfrScene s;
    HfrError err = {0};
    HfrRenderOptions opt = {.quiet = 1, .no_cache = 1};
    if (hfr_scene_load(scene_path, sets, 4, &s, &err) != HFR_OK ||
        hfr_native_render_frame_isa(&s, &opt, isa, f, &err) != HFR_OK) {
        fprintf(stderr, "%s %s %s: %s\n", scene_path, technique, isa, err.message);
        return 0;
    }
    return 1;
}

/* Pixels whose hit or colour differs in any bit. */
static long differing(const HfrFrame *a, const HfrFrame *b)
{
    long n = 0;
    for (size_t i = 0, count = (size_t)a->width * (size_t)a->height; i < count; i++)
        n += memcmp(&a->hits[i], &b->hits[i], sizeof a->hits[i]) != 0 ||
             memcmp(a->rgba + 4 * i, b->rgba + 4 * i, 4 * sizeof(float)) != 0;
    return n;
}

static void test_bits(const char *scene)
{
    const HfrNativeLoops *const *variants;
    int count = hfr_native_isa_variants(&variants);
    for (size_t t = 0; t < sizeof techniques / sizeof techniques[0]; t++) {
        HfrFrame portable;
        if (!render(scene, techniques[t], "portable", &portable)) {
            CHECK(0);
            continue;
        }
        for (int v = 1; v < count; v++) {
            HfrFrame f;
            if (!hfr_native_isa_supported(variants[v])) {
                fprintf(stderr, "%s: not on this CPU, not compared\n", variants[v]->isa);
                continue;
            }
            CHECK(render(scene, techniques[t], variants[v]->isa, &f));
            long diff = differing(&portable, &f);
            if (diff)
                fprintf(stderr, "%s, %s: %ld pixels differ from x86-64\n", techniques[t], variants[v]->isa, diff);
            CHECK(diff == 0);
            hfr_render_frame_free(&f);
        }
        hfr_render_frame_free(&portable);
    }
}

static void test_select(void)
{
    const HfrNativeLoops *loops, *const *variants;
    int count = hfr_native_isa_variants(&variants);
    HfrError err = {0};
    CHECK(count >= 1 && strcmp(variants[0]->isa, "x86-64") == 0);
    CHECK(hfr_native_isa_select("portable", &loops, &err) == HFR_OK && loops == variants[0]);
    /* auto: the newest this CPU runs */
    int newest = 0;
    for (int v = 0; v < count; v++)
        newest = hfr_native_isa_supported(variants[v]) ? v : newest;
    CHECK(hfr_native_isa_select("auto", &loops, &err) == HFR_OK && loops == variants[newest]);
    fprintf(stderr, "auto: %s (%d copies in this build)\n", loops->isa, count);
    CHECK(hfr_native_isa_select("avx9", &loops, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "native ISA=avx9: not an instruction set of this build");
    hfr_error_clear(&err);
    setenv("HFR_NATIVE_ISA", "portable", 1);
    CHECK(hfr_native_isa_select(NULL, &loops, &err) == HFR_OK && loops == variants[0]);
    setenv("HFR_NATIVE_ISA", "bogus", 1);
    CHECK(hfr_native_isa_select(NULL, &loops, &err) == HFR_ERR_INPUT);
    CHECK_STR_CONTAINS(err.message, "HFR_NATIVE_ISA=bogus");
    unsetenv("HFR_NATIVE_ISA");
}

int main(void)
{
    const char *data = getenv("HFR_TEST_DATA");
    char scene[4096];
    snprintf(scene, sizeof scene, "%s/reference/default_scene.json", data ? data : "tests/data");
    test_select();
    test_bits(scene);
    return test_report("test_native_isa");
}
