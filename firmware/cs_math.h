/* cs_math.h - the little mathematics the core needs, without libm.
 *
 * The core must give bit-identical results on the host float build and on
 * the Cortex-M4F, so it does not call a platform libm whose tan or sqrt may
 * round differently: cs_tan is ours (used only for coefficient design, in
 * double), and cs_sqrt maps to the correctly rounded IEEE square root
 * instruction (VSQRT.F32 on the M4F, SQRTSD/SQRTSS on x86).
 */
#ifndef CS_MATH_H
#define CS_MATH_H

#include "cs_real.h"

#define CS_PI 3.14159265358979323846
#define CS_SQRT2 1.41421356237309504880

/* tan(x) in double for |x| < 1e9, within a few ulp. */
double cs_tan(double x);

/* Correctly rounded square root of x >= 0 (0 for x <= 0 or NaN). */
static inline cs_real cs_sqrt(cs_real x)
{
    if (!(x > (cs_real)0))
        return (cs_real)0;
#if defined(__ARM_FP) && !defined(CS_REAL_DOUBLE)
    {
        float r;
        __asm__("vsqrt.f32 %0, %1" : "=t"(r) : "t"(x));
        return r;
    }
#elif defined(CS_REAL_DOUBLE)
    return __builtin_sqrt(x);
#else
    return __builtin_sqrtf(x);
#endif
}

/* |x| (a bit operation, no libm). */
static inline cs_real cs_fabs(cs_real x)
{
#ifdef CS_REAL_DOUBLE
    return __builtin_fabs(x);
#else
    return __builtin_fabsf(x);
#endif
}

/* Is x a finite number? (x - x is NaN for NaN and +-inf.) */
static inline int cs_finite(cs_real x)
{
    return x - x == (cs_real)0;
}

#endif
