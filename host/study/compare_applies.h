/* hfr compare's rule against quiet skips: every list option given must apply to a technique of
 * --techniques (a refinement for parallax alone is an error naming it), judged from the traits
 * of the technique table (scene/technique_params.h). */
#ifndef HFR_COMPARE_APPLIES_H
#define HFR_COMPARE_APPLIES_H

#include "study/compare_args.h"

/* steps_given: --steps was on the command line (not the default list). */
HfrStatus hfr_compare_applies_check(const HfrCompareArgs *a, int steps_given, HfrError *err);

#endif
