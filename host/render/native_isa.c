#include "render/native_isa.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const HfrNativeLoops *const variants[] = {
    &hfr_native_loops_x86_64,
#ifdef HFR_NATIVE_X86_VARIANTS
    &hfr_native_loops_x86_64_v3,
    &hfr_native_loops_x86_64_v4,
#endif
};
enum { VARIANT_COUNT = sizeof variants / sizeof variants[0] };

int hfr_native_isa_variants(const HfrNativeLoops *const **out)
{
    *out = variants;
    return VARIANT_COUNT;
}

/* GCC 12 knows the psABI levels by name (every feature of the level, and the OS's saving of
 * the wider registers); elsewhere the features the compiler uses most from each level. */
#ifdef HFR_NATIVE_X86_VARIANTS
static int cpu_has(const char *isa)
{
    __builtin_cpu_init();
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
    if (strcmp(isa, "x86-64-v3") == 0)
        return __builtin_cpu_supports("x86-64-v3");
    if (strcmp(isa, "x86-64-v4") == 0)
        return __builtin_cpu_supports("x86-64-v4");
#else
    if (strcmp(isa, "x86-64-v3") == 0)
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
               __builtin_cpu_supports("bmi2");
    if (strcmp(isa, "x86-64-v4") == 0)
        return cpu_has("x86-64-v3") && __builtin_cpu_supports("avx512f") &&
               __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
               __builtin_cpu_supports("avx512vl");
#endif
    return 0;
}
#endif

int hfr_native_isa_supported(const HfrNativeLoops *loops)
{
    if (loops == &hfr_native_loops_x86_64)
        return 1;
#ifdef HFR_NATIVE_X86_VARIANTS
    return cpu_has(loops->isa);
#else
    return 0;
#endif
}

static void list_names(char *buf, size_t size)
{
    int n = snprintf(buf, size, "auto");
    for (int i = 0; i < VARIANT_COUNT && n > 0 && (size_t)n < size; i++)
        n += snprintf(buf + n, size - (size_t)n, ", %s", variants[i]->isa);
}

HfrStatus hfr_native_isa_select(const char *name, const HfrNativeLoops **loops, HfrError *err)
{
    const char *from = "native ISA";
    if (!name || !*name) {
        name = getenv("HFR_NATIVE_ISA");
        from = "HFR_NATIVE_ISA";
    }
    *loops = variants[0];
    if (!name || !*name || strcmp(name, "auto") == 0) {
        for (int i = 0; i < VARIANT_COUNT; i++)
            if (hfr_native_isa_supported(variants[i]))
                *loops = variants[i];
        return HFR_OK;
    }
    if (strcmp(name, "portable") == 0) { /* the first copy, whatever its level is called */
        *loops = variants[0];
        return HFR_OK;
    }
    char names[128];
    list_names(names, sizeof names);
    for (int i = 0; i < VARIANT_COUNT; i++)
        if (strcmp(name, variants[i]->isa) == 0) {
            if (!hfr_native_isa_supported(variants[i]))
                return hfr_error_set(err, HFR_ERR_INPUT, "%s=%s: this CPU cannot run it (choose "
                                     "auto, or one of %s that it has)", from, name, names);
            *loops = variants[i];
            return HFR_OK;
        }
    return hfr_error_set(err, HFR_ERR_INPUT, "%s=%.64s: not an instruction set of this build "
                         "(one of %s)", from, name, names);
}
