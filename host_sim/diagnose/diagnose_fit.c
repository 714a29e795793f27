/* diagnose_fit.c - the diagnosis's pulse, its simulation of a model on the
 * record's grid (integrated by the firmware core, then CFC-filtered like the
 * record), and least-squares fits of the base model and the extensions.
 *
 * Fits minimise the acceleration residual (g) over the pulse with the
 * bounded Levenberg-Marquardt of opt.h on log-scaled stiffness and damping.
 * Knot boxes do not overlap (x1 in 5-45% of cm, x2 in 50-95%; likewise the
 * rate knots over v0), so every point in the box builds a valid model. The
 * base fit starts from the equation-error NNLS of firmware/REFERENCE.md §9:
 * with x and v integrated from the record, -m a = k(x) x + c(v) v is linear
 * in the eight knot values; solved over a grid of knot positions.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cs_real.h"
#include "diagnose/diagnose.h"
#include "diagnose/ext.h"
#include "fit/fit.h"
#include "standards/j211.h"
#include "numeric/nnls.h"
#include "numeric/opt.h"
#include "models/sim_drive.h"

#define G0 CS_G
#define MAX_H_S 2e-5       /* integrator sub-step (stiff engine and barrier contacts) */
#define MODEL_PAD_S 0.01   /* at-rest samples before impact, for the model's filter */
#define MAX_PULSE_S 0.25
#define FULL_EVALS 1200    /* LM budget of an extension fit */
#define SCREEN_EVALS 300   /* ... and of each start's first look on a grid of more than */
#define POLISH_STARTS 4    /* ... twice this many starts, this many of which go on */
#ifndef DIAG_BASE_RUNS
#define DIAG_BASE_RUNS 1
#endif

int diag_pulse_make(diag_pulse_t *p, const record_t *r, double mass_kg, double v0_kmh, char *err, size_t errlen)
{
    memset(p, 0, sizeof *p);
    if (!(mass_kg > 0) || !(v0_kmh > 0)) {
        snprintf(err, errlen, "%s: mass and impact speed unknown (give --mass KG and --v0 KMH)", r->name);
        return -1;
    }
    double fs = 1 / r->dt_s;
    size_t i0 = record_index(r, 0);
    if (r->n < i0 + 200) {
        snprintf(err, errlen, "%s: too few samples after impact (%zu)", r->name, r->n - i0);
        return -1;
    }
    double *y = malloc(r->n * sizeof *y);
    if (!y) { snprintf(err, errlen, "out of memory"); return -1; }
    if (j211_filter(y, r->ch[REC_AX], r->n, fs, DIAG_CFC, J211_SAE)) {
        free(y);
        snprintf(err, errlen, "%s: sampling rate %.0f Hz too low for CFC %d", r->name, fs, DIAG_CFC);
        return -1;
    }
    /* pre-impact: mean and spread of the raw samples; the spread is carried
     * through the filter by its white-noise gain sqrt(sum h^2) (= sqrt of
     * the N_eff ratio, as sum h = 1), because the filtered pre-impact samples
     * themselves are contaminated by the phaseless filter's view of the impact */
    double mean = 0;
    p->neff_ratio = diag_neff_ratio_cfc(fs, DIAG_CFC);
    if (i0 >= 20) {
        for (size_t i = 0; i < i0; i++) mean += r->ch[REC_AX][i];
        mean /= (double)i0;
        p->sigma_pre_g = diag_std(r->ch[REC_AX], i0) * sqrt(p->neff_ratio);
    }
    size_t n = r->n - i0, nmax = (size_t)lround(MAX_PULSE_S * fs);
    if (n > nmax) n = nmax;
    p->n = n;
    p->dt_s = r->dt_s;
    p->npre = i0;
    p->mass_kg = mass_kg;
    p->v0_ms = v0_kmh / CS_KMH_PER_MS;
    p->a_g = malloc(n * sizeof *p->a_g);
    p->v_ms = malloc(n * sizeof *p->v_ms);
    p->x_m = malloc(n * sizeof *p->x_m);
    if (!p->a_g || !p->v_ms || !p->x_m) { free(y); diag_pulse_free(p); snprintf(err, errlen, "out of memory"); return -1; }
    for (size_t i = 0; i < n; i++) p->a_g[i] = y[i0 + i] - mean;
    free(y);
    p->v_ms[0] = p->v0_ms;
    p->x_m[0] = 0;
    for (size_t i = 1; i < n; i++) {
        p->v_ms[i] = p->v_ms[i - 1] + 0.5 * (p->a_g[i - 1] + p->a_g[i]) * G0 * p->dt_s;
        p->x_m[i] = p->x_m[i - 1] + 0.5 * (p->v_ms[i - 1] + p->v_ms[i]) * p->dt_s;
    }
    pulse_opts_t po;
    memset(&po, 0, sizeof po);
    po.cfc = DIAG_CFC;
    po.t_end_s = (double)(n - 1) * r->dt_s;
    po.v0_kmh = v0_kmh;
    po.v0_given = 1;
    po.mass_kg = mass_kg;
    char perr[256];
    p->has_cal = pulse_prepare(&p->cal, r, &po, perr, sizeof perr) == 0 && p->cal.n == n;
    p->low_ratio = diag_low_ratio_cfc(fs, DIAG_CFC, DIAG_SPLIT_HZ);
    p->mid_ratio = diag_mid_ratio_cfc(fs, DIAG_CFC, DIAG_SPLIT_HZ, DIAG_MID_HZ);
    return 0;
}

void diag_pulse_free(diag_pulse_t *p)
{
    free(p->a_g); free(p->v_ms); free(p->x_m);
    p->a_g = p->v_ms = p->x_m = NULL;
    if (p->has_cal) pulse_free(&p->cal);
    p->has_cal = 0;
    free(p->occ_a_g); /* restraint_slack hook */
    free(p->occ_low_g);
    p->occ_a_g = p->occ_low_g = NULL;
}

int diag_sim_alloc(diag_sim_t *s, size_t n)
{
    size_t pad = n + (size_t)4096;
    s->a_g = calloc(pad, sizeof *s->a_g);
    s->v_ms = calloc(n, sizeof *s->v_ms);
    s->x_m = calloc(n, sizeof *s->x_m);
    return s->a_g && s->v_ms && s->x_m ? 0 : -1;
}

void diag_sim_free(diag_sim_t *s)
{
    free(s->a_g); free(s->v_ms); free(s->x_m);
    s->a_g = s->v_ms = s->x_m = NULL;
}

/* The sensor's mount: a sensor on a mount of resonance w reads, below its
 * ringing, a - a''/w^2 (the mount's quasi-static relative acceleration;
 * ringing transfer y'' + 2 zeta w y' + w^2 y = -a). Its coefficient
 * c = scale / w^2 is linear in the model's output, so it is solved in closed
 * form against the channel `rec` (least squares, c from 0 to a unit mount at
 * the lowest ringing, 1 / (2 pi DIAG_RING_HZ)^2). Every model carries it. */
static void mount(diag_sim_t *s, const double *rec, size_t n, double dt)
{
    double rd = 0, dd = 0, *a = s->a_g, cmax = 1 / pow(2 * M_PI * DIAG_RING_HZ, 2);
    for (size_t i = 1; i + 1 < n; i++) {
        double d2 = (a[i + 1] - 2 * a[i] + a[i - 1]) / (dt * dt);
        rd += (a[i] - rec[i]) * d2;
        dd += d2 * d2;
    }
    double c = dd > 0 ? fmin(fmax(rd / dd, 0), cmax) : 0;
    s->mount_c = c;
    if (c == 0) return;
    /* in place: a[i-1] is already corrected, so keep the old value */
    double prev = a[0];
    for (size_t i = 1; i + 1 < n; i++) {
        double cur = a[i];
        a[i] -= c * (a[i + 1] - 2 * cur + prev) / (dt * dt);
        prev = cur;
    }
}

int diag_simulate(const model_t *m, const diag_pulse_t *p, diag_sim_t *s)
{
    return diag_simulate_channel(m, p, s, p->a_g);
}

/* diag_simulate's view of one run while sim_drive integrates. */
typedef struct {
    const model_sys_t *sys;
    const diag_pulse_t *p;
    const ext_t *e;
    diag_sim_t *s;
    double *a, dmax;    /* a: the sensor's acceleration after the filter pad */
    int load, sep_found;
} run_t;

/* Sample i: the occupant's load for the step that follows, the sensor's
 * histories, maximum crush, separation and the extension's event. */
static int run_sample(void *ctx, size_t i, lpm_state_t *st)
{
    run_t *q = ctx;
    const model_sys_t *sys = q->sys;
    const diag_pulse_t *p = q->p;
    const lpm_elem_t *c = &sys->lpm.elem[0];
    diag_sim_t *s = q->s;
    int k = sys->sensor;
    if (q->load) lpm_set_load(st, &sys->lpm, k, (cs_real)(-p->occ_kg * p->occ_low_g[i] * G0));
    q->a[i] = st->acc[k] / G0 + sys->offset_g;
    s->v_ms[i] = st->v[k];
    s->x_m[i] = st->x[k];
    double d = st->x[c->a] - (c->b == LPM_GROUND ? 0 : st->x[c->b]);
    if (d > q->dmax) { q->dmax = d; s->t_mc = (double)i * p->dt_s; }
    else if (!q->sep_found && i > 0 && st->force[0] <= 0 && d < q->dmax) {
        q->sep_found = 1;
        s->t_sep = (double)i * p->dt_s;
    }
    if (q->e && q->e->event && isnan(s->t_event)) {
        double x[LPM_MAX_MASS];
        for (int j = 0; j < LPM_MAX_MASS; j++) x[j] = st->x[j];
        if (q->e->event(sys, x)) s->t_event = (double)i * p->dt_s;
    }
    return 0;
}

int diag_simulate_channel(const model_t *m, const diag_pulse_t *p, diag_sim_t *s, const double *rec)
{
    model_sys_t sys;
    char err[128];
    if (model_build(m, &sys, err, sizeof err)) return -1;
    const ext_t *e = ext_of(m->kind);
    size_t pad = (size_t)lround(MODEL_PAD_S / p->dt_s);
    if (pad > 4000) pad = 4000;
    int k = sys.sensor, load = p->occ_load && p->occ_low_g && !(e && e->needs_occupant);
    if (load) {
        if (!(sys.lpm.mass_kg[k] > p->occ_kg)) return -1;
        sys.lpm.mass_kg[k] -= (cs_real)p->occ_kg;
    }
    double *a = s->a_g;
    for (size_t i = 0; i < pad; i++) a[i] = 0;
    s->t_mc = 0;
    s->t_sep = (double)p->n * p->dt_s;
    s->t_event = NAN;
    run_t q = {&sys, p, e, s, a + pad, -1, load, 0};
    sim_drive(&sys, p->dt_s, sim_pace_max_h(MAX_H_S, 0), p->n, run_sample, &q);
    s->dmax_m = q.dmax;
    if (j211_filter(a, a, pad + p->n, 1 / p->dt_s, DIAG_CFC, J211_SAE)) return -1;
    memmove(a, a + pad, p->n * sizeof *a);
    for (size_t i = 0; i < p->n; i++)
        if (!isfinite(a[i])) return -1;
    if (p->mount) mount(s, rec, p->n, p->dt_s);
    else s->mount_c = 0;
    return 0;
}

double diag_ssr(const model_t *m, const diag_pulse_t *p, diag_sim_t *s)
{
    if (diag_simulate(m, p, s)) return INFINITY;
    double r = 0;
    for (size_t i = 0; i < p->n; i++) r += (s->a_g[i] - p->a_g[i]) * (s->a_g[i] - p->a_g[i]);
    return r;
}

int diag_n_free(const model_kind_t *k)
{
    int n = 0;
    for (int i = 0; i < k->n_params; i++) n += !(k->params[i].flags & MP_INPUT);
    return n;
}

/* ---- least squares over the free parameters ------------------------------ */

typedef struct {
    model_t m;
    const diag_pulse_t *p;
    diag_sim_t s;
    diag_space_t sp;
} lsq_t;

static void to_model(lsq_t *q, const double *x) { diag_space_apply(&q->sp, x, &q->m); }

static int resid(const double *x, double *r, void *ctx)
{
    lsq_t *q = ctx;
    to_model(q, x);
    if (diag_simulate(&q->m, q->p, &q->s)) return -1;
    for (size_t i = 0; i < q->p->n; i++) r[i] = q->s.a_g[i] - q->p->a_g[i];
    return 0;
}

/* The objective as a sum of squares (opt_check wants one even for lm). */
static double sumsq_fn(const double *x, double bound, void *ctx)
{
    lsq_t *q = ctx;
    (void)bound;
    to_model(q, x);
    return diag_ssr(&q->m, q->p, &q->s);
}

void diag_param_bounds(const model_t *m, const diag_pulse_t *p, int i, double *lo, double *hi)
{
    const model_param_t *q = &m->kind->params[i];
    const ext_t *e = ext_of(m->kind);
    double cm = m->p[PWLPM_CM_M], v0 = p->v0_ms;
    *lo = q->lo;
    *hi = q->hi;
    if (i == PWLPM_X1_M) { *lo = 0.05 * cm; *hi = 0.45 * cm; }
    if (i == PWLPM_X2_M) { *lo = 0.50 * cm; *hi = 0.95 * cm; }
    if (i == PWLPM_V1_MS) { *lo = 0.05 * v0; *hi = 0.45 * v0; }
    if (i == PWLPM_V2_MS) { *lo = 0.50 * v0; *hi = 0.95 * v0; }
    if (e && e->bounds && i >= EXT_N_BASE) e->bounds(i - EXT_N_BASE, m->p, lo, hi);
}

void diag_space(diag_space_t *s, const model_t *m, const diag_pulse_t *p, const unsigned char *fixed)
{
    s->n = 0;
    for (int i = 0; i < m->kind->n_params && s->n < OPT_MAX_N; i++) {
        if ((m->kind->params[i].flags & MP_INPUT) || (fixed && fixed[i])) continue;
        int j = s->n++;
        s->idx[j] = i;
        s->logp[j] = (m->kind->params[i].flags & MP_LOG) != 0;
        diag_param_bounds(m, p, i, &s->lo[j], &s->hi[j]);
        double v = fmin(fmax(m->p[i], s->lo[j]), s->hi[j]);
        if (s->logp[j]) { s->lo[j] = log(s->lo[j]); s->hi[j] = log(s->hi[j]); v = log(v); }
        s->x0[j] = v;
    }
}

void diag_space_problem(opt_problem_t *pr, const diag_space_t *s, int m, void *ctx, long budget)
{
    memset(pr, 0, sizeof *pr);
    pr->n = s->n;
    pr->lo = s->lo;
    pr->hi = s->hi;
    pr->m = m;
    pr->ctx = ctx;
    pr->seeds = s->x0;
    pr->n_seeds = 1;
    pr->max_evals = budget;
    pr->ftol = 1e-6;
}

void diag_space_apply(const diag_space_t *s, const double *x, model_t *m)
{
    for (int j = 0; j < s->n; j++) m->p[s->idx[j]] = s->logp[j] ? exp(x[j]) : x[j];
}

/* LM from m (in place); returns the SSR reached. */
static double lsq(model_t *m, const diag_pulse_t *p, long budget)
{
    lsq_t q;
    memset(&q, 0, sizeof q);
    q.m = *m;
    q.p = p;
    if (diag_sim_alloc(&q.s, p->n)) { diag_sim_free(&q.s); return INFINITY; }
    diag_space(&q.sp, m, p, NULL);
    opt_problem_t pr;
    diag_space_problem(&pr, &q.sp, (int)p->n, &q, budget);
    pr.f = sumsq_fn;
    pr.resid = resid;
    opt_result_t res;
    double f = INFINITY;
    if (opt_lm(&pr, &res) == 0 && isfinite(res.f)) {
        to_model(&q, res.x);
        *m = q.m;
        f = res.f;
    }
    diag_sim_free(&q.s);
    return f;
}

double diag_polish(model_t *m, const diag_pulse_t *p) { return lsq(m, p, FULL_EVALS); }

/* Hat-function weights of a 4-knot curve at u (ends held). */
static void hats(const double *at, double u, double *w)
{
    w[0] = w[1] = w[2] = w[3] = 0;
    if (u <= at[0]) { w[0] = 1; return; }
    for (int i = 1; i < 4; i++)
        if (u <= at[i]) {
            double f = (u - at[i - 1]) / (at[i] - at[i - 1]);
            w[i - 1] = 1 - f;
            w[i] = f;
            return;
        }
    w[3] = 1;
}

/* The crush force at sample i, from the record: -m a (with the occupant's
 * load, -(m - mo) a - mo a_occupant). */
static double crush_force(const diag_pulse_t *p, size_t i)
{
    double f = -p->mass_kg * p->a_g[i] * G0;
    if (p->occ_load && p->occ_low_g) f += p->occ_kg * (p->a_g[i] - p->occ_low_g[i]) * G0;
    return f;
}

/* Equation error F = k(x) x + c(v) v over the contact, for crush x, crush
 * rate v and knots xk, vk; returns the residual norm, fills the eight knot
 * values. */
static double eq_error(const diag_pulse_t *p, const double *xs, const double *vs, const double *xk, const double *vk,
                       double *kc)
{
    double G[64] = {0}, h[8] = {0}, row[8], wk[4], wc[4], cost = 0;
    for (size_t i = 0; i < p->n; i++) {
        double x = xs[i], v = vs[i], f = crush_force(p, i);
        if (x <= 0 || f <= 0) continue;
        if (v < 0 && i > 0 && vs[i - 1] < 0 && f < 0.02 * p->mass_kg * G0) break;
        hats(xk, x, wk);
        hats(vk, v, wc);
        for (int j = 0; j < 4; j++) { row[j] = wk[j] * x; row[4 + j] = wc[j] * v; }
        for (int a = 0; a < 8; a++) {
            h[a] += row[a] * f;
            for (int b = 0; b < 8; b++) G[a * 8 + b] += row[a] * row[b];
        }
        cost += f * f;
    }
    if (nnls_gram(G, h, 8, kc) < 0) return INFINITY;
    /* |Ax - b|^2 = x'Gx - 2x'h + b'b */
    double q = cost;
    for (int a = 0; a < 8; a++) {
        q -= 2 * kc[a] * h[a];
        for (int b = 0; b < 8; b++) q += kc[a] * G[a * 8 + b] * kc[b];
    }
    return q;
}

/* Crush laws by equation error on a knot grid, from crush xs and its rate
 * vs: for each of the 9 stiffness-knot pairs the best of the 4 damping-knot
 * pairs, into law[] (m's other parameters kept, cm_m set from the crush);
 * err[] their equation errors. -1 when there is no crush. */
static int law_grid(const diag_pulse_t *p, const double *xs, const double *vs, const model_t *m, model_t law[9],
                    double err[9])
{
    static const double fx1[] = {0.15, 0.3, 0.42}, fx2[] = {0.55, 0.7, 0.85}, fv1[] = {0.2, 0.4}, fv2[] = {0.6, 0.85};
    double cm = 0, v0 = p->v0_ms;
    for (size_t i = 0; i < p->n; i++) cm = fmax(cm, xs[i]);
    if (!(cm > 0.01)) return -1;
    cm *= 1.02;
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
            err[3 * a + b] = INFINITY;
            for (int c = 0; c < 2; c++)
                for (int d = 0; d < 2; d++) {
                    double xk[4] = {0, fx1[a] * cm, fx2[b] * cm, cm}, vk[4] = {0, fv1[c] * v0, fv2[d] * v0, v0}, kc[8];
                    double e = eq_error(p, xs, vs, xk, vk, kc);
                    if (!(e < err[3 * a + b])) continue;
                    model_t t = *m;
                    for (int j = 0; j < 4; j++) {
                        t.p[PWLPM_K1 + j] = fmax(kc[j], 1e3);
                        t.p[PWLPM_C1 + j] = fmax(kc[4 + j], 10);
                    }
                    t.p[PWLPM_X1_M] = xk[1];
                    t.p[PWLPM_X2_M] = xk[2];
                    t.p[PWLPM_CM_M] = cm;
                    t.p[PWLPM_V1_MS] = vk[1];
                    t.p[PWLPM_V2_MS] = vk[2];
                    err[3 * a + b] = e;
                    law[3 * a + b] = t;
                }
        }
    return 0;
}

/* Start t's crush law found afresh with its support moving (ext_t.support):
 * the support driven by the recorded crush force, the crush left is the
 * car's travel less the support's, and of the 9 equation-error laws on it
 * (law_grid) the one whose simulation fits the record best. Not the least
 * equation error: that weighs the onset's ringing as force and picks a
 * stiff first segment (diag_fit_base). 0, or -1 (t unchanged). */
static int law_on_support(model_t *t, const ext_t *e, const diag_pulse_t *p, diag_sim_t *s)
{
    size_t n = p->n;
    double *f = malloc(3 * n * sizeof *f), err[9];
    model_t law[9];
    if (!f) return -1;
    double *x = f + n, *v = x + n;
    for (size_t i = 0; i < n; i++) {
        f[i] = p->x_m[i] > 0 ? fmax(crush_force(p, i), 0) : 0;
        x[i] = p->x_m[i];
        v[i] = p->v_ms[i];
    }
    e->support(t->p + EXT_N_BASE, f, n, p->dt_s, x, v);
    int b = -1;
    if (law_grid(p, x, v, t, law, err) == 0)
        for (int j = 0; j < 9; j++) {
            if (isfinite(err[j])) err[j] = diag_ssr(&law[j], p, s);
            if (isfinite(err[j]) && (b < 0 || err[j] < err[b])) b = j;
        }
    if (b >= 0) *t = law[b];
    free(f);
    return b >= 0 ? 0 : -1;
}

/* The caller's start (diag_pulse_t.start) when it is of kind k: polished,
 * and kept in *m when its sum of squares beats *best. */
static void try_start(model_t *m, const model_kind_t *k, const diag_pulse_t *p, double *best)
{
    if (!p->start || p->start->kind != k) return;
    model_t t = *p->start;
    double g = lsq(&t, p, FULL_EVALS);
    if (g < *best) { *best = g; *m = t; }
}

int diag_fit_base(model_t *m, const diag_pulse_t *p)
{
    memset(m, 0, sizeof *m);
    m->kind = &model_pwlpm;
    double v0 = p->v0_ms;
    m->p[PWLPM_MASS_KG] = p->mass_kg;
    m->p[PWLPM_V0_KMH] = v0 * CS_KMH_PER_MS;
    m->p[PWLPM_VCAL_KMH] = v0 * CS_KMH_PER_MS;
    m->p[PWLPM_EXTRAPOLATE] = 0;
    /* equation-error starts over a knot grid, the best one per stiffness-knot
     * pair polished on the filtered objective. Not just the best few overall:
     * the equation error weighs the filtered pulse's ringing as force, most
     * at the onset, and so ranks a stiff first segment that imitates the
     * onset's first ringing cycle above the right knots (a held-out control
     * stuck at 0.218 g rms with the first knot at 15% of the crush, while the
     * same record's base fits to 0.195 g with it at 40%) */
    double best[9];
    model_t cand[9];
    if (law_grid(p, p->x_m, p->v_ms, m, cand, best)) return -1;
    double f = INFINITY;
    for (int s = 0; s < 9; s++) {
        if (!isfinite(best[s])) continue;
        double g = lsq(&cand[s], p, 1500);
        if (g < f) { f = g; *m = cand[s]; }
    }
    try_start(m, m->kind, p, &f);
    /* the global fit from several random streams: a base stuck in a local
     * minimum would hand its misfit to whichever extension escapes it */
    for (int seed = 1; p->has_cal && seed <= DIAG_BASE_RUNS; seed++) {
        fit_opts_t o;
        fit_result_t res;
        char err[256];
        memset(&o, 0, sizeof o);
        o.model = *m;
        o.ch[0] = &p->cal;
        o.method = FIT_DEFAULT;
        o.seed = (uint64_t)seed;
        o.substeps = sim_substeps(sim_pace_max_h(MAX_H_S, 0), p->dt_s);
        if (fit_run(&o, &res, err, sizeof err) == 0) {
            model_t t = res.model;
            t.p[PWLPM_CM_M] = m->p[PWLPM_CM_M];
            double g = lsq(&t, p, 1500);
            if (g < f) { f = g; *m = t; }
        }
    }
    return isfinite(f) ? 0 : -1;
}

double diag_refit_base(model_t *m, const model_t *from, const diag_pulse_t *p)
{
    model_t t = *m;
    for (int j = 0; j < EXT_N_BASE; j++) t.p[j] = from->p[j];
    double f = lsq(&t, p, 1200);
    if (isfinite(f)) *m = t;
    return f;
}

/* LM from each of the ns starts t, the best into *m when it beats *best.
 * On a large grid every start a short way, then the best few to
 * convergence: most starts settle early in a poor basin, and the good basin
 * is among the lowest after a few hundred evaluations (screening the
 * engine's 7 starts to 3 lost fixed-seed case 23's best basin, so small
 * grids run every start in full). */
static void run_starts(model_t *t, int ns, const diag_pulse_t *p, model_t *m, double *best)
{
    double f[EXT_MAX_START];
    int screen = ns > 2 * POLISH_STARTS;
    for (int i = 0; i < ns; i++) f[i] = lsq(&t[i], p, screen ? SCREEN_EVALS : FULL_EVALS);
    for (int r = 0; r < (screen ? POLISH_STARTS : ns); r++) {
        int b = -1;
        for (int i = 0; i < ns; i++)
            if (isfinite(f[i]) && (b < 0 || f[i] < f[b])) b = i;
        if (b < 0) break;
        double g = screen ? lsq(&t[b], p, FULL_EVALS) : f[b];
        f[b] = INFINITY;  /* taken */
        if (g < *best) { *best = g; *m = t[b]; }
    }
}

int diag_fit_ext(model_t *m, const model_kind_t *k, const model_t *base, const diag_pulse_t *p)
{
    const ext_t *e = ext_of(k);
    if (!e) return -1;
    diag_sim_t s;
    if (diag_sim_alloc(&s, p->n)) { diag_sim_free(&s); return -1; }
    double dmax = diag_simulate(base, p, &s) ? base->p[PWLPM_CM_M] : s.dmax_m;
    diag_sim_free(&s);
    int ng = e->start(0, p->mass_kg, dmax, (double[EXT_MAX_P]){0});
    int ns = e->adapt ? 2 * ng : ng; /* ext.h: each start as is and bent back */
    if (ns > EXT_MAX_START) ns = EXT_MAX_START;
    model_t t[EXT_MAX_START];
    for (int i = 0; i < ns; i++) {
        memset(&t[i], 0, sizeof t[i]);
        t[i].kind = k;
        for (int j = 0; j < EXT_N_BASE; j++) t[i].p[j] = base->p[j];
        e->start(i % ng, p->mass_kg, dmax, t[i].p + EXT_N_BASE);
        if (i >= ng) e->adapt(t[i].p);
    }
    double best = INFINITY;
    run_starts(t, ns, p, m, &best);
    try_start(m, k, p, &best);
    return isfinite(best) ? 0 : -1;
}

int diag_refine_ext(model_t *m, const diag_pulse_t *p)
{
    const ext_t *e = ext_of(m->kind);
    if (!e || !e->support) return 0;
    diag_sim_t s;
    if (diag_sim_alloc(&s, p->n)) { diag_sim_free(&s); return -1; }
    double best = diag_ssr(m, p, &s), before = best;
    int ns = e->start(0, p->mass_kg, s.dmax_m, (double[EXT_MAX_P]){0});
    if (ns > EXT_MAX_START) ns = EXT_MAX_START;
    model_t t[EXT_MAX_START], got = *m;
    for (int i = 0; i < ns; i++) {
        t[i] = *m;
        e->start(i, p->mass_kg, s.dmax_m, t[i].p + EXT_N_BASE);
        law_on_support(&t[i], e, p, &s);
    }
    diag_sim_free(&s);
    run_starts(t, ns, p, &got, &best);
    if (!(best < before)) return 0;
    *m = got;
    return 1;
}

int diag_start_check(const model_t *m, char *err, size_t errlen)
{
    const ext_t *e = ext_of(m->kind);
    if (m->kind == &model_pwlpm || (e && !e->needs_occupant && !e->needs_engine)) return 0;
    snprintf(err, errlen, "start model %s: not the pwlpm or a vehicle-channel extension of the catalogue",
             m->kind->name);
    return -1;
}
