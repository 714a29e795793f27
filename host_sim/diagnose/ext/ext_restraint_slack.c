/* ext_restraint_slack.c - belt slack of the vehicle-occupant model, fitted
 * to the vehicle and the occupant channel (ext_restraint_slack.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "diagnose/ext.h"
#include "diagnose/ext/ext_restraint_slack.h"
#include "standards/butter.h"
#include "standards/j211.h"
#include "numeric/opt.h"

#define I_OCC (EXT_N_BASE)          /* occupant_kg */
#define I_FREQ (EXT_N_BASE + 1)
#define I_ZETA (EXT_N_BASE + 2)
#define I_SLACK (EXT_N_BASE + 3)

static const model_param_t params[] = {PWLPM_PARAM_ROWS {"occupant_kg", 1, 1e3, MP_INPUT},
                                       {"restraint_frequency_hz", 2, 60, MP_LOG},
                                       {"restraint_zeta", 0.01, 1.5, 0}, {"slack_m", 0, 0.3, 0}};

static int build(const double *p, model_sys_t *sys, char *err, unsigned long errlen)
{
    if (model_pwlpm.build(p, sys, err, errlen)) return -1;
    double m = p[PWLPM_MASS_KG], mo = p[I_OCC], w = 2 * M_PI * p[I_FREQ], k = mo * w * w;
    if (!(mo < 0.5 * m)) {
        snprintf(err, errlen, "occupant_kg: must be below half of mass_kg");
        return -1;
    }
    lpm_model_t *l = &sys->lpm;
    l->n_mass = 2;
    l->mass_kg[0] = (cs_real)(m - mo);
    l->mass_kg[1] = (cs_real)mo;
    sys->v0_ms[1] = sys->v0_ms[0];
    sys->mass_name[0] = "vehicle";
    sys->mass_name[1] = "occupant";
    /* the belt holds the occupant back: from the occupant (behind) into the vehicle */
    model_kelvin_elem(&l->elem[1], 1, 0, k, 2 * p[I_ZETA] * sqrt(k * mo), LPM_COMPRESSIVE);
    l->elem[1].gap = (cs_real)p[I_SLACK];
    l->n_elem = 2;
    return 0;
}

const model_kind_t model_restraint_slack = {
    "restraint_slack", "pwlpm vehicle with an occupant on a Kelvin belt that engages after slack_m",
    (int)(sizeof params / sizeof params[0]), params, build};

/* The same system seen by a sensor on the occupant (for its channel). */
static int build_occ(const double *p, model_sys_t *sys, char *err, unsigned long errlen)
{
    int rc = build(p, sys, err, errlen);
    sys->sensor = 1;
    return rc;
}
static const model_kind_t occ_view = {"restraint_slack", "occupant sensor", (int)(sizeof params / sizeof params[0]),
                                      params, build_occ};

static int start(int i, double mass_kg, double dmax_m, double *ext)
{
    (void)mass_kg; (void)dmax_m;
    if (i < 1) { ext[0] = OCC_DEFAULT_KG; ext[1] = 10; ext[2] = 0.2; ext[3] = 0.02; }
    return 1;
}

/* The occupant has taken up the slack. */
static int event(const model_sys_t *sys, const double *x)
{
    return x[1] - x[0] >= sys->lpm.elem[1].gap;
}

static void describe(const diag_cand_t *c, const diag_result_t *r, char *buf, size_t len)
{
    if (r->occ) diag_occ_describe(r->occ, c->p_val, buf, len);
    else snprintf(buf, len, "%s", c->effect);
}

const ext_t ext_restraint_slack = {
    .kind = &model_restraint_slack, .region = EXT_AFTER_EVENT, .start = start, .describe = describe,
    .event = event, .needs_occupant = 1};

int diag_occ_add(diag_pulse_t *p, const record_t *r, double occupant_kg, char *err, size_t errlen)
{
    if (fabs(r->dt_s - p->dt_s) > 1e-6 * p->dt_s) {
        snprintf(err, errlen, "%s: occupant channel at %.0f Hz, the vehicle's at %.0f Hz (need the same rate)",
                 r->name, 1 / r->dt_s, 1 / p->dt_s);
        return -1;
    }
    size_t i0 = record_index(r, 0);
    if (r->n < i0 + p->n) {
        snprintf(err, errlen, "%s: occupant channel ends %.1f ms after impact, the vehicle's %.1f ms",
                 r->name, 1e3 * (double)(r->n - i0) * r->dt_s, 1e3 * (double)p->n * p->dt_s);
        return -1;
    }
    if (!(occupant_kg > 0 && occupant_kg < 0.5 * p->mass_kg)) {
        snprintf(err, errlen, "occupant mass %g kg: must be > 0 and below half the test mass", occupant_kg);
        return -1;
    }
    double *y = malloc(r->n * sizeof *y);
    if (!y) { snprintf(err, errlen, "out of memory"); return -1; }
    if (j211_filter(y, r->ch[REC_AX], r->n, 1 / r->dt_s, DIAG_CFC, J211_SAE)) {
        free(y);
        snprintf(err, errlen, "%s: sampling rate too low for CFC %d", r->name, DIAG_CFC);
        return -1;
    }
    double mean = 0;
    for (size_t i = 0; i < i0; i++) mean += r->ch[REC_AX][i];
    if (i0) mean /= (double)i0;
    p->occ_sigma_pre_g = i0 >= 20 ? diag_std(r->ch[REC_AX], i0) * sqrt(p->neff_ratio) : 0;
    for (size_t i = 0; i < p->n; i++) y[i] = y[i0 + i] - mean;
    /* the load the belt puts on the body (diag_simulate): the occupant's
     * motion, 6-14 Hz belts, without its sensor's structural ringing, which
     * the body does not feel as a force */
    double *lo = malloc(p->n * sizeof *lo);
    if (!lo || butter_phaseless(lo, y, p->n, 1 / p->dt_s, DIAG_SPLIT_HZ)) {
        free(y);
        free(lo);
        snprintf(err, errlen, "%s: cannot low-pass the occupant channel at %.0f Hz", r->name, DIAG_SPLIT_HZ);
        return -1;
    }
    p->occ_a_g = y;
    p->occ_low_g = lo;
    p->occ_kg = occupant_kg;
    return 0;
}

void diag_occ_free(struct diag_occ *o) { free(o); }

void diag_occ_rebase(const struct diag_occ *o, diag_cand_t *c, int n_cand, size_t n, double n_eff, double ic0)
{
    double ic = diag_ic(o->ssr_vehicle_base, n, n_eff, o->k_base);
    if (!(ic < ic0)) return;
    for (int i = 0; i < n_cand; i++) c[i].delta_ic += ic0 - ic;
}

void diag_occ_describe(const struct diag_occ *o, const double *v, char *buf, size_t len)
{
    char where[96] = "exceeds the noise in no window";
    if (o->n_win)
        snprintf(where, sizeof where, "is concentrated at %.0f-%.0f ms", 1e3 * o->win[0].t_start_s,
                 1e3 * o->win[0].t_end_s);
    snprintf(buf, len, "in the occupant channel the residual of the belt without slack %s; a belt slack of %.1f cm "
             "(restraint %.1f Hz, damping ratio %.2f), taken up at %.0f ms, fitted to both channels (occupant RMSE "
             "%.2f g -> %.2f g)", where, 100 * v[0], v[1], v[2], 1e3 * v[3], o->rmse_before_g, o->rmse_after_g);
}

/* ---- two-channel least squares ------------------------------------------ */

typedef struct {
    model_t m;
    const diag_pulse_t *p;
    diag_sim_t sv, so;
    double wv, wo;                      /* channel weights: 1 / residual rms */
    diag_space_t sp;
} fit2_t;

static void to_model(fit2_t *q, const double *x) { diag_space_apply(&q->sp, x, &q->m); }

/* Both channels of m; 0 or -1. */
static int sim2(const model_t *m, const diag_pulse_t *p, diag_sim_t *sv, diag_sim_t *so)
{
    model_t o = *m;
    o.kind = &occ_view;
    return diag_simulate(m, p, sv) || diag_simulate_channel(&o, p, so, p->occ_a_g) ? -1 : 0;
}

static int resid(const double *x, double *r, void *ctx)
{
    fit2_t *q = ctx;
    const diag_pulse_t *p = q->p;
    to_model(q, x);
    if (sim2(&q->m, p, &q->sv, &q->so)) return -1;
    for (size_t i = 0; i < p->n; i++) {
        r[i] = q->wv * (q->sv.a_g[i] - p->a_g[i]);
        r[p->n + i] = q->wo * (q->so.a_g[i] - p->occ_a_g[i]);
    }
    return 0;
}

static double sumsq(const double *x, double bound, void *ctx)
{
    fit2_t *q = ctx;
    double *r = malloc(2 * q->p->n * sizeof *r), s = 0;
    (void)bound;
    if (!r || resid(x, r, ctx)) { free(r); return INFINITY; }
    for (size_t i = 0; i < 2 * q->p->n; i++) s += r[i] * r[i];
    free(r);
    return s;
}

/* LM from m over the occupant's belt (and slack when slack_free), plus the
 * vehicle's parameters when vehicle_free; returns the weighted SSR. */
static double fit2(model_t *m, const diag_pulse_t *p, double wv, double wo, int vehicle_free, int slack_free,
                   long budget)
{
    fit2_t q;
    memset(&q, 0, sizeof q);
    q.m = *m;
    q.p = p;
    q.wv = wv;
    q.wo = wo;
    double f = INFINITY;
    unsigned char fixed[MODEL_MAX_PARAMS] = {0};
    for (int i = 0; i < m->kind->n_params; i++)
        fixed[i] = (i < EXT_N_BASE && !vehicle_free) || (i == I_SLACK && !slack_free);
    diag_space(&q.sp, m, p, fixed);
    if (diag_sim_alloc(&q.sv, p->n) || diag_sim_alloc(&q.so, p->n)) goto done;
    opt_problem_t pr;
    diag_space_problem(&pr, &q.sp, (int)(2 * p->n), &q, budget);
    pr.f = sumsq;
    pr.resid = resid;
    opt_result_t res;
    if (opt_lm(&pr, &res) == 0 && isfinite(res.f)) {
        to_model(&q, res.x);
        *m = q.m;
        f = res.f;
    }
done:
    diag_sim_free(&q.sv);
    diag_sim_free(&q.so);
    return f;
}

/* Per-channel SSR (g^2) of m, and its simulations. */
static int ssr2(const model_t *m, const diag_pulse_t *p, diag_sim_t *sv, diag_sim_t *so, double *ssv, double *sso)
{
    if (sim2(m, p, sv, so)) return -1;
    *ssv = *sso = 0;
    for (size_t i = 0; i < p->n; i++) {
        *ssv += (sv->a_g[i] - p->a_g[i]) * (sv->a_g[i] - p->a_g[i]);
        *sso += (so->a_g[i] - p->occ_a_g[i]) * (so->a_g[i] - p->occ_a_g[i]);
    }
    return 0;
}

/* Weights 1 / rms of each channel's residual under m. */
static int weights(const model_t *m, const diag_pulse_t *p, double *wv, double *wo)
{
    diag_sim_t sv, so;
    double ssv, sso;
    int rc = diag_sim_alloc(&sv, p->n) || diag_sim_alloc(&so, p->n) || ssr2(m, p, &sv, &so, &ssv, &sso) ? -1 : 0;
    diag_sim_free(&sv); diag_sim_free(&so);
    if (!rc) {
        *wv = 1 / fmax(sqrt(ssv / (double)p->n), 1e-6);
        *wo = 1 / fmax(sqrt(sso / (double)p->n), 1e-6);
    }
    return rc;
}

/* Base (slack 0) from the vehicle fit: the belt over a frequency grid on
 * the occupant channel alone with the vehicle held (the vehicle channel
 * would pull the belt rigid to restore the single-mass fit), then every
 * parameter but the slack free on both channels, each weighted by its own
 * residual rms; *wv, *wo get the weights of the base found. */
static double fit_base(model_t *b, const diag_pulse_t *p, double *wv, double *wo)
{
    static const double f0[] = {5, 9, 15, 25};
    double best = INFINITY;
    model_t t0 = *b;
    for (int i = 0; i < 4; i++) {
        model_t t = t0;
        t.p[I_FREQ] = f0[i];
        t.p[I_ZETA] = 0.2;
        double f = fit2(&t, p, 0, 1, 0, 0, 300);
        if (f < best) { best = f; *b = t; }
    }
    if (!isfinite(best) || weights(b, p, wv, wo)) return INFINITY;
    if (!isfinite(fit2(b, p, *wv, *wo, 1, 0, 1500)) || weights(b, p, wv, wo)) return INFINITY;
    return 2.0 * (double)p->n; /* the weighted SSR of b under its own weights */
}

int diag_occ_candidate(const diag_pulse_t *p, const model_t *vehicle_base, diag_cand_t *c, struct diag_occ **out)
{
    size_t n = p->n;
    *out = NULL;
    memset(c, 0, sizeof *c);
    c->effect = model_restraint_slack.name;
    struct diag_occ *o = calloc(1, sizeof *o);
    diag_sim_t bv, bo, av, ao;
    memset(&bv, 0, sizeof bv); memset(&bo, 0, sizeof bo); memset(&av, 0, sizeof av); memset(&ao, 0, sizeof ao);
    if (!o || diag_sim_alloc(&bv, n) || diag_sim_alloc(&bo, n) || diag_sim_alloc(&av, n) || diag_sim_alloc(&ao, n))
        goto fail;

    model_t base;
    memset(&base, 0, sizeof base);
    base.kind = &model_restraint_slack;
    for (int j = 0; j < EXT_N_BASE; j++) base.p[j] = vehicle_base->p[j];
    base.p[I_OCC] = p->occ_kg;
    base.p[I_SLACK] = 0;
    double wv = 1, wo = 1;
    double fb = fit_base(&base, p, &wv, &wo);
    if (!isfinite(fb)) goto fail;

    /* augmentation: slack over a grid with the vehicle held, the best two
     * polished with everything free */
    static const double s0[] = {0.01, 0.03, 0.06, 0.1, 0.16};
    model_t stage[2] = {base, base}, aug = base;
    double sf[2] = {INFINITY, INFINITY};
    for (int i = 0; i < 5; i++) {
        model_t t = base;
        t.p[I_SLACK] = s0[i];
        double f = fit2(&t, p, 0, wo, 0, 1, 300);
        if (f < sf[0]) { sf[1] = sf[0]; stage[1] = stage[0]; sf[0] = f; stage[0] = t; }
        else if (f < sf[1]) { sf[1] = f; stage[1] = t; }
    }
    double fa = INFINITY;
    for (int i = 0; i < 2; i++) {
        if (!isfinite(sf[i])) continue;
        model_t t = stage[i];
        double f = fit2(&t, p, wv, wo, 1, 1, 1500);
        if (f < fa) { fa = f; aug = t; }
    }
    if (!isfinite(fa)) goto fail;
    /* the augmentation's fit is a second start for the base too */
    model_t b2 = aug;
    b2.p[I_SLACK] = 0;
    if (fit2(&b2, p, wv, wo, 1, 0, 1200) < fb) base = b2;

    double sbv, sbo, sav, sao;
    if (ssr2(&base, p, &bv, &bo, &sbv, &sbo) || ssr2(&aug, p, &av, &ao, &sav, &sao)) goto fail;
    double ne = (double)n * p->neff_ratio, dn = (double)n;
    int k0 = diag_n_free(&model_restraint_slack) - 1;
    double ic0 = ne * log(sbv / dn) + ne * log(sbo / dn) + k0 * log(2 * ne);
    double ic1 = ne * log(sav / dn) + ne * log(sao / dn) + (k0 + 1) * log(2 * ne);
    c->delta_ic = ic1 - ic0;
    c->ssr = sav;
    c->rmse_g = sqrt(sav / dn);
    c->model = aug;
    o->rmse_before_g = sqrt(sbo / dn);
    o->rmse_after_g = sqrt(sao / dn);
    o->t_taken_s = av.t_event;
    o->ssr_vehicle_base = sbv;
    o->k_base = k0;

    /* where the improvement lies: the occupant channel's share of the
     * criterion's drop, and the share of that channel's SSR drop from impact
     * to OCC_REGION_AFTER_S after the take-up (before it, the base's belt
     * holds an occupant that really flies free) */
    double gain = 0, gain_in = 0;
    for (size_t i = 0; i < n; i++) {
        double eo = bo.a_g[i] - p->occ_a_g[i], eoa = ao.a_g[i] - p->occ_a_g[i], g = eo * eo - eoa * eoa;
        gain += g;
        if (!isnan(o->t_taken_s) && (double)i * p->dt_s <= o->t_taken_s + OCC_REGION_AFTER_S) gain_in += g;
    }
    double dv = log(sav / sbv), dof = log(sao / sbo);
    o->share_occupant = dof < 0 ? dof / (dof + fmin(dv, 0)) : 0;
    c->gain_in_region = gain > 0 ? gain_in / gain : 0;
    c->delta_ic_band = NAN; /* the band test is the vehicle-channel candidates' (diagnose.c) */
    c->n_p = 4;
    c->p_name[0] = "slack_m";                c->p_val[0] = aug.p[I_SLACK];
    c->p_name[1] = "restraint_frequency_hz"; c->p_val[1] = aug.p[I_FREQ];
    c->p_name[2] = "restraint_zeta";         c->p_val[2] = aug.p[I_ZETA];
    c->p_name[3] = "slack_taken_up_s";       c->p_val[3] = o->t_taken_s;
    c->valid = 1;
    if (isnan(o->t_taken_s)) { c->valid = 0; c->why_not = "the slack is never taken up"; }
    else if (gain <= 0) { c->valid = 0; c->why_not = "no improvement in the occupant channel"; }
    else if (o->share_occupant < OCC_MIN_IN_REGION) {
        c->valid = 0;
        c->why_not = "the improvement lies in the vehicle channel, not the occupant's";
    } else if (c->gain_in_region < OCC_MIN_IN_REGION) {
        c->valid = 0;
        c->why_not = "the occupant channel improves long after the slack is taken up";
    }

    /* the occupant channel's own mismatch windows, against the base */
    double *ro = malloc(n * sizeof *ro), *rv = malloc(n * sizeof *rv), *rx = malloc(n * sizeof *rx);
    if (ro && rv && rx) {
        double peak = 0, sig;
        for (size_t i = 0; i < n; i++) {
            ro[i] = bo.a_g[i] - p->occ_a_g[i];
            rv[i] = rx[i] = 0;
            peak = fmax(peak, fabs(p->occ_a_g[i]));
        }
        sig = fmax(p->occ_sigma_pre_g, diag_rms_above(ro, n, 1 / p->dt_s, DIAG_SPLIT_HZ));
        double scale[3] = {fmax(peak, 1e-9), 1, 1};
        o->n_win = diag_windows(ro, rv, rx, n, p->dt_s, sig, bo.t_mc, bo.t_sep, scale, o->win, DIAG_MAX_WIN);
    }
    free(ro); free(rv); free(rx);
    diag_sim_free(&bv); diag_sim_free(&bo); diag_sim_free(&av); diag_sim_free(&ao);
    *out = o;
    return 0;
fail:
    diag_sim_free(&bv); diag_sim_free(&bo); diag_sim_free(&av); diag_sim_free(&ao);
    free(o);
    return -1;
}
