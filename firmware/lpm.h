/* lpm.h - fixed-step integrator for (piecewise) lumped-parameter crash models.
 *
 * A model is a set of point masses on one axis joined by force elements.
 * Axis: x positive in the direction of travel, so a car driving into a barrier
 * starts with v = +v0 and crush is x > 0. Accelerations come out in m/s^2 on
 * the same axis: the frontal deceleration is negative (SAE J211).
 *
 * An element joins mass a (the one behind, moving into it) to mass b (in front;
 * LPM_GROUND = the rigid barrier, fixed at 0). Its deflection and rate are
 *     d = (x_a - x_b) - gap,   dd = v_a - v_b      (compression positive)
 * and its force f pushes a back and b forward:  acc_a -= f/m_a, acc_b += f/m_b.
 *
 * Laws (lpm_elem_t.law):
 *   LPM_PWL   f = k(d)*d + c(dd)*dd        thesis eq F.1-F.2, F.5/F.6: k and c
 *             piecewise linear through four knots (k1..k4 at 0,x1,x2,cm;
 *             c1..c4 at 0,v1,v2,v0). Knot values constant = linear Kelvin (2.24).
 *   LPM_POLY  f = k1*d + k3*d^3 + c1*dd + c3*dd^3   cubic model, eq 2.25
 *             (k.val[0]=k1, k.val[1]=k3, c.val[0]=c1, c.val[1]=c3).
 * Options (flags):
 *   LPM_COMPRESSIVE  contact can only push: f = 0 while d <= 0 (gap open,
 *                    separated) and f = max(f, 0) otherwise (eq F.1 contact).
 *   LPM_EXTRAPOLATE  beyond the outer knots k and c continue linearly (F.6,
 *                    prediction) and are clamped at zero; without it they hold
 *                    their end values (F.5, calibration range).
 * Extra physics on any element (0 = off):
 *   unload_ratio     elastic-plastic unloading: below the deepest deflection
 *                    dmax the spring force falls along a line of slope
 *                    unload_ratio * (secant loading stiffness at dmax), so it
 *                    reaches zero at the permanent set dmax*(1 - 1/ratio).
 *   friction_n       Coulomb force of this magnitude opposing dd (mu*m*g),
 *                    regularised over |dd| < LPM_FRICTION_V0.
 *
 * Integration: semi-implicit (symplectic) Euler,
 *     v[n+1] = v[n] + acc(x[n], v[n]) * h,   x[n+1] = x[n] + v[n+1] * h,
 * with h = dt / substeps. It is first-order in the staggering of x and v but
 * energy-stable (no spurious growth of an undamped oscillator) and handles the
 * kinks of contact, separation and hysteresis without special cases. History
 * (dmax) is updated once per sub-step, after the position update.
 *
 * No heap, no globals: the model is const data, the state is the caller's.
 */
#ifndef LPM_H
#define LPM_H

#include <stdint.h>
#include "cs_real.h"

#define LPM_MAX_MASS 4
#define LPM_MAX_ELEM 8
#define LPM_GROUND  (-1)
#define LPM_FRICTION_V0 ((cs_real)0.01) /* m/s */

enum { LPM_PWL = 0, LPM_POLY = 1 };
enum { LPM_COMPRESSIVE = 1u << 0, LPM_EXTRAPOLATE = 1u << 1 };

/* A piecewise-linear curve through four knots, at[] ascending. */
typedef struct {
    cs_real at[4];
    cs_real val[4];
} lpm_pwl_t;

typedef struct {
    int8_t a, b;           /* mass indices; b may be LPM_GROUND */
    uint8_t law, flags;
    cs_real gap;           /* m, deflection at which the element engages */
    lpm_pwl_t k;           /* N/m over deflection d (m) */
    lpm_pwl_t c;           /* Ns/m over rate dd (m/s) */
    cs_real unload_ratio;  /* 0 = elastic; > 1 = elastic-plastic unloading */
    cs_real friction_n;    /* N, 0 = none */
} lpm_elem_t;

typedef struct {
    uint8_t n_mass, n_elem;
    cs_real mass_kg[LPM_MAX_MASS];
    lpm_elem_t elem[LPM_MAX_ELEM];
} lpm_model_t;

typedef struct {
    cs_real t;                      /* s since the start */
    cs_real x[LPM_MAX_MASS];        /* m */
    cs_real v[LPM_MAX_MASS];        /* m/s */
    cs_real acc[LPM_MAX_MASS];      /* m/s^2, at (t, x, v) */
    cs_real force[LPM_MAX_ELEM];    /* N, element forces at (t, x, v) */
    cs_real dmax[LPM_MAX_ELEM];     /* m, deepest deflection so far */
    cs_real load_n[LPM_MAX_MASS];   /* N, a known external force on each mass
                                       (lpm_set_load; 0 from lpm_init) */
} lpm_state_t;

/* Value of a curve at u; extrapolate: continue the end segments linearly and
 * clamp at zero, else hold the end values. */
cs_real lpm_pwl_eval(const lpm_pwl_t *p, cs_real u, int extrapolate);

/* A curve with one constant value (a linear spring or dashpot). */
void lpm_pwl_const(lpm_pwl_t *p, cs_real value);

/* Force of element e at deflection d, rate dd, with deepest deflection dmax. */
cs_real lpm_elem_force(const lpm_elem_t *e, cs_real d, cs_real dd, cs_real dmax);

/* Start: all masses at x = 0 with velocities v0_ms[i] (m/s); t = 0. */
void lpm_init(lpm_state_t *s, const lpm_model_t *m, const cs_real *v0_ms);

/* Recompute force[] and acc[] from the current t, x, v, dmax (call after
 * setting a state by hand, e.g. from measured crush and velocity). */
void lpm_eval(lpm_state_t *s, const lpm_model_t *m);

/* Set the external force on mass i to force_n (N, + forward) and update
 * acc[] to it; it holds through the following steps until set again (a
 * measured load, e.g. an occupant's belt force on the body, sample by
 * sample). */
void lpm_set_load(lpm_state_t *s, const lpm_model_t *m, int i, cs_real force_n);

/* Advance by dt in `substeps` equal sub-steps (>= 1). */
void lpm_step(lpm_state_t *s, const lpm_model_t *m, cs_real dt, int substeps);

#endif
