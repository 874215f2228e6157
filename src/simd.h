/* foilcat: four doubles at a time, for the kernels of the hull integration
 * (hydrokernel.c).
 *
 * GCC and clang vector extensions: element-wise IEEE arithmetic, lowered
 * to two SSE2 registers per vector in the x86-64 baseline build and to one
 * AVX2 register in the AVX2 build. Every operation rounds as the scalar one
 * does and neither build fuses a multiply and an add (-ffp-contract=off),
 * so both builds give the same bits on every machine. Only static inline
 * functions take these types, never an exported one (-Wno-psabi).
 *
 * sin, cos and exp are computed here rather than by the C library, four at
 * a time: Cody-Waite reduction and the Taylor series, within about two
 * ulps (docs/performance.md; sin and cos below FC_TRIG_MAX, the C
 * library's above); the same on every platform, where the C library's differ (and
 * glibc's pick FMA code by processor). Their speed is bound by the chains
 * of dependent operations, so the series are summed by Estrin's scheme and
 * the callers interleave independent vectors. */
#ifndef FC_SIMD_H
#define FC_SIMD_H

#include <math.h>
#include <string.h>
#if defined(__AVX__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

typedef double fc_v4 __attribute__((vector_size(32)));
typedef long long fc_v4i __attribute__((vector_size(32))); /* lane masks: -1 true, 0 false */
typedef unsigned long long fc_v4u __attribute__((vector_size(32))); /* bit arithmetic */

static inline fc_v4 fc_ld(const double *p)
{
    fc_v4 v;
    memcpy(&v, p, sizeof v);
    return v;
}

static inline void fc_st(double *p, fc_v4 v)
{
    memcpy(p, &v, sizeof v);
}

static inline fc_v4 fc_set1(double x)
{
    return (fc_v4){x, x, x, x};
}

/* Comparisons, lane by lane: all ones where true. GCC compiles a
 * comparison of 4-double vectors into scalar code and branches when the
 * processor has no 4-double registers, so the baseline build compares the
 * two halves, each one SSE2 instruction. */
typedef double fc_v2 __attribute__((vector_size(16)));
#if defined(__AVX__) || !defined(__SSE2__)
#define FC_CMP(name, op)                                                                      \
    static inline fc_v4i name(fc_v4 a, fc_v4 b)                                              \
    {                                                                                         \
        return a op b;                                                                        \
    }
#else
#define FC_CMP(name, op)                                                                      \
    static inline fc_v4i name(fc_v4 a, fc_v4 b)                                              \
    {                                                                                         \
        const fc_v2 a0 = __builtin_shufflevector(a, a, 0, 1), a1 = __builtin_shufflevector(a, a, 2, 3); \
        const fc_v2 b0 = __builtin_shufflevector(b, b, 0, 1), b1 = __builtin_shufflevector(b, b, 2, 3); \
        const fc_v2 r0 = (fc_v2)(a0 op b0), r1 = (fc_v2)(a1 op b1);                           \
        return (fc_v4i)__builtin_shufflevector(r0, r1, 0, 1, 2, 3);                          \
    }
#endif
FC_CMP(fc_lt, <)
FC_CMP(fc_le, <=)
FC_CMP(fc_eq, ==)
#undef FC_CMP

/* the sign bit of each lane */
#define FC_SIGN ((fc_v4i){-0x7fffffffffffffffLL - 1, -0x7fffffffffffffffLL - 1, -0x7fffffffffffffffLL - 1, \
                          -0x7fffffffffffffffLL - 1})

/* m ? a : b, lane by lane (m all ones or all zeros in each lane: the
 * blend of AVX, which reads the sign bit, and the bitwise form agree) */
static inline fc_v4 fc_sel(fc_v4i m, fc_v4 a, fc_v4 b)
{
#ifdef __AVX__
    return (fc_v4)_mm256_blendv_pd((__m256d)b, (__m256d)a, (__m256d)m);
#else
    return (fc_v4)((m & (fc_v4i)a) | (~m & (fc_v4i)b));
#endif
}

/* m ? a : 0 */
static inline fc_v4 fc_and(fc_v4i m, fc_v4 a)
{
    return (fc_v4)(m & (fc_v4i)a);
}

/* p[ix[0]], ..., p[ix[3]] (four loads: AVX2's gather instruction was slower
 * here) */
static inline fc_v4 fc_gather(const double *p, const int *ix)
{
    return (fc_v4){p[ix[0]], p[ix[1]], p[ix[2]], p[ix[3]]};
}

/* the sign bits of the lanes of a mask, one bit per lane */
static inline int fc_bits(fc_v4i m)
{
#if defined(__AVX__)
    return _mm256_movemask_pd((__m256d)m);
#elif defined(__SSE2__)
    const __m128d lo = {((fc_v4)m)[0], ((fc_v4)m)[1]}, hi = {((fc_v4)m)[2], ((fc_v4)m)[3]};
    return _mm_movemask_pd(lo) | _mm_movemask_pd(hi) << 2;
#else
    return (m[0] < 0) | (m[1] < 0) << 1 | (m[2] < 0) << 2 | (m[3] < 0) << 3;
#endif
}

static inline int fc_any(fc_v4i m)
{
    return fc_bits(m) != 0;
}

static inline fc_v4 fc_abs(fc_v4 x)
{
    return (fc_v4)((fc_v4i)x & ~FC_SIGN);
}

/* -x where m, x elsewhere */
static inline fc_v4 fc_negate(fc_v4i m, fc_v4 x)
{
    return (fc_v4)((fc_v4i)x ^ (m & FC_SIGN));
}

static inline fc_v4 fc_min(fc_v4 a, fc_v4 b)
{
    return fc_sel(fc_lt(a, b), a, b);
}

static inline fc_v4 fc_max(fc_v4 a, fc_v4 b)
{
    return fc_sel(fc_lt(b, a), a, b);
}

/* the sum of the lanes, always in the same order */
static inline double fc_hsum(fc_v4 v)
{
    return (v[0] + v[1]) + (v[2] + v[3]);
}

/* 1.5 * 2^52: x + FC_ROUNDER - FC_ROUNDER is x rounded to an integer, and
 * the bits of x + FC_ROUNDER less those of FC_ROUNDER are that integer, for
 * |x| < 2^51 */
#define FC_ROUNDER 6755399441055744.0

/* |x| up to which the reduction of sin and cos is exact to the last bits:
 * the multiple j of pi/2 then has at most 20 bits */
#define FC_TRIG_MAX 1.6e6

/* sin and cos of x: x = j pi/2 + r with |r| <= pi/4 (pi/2 in three parts,
 * the first two of 33 bits so that j times them is exact), then the Taylor
 * series of sin r to r^17 and of cos r to r^18 (truncation below 3e-19),
 * summed by Estrin's scheme (pairs of terms, then pairs of pairs: a short
 * chain of dependent operations, which is what bounds the speed here).
 * Lanes with |x| >= FC_TRIG_MAX (or not finite) take the C library's. */
static inline __attribute__((always_inline)) void fc_sincos(fc_v4 x, fc_v4 *s, fc_v4 *c)
{
    const double P1 = 0x1.921fb544p+0, P2 = 0x1.0b4611a6p-34, P3 = 0x1.3198a2e037073p-69;
    const fc_v4 rounder = fc_set1(FC_ROUNDER);
    fc_v4 jr = x * fc_set1(0x1.45f306dc9c883p-1) + rounder; /* x 2 / pi */
    fc_v4 j = jr - rounder;
    fc_v4i q = (fc_v4i)((fc_v4u)jr - (fc_v4u)rounder);
    fc_v4 r = ((x - j * fc_set1(P1)) - j * fc_set1(P2)) - j * fc_set1(P3);
    fc_v4 z = r * r, z2 = z * z, z4 = z2 * z2;
    /* sin r = r + r z (b0 + b1 z + ... + b7 z^7), b_k = (-1)^(k+1) / (2k + 3)! */
    fc_v4 s01 = fc_set1(-1.0 / 6.0) + fc_set1(1.0 / 120.0) * z;
    fc_v4 s23 = fc_set1(-1.0 / 5040.0) + fc_set1(1.0 / 362880.0) * z;
    fc_v4 s45 = fc_set1(-1.0 / 39916800.0) + fc_set1(1.0 / 6227020800.0) * z;
    fc_v4 s67 = fc_set1(-1.0 / 1307674368000.0) + fc_set1(1.0 / 355687428096000.0) * z;
    fc_v4 ps = (s01 + z2 * s23) + z4 * (s45 + z2 * s67);
    fc_v4 sr = r + (r * z) * ps;
    /* cos r = 1 - z (c0 + c1 z + ... + c8 z^8), c_k = (-1)^k / (2k + 2)! */
    fc_v4 c01 = fc_set1(0.5) + fc_set1(-1.0 / 24.0) * z;
    fc_v4 c23 = fc_set1(1.0 / 720.0) + fc_set1(-1.0 / 40320.0) * z;
    fc_v4 c45 = fc_set1(1.0 / 3628800.0) + fc_set1(-1.0 / 479001600.0) * z;
    fc_v4 c67 = fc_set1(1.0 / 87178291200.0) + fc_set1(-1.0 / 20922789888000.0) * z;
    fc_v4 pc = ((c01 + z2 * c23) + z4 * (c45 + z2 * c67)) + (z4 * z4) * fc_set1(1.0 / 6402373705728000.0);
    fc_v4 cr = fc_set1(1.0) - z * pc;
    /* quadrant: j = 0 (s, c), 1 (c, -s), 2 (-s, -c), 3 (-c, s); masks from
     * the bits of j by shifts (x86-64's baseline has no 64-bit compares) */
    const fc_v4u one = {1, 1, 1, 1}, qu = (fc_v4u)q;
    fc_v4i swap = (fc_v4i)(-(qu & one));
    fc_v4 sv = fc_sel(swap, cr, sr), cv = fc_sel(swap, sr, cr);
    fc_v4i negS = (fc_v4i)(((qu >> 1) & one) << 63), negC = (fc_v4i)((((qu + one) >> 1) & one) << 63);
    *s = (fc_v4)((fc_v4i)sv ^ negS);
    *c = (fc_v4)((fc_v4i)cv ^ negC);
    fc_v4i big = ~fc_lt(fc_abs(x), fc_set1(FC_TRIG_MAX));
    if (fc_any(big))
        for (int i = 0; i < 4; i++)
            if (big[i]) (*s)[i] = sin(x[i]), (*c)[i] = cos(x[i]);
}

/* e^x: x = n ln 2 + r with |r| <= ln 2 / 2 (ln 2 in two parts, the first
 * of 32 bits), the Taylor series of e^r to r^13 (truncation below 5e-18)
 * by Estrin's scheme, times 2^n through the exponent bits. Below -708: 0;
 * above 708: inf. */
static inline __attribute__((always_inline)) fc_v4 fc_exp(fc_v4 x)
{
    const double L1 = 0x1.62e42feep-1, L2 = 0x1.a39ef35793c76p-33;
    const fc_v4 rounder = fc_set1(FC_ROUNDER), lim = fc_set1(708.0);
    fc_v4 xc = fc_min(fc_max(x, -lim), lim);
    fc_v4 nr = xc * fc_set1(0x1.71547652b82fep+0) + rounder; /* x / ln 2 */
    fc_v4 n = nr - rounder;
    fc_v4u ni = (fc_v4u)nr - (fc_v4u)rounder;
    fc_v4 r = (xc - n * fc_set1(L1)) - n * fc_set1(L2);
    fc_v4 r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
    fc_v4 p01 = fc_set1(1.0) + r, p23 = fc_set1(0.5) + fc_set1(1.0 / 6.0) * r;
    fc_v4 p45 = fc_set1(1.0 / 24.0) + fc_set1(1.0 / 120.0) * r;
    fc_v4 p67 = fc_set1(1.0 / 720.0) + fc_set1(1.0 / 5040.0) * r;
    fc_v4 p89 = fc_set1(1.0 / 40320.0) + fc_set1(1.0 / 362880.0) * r;
    fc_v4 p1011 = fc_set1(1.0 / 3628800.0) + fc_set1(1.0 / 39916800.0) * r;
    fc_v4 p1213 = fc_set1(1.0 / 479001600.0) + fc_set1(1.0 / 6227020800.0) * r;
    fc_v4 p = ((p01 + r2 * p23) + r4 * (p45 + r2 * p67)) + r8 * ((p89 + r2 * p1011) + r4 * p1213);
    fc_v4 e = (fc_v4)((fc_v4u)p + (ni << 52));
    e = fc_sel(fc_lt(x, -lim), fc_set1(0.0), e);
    e = fc_sel(fc_lt(lim, x), fc_set1(HUGE_VAL), e);
    return fc_sel(fc_eq(x, x), e, x); /* NaN stays NaN */
}

#endif
