/* cs_math.c - tan without libm (see cs_math.h). */
#include "cs_math.h"

/* pi/2 split so that k * PIO2_HI is exact for the k we meet (Cody-Waite). */
#define PIO2_HI 1.57079632673412561417e+00
#define PIO2_LO 6.07710050650619224932e-11

double cs_tan(double x)
{
    double kf = x * (2.0 / CS_PI);
    long k = (long)(kf + (kf >= 0.0 ? 0.5 : -0.5));
    double r = (x - (double)k * PIO2_HI) - (double)k * PIO2_LO;   /* |r| <= pi/4 */
    double r2 = r * r;
    /* Taylor series; at |r| = pi/4 the 14th terms are below 1e-30. */
    double s = r, c = 1.0, ts = r, tc = 1.0;
    for (int i = 1; i <= 14; i++) {
        ts *= -r2 / (double)((2 * i) * (2 * i + 1));
        tc *= -r2 / (double)((2 * i - 1) * (2 * i));
        s += ts;
        c += tc;
    }
    return (k & 1) ? -c / s : s / c;
}
