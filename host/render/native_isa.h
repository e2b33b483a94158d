/* Which compiled copy of the native renderer's loops runs (native_loops.h): the portable
 * x86-64 baseline, or a copy for a newer instruction set that this CPU has. */
#ifndef HFR_NATIVE_ISA_H
#define HFR_NATIVE_ISA_H

#include "base/error.h"
#include "render/native_loops.h"

/* The copies in this build, portable first and each later one a superset of the one before;
 * returns their count. */
int hfr_native_isa_variants(const HfrNativeLoops *const **variants);
/* 1 when this CPU (and its OS) can run the copy. */
int hfr_native_isa_supported(const HfrNativeLoops *loops);
/* The copy named (an HfrNativeLoops.isa; "portable": the first), or with "auto" the newest
 * this CPU runs; NULL or ""
 * reads $HFR_NATIVE_ISA, else auto. A name not in this build, or one this CPU cannot run, is
 * HFR_ERR_INPUT naming it and the choices. */
HfrStatus hfr_native_isa_select(const char *name, const HfrNativeLoops **loops, HfrError *err);

#endif
