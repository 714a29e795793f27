/* test_validate - the front load path's model and the validation of a
 * fitted model against channels it did not see (fit/validate.h,
 * fit/world.h), against momentum, a second computation of each figure and
 * the pwlpm the model reduces to. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "cs_real.h"
#include "fit/metrics.h"
#include "fit/validate.h"
#include "fit/world.h"
#include "lpm.h"
#include "models/model.h"

#define DT 1e-4
#define N 1500

/* A pwlpm of 1500 kg at 56 km/h (the thesis's calibration shape). */
static void pwlpm(model_t *m)
{
    static const double p[] = {1500, 56, 1.5e5, 4e5, 6e5, 1e6, 0.12, 0.30, 0.6, 9e4, 5e4, 3e4, 1.5e4, 4, 10, 56, -1};
    m->kind = model_kind("pwlpm");
    memcpy(m->p, p, sizeof p);
}

/* The front load path on that pwlpm: a quarter of the car ahead, striking
 * after 0.15 m and its block 0.1 m further. */
static void front(model_t *m, const model_t *base)
{
    m->kind = model_kind("front_load_path");
    memcpy(m->p, base->p, sizeof(double) * 17);
    static const double own[] = {0.25, 0.15, 3e5, 0.10, 5e6, 3e3, 5, 1e6, 1e3, 0.2, 3e6};
    memcpy(m->p + 17, own, sizeof own);
}

/* A channel to predict, its "measured" samples given. */
static void chan(val_chan_t *c, int kind, const char *mass, double *meas)
{
    memset(c, 0, sizeof *c);
    snprintf(c->name, sizeof c->name, "test");
    c->kind = kind;
    snprintf(c->mass, sizeof c->mass, "%s", mass);
    c->unit = kind == VAL_FORCE ? "kN" : "g";
    c->scale = 1;
    c->n = N;
    c->dt_s = DT;
    c->meas = meas;
}

/* The model's masses' velocities after N steps, straight from the integrator. */
static void end_state(const model_t *m, model_sys_t *sys, lpm_state_t *s)
{
    char err[128];
    CHECK(model_build(m, sys, err, sizeof err) == 0, "%s builds: %s", m->kind->name, err);
    cs_real v0[LPM_MAX_MASS];
    for (int i = 0; i < LPM_MAX_MASS; i++) v0[i] = (cs_real)sys->v0_ms[i];
    lpm_init(s, &sys->lpm, v0);
    for (int i = 1; i < N; i++) lpm_step(s, &sys->lpm, (cs_real)DT, 1);
}

static void barrier_force_is_momentum(void)
{
    model_t b, f;
    pwlpm(&b);
    front(&f, &b);
    double *zero = calloc(N, sizeof *zero), *pf = malloc(N * sizeof *pf), *pa = malloc(N * sizeof *pa),
           *pe = malloc(N * sizeof *pe);
    val_chan_t cf, ca, ce;
    val_fig_t fig;
    chan(&cf, VAL_FORCE, "", zero);
    chan(&ca, VAL_ACCEL, "", zero);
    chan(&ce, VAL_ACCEL, "engine", zero);
    CHECK(val_predict(&f, &cf, 1, pf, &fig) == 0, "front_load_path: barrier force predicted");
    CHECK(val_predict(&f, &ca, 1, pa, &fig) == 0, "front_load_path: compartment predicted");
    CHECK(val_predict(&f, &ce, 1, pe, &fig) == 0 && fig.own_mass, "front_load_path: the engine is its mass 1");
    /* the barrier's force on the car is the momentum both masses lose:
     * F = m_c a_c + m_f a_f at every sample (the filter is linear) */
    double mf = 0.25 * 1500, mc = 1500 - mf, worst = 0;
    for (int i = 0; i < N; i++) worst = fmax(worst, fabs(pf[i] - CS_G * (mc * pa[i] + mf * pe[i])));
    CHECK(worst < 1e-6 * 1e6, "barrier force = m_c a_c + m_f a_f: worst %.3g N", worst);
    /* and its impulse is the momentum lost, from the integrator's own
     * velocities (unfiltered: the filter keeps the area) */
    model_sys_t sys;
    lpm_state_t s;
    end_state(&f, &sys, &s);
    double imp = 0, lost = mc * (s.v[0] - sys.v0_ms[0]) + mf * (s.v[1] - sys.v0_ms[1]);
    for (int i = 1; i < N; i++) imp += 0.5 * (pf[i - 1] + pf[i]) * DT;
    CHECK(fabs(imp - lost) < 0.01 * fabs(lost), "impulse %.6g N s = momentum change %.6g N s", imp, lost);
    /* the base: one mass, F = m a */
    CHECK(val_predict(&b, &cf, 1, pf, &fig) == 0 && val_predict(&b, &ce, 1, pe, &fig) == 0, "pwlpm predicted");
    CHECK(!fig.own_mass, "pwlpm has no engine: its one body predicts it");
    worst = 0;
    for (int i = 0; i < N; i++) worst = fmax(worst, fabs(pf[i] - CS_G * 1500 * pe[i]));
    CHECK(worst < 1, "pwlpm: barrier force = m a, worst %.3g N", worst);
    free(zero); free(pf); free(pa); free(pe);
}

static void figures(void)
{
    model_t b;
    pwlpm(&b);
    double *meas = malloc(N * sizeof *meas), *pred = malloc(N * sizeof *pred);
    val_chan_t c;
    val_fig_t f;
    chan(&c, VAL_ACCEL, "", meas);
    for (int i = 0; i < N; i++) meas[i] = 0;
    CHECK(val_predict(&b, &c, 1, pred, &f) == 0, "predicted");
    /* measured = the model itself: no error, the same peak */
    memcpy(meas, pred, N * sizeof *meas);
    CHECK(val_predict(&b, &c, 1, NULL, &f) == 0, "predicted again");
    CHECK_NEAR(f.sg_c, 0, 1e-9, "Sprague-Geers C of the model against itself");
    CHECK_NEAR(f.corr, 1, 1e-12, "correlation with itself");
    CHECK(f.peak == f.peak_model && f.t_peak_s == f.t_peak_model_s, "the same peak and time");
    /* measured = model scaled by 1.2 and 5 ms later: M = 1/1.2 - 1, the
     * peaks 5 ms apart, and r as computed here */
    size_t lag = 50, kp = 0;
    for (size_t i = 0; i < N; i++) meas[i] = i >= lag ? 1.2 * pred[i - lag] : 0;
    for (size_t i = 0; i < N; i++) if (fabs(pred[i]) > fabs(pred[kp])) kp = i;
    CHECK(val_predict(&b, &c, 1, NULL, &f) == 0, "predicted against the shifted");
    CHECK_NEAR(f.t_peak_s - f.t_peak_model_s, lag * DT, 1e-9, "peak times 5 ms apart");
    CHECK_NEAR(f.peak, 1.2 * pred[kp], 1e-9, "measured peak is 1.2 times the model's");
    double m2 = 0, c2 = 0;
    for (size_t i = 0; i < N; i++) { m2 += meas[i] * meas[i]; c2 += pred[i] * pred[i]; }
    CHECK_NEAR(f.sg_m, sqrt(c2 / m2) - 1, 1e-12, "Sprague-Geers M from the sums");
    /* a force channel that reads compression positive: the prediction turns */
    val_chan_t cf;
    chan(&cf, VAL_FORCE, "", meas);
    for (int i = 0; i < N; i++) meas[i] = 0;
    CHECK(val_predict(&b, &cf, 1, pred, &f) == 0, "force predicted");
    CHECK(f.peak_model < 0, "on the car, compression is negative (%.4g N)", f.peak_model);
    for (int i = 0; i < N; i++) meas[i] = -pred[i];
    CHECK(val_predict(&b, &cf, 1, NULL, &f) == 0 && f.peak_model > 0 && f.sg_c < 1e-9,
          "a channel positive in compression gets a positive prediction");
    free(meas); free(pred);
}

/* With the group never reaching the barrier, no firewall and stiff mounts,
 * the two masses are one car: the pwlpm's pulse. */
static void reduces_to_pwlpm(void)
{
    model_t b, f;
    pwlpm(&b);
    front(&f, &b);
    double *zero = calloc(N, sizeof *zero), *pb = malloc(N * sizeof *pb), *pf = malloc(N * sizeof *pf);
    f.p[17 + 1] = 1.5;  /* front_gap_m: beyond the crush */
    f.p[17 + 7] = 1e8;  /* mount_k */
    f.p[17 + 8] = 1e5;  /* mount_c */
    f.p[17 + 9] = 1.5;  /* firewall_gap_m */
    val_chan_t c;
    val_fig_t fig;
    chan(&c, VAL_ACCEL, "", zero);
    CHECK(val_predict(&b, &c, 10, pb, &fig) == 0 && val_predict(&f, &c, 10, pf, &fig) == 0, "both predicted");
    /* after the first 10 ms: at contact the damping's step meets the
     * compartment alone, and the mounts (95 Hz) take a period to share it */
    double worst = 0, peak = 0;
    for (int i = 100; i < N; i++) { worst = fmax(worst, fabs(pf[i] - pb[i])); peak = fmax(peak, fabs(pb[i])); }
    CHECK(worst < 0.02 * peak, "front_load_path on rigid mounts = pwlpm: worst %.3g g of %.3g g", worst, peak);
    free(zero); free(pb); free(pf);
}

static void bounds(void)
{
    fit_opts_t o;
    memset(&o, 0, sizeof o);
    pwlpm(&o.model);
    model_t m = o.model;
    int idx[32];
    CHECK(fit_on_bounds(&o, &m, idx, 32) == 0, "the thesis's pwlpm rests on no bound");
    int k1 = model_param_index(m.kind, "k1"), c4 = model_param_index(m.kind, "c4"), x2 = model_param_index(m.kind, "x2_m");
    m.p[k1] = 10;      /* the stiffness's floor: zero stiffness, a physical value */
    m.p[x2] = 0.995 * m.p[model_param_index(m.kind, "cm_m")]; /* two knots merged */
    CHECK(fit_on_bounds(&o, &m, idx, 32) == 0, "a stiffness at its floor and a knot at the next are no bound");
    m.p[c4] = 1e6;     /* the damping's ceiling: a range's edge */
    CHECK(fit_on_bounds(&o, &m, idx, 32) == 1 && idx[0] == c4, "c4 at its ceiling is on a bound");
    for (int i = 0; i < m.kind->n_params; i++)
        if (!(m.kind->params[i].flags & MP_INPUT) && i != c4) o.free_mask |= 1ull << i;
    CHECK(fit_on_bounds(&o, &m, idx, 32) == 0, "a parameter held by the caller is not counted");
}

/* Pulses outside the models' world, built here. */
static void world(void)
{
    pulse_t p;
    char err[128], why[320];
    double *a = malloc(N * sizeof *a);
    rec_setup_t s = {0};
    /* a stop: half-sine of -25 g over 90 ms from 50 km/h (dv 14 m/s) */
    for (int i = 0; i < N; i++) a[i] = i * DT < 0.09 ? -25 * CS_G * sin(M_PI * i * DT / 0.09) : 0;
    CHECK(pulse_from_accel(&p, a, N, DT, 50 / 3.6, 1500, 60, err, sizeof err) == 0, "pulse: %s", err);
    CHECK(fit_world(&p, &s, why, sizeof why) == 0, "a stop against a barrier is in the world: %s", why);
    s.barrier = REC_BARRIER_DEFORMABLE;
    CHECK(fit_world(&p, &s, why, sizeof why) == 1 && strstr(why, "deformable"), "a deformable barrier: %s", why);
    pulse_free(&p);
    s.barrier = REC_BARRIER_RIGID;
    /* a glance: -8 g over 60 ms takes 3 m/s of 15.6 */
    for (int i = 0; i < N; i++) a[i] = i * DT < 0.06 ? -8 * CS_G * sin(M_PI * i * DT / 0.06) : 0;
    pulse_from_accel(&p, a, N, DT, 56 / 3.6, 1500, 60, err, sizeof err);
    CHECK(fit_world(&p, &s, why, sizeof why) == 1 && strstr(why, "keeps moving"), "a glance: %s", why);
    pulse_free(&p);
    /* pushed from behind */
    for (int i = 0; i < N; i++) a[i] = i * DT < 0.1 ? 10 * CS_G * sin(M_PI * i * DT / 0.1) : 0;
    pulse_from_accel(&p, a, N, DT, 1, 1500, 60, err, sizeof err);
    CHECK(fit_world(&p, &s, why, sizeof why) == 1 && strstr(why, "rear impact"), "a rear impact: %s", why);
    pulse_free(&p);
    free(a);
}

int main(void)
{
    barrier_force_is_momentum();
    figures();
    reduces_to_pwlpm();
    bounds();
    world();
    return check_done("test_validate");
}
