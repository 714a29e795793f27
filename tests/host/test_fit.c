/* test_fit.c - pulse preparation and calibration against independent truths:
 *   - pulse_prepare on a half-sine pulse with a zero offset: velocity,
 *     crush and its time against the closed forms of the half sine;
 *   - equation-error seeds and parameter recovery: pulses simulated from
 *     known PWLPM parameters (host_sim/sim.h, 10 sub-steps) plus white
 *     accelerometer noise and 420 Hz structural ringing, read back like a recording (pre-impact segment,
 *     CFC 60), are refitted to the noise floor (the RMS of the noise alone
 *     after the same filter), and the physical outputs - maximum crush, its
 *     time, rebound - of the fitted model match the truth's;
 *   - the objectives: the value a fit reports is the sum of squared (L2) or
 *     absolute (F.7, the GA's) residuals recomputed here from the curves;
 *   - determinism per seed. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "cs_real.h"
#include "fit/fit.h"
#include "fit/fit_seed.h"
#include "standards/j211.h"
#include "numeric/rng.h"
#include "models/pwlpm.h"
#include "models/sim.h"

#define PI 3.141592653589793

/* a = -A sin(pi t / T) on [0, T] (30 g for 100 ms from 15 m/s), zero before
 * and after, read with a zero offset of 0.8 g: 200 samples before t = 0 and
 * 2500 from it at 10 kHz. */
static const double A = 30 * CS_G, T = 0.1, v0 = 15, dt = 1e-4, off_g = 0.8;
static const size_t n_pre = 200, n_half = 200 + 2500;
static record_t half;
static pulse_t hp;   /* the half sine prepared with the default options */

/* The half-sine record, made once. */
static record_t *half_sine(void)
{
    static int made;
    if (!made) {
        made = 1;
        memset(&half, 0, sizeof half);
        half.n = n_half, half.dt_s = dt, half.t0_s = -(double)n_pre * dt, half.axes = 1, half.mass_kg = 1000,
        half.v0_kmh = v0 * 3.6;
        half.ch[REC_AX] = malloc(sizeof(double) * n_half);
        for (size_t i = 0; i < n_half; i++) {
            double t = record_time(&half, i);
            half.ch[REC_AX][i] = off_g + (t >= 0 && t <= T ? -A * sin(PI * t / T) / CS_G : 0);
        }
    }
    return &half;
}

/* The half sine through pulse_prepare with the default options, once. */
static const pulse_t *half_sine_pulse(void)
{
    static int made;
    if (!made) {
        made = 1;
        char err[256];
        pulse_opts_t o = {0};
        CHECK(pulse_prepare(&hp, half_sine(), &o, err, sizeof err) == 0, "prepare half sine: %s", err);
    }
    return &hp;
}

/* The zero is the mean of the pre-impact segment: the offset itself. */
static void zero_is_the_pre_impact_mean(void)
{
    const pulse_t *p = half_sine_pulse();
    CHECK_NEAR(p->zero_g, off_g, 1e-12, "pre-impact mean = the offset");
}

/* Maximum crush and its time match the half sine's closed forms
 * (0.2 ms, 0.2 %). */
static void crush_and_its_time_match_the_closed_form(void)
{
    const pulse_t *p = half_sine_pulse();
    double tm = T / PI * acos(1 - v0 * PI / (A * T));
    double xm = v0 * tm - A * T / PI * (tm - T / PI * sin(PI * tm / T));
    CHECK_NEAR(p->t_max_crush_s, tm, 2e-4, "time of maximum crush (closed form)");
    CHECK_REL(p->max_crush_m, xm, 2e-3, "maximum crush (closed form)");
}

/* CFC 60 keeps the 5 Hz half sine's 30 g peak within 0.3 g. */
static void cfc60_keeps_the_peak(void)
{
    const pulse_t *p = half_sine_pulse();
    CHECK_NEAR(p->peak_g, 30, 0.3, "peak of the filtered half sine (CFC 60 barely touches 5 Hz)");
}

/* The pulse ends where the deceleration falls below 5 % of its peak after
 * maximum crush (sin < 0.05), with the closed form's velocity there; the
 * default window runs 20 ms beyond. */
static void pulse_ends_below_5pct_of_peak_and_the_window_20ms_later(void)
{
    const pulse_t *p = half_sine_pulse();
    CHECK_NEAR(p->rebound_ms, v0 - A * T / PI * (1 - cos(PI * p->t_sep_s / T)), 0.02, "velocity at the end of the pulse");
    double tsep = T - T / PI * asin(0.05);
    CHECK_NEAR(p->t_sep_s, tsep, 1e-3, "end of pulse");
    CHECK_NEAR(p->t_end_s, tsep + 0.02, 1.1e-3, "default window = end + 20 ms");
}

/* The effective number of samples counts the CFC's bandwidth:
 * N_eff = N * 2 * (CFC/0.6) / fs. */
static void n_eff_counts_the_cfc_bandwidth(void)
{
    const pulse_t *p = half_sine_pulse();
    CHECK_NEAR(p->n_eff, (double)p->n * 2 * 100 * dt, 1e-9, "N_eff = N * 2 * (CFC/0.6) / fs");
}

/* Velocity and crush integrate from v0 and 0, to the closed form's velocity
 * after the pulse, v0 - 2 A T / pi. */
static void velocity_and_crush_integrate_from_v0_and_zero(void)
{
    const pulse_t *p = half_sine_pulse();
    CHECK_NEAR(p->v_ms[0], v0, 1e-12, "v starts at v0");
    CHECK_NEAR(p->x_m[0], 0, 1e-15, "x starts at 0");
    double vend = v0 - 2 * A * T / PI;
    CHECK_NEAR(p->v_ms[p->n - 1], vend, 0.01, "velocity after the pulse (closed form)");
}

/* A window given in seconds sets the sample count: 0.12 s at 10 kHz. */
static void a_window_of_0_12s_holds_1201_samples(void)
{
    pulse_t p;
    char err[256];
    pulse_opts_t o = {0};
    o.t_end_s = 0.12;
    pulse_prepare(&p, half_sine(), &o, err, sizeof err);
    CHECK(p.n == 1201, "0.12 s at 10 kHz = 1201 samples (got %zu)", p.n);
    pulse_free(&p);
}

/* An unknown impact speed, or 5 samples after t = 0, is an error. */
static void no_speed_or_too_short_a_record_is_an_error(void)
{
    record_t *r = half_sine();
    pulse_t p;
    char err[256];
    r->v0_kmh = 0;
    CHECK(pulse_prepare(&p, r, &(pulse_opts_t){0}, err, sizeof err) == -1 && strstr(err, "impact speed"),
          "unknown impact speed is an error: %s", err);
    r->v0_kmh = 54;
    r->n = n_pre + 5;
    CHECK(pulse_prepare(&p, r, &(pulse_opts_t){0}, err, sizeof err) == -1, "5 samples after t = 0 is an error");
    r->n = n_half;
}

/* A truth PWLPM and the recording it makes. */
typedef struct {
    double mass, v0_kmh, fs, noise_g;
    double k[4], x1, x2, c[4], v1, v2;
    uint64_t seed;
} truth_t;

static void truth_model(const truth_t *t, double cm, model_t *m)
{
    memset(m, 0, sizeof *m);
    m->kind = &model_pwlpm;
    m->p[PWLPM_MASS_KG] = t->mass;
    m->p[PWLPM_V0_KMH] = m->p[PWLPM_VCAL_KMH] = t->v0_kmh;
    for (int j = 0; j < 4; j++) {
        m->p[PWLPM_K1 + j] = t->k[j];
        m->p[PWLPM_C1 + j] = t->c[j];
    }
    m->p[PWLPM_X1_M] = t->x1;
    m->p[PWLPM_X2_M] = t->x2;
    m->p[PWLPM_CM_M] = cm;
    m->p[PWLPM_V1_MS] = t->v1;
    m->p[PWLPM_V2_MS] = t->v2;
    m->p[PWLPM_EXTRAPOLATE] = -1;
}

/* Simulate the truth (cm = its own maximum crush, by fixed-point iteration),
 * then the recording: 20 ms of pre-impact, white noise. */
static void make_record(const truth_t *t, model_t *m, sim_result_t *sr, record_t *r, double *noise_rms_g, size_t nwin)
{
    double cm = 0.6;
    model_sys_t sys;
    char err[256];
    sim_opts_t so = {1.0 / t->fs, 10, 0.3};
    for (int it = 0;; it++) {
        truth_model(t, cm, m);
        CHECK(model_build(m, &sys, err, sizeof err) == 0, "truth builds: %s", err);
        sim_run(&sys, &so, sr, err, sizeof err);
        double c2 = sr->mass[0].max_crush_m;
        if (fabs(c2 - cm) < 1e-7 || it == 60) break;
        cm = c2;
        sim_free(sr);
    }
    CHECK_NEAR(m->p[PWLPM_CM_M], sr->mass[0].max_crush_m, 1e-6, "truth's upper knot = its maximum crush");
    size_t npre = (size_t)(0.02 * t->fs), n = npre + sr->n;
    memset(r, 0, sizeof *r);
    r->n = n, r->dt_s = 1 / t->fs, r->t0_s = -(double)npre / t->fs, r->axes = 1;
    r->mass_kg = t->mass, r->v0_kmh = t->v0_kmh;
    snprintf(r->name, sizeof r->name, "synthetic");
    r->ch[REC_AX] = malloc(sizeof(double) * n);
    double *noise = malloc(sizeof(double) * n);
    rng_t g;
    rng_seed(&g, t->seed);
    for (size_t i = 0; i < n; i++) {
        /* white noise, and structural ringing at 420 Hz from the impact on */
        double tt = r->t0_s + (double)i / t->fs;
        noise[i] = t->noise_g * rng_normal(&g) + (tt >= 0 ? 5.0 * exp(-tt / 0.03) * sin(2 * PI * 420 * tt) : 0);
        r->ch[REC_AX][i] = (i < npre ? 0 : sr->a_g[0][i - npre]) + noise[i];
    }
    /* The noise floor: the noise alone through the same filter, over the window. */
    j211_filter(noise, noise, n, t->fs, 60, J211_SAE);
    double s = 0;
    for (size_t i = 0; i < nwin; i++) s += noise[npre + i] * noise[npre + i];
    *noise_rms_g = sqrt(s / (double)nwin);
    free(noise);
}

/* One truth's recording refitted: the truth's own crash, the record's pulse,
 * the noise floor and the fit from seed 1. */
typedef struct {
    const char *name;
    truth_t t;
    model_t truth;
    sim_result_t st;
    record_t r;
    double floor_g, rmse;
    pulse_t p;
    fit_opts_t o;
    fit_result_t res;
} refit_t;

/* A mid-size car at 56 km/h, 10 kHz; a small car at 40 km/h, 20 kHz. */
static refit_t cars[2] = {
    {.name = "mid-size 56 km/h",
     .t = {1500, 56, 10000, 3.0, {1.5e5, 4.0e5, 6.0e5, 1.0e6}, 0.12, 0.30, {9.0e4, 5.0e4, 3.0e4, 1.5e4}, 4.0, 10.0, 11}},
    {.name = "small 40 km/h",
     .t = {1100, 40, 20000, 4.0, {3.0e5, 2.5e5, 6.0e5, 1.5e6}, 0.08, 0.20, {6.0e4, 4.0e4, 2.5e4, 1.2e4}, 3.0, 7.0, 12}},
};

/* Car i's recording made, prepared over 0.12 s and refitted from the truth's
 * start with seed 1, once. */
static refit_t *refit(int i)
{
    static int made[2];
    refit_t *c = &cars[i];
    if (made[i]) return c;
    made[i] = 1;
    size_t nwin = (size_t)(0.12 * c->t.fs) + 1;
    make_record(&c->t, &c->truth, &c->st, &c->r, &c->floor_g, nwin);
    char err[256];
    pulse_opts_t po = {0};
    po.t_end_s = 0.12;
    CHECK(pulse_prepare(&c->p, &c->r, &po, err, sizeof err) == 0, "%s: prepare: %s", c->name, err);
    memset(&c->o, 0, sizeof c->o);
    c->o.model.kind = c->truth.kind;
    memcpy(c->o.model.p, c->truth.p, sizeof c->o.model.p);
    fit_inputs_from_pulse(&c->o.model, &c->p);
    c->o.ch[0] = &c->p;
    c->o.seed = 1;
    CHECK(fit_run(&c->o, &c->res, err, sizeof err) == 0, "%s: fit: %s", c->name, err);
    c->rmse = c->res.metrics[0].rmse_accel_g;
    return c;
}

/* Pulses simulated from known PWLPM parameters plus noise and ringing are
 * refitted to within 1.2 x the noise floor (the noise alone through CFC 60). */
static void refit_reaches_the_noise_floor(void)
{
    for (int i = 0; i < 2; i++) {
        const refit_t *c = refit(i);
        CHECK(c->rmse <= 1.2 * c->floor_g, "%s: RMSE %.4f g within 1.2 x the filtered noise %.4f g", c->name,
              c->rmse, c->floor_g);
    }
}

/* The refitted model's crash (by sim_run) has the truth's maximum crush
 * (6 mm), its time (1 ms) and rebound (1 km/h): the noise integrated over
 * the pulse moves the record's own kinematics by about sigma_a sqrt(N) dt =
 * 0.3 km/h and a few mm. */
static void refit_crash_has_the_truth_s_crush_time_and_rebound(void)
{
    for (int i = 0; i < 2; i++) {
        const refit_t *c = refit(i);
        model_sys_t sys;
        sim_result_t sf;
        char err[256];
        sim_opts_t so = {1.0 / c->t.fs, 10, 0.3};
        model_build(&c->res.model, &sys, err, sizeof err);
        sim_run(&sys, &so, &sf, err, sizeof err);
        CHECK_NEAR(sf.mass[0].max_crush_m, c->st.mass[0].max_crush_m, 0.006, "max crush (m) of the refit vs the truth");
        CHECK_NEAR(sf.mass[0].t_max_crush_s, c->st.mass[0].t_max_crush_s, 0.001, "time of max crush (s)");
        CHECK_NEAR(sf.mass[0].rebound_kmh, c->st.mass[0].rebound_kmh, 1.0, "rebound (km/h)");
        printf("%s: record itself: crush %.4f m at %.4f s, v %.2f km/h at %.4f s\n", c->name, c->p.max_crush_m,
               c->p.t_max_crush_s, c->p.rebound_ms * 3.6, c->p.t_sep_s);
        printf("%s: RMSE %.4f g (noise floor %.4f g), crush %.4f / %.4f m, t %.4f / %.4f s, rebound %.2f / %.2f km/h, %ld evals\n",
               c->name, c->rmse, c->floor_g, sf.mass[0].max_crush_m, c->st.mass[0].max_crush_m, sf.mass[0].t_max_crush_s,
               c->st.mass[0].t_max_crush_s, sf.mass[0].rebound_kmh, c->st.mass[0].rebound_kmh, c->res.evals);
        sim_free(&sf);
    }
}

/* The same seed gives the same bits; another seed the same RMSE within 1 %. */
static void same_seed_same_bits_another_seed_the_same_optimum(void)
{
    for (int i = 0; i < 2; i++) {
        const refit_t *c = refit(i);
        char err[256];
        fit_opts_t o = c->o;
        fit_result_t again, other;
        fit_run(&o, &again, err, sizeof err);
        CHECK(!memcmp(again.model.p, c->res.model.p, sizeof c->res.model.p) && again.evals == c->res.evals,
              "%s: same seed, bit-identical fit", c->name);
        o.seed = 2;
        fit_run(&o, &other, err, sizeof err);
        CHECK_REL(other.metrics[0].rmse_accel_g, c->rmse, 0.01, "another seed reaches the same RMSE within 1%");
    }
}

/* The default fit's reported objective is the sum of squared residuals in g,
 * recomputed here from its curves. */
static void l2_objective_is_the_sum_of_squared_residuals(void)
{
    for (int i = 0; i < 2; i++) {
        const refit_t *c = refit(i);
        double *a = malloc(sizeof(double) * c->p.n), l2 = 0;
        fit_curves(&c->res.model, &c->p, -1, 1, 1, a, NULL, NULL);
        for (size_t j = 0; j < c->p.n; j++) l2 += (a[j] - c->p.a_g[j]) * (a[j] - c->p.a_g[j]);
        CHECK_REL(c->res.cost, l2, 1e-12, "L2 objective = sum of squared residuals in g");
        free(a);
    }
}

/* The GA (seed 2, 3000 evaluations) reports F.7, the sum of absolute
 * residuals in g, keeps its budget and does not beat the default fit. */
static void ga_objective_is_f7_within_its_budget(void)
{
    for (int i = 0; i < 2; i++) {
        const refit_t *c = refit(i);
        char err[256];
        fit_opts_t o = c->o;
        o.seed = 2;
        o.method = FIT_GA;
        o.objective = FIT_AUTO;
        o.max_evals = 3000;
        fit_result_t ga;
        CHECK(fit_run(&o, &ga, err, sizeof err) == 0, "%s: GA runs: %s", c->name, err);
        double *a = malloc(sizeof(double) * c->p.n), l1 = 0;
        fit_curves(&ga.model, &c->p, -1, 1, 1, a, NULL, NULL);
        for (size_t j = 0; j < c->p.n; j++) l1 += fabs(a[j] - c->p.a_g[j]);
        CHECK_REL(ga.cost, l1, 1e-12, "GA objective = F.7, sum of absolute residuals in g");
        CHECK(ga.evals <= 3000, "GA keeps its budget (%ld)", ga.evals);
        CHECK(ga.metrics[0].rmse_accel_g >= 0.99 * c->rmse, "the default is not beaten by the GA (%.4f vs %.4f g)",
              ga.metrics[0].rmse_accel_g, c->rmse);
        free(a);
    }
}

int main(void)
{
    zero_is_the_pre_impact_mean();
    crush_and_its_time_match_the_closed_form();
    cfc60_keeps_the_peak();
    pulse_ends_below_5pct_of_peak_and_the_window_20ms_later();
    n_eff_counts_the_cfc_bandwidth();
    velocity_and_crush_integrate_from_v0_and_zero();
    a_window_of_0_12s_holds_1201_samples();
    no_speed_or_too_short_a_record_is_an_error();
    refit_reaches_the_noise_floor();
    refit_crash_has_the_truth_s_crush_time_and_rebound();
    same_seed_same_bits_another_seed_the_same_optimum();
    l2_objective_is_the_sum_of_squared_residuals();
    ga_objective_is_f7_within_its_budget();
    pulse_free(&hp);
    record_free(&half);
    for (int i = 0; i < 2; i++) {
        sim_free(&cars[i].st);
        pulse_free(&cars[i].p);
        record_free(&cars[i].r);
    }
    return check_done("test_fit");
}
