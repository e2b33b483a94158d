/* x^s for the specular lobe, x a cosine in [0, 1] and s > 0, as exp2(s log2 x) with log2 and
 * exp2 written out in basic arithmetic. Why not the library's pow/exp2/log2: each library
 * (host libm, PoCL's scalar and PoCL's vector builtins) rounds its own way, so the packet
 * kernels had to call the scalar builtins lane by lane to stay bit-identical to the plain
 * kernels, which was half of the packet shading's work (bench/README.md, "Shading"). Written
 * out in +, -, *, / and bit operations, which every IEEE device rounds alike, the same
 * expressions give the same bits in the host build, the plain kernels and every lane of the
 * packet kernels (kernels/packet/hfr_unit_pow_simd.h repeats them on vectors, expression for
 * expression). Accuracy: a few ulp of log2 and exp2 (tests/host/test_shared_math.c bounds the
 * error of x^s against double-precision pow). */
#ifndef HFR_UNIT_POW_H
#define HFR_UNIT_POW_H

#include "hfr_compat.h"

/* log2 m for m in [sqrt(1/2), sqrt(2)]: with t = (m - 1) / (m + 1), ln m = 2 atanh t =
 * 2 (t + t^3/3 + t^5/5 + ...), |t| <= 0.172; the first omitted term (t^11 / 11 times 2 / ln 2)
 * is below 1e-9, far under float's ulp of the result. Coefficients: 2 / (k ln 2). */
#define HFR_LOG2_C1 2.8853900817779268f
#define HFR_LOG2_C3 0.9617966939259757f
#define HFR_LOG2_C5 0.5770780163555853f
#define HFR_LOG2_C7 0.41219858311113244f
#define HFR_LOG2_C9 0.3205988979753252f
/* 2^f for f in [-1/2, 1/2] as e^(f ln 2) = sum (ln 2)^k f^k / k!; the first omitted term,
 * (ln 2)^8 / 8! / 2^8, is 5e-9 of the result. Coefficients: (ln 2)^k / k!. */
#define HFR_EXP2_C1 0.6931471805599453f
#define HFR_EXP2_C2 0.2402265069591007f
#define HFR_EXP2_C3 0.055504108664821576f
#define HFR_EXP2_C4 0.009618129107628477f
#define HFR_EXP2_C5 0.0013333558146428441f
#define HFR_EXP2_C6 0.00015403530393381606f
#define HFR_EXP2_C7 1.5252733804059838e-05f

/* log2 x for finite x > 0, subnormals included (scaled by 2^23 first). */
HFR_INLINE float hfr_log2_positive(float x)
{
    int sub = x < 1.17549435e-38f; /* FLT_MIN */
    float y = sub ? x * 8388608.0f : x;
    hfr_int bits = hfr_as_int(y);
    hfr_int e = ((bits >> 23) & 0xff) - (sub ? 150 : 127);
    float m = hfr_as_float((bits & 0x007fffff) | 0x3f800000); /* [1, 2) */
    int high = m > 1.41421356f;
    m = high ? m * 0.5f : m;
    e = high ? e + 1 : e;
    float t = (m - 1.0f) / (m + 1.0f);
    float t2 = t * t;
    float p = HFR_LOG2_C1 + t2 * (HFR_LOG2_C3 + t2 * (HFR_LOG2_C5 + t2 * (HFR_LOG2_C7 + t2 * HFR_LOG2_C9)));
    return (float)e + t * p;
}

/* 2^y; 0 below -126 (the result would be subnormal: no colour sees it), 2^127-ish above. */
HFR_INLINE float hfr_exp2_clamped(float y)
{
    y = y > 127.0f ? 127.0f : y;
    float n = hfr_floor(y + 0.5f);
    float f = y - n;
    float p = 1.0f + f * (HFR_EXP2_C1 + f * (HFR_EXP2_C2 + f * (HFR_EXP2_C3 + f * (HFR_EXP2_C4 +
              f * (HFR_EXP2_C5 + f * (HFR_EXP2_C6 + f * HFR_EXP2_C7))))));
    hfr_int k = (hfr_int)n;
    k = k < -126 ? -126 : k;
    float r = p * hfr_as_float((k + 127) << 23);
    return y < -126.0f ? 0.0f : r;
}

/* x^s for s > 0: 0 for x <= 0 (a lobe facing away). */
HFR_INLINE float hfr_unit_pow(float x, float s)
{
    return x > 0.0f ? hfr_exp2_clamped(s * hfr_log2_positive(x)) : 0.0f;
}

#endif
