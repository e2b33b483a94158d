/* hfr_unit_pow (shared/hfr_unit_pow.h) in vector lanes: the same expressions in the same order,
 * each branch a select, so every lane gets the scalar function's bits. OpenCL C only. */
#ifndef HFR_UNIT_POW_SIMD_H
#define HFR_UNIT_POW_SIMD_H

#include "hfr_march_simd.h"
#include "shared/hfr_unit_pow.h"

/* hfr_log2_positive */
HFR_SIMD_INLINE hfr_vf hfr_simd_log2_positive(hfr_vf x)
{
    hfr_vi sub = x < 1.17549435e-38f;
    hfr_vf y = select(x, x * 8388608.0f, sub);
    hfr_vi bits = hfr_vf_as_vi(y);
    hfr_vi e = ((bits >> 23) & 0xff) - select((hfr_vi)127, (hfr_vi)150, sub);
    hfr_vf m = hfr_vi_as_vf((bits & 0x007fffff) | 0x3f800000);
    hfr_vi high = m > 1.41421356f;
    m = select(m, m * 0.5f, high);
    e = select(e, e + 1, high);
    hfr_vf t = (m - 1.0f) / (m + 1.0f);
    hfr_vf t2 = t * t;
    hfr_vf p = HFR_LOG2_C1 + t2 * (HFR_LOG2_C3 + t2 * (HFR_LOG2_C5 + t2 * (HFR_LOG2_C7 + t2 * HFR_LOG2_C9)));
    return hfr_vf_from_i(e) + t * p;
}

/* hfr_exp2_clamped */
HFR_SIMD_INLINE hfr_vf hfr_simd_exp2_clamped(hfr_vf y)
{
    y = select(y, (hfr_vf)127.0f, y > 127.0f);
    hfr_vf n = floor(y + 0.5f);
    hfr_vf f = y - n;
    hfr_vf p = 1.0f + f * (HFR_EXP2_C1 + f * (HFR_EXP2_C2 + f * (HFR_EXP2_C3 + f * (HFR_EXP2_C4 +
               f * (HFR_EXP2_C5 + f * (HFR_EXP2_C6 + f * HFR_EXP2_C7))))));
    hfr_vi k = hfr_vi_from_f(n);
    k = select(k, (hfr_vi)-126, k < -126);
    hfr_vf r = p * hfr_vi_as_vf((k + 127) << 23);
    return select(r, (hfr_vf)0.0f, y < -126.0f);
}

/* hfr_unit_pow */
HFR_SIMD_INLINE hfr_vf hfr_simd_unit_pow(hfr_vf x, float s)
{
    return select((hfr_vf)0.0f, hfr_simd_exp2_clamped(s * hfr_simd_log2_positive(x)), x > 0.0f);
}

#endif
