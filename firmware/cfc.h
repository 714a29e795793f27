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

/* The causal real-time filter: the section applied twice in cascade. */
typedef struct {
    cfc_coef_t c;
    cfc_biquad_t s[2];
} cfc_t;

/* Design class cfc (60, 180, 600, 1000) at fs_hz. Returns 0, or -1 when the
 * class is unknown or fs_hz < 10 * cfc (c untouched). */
int cfc_design(cfc_coef_t *c, int cfc, double fs_hz, int variant);

/* One step of a single section. */
cs_real cfc_biquad_step(cfc_biquad_t *s, const cfc_coef_t *c, cs_real x);

/* Start the causal cascade at rest on level x0 (no start-up transient). */
void cfc_init(cfc_t *f, const cfc_coef_t *c, cs_real x0);

/* Filter one sample. */
cs_real cfc_step(cfc_t *f, cs_real x);

/* Low-frequency group delay of the causal cascade, in seconds. */
double cfc_delay_s(const cfc_coef_t *c, double fs_hz);

#endif
