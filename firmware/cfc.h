/* cfc.h - SAE J211-1 channel frequency class (CFC) filter.
 *
 * The J211-1 two-pole Butterworth-type section (firmware/REFERENCE.md §2):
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
#include "cs_config.h"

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
 * as small as direct form I's for these pole radii, see tests/firmware/test_cfc_f32). */
typedef struct {
    cfc_coef_t c;
    cs_real z[4];     /* s1, s2 of the first section, t1, t2 of the second */
} cfc_t;

/* CS_AXES channels of one design (a logger's axes): the coefficients once,
 * the states side by side, so that on the M4F all twelve move with one
 * VLDM and one VSTM. */
typedef struct {
    cfc_coef_t c;
    cs_real z[CS_AXES][4];
} cfc_bank_t;

/* Design class cfc (60, 180, 600, 1000) at fs_hz. Returns 0, or -1 when the
 * class is unknown or fs_hz < 10 * cfc (c untouched). */
int cfc_design(cfc_coef_t *c, int cfc, double fs_hz, int variant);

/* One step of a single section. */
cs_real cfc_biquad_step(cfc_biquad_t *s, const cfc_coef_t *c, cs_real x);

/* Start the causal cascade at rest on level x0 (no start-up transient). */
void cfc_init(cfc_t *f, const cfc_coef_t *c, cs_real x0);

static inline cs_real cfc_cascade(cs_real a0, cs_real b1, cs_real b2, cs_real x, cs_real z[4]);

/* Filter one sample. x must be finite: a NaN or inf would stay in the
 * recursion until the next cfc_init, so faulty samples are substituted
 * before the filter, once, where they are flagged (firmware/logger.c
 * faulty() holds the last good sample). Inline: it is the hottest code of
 * the logger (once per axis per tick). Uses a1 = 2 a0 = 2 a2, true of every
 * J211 section. */
static inline cs_real cfc_step(cfc_t *f, cs_real x)
{
    return cfc_cascade(f->c.a0, f->c.b1, f->c.b2, x, f->z);
}

/* Start a bank at rest on level x0, every channel (as cfc_init). */
void cfc_bank_init(cfc_bank_t *b, const cfc_coef_t *c, cs_real x0);

/* Channel ch of a bank at rest on level x0 (the others unchanged). */
void cfc_bank_start(cfc_bank_t *b, int ch, cs_real x0);

/* Filter one sample of channels 0 .. n-1 (n = 1 or CS_AXES): x in, y out.
 * The same arithmetic as cfc_step, channel by channel. */
static inline void cfc_bank_step(cfc_bank_t *b, int n, const cs_real *x, cs_real *y);

/* The cascade on coefficients a0, b1, b2 and states z (the only copy of the
 * arithmetic; a caller with several channels passes the coefficients in
 * registers). */
static inline cs_real cfc_cascade(cs_real a0, cs_real b1, cs_real b2, cs_real x, cs_real z[4])
{
    cs_real ax = a0 * x;
    cs_real w = ax + z[0];
    z[0] = (ax + ax) + b1 * w + z[1];
    z[1] = ax + b2 * w;
    cs_real aw = a0 * w;
    cs_real y = aw + z[2];
    z[2] = (aw + aw) + b1 * y + z[3];
    z[3] = aw + b2 * y;
    return y;
}

static inline void cfc_bank_step(cfc_bank_t *b, int n, const cs_real *x, cs_real *y)
{
#if defined(__ARM_FP) && !defined(CS_REAL_DOUBLE) && CS_AXES == 3
    _Static_assert(sizeof(cfc_coef_t) == 5 * sizeof(float) && __builtin_offsetof(cfc_bank_t, z) == sizeof(cfc_coef_t),
                   "the coefficients sit just before the states: one VLDM takes both");
    /* The coefficients (a0 a1 a2 b1 b2 in s11-s15) and the states (s16 on)
     * by one VLDM, the states back by one VSTM (the compiler would load and
     * store them one by one). */
    register float c0 __asm__("s11"), c3 __asm__("s14"), c4 __asm__("s15");
    if (n == 3) {
        register float r0 __asm__("s16"), r1 __asm__("s17"), r2 __asm__("s18"), r3 __asm__("s19"),
            r4 __asm__("s20"), r5 __asm__("s21"), r6 __asm__("s22"), r7 __asm__("s23"),
            r8 __asm__("s24"), r9 __asm__("s25"), r10 __asm__("s26"), r11 __asm__("s27");
        __asm__("vldmia %15, {s11-s27}"
                : "=t"(c0), "=t"(c3), "=t"(c4), "=t"(r0), "=t"(r1), "=t"(r2), "=t"(r3), "=t"(r4), "=t"(r5),
                  "=t"(r6), "=t"(r7), "=t"(r8), "=t"(r9), "=t"(r10), "=t"(r11)
                : "r"(&b->c), "m"(*b)
                : "s12", "s13");
        const cs_real a0 = c0, b1 = c3, b2 = c4;
        float z[12] = {r0, r1, r2, r3, r4, r5, r6, r7, r8, r9, r10, r11};
        y[0] = cfc_cascade(a0, b1, b2, x[0], z);
        y[1] = cfc_cascade(a0, b1, b2, x[1], z + 4);
        y[2] = cfc_cascade(a0, b1, b2, x[2], z + 8);
        register float o0 __asm__("s16") = z[0], o1 __asm__("s17") = z[1], o2 __asm__("s18") = z[2],
            o3 __asm__("s19") = z[3], o4 __asm__("s20") = z[4], o5 __asm__("s21") = z[5],
            o6 __asm__("s22") = z[6], o7 __asm__("s23") = z[7], o8 __asm__("s24") = z[8],
            o9 __asm__("s25") = z[9], o10 __asm__("s26") = z[10], o11 __asm__("s27") = z[11];
        __asm__("vstmia %13, {s16-s27}"
                : "=m"(b->z)
                : "t"(o0), "t"(o1), "t"(o2), "t"(o3), "t"(o4), "t"(o5),
                  "t"(o6), "t"(o7), "t"(o8), "t"(o9), "t"(o10), "t"(o11), "r"(&b->z[0][0]));
        return;
    }
    if (n == 1) {
        register float r0 __asm__("s16"), r1 __asm__("s17"), r2 __asm__("s18"), r3 __asm__("s19");
        __asm__("vldmia %7, {s11-s19}"
                : "=t"(c0), "=t"(c3), "=t"(c4), "=t"(r0), "=t"(r1), "=t"(r2), "=t"(r3)
                : "r"(&b->c), "m"(*b)
                : "s12", "s13");
        float z[4] = {r0, r1, r2, r3};
        y[0] = cfc_cascade(c0, c3, c4, x[0], z);
        register float o0 __asm__("s16") = z[0], o1 __asm__("s17") = z[1], o2 __asm__("s18") = z[2],
            o3 __asm__("s19") = z[3];
        __asm__("vstmia %5, {s16-s19}" : "=m"(b->z[0]) : "t"(o0), "t"(o1), "t"(o2), "t"(o3), "r"(&b->z[0][0]));
        return;
    }
#endif
    const cs_real a0 = b->c.a0, b1 = b->c.b1, b2 = b->c.b2;
    for (int i = 0; i < n; i++)
        y[i] = cfc_cascade(a0, b1, b2, x[i], b->z[i]);
}

/* The causal cascade's l1 gain, sum |h[k]| of its impulse response: no
 * output exceeds it times the largest input (to 1e-6 and the rounding of
 * cs_real: callers add a margin). */
double cfc_l1_gain(const cfc_coef_t *c);

/* Low-frequency group delay of the causal cascade, in seconds. */
double cfc_delay_s(const cfc_coef_t *c, double fs_hz);

#endif
