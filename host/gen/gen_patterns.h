/* The pattern table of `hfr gen`: names, descriptions and parameters (defaults, ranges, docs),
 * and the resolution of --size/--seed/--set into validated HfrGenParams. Plain C, no OpenCL:
 * the host tests use it with the shared pattern math (kernels/shared/hfr_patterns.h). */
#ifndef HFR_GEN_PATTERNS_H
#define HFR_GEN_PATTERNS_H

#include <stdio.h>

#include "base/error.h"
#include "shared/hfr_patterns.h"

#define HFR_GEN_DEFAULT_SIZE 512
#define HFR_GEN_MIN_SIZE 8
#define HFR_GEN_MAX_SIZE 8192
#define HFR_GEN_DEFAULT_SEED 1u
/* Relief depth over texture width of the shipped scenes: depth_scale 0.05 on a 2-unit surface
 * tiled twice, 0.05 / (2 / 2). */
#define HFR_GEN_DEFAULT_NORMAL_SCALE 0.05f

typedef struct HfrGenParamInfo {
    const char *name;
    int index; /* into HfrGenParams.param, an HFR_<PATTERN>_* index */
    float def, min, max;
    int integer;
    const char *doc;
} HfrGenParamInfo;

typedef struct HfrGenPatternInfo {
    const char *name;
    int id; /* HFR_PATTERN_* */
    const char *description;
    const HfrGenParamInfo *params;
    int param_count;
} HfrGenPatternInfo;

/* NULL when id is out of range / name unknown. */
const HfrGenPatternInfo *hfr_gen_patterns_get(int id);
const HfrGenPatternInfo *hfr_gen_patterns_find(const char *name);
void hfr_gen_patterns_defaults(int id, int size, hfr_uint seed, HfrGenParams *out);

/* Resolves PATTERN (a name or "all") with its --set overrides into *count validated parameter
 * sets. A set is "name=value" or "pattern.name=value"; with "all", an unqualified name applies
 * to every pattern that has it and must belong to at least one. Errors are one line,
 * "gen: --set foo=1: unknown parameter for pattern bricks (known: ...)", status HFR_ERR_INPUT. */
HfrStatus hfr_gen_patterns_resolve(const char *pattern, int size, hfr_uint seed,
                                   const char *const *sets, int set_count,
                                   HfrGenParams out[HFR_PATTERN_COUNT], int *count, HfrError *err);
/* Cross-parameter checks of one resolved set (rows even, grout narrower than a tile, ...). */
HfrStatus hfr_gen_patterns_check(const HfrGenParams *p, HfrError *err);
/* "bricks size=512 seed=1 normal_scale=0.05 rows=8 ...": the resolved values, for --verbose
 * and the EXR header. */
void hfr_gen_patterns_describe(const HfrGenParams *p, char *buf, size_t size);
/* The text of `hfr gen --list`. */
void hfr_gen_patterns_list(FILE *out);

#endif
