/* cfc.h - SAE J211-1 channel frequency class (CFC) filter.
 *
 * The J211-1 two-pole Butterworth-type section (REFERENCE.md section 1):
 *   wd = 2*pi*CFC*2.0775 (SAE) or 2*pi*(CFC/0.6)*1.25 (ISO 6487 variant)
 *   wa = tan(wd*T/2), D = 1 + sqrt(2)*wa + wa^2
 *   a0 = wa^2/D, a1 = 2*a0, a2 = a0, b1 = -2*(wa^2 - 1)/D,
 *   b2 = (-1 + sqrt(2)*wa - wa^2)/D
 *   y[t] = a0 x[t] + a1 x[t-1] + a2 x[t-2] + b1 y[t-1] + b2 y[t-2]
 * The standard (phaseless) filter runs the section forward then backward
 * (host_sim/j211.h). A real-time logger cannot run backward: cfc_t cascades
 * the section twice causally, which has the same magnitude |H|^2 and a phase
 * lag (cfc_delay_s gives the group delay at low frequency).
 *
 * Coefficients are designed in double with the core's own tan, so the float
 * host build and the target get bit-identical coefficients.
 */
#ifndef CFC_H
#define CFC_H

#include "cs_real.h"

enum { CFC_SAE = 0, CFC_ISO6487 = 1 };

typedef struct {
    cs_real a0, a1, a2, b1, b2;
} cfc_coef_t;

/* One section's memory (direct form I). */
typedef struct {
    cs_real x1, x2, y1, y2;
} cfc_biquad_t;

/* The causal real-time filter: the section applied twice in cascade, each
 * in transposed direct form II (two states per section, three
 * multiplications: the fewest operations per tick; in float its roundoff is
 * as small as direct form I's for these pole radii, see tests/test_cfc_f32). */
typedef struct {
    cfc_coef_t c;
    cs_real s1, s2;   /* first section */
    cs_real t1, t2;   /* second section */
} cfc_t;

/* Design class cfc (60, 180, 600, 1000) at fs_hz. Returns 0, or -1 when the
 * class is unknown or fs_hz < 10 * cfc (c untouched). */
int cfc_design(cfc_coef_t *c, int cfc, double fs_hz, int variant);

/* One step of a single section. */
cs_real cfc_biquad_step(cfc_biquad_t *s, const cfc_coef_t *c, cs_real x);

/* Start the causal cascade at rest on level x0 (no start-up transient). */
void cfc_init(cfc_t *f, const cfc_coef_t *c, cs_real x0);

/* Filter one sample. x must be finite: a NaN or inf would stay in the
 * recursion until the next cfc_init, so faulty samples are substituted
 * before the filter, once, where they are flagged (firmware/logger.c
 * take_sample repeats the last good sample). Inline: it is the hottest code
 * of the logger (once per axis per tick). Uses a1 = 2 a0 = 2 a2, true of
 * every J211 section. */
static inline cs_real cfc_step_k(cfc_t *f, cs_real a0, cs_real b1, cs_real b2, cs_real x);
static inline cs_real cfc_step(cfc_t *f, cs_real x)
{
    return cfc_step_k(f, f->c.a0, f->c.b1, f->c.b2, x);
}

/* cfc_step with f's coefficients a0, b1, b2 passed in: a caller running
 * several channels of one design (the logger's axes) loads them once and
 * keeps them in registers. */
static inline cs_real cfc_step_k(cfc_t *f, cs_real a0, cs_real b1, cs_real b2, cs_real x)
{
    cs_real ax = a0 * x;
    cs_real w = ax + f->s1;
    f->s1 = (ax + ax) + b1 * w + f->s2;
    f->s2 = ax + b2 * w;
    cs_real aw = a0 * w;
    cs_real y = aw + f->t1;
    f->t1 = (aw + aw) + b1 * y + f->t2;
    f->t2 = aw + b2 * y;
    return y;
}

/* Low-frequency group delay of the causal cascade, in seconds. */
double cfc_delay_s(const cfc_coef_t *c, double fs_hz);

#endif
