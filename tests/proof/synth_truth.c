/* synth_truth.c - the generator's own physics: force laws and an RK4
 * integrator at 5 us. Independent of firmware/lpm.c by construction (no
 * shared code, a fourth-order method against the core's first-order one).
 *
 * The crush law (synth.h: law, rebound, extrapolate, sticky):
 *   spring    pwl: k(d) d with k piecewise linear through four knots (F.5a);
 *             beyond the last knot held, or (extrapolate) continued along
 *             the end segment and clamped at zero. measured: SYN_SHAPE,
 *             a cubic fitted to a measured force-crush curve (a smooth
 *             stiffness), times a smooth perturbation 1 + a sin(...),
 *             scaled to shape_d and shape_f; beyond shape_d its stiffness
 *             F/d is held, or (extrapolate) it continues along its end
 *             tangent.
 *   damping   c(u) dd with c piecewise linear through four rate knots over
 *             0..v0; u = dd (SYN_REB_HOLD: negative rates take c(0), or
 *             with extrapolate the first segment continued, clamped at
 *             zero) or u = |dd| (SYN_REB_SPEED).
 *   contact   compressive: no force at d <= 0, and never a pull; sticky:
 *             once the force has fallen to zero after loading, the
 *             contact stays open for the rest of the record.
 * Structures (x positive in the direction of travel, barrier face at 0):
 *   base          one mass, the crush law into the rigid barrier.
 *   hysteresis    below the deepest crush dmax the spring force falls along
 *                 slope ratio*F(dmax)/dmax, reaching zero at dmax*(1 - 1/ratio)
 *                 (measured law: the loading curve blended towards that line
 *                 with weight hyst_w, the effect's magnitude).
 *   secondary     body (m - me) carries the crush law; the engine (me) rides
 *                 on mounts (k = me*(2 pi f)^2, 10% damping) and strikes the
 *                 barrier once the body has crushed gap_m (stiffness aux,
 *                 20% damping); when the body has moved SYN_TRAVEL_M into the
 *                 engine, the firewall pushes it directly (SYN_FIREWALL_K).
 *   offset        the sensor reads offset_g more from impact onward.
 *   barrier       the crush law acts between car and a barrier mass mb on a
 *                 support spring mb*(2 pi f)^2 (10% damping).
 *   compartment   front mass (m - mc) carries the crush law; the compartment
 *                 mc is joined by a spring of natural frequency f (reduced
 *                 mass, 10% damping); the sensor is on the compartment.
 *   friction      mu*m*g opposing the car's motion from impact onward.
 *   occupant      (base or friction-free body of the test mass less the
 *                 occupant) the occupant, mass 2, on a belt k = mo (2 pi f)^2,
 *                 c = 2 zeta sqrt(k mo), tension only, engaging once the
 *                 occupant has moved slack_m forward relative to the body.
 */
#include <math.h>
#include <string.h>
#include "synth.h"

#define G0 9.80665
#ifndef H_S
#define H_S 5e-6   /* s: 4x finer than the core's 20 us sub-step; the records at 1 us differ by at most one 16-bit step */
#endif
#define SYN_TRAVEL_M 0.04
#define SYN_FIREWALL_K 3e6
#define SYN_FRICTION_V 0.01

/* The measured shape: force against crush, S(u) = a1 u + a2 u^2 + a3 u^3 in
 * units of the crush and force scales: the least-squares cubic through the
 * origin to NHTSA test 10146's left rear seat crossmember (curve 93, CFC
 * 60): F = -m a over its peak against the crush integrated from 57.09 km/h
 * over its maximum, loading phase (rms misfit 0.12 of the peak: the engine's
 * and the ringing's bumps left out). Its stiffness S(u)/u = a1 + a2 u + a3 u^2
 * falls from 1.96 to 0.60 at u = 0.68 and rises to 0.91 at u = 1: smooth,
 * and S rises throughout. */
static const double SYN_SHAPE[3] = {1.9597, -4.0052, 2.9511};

/* A curve through four knots at u: linear between them; outside, held at
 * the end values, or (extrap) continued along the end segment, clamped at 0. */
static double knots(const double *at, const double *val, double u, int extrap)
{
    int seg = 2;
    if (u < at[1]) seg = 0;
    else if (u < at[2]) seg = 1;
    if (!extrap && u <= at[0]) return val[0];
    if (!extrap && u >= at[3]) return val[3];
    double y = val[seg] + (val[seg + 1] - val[seg]) * (u - at[seg]) / (at[seg + 1] - at[seg]);
    return y > 0 ? y : 0;
}

static double shape_at(double u) { return u * (SYN_SHAPE[0] + u * (SYN_SHAPE[1] + u * SYN_SHAPE[2])); }
static double shape_slope(double u) { return SYN_SHAPE[0] + u * (2 * SYN_SHAPE[1] + u * 3 * SYN_SHAPE[2]); }

double syn_shape_integral(double u)
{
    return u * u * (SYN_SHAPE[0] / 2 + u * (SYN_SHAPE[1] / 3 + u * SYN_SHAPE[2] / 4));
}

/* The measured law's spring force at crush d >= 0: the shape times a
 * smooth perturbation; beyond shape_d its stiffness F/d is held, or
 * (extrapolate) it continues along its end tangent. */
static double measured(const syn_truth_t *t, double d)
{
    double u = d / t->shape_d, w = 1 + t->wig_amp * sin(2 * M_PI * t->wig_cycles * fmin(u, 1) + t->wig_phase);
    if (u <= 1) return t->shape_f * shape_at(u) * w;
    double f1 = t->shape_f * shape_at(1) * w;
    if (!t->extrapolate) return f1 * u;
    return f1 + t->shape_f * shape_slope(1) * w * (u - 1);
}

/* Spring part of the crush law at crush d > 0. */
static double spring(const syn_truth_t *t, double d)
{
    if (t->law == SYN_LAW_MEASURED) return measured(t, d);
    return knots(t->kx, t->kval, d, t->extrapolate) * d;
}

/* Damping coefficient at rate dd (synth.h: rebound conventions). */
static double damping(const syn_truth_t *t, double dd)
{
    return knots(t->cx, t->cval, t->rebound == SYN_REB_SPEED ? fabs(dd) : dd, t->extrapolate);
}

/* Crush force of the vehicle's front at crush d, rate dd, history dmax,
 * before the contact's one-sidedness (may be negative). */
static double crush_law(const syn_truth_t *t, int hyst, double d, double dd, double dmax)
{
    double fs = spring(t, d);
    if (hyst && d < dmax) {
        /* the measured law's curve is not straight near dmax, so the line
         * alone is never a small effect there: it unloads along the blend
         * of the loading curve and the line (weight hyst_w) */
        double kd = spring(t, dmax) / dmax, line = kd * dmax - t->p[0] * kd * (dmax - d);
        if (line < 0) line = 0;
        fs = t->law == SYN_LAW_MEASURED ? fs + t->hyst_w * (line - fs) : line;
    }
    return fs + damping(t, dd) * dd;
}

/* The contact's force: no force while open (d <= 0, or latched open), never a pull. */
static double crush_force(const syn_truth_t *t, int hyst, double d, double dd, double dmax, int open)
{
    if (d <= 0 || open) return 0;
    double f = crush_law(t, hyst, d, dd, dmax);
    return f > 0 ? f : 0;
}

typedef struct { double x[3], v[3]; } st_t;
/* The contact's history: deepest crush, engaged (it has pushed), open
 * (sticky: it let go and stays so). */
typedef struct { double dmax; int engaged, open; } hist_t;

/* Index of the mass carrying the sensor, and the crush deflection and rate. */
static int sensor_of(int e) { return e == SYN_COMPARTMENT ? 1 : 0; }
static double crush_of(int e, const st_t *s) { return e == SYN_BARRIER ? s->x[0] - s->x[1] : s->x[0]; }
static double crush_rate(int e, const st_t *s) { return e == SYN_BARRIER ? s->v[0] - s->v[1] : s->v[0]; }

static void deriv(const syn_truth_t *t, int on, const st_t *s, const hist_t *h, double *a)
{
    double m = t->mass_kg, dmax = h->dmax;
    int e = on ? t->effect : SYN_NONE;
    double f = crush_force(t, e == SYN_HYSTERESIS, crush_of(e, s), crush_rate(e, s), dmax, h->open);
    a[0] = a[1] = a[2] = 0;
    switch (e) {
    case SYN_SECONDARY: {
        double me = t->p[1], mb = m - me;
        double km = me * pow(2 * M_PI * t->p[2], 2), cm = 2 * 0.1 * sqrt(km * me);
        double fm = km * (s->x[0] - s->x[1]) + cm * (s->v[0] - s->v[1]);
        double dfw = s->x[0] - s->x[1] - SYN_TRAVEL_M, ffw = 0;
        if (dfw > 0) ffw = SYN_FIREWALL_K * dfw;
        double de = s->x[1] - t->p[0], fe = 0;
        if (de > 0) {
            fe = t->aux * de + 2 * 0.2 * sqrt(t->aux * me) * s->v[1];
            if (fe < 0) fe = 0;
        }
        a[0] = (-f - fm - ffw) / mb;
        a[1] = (fm + ffw - fe) / me;
        break;
    }
    case SYN_BARRIER: {
        double mb = t->p[0], kb = mb * pow(2 * M_PI * t->p[1], 2), cb = 2 * 0.1 * sqrt(kb * mb);
        a[0] = -f / m;
        a[1] = (f - kb * s->x[1] - cb * s->v[1]) / mb;
        break;
    }
    case SYN_COMPARTMENT: {
        double mc = t->p[0], m1 = m - mc, mu = m1 * mc / m;
        double k2 = mu * pow(2 * M_PI * t->p[1], 2), c2 = 2 * 0.1 * sqrt(k2 * mu);
        double fl = k2 * (s->x[1] - s->x[0]) + c2 * (s->v[1] - s->v[0]);
        a[0] = (-f + fl) / m1;
        a[1] = -fl / mc;
        break;
    }
    default: {
        if (t->occupant) {
            double mo = t->occ_kg, k = mo * pow(2 * M_PI * t->occ_hz, 2), c = 2 * t->occ_zeta * sqrt(k * mo);
            double d = s->x[2] - s->x[0] - (e == SYN_SLACK ? t->p[0] : 0), fb = 0;
            if (d > 0) {
                fb = k * d + c * (s->v[2] - s->v[0]);
                if (fb < 0) fb = 0;
            }
            a[0] = (-f + fb) / (m - mo);
            a[2] = -fb / mo;
            break;
        }
        a[0] = -f / m;
        if (e == SYN_FRICTION) {
            double r = s->v[0] / SYN_FRICTION_V;
            if (r > 1) r = 1;
            if (r < -1) r = -1;
            a[0] -= t->p[0] * G0 * r;
        }
    }
    }
}

static void rk4(const syn_truth_t *t, int on, st_t *s, const hist_t *h)
{
    st_t k1, k2, k3, k4, tmp;
    double a[3];
    deriv(t, on, s, h, a);
    for (int i = 0; i < 3; i++) { k1.x[i] = s->v[i]; k1.v[i] = a[i]; }
    for (int i = 0; i < 3; i++) { tmp.x[i] = s->x[i] + 0.5 * H_S * k1.x[i]; tmp.v[i] = s->v[i] + 0.5 * H_S * k1.v[i]; }
    deriv(t, on, &tmp, h, a);
    for (int i = 0; i < 3; i++) { k2.x[i] = tmp.v[i]; k2.v[i] = a[i]; }
    for (int i = 0; i < 3; i++) { tmp.x[i] = s->x[i] + 0.5 * H_S * k2.x[i]; tmp.v[i] = s->v[i] + 0.5 * H_S * k2.v[i]; }
    deriv(t, on, &tmp, h, a);
    for (int i = 0; i < 3; i++) { k3.x[i] = tmp.v[i]; k3.v[i] = a[i]; }
    for (int i = 0; i < 3; i++) { tmp.x[i] = s->x[i] + H_S * k3.x[i]; tmp.v[i] = s->v[i] + H_S * k3.v[i]; }
    deriv(t, on, &tmp, h, a);
    for (int i = 0; i < 3; i++) { k4.x[i] = tmp.v[i]; k4.v[i] = a[i]; }
    for (int i = 0; i < 3; i++) {
        s->x[i] += H_S / 6 * (k1.x[i] + 2 * k2.x[i] + 2 * k3.x[i] + k4.x[i]);
        s->v[i] += H_S / 6 * (k1.v[i] + 2 * k2.v[i] + 2 * k3.v[i] + k4.v[i]);
    }
}

double syn_truth_run(const syn_truth_t *t, int effect_off, double fs_hz, size_t n, double *acc,
                     double *dmax_m)
{
    return syn_truth_run2(t, effect_off, fs_hz, n, acc, NULL, dmax_m);
}

double syn_truth_run2(const syn_truth_t *t, int effect_off, double fs_hz, size_t n, double *acc, double *occ,
                      double *dmax_m)
{
    int on = !effect_off, e = on ? t->effect : SYN_NONE;
    st_t s;
    memset(&s, 0, sizeof s);
    s.v[0] = t->v0_ms;
    if (e == SYN_SECONDARY || e == SYN_COMPARTMENT) s.v[1] = t->v0_ms;
    if (t->occupant) s.v[2] = t->v0_ms;
    hist_t h = {0, 0, 0};
    double tmax = 0, a[3];
    long per = lround(1.0 / (fs_hz * H_S));
    for (size_t i = 0; i < n; i++) {
        deriv(t, on, &s, &h, a);
        acc[i] = a[sensor_of(e)] + (e == SYN_OFFSET ? t->p[0] * G0 : 0);
        if (occ) occ[i] = a[2];
        for (long j = 0; j < per; j++) {
            rk4(t, on, &s, &h);
            double d = crush_of(e, &s);
            if (d > h.dmax) { h.dmax = d; tmax = (double)i / fs_hz + (double)(j + 1) * H_S; }
            if (t->sticky && !h.open) { /* the contact lets go once, for good */
                double f = d > 0 ? crush_law(t, e == SYN_HYSTERESIS, d, crush_rate(e, &s), h.dmax) : 0;
                if (f > 0) h.engaged = 1;
                else if (h.engaged) h.open = 1;
            }
        }
    }
    if (dmax_m) *dmax_m = h.dmax;
    return tmax;
}
