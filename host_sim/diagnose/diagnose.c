/* diagnose.c - the diagnosis pipeline (diagnose.h): base fit, noise,
 * windows, catalogue refits, choice by BIC on N_eff, the sentence. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cs_real.h"
#include "diagnose/diagnose.h"
#include "diagnose/ext.h"
#include "diagnose/ext/ext_restraint_slack.h"

static double rebound_kmh(const double *v, size_t n)
{
    double m = 0;
    for (size_t i = 0; i < n; i++) m = fmin(m, v[i]);
    return -m * CS_KMH_PER_MS;
}

static void compare(metrics_t *out, const diag_pulse_t *p, const diag_sim_t *s)
{
    metrics_compare(out, p->a_g, s->a_g, p->v_ms, s->v_ms, p->x_m, s->x_m, p->n);
}

/* Is time t inside the region where extension e's physics acts? */
static int in_region(const ext_t *e, const diag_sim_t *s, double t, double t_end)
{
    switch (e->region) {
    case EXT_AFTER_MC: return t >= s->t_mc;
    case EXT_AFTER_SEP: return s->t_sep < t_end - 0.01 ? t >= s->t_sep : 1;
    case EXT_CONTACT: return t <= s->t_sep + 0.01;
    case EXT_AFTER_EVENT: /* without its event (the gap never closes) the added mass still acts
                             through its mounts while the body is in contact */
        return isnan(s->t_event) ? t <= s->t_sep + 0.01 : t >= s->t_event - 0.002;
    default: return 1;
    }
}

/* Does an extension parameter sit on its search bound (diagnose_fit.c's)?
 * A range's edge is no physical value, except a lower bound flagged
 * MP_LIMIT_LO: unloading_ratio 1 is elastic unloading along a straight
 * line, and half the car is the lightest passenger compartment. */
static int pinned(const model_t *m, const diag_pulse_t *p)
{
    for (int i = EXT_N_BASE; i < m->kind->n_params; i++) {
        const model_param_t *q = &m->kind->params[i];
        int lg = (q->flags & MP_LOG) != 0, lo_is_limit = (q->flags & MP_LIMIT_LO) != 0;
        if (q->flags & MP_INPUT) continue;
        double lo, hi, v = m->p[i];
        diag_param_bounds(m, p, i, &lo, &hi);
        if (lg) { lo = log(lo); hi = log(hi); v = log(fmax(v, 1e-300)); }
        if (hi > lo && ((!lo_is_limit && v - lo < DIAG_PIN_TOL * (hi - lo)) || hi - v < DIAG_PIN_TOL * (hi - lo)))
            return 1;
    }
    return 0;
}

/* An offset must stand out of the record's own noise where it shows alone:
 * after separation (the whole record without one, or with under three
 * blocks after it), offset / se of the residual's mean there, by batch
 * means (correlated noise, ringing), beyond Student's t at 1% two-sided (its
 * sign is not known beforehand), the 1% shared among the catalogue's tests
 * (DIAG_Z_OFFSET). The record's zero is the mean of the raw pre-impact
 * samples: its error (raw spread / sqrt of their count, white before the
 * filter) reads as an offset from impact on exactly like a zero shift, so it
 * joins the standard error (Welch-Satterthwaite degrees of freedom). ra2
 * holds the candidate's residual, s its simulation. */
static int offset_significant(const diag_cand_t *c, const double *ra2, size_t n, const diag_pulse_t *p,
                              const diag_sim_t *s, double t_end)
{
    size_t i0 = s->t_sep < t_end - 0.01 ? (size_t)(s->t_sep / p->dt_s) : 0, blk = (size_t)lround(DIAG_BLOCK_S / p->dt_s);
    if (i0 >= n || n - i0 < 3 * blk) i0 = 0; /* too short after separation: the whole record, where it acts too */
    int nb;
    double se = diag_mean_se(ra2 + i0, n - i0, blk, &nb);
    if (!(nb >= 3) || !(se > 0)) return 0;
    double v1 = se * se, v2 = 0, dof = nb - 1;
    if (p->npre >= 20 && p->neff_ratio > 0 && p->sigma_pre_g > 0) {
        v2 = p->sigma_pre_g * p->sigma_pre_g / (p->neff_ratio * (double)p->npre);
        dof = (v1 + v2) * (v1 + v2) / (v1 * v1 / (nb - 1) + v2 * v2 / ((double)p->npre - 1));
    }
    double off = c->model.p[EXT_N_BASE];
    return fabs(off) / sqrt(v1 + v2) > diag_t_quantile(dof, DIAG_Z_OFFSET);
}

/* What a candidate is scored against: the base's residual ra and BIC (ic0
 * on n_eff), the same below the ringing (ic_b0 on n_eff_band, a moving
 * average over w_ring samples); scratch ra2 and lo of n samples and s. */
typedef struct {
    const double *ra;
    double ic0, n_eff, ic_b0, n_eff_band, t_end;
    size_t w_ring;
    double *ra2, *lo;
    diag_sim_t *s;
} score_t;

/* Candidate c of extension e: its fit figures, parameters and whether it
 * counts (diagnose.h, step 5). */
static void score(diag_cand_t *c, const ext_t *e, const diag_pulse_t *p, const score_t *k)
{
    size_t n = p->n;
    diag_sim_t *s = k->s;
    c->n_p = 0;
    c->valid = 0;
    c->why_not = NULL;
    if (diag_simulate(&c->model, p, s)) { c->delta_ic = INFINITY; c->why_not = "cannot be simulated"; return; }
    double ssr = 0, gain = 0, gain_in = 0, len_in = 0;
    for (size_t j = 0; j < n; j++) {
        k->ra2[j] = s->a_g[j] - p->a_g[j];
        ssr += k->ra2[j] * k->ra2[j];
        double g = k->ra[j] * k->ra[j] - k->ra2[j] * k->ra2[j];
        int in = in_region(e, s, (double)j * p->dt_s, k->t_end);
        gain += g;
        if (in) { gain_in += g; len_in += 1; }
    }
    c->ssr = ssr;
    c->rmse_g = sqrt(ssr / (double)n);
    double ssr_b = 0;
    diag_smooth(k->ra2, n, k->w_ring, k->lo);
    for (size_t j = 0; j < n; j++) ssr_b += k->lo[j] * k->lo[j];
    c->delta_ic_band = diag_ic(ssr_b, n, k->n_eff_band, diag_n_free(e->kind)) - k->ic_b0;
    c->delta_ic = diag_ic(ssr, n, k->n_eff, diag_n_free(e->kind)) - k->ic0;
    c->gain_in_region = gain > 0 ? gain_in / gain : 0;
    int np = e->kind->n_params - EXT_N_BASE;
    for (int j = 0; j < np && c->n_p < DIAG_MAX_EXT_P; j++) {
        c->p_name[c->n_p] = e->kind->params[EXT_N_BASE + j].name;
        c->p_val[c->n_p++] = c->model.p[EXT_N_BASE + j];
    }
    if (e->derived)
        c->n_p += e->derived(c->model.p, s->dmax_m, c->p_name + c->n_p, c->p_val + c->n_p, DIAG_MAX_EXT_P - c->n_p);
    c->valid = 1;
    c->t_event = s->t_event;
    if (gain <= 0) { c->valid = 0; c->why_not = "no improvement"; }
    else if (gain_in <= 0) { c->valid = 0; c->why_not = "no improvement where its physics acts"; }
    else if (e->region == EXT_AFTER_SEP && len_in < (double)n && c->gain_in_region < DIAG_MIN_IN_REGION) {
        /* an offset shows after separation, where the body is at rest; a
         * better fit of the pulse alone is the base refit's doing */
        c->valid = 0;
        c->why_not = "the improvement lies outside where its physics acts";
    }
    else if (p->occ_a_g && e->event && isnan(s->t_event)) {
        /* with the occupant channel given, the occupant on its belt is
         * known physics, and an engine on mounts that never strikes is
         * the same thing to the vehicle: a sprung mass loading the body */
        c->valid = 0;
        c->why_not = "a sprung mass that never strikes is the occupant's load";
    }
    else if (!(c->delta_ic_band < 0)) {
        /* all its evidence lies in the structural ringing band */
        c->valid = 0;
        c->why_not = "no improvement below the structural ringing band";
    } else if (pinned(&c->model, p)) {
        /* a search range's edge is no physical value: the extension bends
         * to its limit to imitate something else */
        c->valid = 0;
        c->why_not = "a parameter sits on its search bound";
    } else if (e->region == EXT_AFTER_SEP && !offset_significant(c, k->ra2, n, p, s, k->t_end)) {
        c->valid = 0;
        c->why_not = "the offset is within the noise of the record's mean";
    }
}

/* Look-alikes (ext_t.alike: a friction and a zero shift after separation)
 * cannot be told apart by where they act, so each candidate c[i] of
 * extension ce[i] counts only when it explains the record better than
 * every look-alike does, by the naming margin. */
static void confusable(diag_cand_t *c, const ext_t *const *ce, int n)
{
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            if (j != i && ce[i]->alike && ce[j]->alike == ce[i]->alike && c[i].valid &&
                !(c[i].delta_ic < c[j].delta_ic + DIAG_DELTA_IC)) {
                c[i].valid = 0;
                c[i].why_not = ce[j]->alike_note;
            }
}

/* The band below DIAG_SPLIT_HZ of residual x: its rms, the rms from there
 * to DIAG_MID_HZ, and the noise's level in the band, the larger of two
 * readings: white noise measured before impact, carried into the band; and
 * the residual's own level just above the band (where no lumped crush model
 * acts) carried down as a flat spectrum. The second holds the structural
 * ringing's onset, a transient that starts with the pulse: its spectrum is
 * flat below the mode, so it reaches the band as much as the band above
 * it. lo is scratch of n. 0 or -1. */
static int low_band(const double *x, size_t n, const diag_pulse_t *p, double *lo, double *rms_low, double *rms_mid,
                    double *noise)
{
    size_t w_lo = (size_t)lround(1 / (p->dt_s * DIAG_SPLIT_HZ)) | 1;
    size_t w_mid = (size_t)lround(1 / (p->dt_s * DIAG_MID_HZ)) | 1;
    double a = 0, b = 0;
    if (diag_lowpass(x, n, w_lo, lo)) return -1;
    for (size_t i = 0; i < n; i++) a += lo[i] * lo[i];
    if (diag_midpass(x, n, w_lo, w_mid, lo)) return -1;
    for (size_t i = 0; i < n; i++) b += lo[i] * lo[i];
    *rms_low = sqrt(a / (double)n);
    *rms_mid = sqrt(b / (double)n);
    *noise = fmax(p->sigma_pre_g * p->low_ratio, *rms_mid * p->low_ratio / p->mid_ratio);
    return 0;
}

static int cmp_cand(const void *a, const void *b)
{
    const diag_cand_t *x = a, *y = b;
    return (x->delta_ic > y->delta_ic) - (x->delta_ic < y->delta_ic);
}

/* The finding in words (ext_t.describe). */
static void describe(const diag_result_t *r, const diag_cand_t *c, char *buf, size_t len)
{
    const ext_t *e = ext_of(c->model.kind);
    if (e && e->describe) e->describe(c, r, buf, len);
    else snprintf(buf, len, "%s", c->effect);
}

static void sentence(diag_result_t *r, const diag_pulse_t *p)
{
    char where[384] = "", what[256];
    size_t o = 0;
    if (r->n_win > 0) {
        o += (size_t)snprintf(where + o, sizeof where - o, "the residual is concentrated at ");
        for (int i = 0; i < r->n_win && i < 3 && o < sizeof where; i++)
            o += (size_t)snprintf(where + o, sizeof where - o, "%s%.0f-%.0f ms, %s, and shows most in %s",
                                  i ? "; at " : "", 1e3 * r->win[i].t_start_s, 1e3 * r->win[i].t_end_s,
                                  diag_phase_name(r->win[i].phase), diag_quantity_name(r->win[i].quantity));
    } else {
        snprintf(where, sizeof where, "no window of the residual exceeds the noise");
    }
    if (r->best >= 0) {
        const diag_cand_t *c = &r->cand[r->best];
        describe(r, c, what, sizeof what);
        int n = snprintf(r->explanation, sizeof r->explanation,
                         "%s; %s explains it: rebound %.1f -> %.1f km/h, RMSE of acceleration %.2f g -> %.2f g "
                         "(delta BIC %.1f on N_eff %.0f)",
                         where, what, r->rebound_before_kmh, r->rebound_after_kmh, r->before.rmse_accel_g,
                         r->after.rmse_accel_g, c->delta_ic, r->n_eff);
        /* a valid rival within the naming margin: the record does not tell
         * the two apart, and the engineer must hear it (judged on the like
         * searches the catalogue was compared on) */
        for (int i = r->best + 1; i < r->n_cand && n > 0 && (size_t)n < sizeof r->explanation; i++)
            if (r->cand[i].valid && r->cand[i].delta_ic_compared < c->delta_ic_compared - DIAG_DELTA_IC) {
                n += snprintf(r->explanation + n, sizeof r->explanation - (size_t)n,
                              "; %s fits nearly as well (delta BIC %.1f), so the record does not tell the two "
                              "apart", r->cand[i].effect, r->cand[i].delta_ic);
                break;
            }
        if (!r->complete && n > 0 && (size_t)n < sizeof r->explanation)
            snprintf(r->explanation + n, sizeof r->explanation - (size_t)n,
                     "; below %.0f Hz it explains %.0f%% of the residual's excess over the noise (%.3f g "
                     "there): incomplete", DIAG_SPLIT_HZ, 100 * r->excess_explained, r->noise_low_after_g);
    } else if (!strcmp(r->finding, "none")) {
        snprintf(r->explanation, sizeof r->explanation,
                 "the base model explains the record to within its noise: residual below %.0f Hz %.3f g rms "
                 "against %.3f g of noise there (residual %.2f g rms in all, noise %.2f g); %s", DIAG_SPLIT_HZ,
                 r->rms_low_g, r->noise_low_g, r->rmse_base_g, r->sigma_g, where);
    } else {
        snprintf(r->explanation, sizeof r->explanation,
                 "%s; the residual (%.2f g rms) exceeds the noise (%.2f g) but no catalogue extension explains "
                 "it (best delta BIC %.1f)", where, r->rmse_base_g, r->sigma_g,
                 r->n_cand ? r->cand[0].delta_ic : 0.0);
    }
    if (p->rigid_barrier) {
        size_t n = strlen(r->explanation);
        snprintf(r->explanation + n, sizeof r->explanation - n,
                 "; the barrier is rigid (the test's set-up), so its compliance was not tested");
    }
}

int diagnose(const diag_pulse_t *p, diag_result_t *r)
{
    diag_pulse_t pm = *p, po = *p;
    p = &pm;
    memset(r, 0, sizeof *r);
    r->best = -1;
    size_t n = p->n;
    double *ra = malloc(n * sizeof *ra), *rv = malloc(n * sizeof *rv), *rx = malloc(n * sizeof *rx);
    double *ra2 = malloc(n * sizeof *ra2), *lo = malloc(n * sizeof *lo), *rb = malloc(n * sizeof *rb);
    const ext_t *ce[DIAG_MAX_CAND];
    diag_sim_t s;
    memset(&s, 0, sizeof s);
    if (!ra || !rv || !rx || !ra2 || !lo || !rb || diag_sim_alloc(&s, n)) goto fail;
    if (diag_sim_alloc(&r->sim_base, n) || diag_sim_alloc(&r->sim_aug, n)) goto fail;
    if (diag_fit_base(&r->base, p)) goto fail;

    /* every extension, fitted with the base parameters free */
    for (int i = 0; ext_at(i) && r->n_cand < DIAG_MAX_CAND; i++) {
        const ext_t *e = ext_at(i);
        diag_cand_t *c = &r->cand[r->n_cand];
        if (e->needs_occupant || e->needs_engine) continue;
        if (e->barrier && p->rigid_barrier) continue;   /* the test's set-up: a wall without a face of its own */
        memset(c, 0, sizeof *c);
        c->effect = e->kind->name;
        if (diag_fit_ext(&c->model, e->kind, &r->base, p)) continue;
        ce[r->n_cand++] = e;
    }
    /* an extension's fit is also a new start for the base: the comparison
     * must be against the best base found, not against a local minimum */
    double ssr0 = diag_ssr(&r->base, p, &s);
    for (int i = 0; i < r->n_cand; i++) {
        model_t t = r->base;
        if (isfinite(diag_refit_base(&t, &r->cand[i].model, p))) {
            double f = diag_ssr(&t, p, &s);
            if (f < ssr0) { ssr0 = f; r->base = t; }
        }
    }
    /* the sensor's mount (diag_simulate): each fit found its basin on the
     * body's response; the mount's term is then added to every model and
     * each polished with it. From here on every model carries it */
    pm.mount = 1;
    /* with the occupant channel, its belt load on the body is measured
     * physics the vehicle's models carry from here on too; the two-channel
     * fits (restraint_slack) hold the occupant themselves and start from
     * the base without it */
    po.mount = 1;
    model_t occ_start = r->base;
    if (p->occ_a_g) diag_polish(&occ_start, &po);
    pm.occ_load = p->occ_a_g != NULL;
    r->occ_load_kg = p->occ_load ? p->occ_kg : 0;
    diag_polish(&r->base, p);
    if (p->occ_load) {
        /* the load shifts the crush law the unloaded fit found: the base is
         * fitted again with it, and the better of the two kept */
        model_t t;
        if (!diag_fit_base(&t, p) && diag_polish(&t, p) < diag_ssr(&r->base, p, &s)) r->base = t;
    }
    for (int i = 0; i < r->n_cand; i++) diag_polish(&r->cand[i].model, p);
    if (diag_simulate(&r->base, p, &r->sim_base)) goto fail;

    double peak = 0, dmax = 0;
    ssr0 = 0;
    for (size_t i = 0; i < n; i++) {
        ra[i] = r->sim_base.a_g[i] - p->a_g[i];
        rv[i] = r->sim_base.v_ms[i] - p->v_ms[i];
        rx[i] = r->sim_base.x_m[i] - p->x_m[i];
        ssr0 += ra[i] * ra[i];
        peak = fmax(peak, fabs(p->a_g[i]));
        dmax = fmax(dmax, p->x_m[i]);
    }
    r->n_eff = (double)n * p->neff_ratio;
    r->rmse_base_g = sqrt(ssr0 / (double)n);
    r->sigma_pre_g = p->sigma_pre_g;
    r->sigma_hf_g = diag_rms_above(ra, n, 1 / p->dt_s, DIAG_SPLIT_HZ);
    r->sigma_g = fmax(r->sigma_pre_g, r->sigma_hf_g);
    /* misfit test in the band where lumped-model physics lives */
    if (low_band(ra, n, p, lo, &r->rms_low_g, &r->rms_mid_g, &r->noise_low_g)) goto fail;
    /* white noise there is chi-square on the band's own independent samples
     * (about 4 in 0.16 s, not 2 * 40 Hz * T): its 99th percentile */
    r->n_eff_low = (double)n * diag_neff_ratio_low(1 / p->dt_s, DIAG_CFC, DIAG_SPLIT_HZ);
    r->low_factor = sqrt(diag_chi2_quantile(r->n_eff_low, DIAG_Z_TEST) / r->n_eff_low);
    r->misfit = r->rms_low_g > r->low_factor * r->noise_low_g;
    r->t_mc = r->sim_base.t_mc;
    r->t_sep = r->sim_base.t_sep;
    double scale[3] = {fmax(peak, 1e-9), p->v0_ms, fmax(dmax, 1e-9)};
    r->n_win = diag_windows(ra, rv, rx, n, p->dt_s, r->sigma_g, r->t_mc, r->t_sep, scale, r->win, DIAG_MAX_WIN);

    int k0 = diag_n_free(r->base.kind);
    double ic0 = diag_ic(ssr0, n, r->n_eff, k0), t_end = (double)n * p->dt_s;
    /* the band below the structural ringing: ringing is correlated noise a
     * flexible extension can partly follow, so evidence counted there only
     * is physics (its own N_eff: fewer independent samples than the CFC band) */
    size_t w_ring = (size_t)lround(1 / (p->dt_s * DIAG_RING_HZ)) | 1;
    double n_eff_band = (double)n * diag_neff_ratio_band(1 / p->dt_s, DIAG_CFC, DIAG_RING_HZ), ssr_b0 = 0;
    diag_smooth(ra, n, w_ring, rb);
    for (size_t j = 0; j < n; j++) ssr_b0 += rb[j] * rb[j];
    double ic_b0 = diag_ic(ssr_b0, n, n_eff_band, k0);
    score_t sk = {ra, ic0, r->n_eff, ic_b0, n_eff_band, t_end, w_ring, ra2, lo, &s};
    for (int i = 0; i < r->n_cand; i++) score(&r->cand[i], ce[i], p, &sk);
    confusable(r->cand, ce, r->n_cand);
    /* restraint_slack hook (ext_restraint_slack.h): two channels, its own base */
    if (p->occ_a_g && r->n_cand < DIAG_MAX_CAND && !diag_occ_candidate(&po, &occ_start, &r->cand[r->n_cand], &r->occ)) {
        diag_occ_rebase(r->occ, r->cand, r->n_cand, n, r->n_eff, ic0);
        r->n_cand++;
    }
    qsort(r->cand, (size_t)r->n_cand, sizeof r->cand[0], cmp_cand);

    for (int i = 0; i < r->n_cand; i++) r->cand[i].delta_ic_compared = r->cand[i].delta_ic;
    for (int i = 0; i < r->n_cand; i++)
        if (r->cand[i].valid && r->cand[i].delta_ic < DIAG_DELTA_IC) { r->best = i; break; }
    /* the finding's estimate: the catalogue is compared on like searches,
     * then the named extension's own fit is searched further
     * (diag_refine_ext) and kept when it fits better and still counts */
    if (r->best >= 0) {
        diag_cand_t t = r->cand[r->best];
        if (diag_refine_ext(&t.model, p) == 1) {
            score(&t, ext_of(t.model.kind), p, &sk);
            if (t.valid && t.delta_ic < r->cand[r->best].delta_ic) r->cand[r->best] = t;
        }
    }
    compare(&r->before, p, &r->sim_base);
    r->rebound_before_kmh = rebound_kmh(r->sim_base.v_ms, n);
    if (r->best >= 0) {
        const diag_cand_t *c = &r->cand[r->best];
        r->finding = c->effect;
        r->augmented = c->model;
        diag_simulate(&r->augmented, p, &r->sim_aug);
        /* complete: what is left is noise in the whole band and below
         * DIAG_SPLIT_HZ; the share explained is counted in that band, where
         * ringing does not swamp the excess. The noise there is read again
         * from the augmented residual: the physics found is out of its
         * 40-100 Hz band then (a 60 Hz link is in the base residual's) */
        double low_aug, mid_aug, nl;
        for (size_t j = 0; j < n; j++) ra2[j] = r->sim_aug.a_g[j] - p->a_g[j];
        if (low_band(ra2, n, p, lo, &low_aug, &mid_aug, &nl)) goto fail;
        double excess = r->rms_low_g * r->rms_low_g - nl * nl;
        r->noise_low_after_g = nl;
        double drop = r->rms_low_g * r->rms_low_g - low_aug * low_aug;
        r->excess_explained = excess > 0 ? fmax(0, fmin(1, drop / excess)) : 1;
        r->complete = c->rmse_g <= DIAG_NOISE_FACTOR * r->sigma_g && low_aug <= r->low_factor * nl;
        /* where the improvement is concentrated, below the structural ringing */
        r->has_win = diag_gain_window(ra, ra2, n, p->dt_s, w_ring, DIAG_WIN_SHARE, &r->win_t0_s, &r->win_t1_s) == 0;
    } else {
        r->augmented = r->base;
        diag_simulate(&r->augmented, p, &r->sim_aug);
        r->noise_low_after_g = r->noise_low_g;
        r->complete = !r->misfit;
        r->finding = r->complete ? "none" : "unexplained";
    }
    compare(&r->after, p, &r->sim_aug);
    r->rebound_after_kmh = rebound_kmh(r->sim_aug.v_ms, n);
    sentence(r, p);
    free(ra); free(rv); free(rx); free(ra2); free(lo); free(rb);
    diag_sim_free(&s);
    return 0;
fail:
    free(ra); free(rv); free(rx); free(ra2); free(lo); free(rb);
    diag_sim_free(&s);
    diag_result_free(r);
    return -1;
}

void diag_result_free(diag_result_t *r)
{
    diag_sim_free(&r->sim_base);
    diag_sim_free(&r->sim_aug);
    diag_occ_free(r->occ); /* restraint_slack hook */
    r->occ = NULL;
}

const char *diag_cand_note(const diag_cand_t *c, char *buf, size_t len)
{
    if (!c->valid) snprintf(buf, len, "rejected: %s", c->why_not ? c->why_not : "");
    else if (c->delta_ic != c->delta_ic_compared)
        snprintf(buf, len, "named at %.2f, then its fit searched further", c->delta_ic_compared);
    else snprintf(buf, len, "%s", "");
    return buf;
}
