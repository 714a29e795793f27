/* fit.c - calibration of a model kind to prepared channels (see fit.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "cs_real.h"
#include "fit/fit.h"
#include "fit/fit_seed.h"
#include "lpm.h"
#include "models/sim_drive.h"
#include "numeric/opt.h"

#define MAX_SEEDS 12          /* equation-error seeds kept */
#define EVALS_PER_PARAM 1000  /* FIT_DEFAULT budget, all stages, per free parameter */
#define SEED_LM_EVALS 200     /* quick polish of each seed */
#define DE_SHARE 70           /* % of what is left that goes to DE */
#define POLISH_EVALS 600      /* each final polish */
#define LM_RESTARTS 8         /* perturbed restarts of the polish without gain */

typedef struct {
    const fit_opts_t *o;
    const model_kind_t *k;
    double p[MODEL_MAX_PARAMS];      /* working parameters (inputs fixed) */
    int nf, idx[OPT_MAX_N], logp[OPT_MAX_N];
    int ngr, gr[OPT_MAX_N][3], grn[OPT_MAX_N]; /* knot groups kept in order (search indices) */
    double lo[OPT_MAX_N], hi[OPT_MAX_N]; /* search coordinates */
    int n_ch, mass[2];
    double sign[2], weight[2];
    size_t n;                        /* samples compared per channel */
    int substeps;
    double dt;
    double wa, wv, wx;
    int l1, nq;                      /* L1 objective; quantities with weight != 0 */
    long evals;
} ctx_t;

int fit_method(const char *name)
{
    static const char *const names[] = {"default", "ga", "de", "cmaes", "nm", "lm"};
    for (int i = 0; i < 6; i++)
        if (!strcmp(name, names[i])) return i;
    return -1;
}

static void set_param(model_t *m, const char *name, double v)
{
    int i = model_param_index(m->kind, name);
    if (i >= 0) m->p[i] = v;
}

void fit_inputs_from_pulse(model_t *m, const pulse_t *p)
{
    if (p->mass_kg > 0) set_param(m, "mass_kg", p->mass_kg);
    set_param(m, "v0_kmh", p->v0_ms * CS_KMH_PER_MS);
    set_param(m, "vcal_kmh", p->v0_ms * CS_KMH_PER_MS);
    set_param(m, "cm_m", p->max_crush_m);
}

/* Search coordinate <-> parameter. The free knots of a curve are sorted, so
 * that every point of the box is a valid model (the search need not learn
 * the order x1 < x2 < cm; swapping two knots names the same curve). */
static void to_params(const ctx_t *c, const double *z, double *p)
{
    memcpy(p, c->p, sizeof(double) * (size_t)c->k->n_params);
    for (int j = 0; j < c->nf; j++) p[c->idx[j]] = c->logp[j] ? pow(10, z[j]) : z[j];
    for (int g = 0; g < c->ngr; g++) {
        double v[3];
        int n = c->grn[g];
        for (int a = 0; a < n; a++) v[a] = p[c->idx[c->gr[g][a]]];
        for (int a = 1; a < n; a++)
            for (int b = a; b > 0 && v[b] < v[b - 1]; b--) { double t = v[b]; v[b] = v[b - 1]; v[b - 1] = t; }
        for (int a = 0; a < n; a++) p[c->idx[c->gr[g][a]]] = v[a];
    }
}

/* Knot groups by name: PREFIXx1_m, PREFIXx2_m, PREFIXcm_m and PREFIXv1_ms,
 * PREFIXv2_ms, PREFIXvmax_ms; only the free members, in knot order. */
static void find_groups(ctx_t *c)
{
    static const char *const sets[2][3] = {{"x1_m", "x2_m", "cm_m"}, {"v1_ms", "v2_ms", "vmax_ms"}};
    for (int j = 0; j < c->nf; j++) {
        const char *nm = c->k->params[c->idx[j]].name;
        for (int s = 0; s < 2; s++) {
            size_t ln = strlen(nm), ls = strlen(sets[s][0]);
            if (ln < ls || strcmp(nm + ln - ls, sets[s][0])) continue;
            int n = 0, *g = c->gr[c->ngr];
            for (int a = 0; a < 3; a++) {
                char full[96];
                snprintf(full, sizeof full, "%.*s%s", (int)(ln - ls), nm, sets[s][a]);
                for (int q = 0; q < c->nf; q++)
                    if (!strcmp(c->k->params[c->idx[q]].name, full)) g[n++] = q;
            }
            if (n >= 2) c->grn[c->ngr++] = n;
        }
    }
}

static void to_coords(const ctx_t *c, const double *p, double *z)
{
    for (int j = 0; j < c->nf; j++) {
        double v = p[c->idx[j]];
        z[j] = c->logp[j] ? (v > 0 ? log10(v) : c->lo[j]) : v;
        if (!(z[j] >= c->lo[j])) z[j] = c->lo[j];
        if (z[j] > c->hi[j]) z[j] = c->hi[j];
    }
}

/* One evaluation's comparison while sim_drive integrates. */
typedef struct {
    const ctx_t *c;
    int mass[2];
    double off[2], bound, cost;
    double *r;
} eval_t;

/* Sample i's residuals into the cost (and r); non-zero once it passes the bound. */
static int eval_sample(void *ctx, size_t i, lpm_state_t *s)
{
    eval_t *ev = ctx;
    const ctx_t *c = ev->c;
    for (int ch = 0; ch < c->n_ch; ch++) {
        const pulse_t *p = c->o->ch[ch];
        int q = 0, mi = ev->mass[ch];
        double sg = c->sign[ch], wc = c->weight[ch];
        double e[3] = {wc * c->wa * (sg * s->acc[mi] / CS_G + ev->off[ch] - p->a_g[i]),
                       wc * c->wv * CS_KMH_PER_MS * (sg * s->v[mi] - p->v_ms[i]),
                       wc * c->wx * 100 * (sg * s->x[mi] - p->x_m[i])};
        double w[3] = {c->wa, c->wv, c->wx};
        for (int k = 0; k < 3; k++) {
            if (w[k] == 0) continue;
            if (ev->r) ev->r[((size_t)ch * c->nq + q) * c->n + i] = e[k];
            ev->cost += c->l1 ? fabs(e[k]) : e[k] * e[k];
            q++;
        }
    }
    return !(ev->cost <= ev->bound);
}

/* Integrate and compare. bound: early exit (opt.h); r: residuals or NULL. */
static double simulate(ctx_t *c, const double *z, double bound, double *r)
{
    model_t m = {c->k, {0}};
    model_sys_t sys;
    char err[128];
    to_params(c, z, m.p);
    c->evals++;
    if (model_build(&m, &sys, err, sizeof err)) return INFINITY;
    eval_t ev = {c, {sys.sensor, c->mass[1]}, {sys.offset_g, 0}, bound, 0, r};
    if (c->n_ch == 2 && ev.mass[1] >= sys.lpm.n_mass) return INFINITY;
    sim_drive(&sys, c->dt, sim_pace_count(c->substeps), c->n, eval_sample, &ev);
    if (!(ev.cost <= bound)) return ev.cost == ev.cost ? ev.cost : INFINITY; /* early exit, or NaN */
    return ev.cost;
}

static double obj_f(const double *z, double bound, void *ctx) { return simulate(ctx, z, bound, NULL); }

static int obj_r(const double *z, double *r, void *ctx)
{
    return isfinite(simulate(ctx, z, INFINITY, r)) ? 0 : -1;
}

/* fit_curves's histories of one mass. */
typedef struct {
    int mi;
    double sign, off;
    double *a_g, *v_ms, *x_m;
} curves_t;

static int curves_sample(void *ctx, size_t i, lpm_state_t *s)
{
    curves_t *c = ctx;
    if (c->a_g) c->a_g[i] = c->sign * s->acc[c->mi] / CS_G + c->off;
    if (c->v_ms) c->v_ms[i] = c->sign * s->v[c->mi];
    if (c->x_m) c->x_m[i] = c->sign * s->x[c->mi];
    return 0;
}

int fit_curves(const model_t *m, const pulse_t *p, int mass, double sign, int substeps,
               double *a_g, double *v_ms, double *x_m)
{
    model_sys_t sys;
    char err[128];
    if (model_build(m, &sys, err, sizeof err)) return -1;
    int mi = mass < 0 ? sys.sensor : mass;
    curves_t c = {mi, sign == 0 ? 1 : sign, mi == sys.sensor ? sys.offset_g : 0, a_g, v_ms, x_m};
    sim_drive(&sys, p->dt_s, sim_pace_count(substeps), p->n, curves_sample, &c);
    return 0;
}

void fit_param_box(const fit_opts_t *o, int i, double *lo, double *hi)
{
    const model_kind_t *k = o->model.kind;
    const model_param_t *q = &k->params[i];
    int icm = model_param_index(k, "cm_m"), ivc = model_param_index(k, "vcal_kmh");
    *lo = q->lo, *hi = q->hi;
    if (icm >= 0 && (!strcmp(q->name, "x1_m") || !strcmp(q->name, "x2_m"))) *hi = fmin(*hi, 0.995 * o->model.p[icm]);
    if (ivc >= 0 && (!strcmp(q->name, "v1_ms") || !strcmp(q->name, "v2_ms"))) *hi = fmin(*hi, 0.995 * o->model.p[ivc] / CS_KMH_PER_MS);
    if (o->lo) *lo = fmax(*lo, o->lo[i]);
    if (o->hi) *hi = fmin(*hi, o->hi[i]);
}

/* Free parameters, their search box and the comparison setup. */
static int setup(ctx_t *c, const fit_opts_t *o, char *err, size_t errlen)
{
    memset(c, 0, sizeof *c);
    c->o = o;
    c->k = o->model.kind;
    if (!c->k) { snprintf(err, errlen, "fit: no model kind"); return -1; }
    memcpy(c->p, o->model.p, sizeof(double) * (size_t)c->k->n_params);
    for (int i = 0; i < c->k->n_params; i++) {
        const model_param_t *q = &c->k->params[i];
        int free_ = o->free_mask ? (int)(o->free_mask >> i & 1) : !(q->flags & MP_INPUT);
        if (!free_) continue;
        if (c->nf == OPT_MAX_N) { snprintf(err, errlen, "fit: more than %d free parameters", OPT_MAX_N); return -1; }
        double lo, hi;
        const char *nm = q->name;
        fit_param_box(o, i, &lo, &hi);
        if (!(lo < hi)) { snprintf(err, errlen, "fit: %s has an empty range [%g, %g]", nm, lo, hi); return -1; }
        int lg = (q->flags & MP_LOG) && lo > 0;
        c->idx[c->nf] = i;
        c->logp[c->nf] = lg;
        c->lo[c->nf] = lg ? log10(lo) : lo;
        c->hi[c->nf] = lg ? log10(hi) : hi;
        c->nf++;
    }
    if (c->nf == 0) { snprintf(err, errlen, "fit: no free parameter"); return -1; }
    find_groups(c);
    if (!o->ch[0]) { snprintf(err, errlen, "fit: no channel"); return -1; }
    c->n_ch = o->ch[1] ? 2 : 1;
    c->n = o->ch[0]->n;
    c->dt = o->ch[0]->dt_s;
    if (c->n_ch == 2) {
        if (fabs(o->ch[1]->dt_s - c->dt) > 1e-9 * c->dt) {
            snprintf(err, errlen, "fit: the two channels have different sampling intervals");
            return -1;
        }
        if (o->ch[1]->n < c->n) c->n = o->ch[1]->n;
    }
    c->substeps = o->substeps; /* sim_pace_count: 0 = 1 */
    c->mass[0] = -1;
    c->mass[1] = 1;
    for (int ch = 0; ch < 2; ch++) {
        c->sign[ch] = o->ch_sign[ch] != 0 ? o->ch_sign[ch] : 1;
        c->weight[ch] = o->ch_weight[ch] > 0 ? o->ch_weight[ch] : 1;
    }
    c->wa = o->w_accel, c->wv = o->w_vel, c->wx = o->w_disp;
    if (c->wa == 0 && c->wv == 0 && c->wx == 0) c->wa = 1;
    c->nq = (c->wa != 0) + (c->wv != 0) + (c->wx != 0);
    c->l1 = o->objective == FIT_L1 || (o->objective == FIT_AUTO && o->method == FIT_GA);
    if (o->use_start) {
        model_sys_t sys;
        if (model_build(&o->model, &sys, err, errlen)) return -1;
    }
    return 0;
}

/* Seeds in search coordinates: the caller's, the start, equation error. */
static int collect_seeds(ctx_t *c, double *zs, int max)
{
    const fit_opts_t *o = c->o;
    int ns = 0, np = c->k->n_params;
    if (o->use_start && ns < max) to_coords(c, o->model.p, zs + (size_t)ns++ * c->nf);
    for (int s = 0; s < o->n_seeds && ns < max; s++) to_coords(c, o->seeds + (size_t)s * np, zs + (size_t)ns++ * c->nf);
    if (ns < max && (o->method == FIT_DEFAULT || o->eq_seeds)) {
        model_t m = {c->k, {0}};
        memcpy(m.p, c->p, sizeof m.p);
        double *full = malloc(sizeof(double) * (size_t)MAX_SEEDS * np);
        int ne = c->n_ch == 1 ? fit_seed_pwl(&m, o->ch[0], full, MAX_SEEDS)
               : model_param_index(c->k, "target_kg") >= 0
                   ? fit_seed_vtv(&m, o->ch[0], o->ch[1], c->sign[1], full, MAX_SEEDS)
                   : fit_seed_occupant(&m, o->ch[0], o->ch[1], full, MAX_SEEDS);
        for (int s = 0; s < ne && ns < max; s++) to_coords(c, full + (size_t)s * np, zs + (size_t)ns++ * c->nf);
        free(full);
    }
    if (ns == 0 && (o->method == FIT_NM || o->method == FIT_LM)) {
        /* A local method needs a valid start: the box centre, with the knots
         * of each curve spread over their range (the centre would make them
         * coincide). */
        double *z = zs;
        for (int j = 0; j < c->nf; j++) z[j] = 0.5 * (c->lo[j] + c->hi[j]);
        for (int g = 0; g < c->ngr; g++)
            for (int a = 0; a < c->grn[g]; a++) {
                int j = c->gr[g][a];
                z[j] = c->lo[j] + (c->hi[j] - c->lo[j]) * (a + 1) / (c->grn[g] + 1);
            }
        ns = 1;
    }
    return ns;
}

static void problem(ctx_t *c, opt_problem_t *p, const double *seeds, int ns, long evals)
{
    memset(p, 0, sizeof *p);
    p->n = c->nf;
    p->lo = c->lo;
    p->hi = c->hi;
    p->f = obj_f;
    p->resid = c->l1 ? NULL : obj_r;
    p->m = (int)((size_t)c->n_ch * c->nq * c->n);
    p->ctx = c;
    p->seeds = seeds;
    p->n_seeds = ns;
    p->max_evals = evals;
    p->seed = c->o->seed;
    p->progress = c->o->progress;
    p->pctx = c->o->pctx;
}

/* LM from start, within `evals`; keeps the better of it and (zbest, fbest). */
static void polish(ctx_t *c, const double *start, long evals, double *zbest, double *fbest)
{
    opt_problem_t p;
    opt_result_t r;
    problem(c, &p, start, 1, evals);
    if (c->l1) opt_nm(&p, &r); /* no least squares for L1: Nelder-Mead */
    else opt_lm(&p, &r);
    if (r.f < *fbest) {
        memcpy(zbest, r.x, sizeof(double) * (size_t)c->nf);
        *fbest = r.f;
    }
}

/* Seeds, each polished briefly -> DE around them -> polish of the best with
 * perturbed restarts. */
static void run_default(ctx_t *c, const double *zs, int ns, double *zbest, double *fbest)
{
    long budget = c->o->max_evals > 0 ? c->o->max_evals : EVALS_PER_PARAM * (long)c->nf;
    int nf = c->nf;
    double *pool = malloc(sizeof(double) * (size_t)(2 * ns + 1) * nf);
    int np = 0;
    *fbest = INFINITY;
    for (int s = 0; s < ns && c->evals < budget; s++) {
        double z[OPT_MAX_N], f = INFINITY;
        memcpy(pool + (size_t)np++ * nf, zs + (size_t)s * nf, sizeof(double) * (size_t)nf);
        polish(c, zs + (size_t)s * nf, SEED_LM_EVALS, z, &f);
        if (isfinite(f)) memcpy(pool + (size_t)np++ * nf, z, sizeof(double) * (size_t)nf);
        if (f < *fbest) { *fbest = f; memcpy(zbest, z, sizeof(double) * (size_t)nf); }
    }
    opt_problem_t p;
    opt_result_t r;
    long left = budget - c->evals;
    problem(c, &p, pool, np, left * DE_SHARE / 100);
    p.spread = 0.05;
    p.pop = 10 + 2 * nf;
    opt_de(&p, &r);
    if (r.f < *fbest) { *fbest = r.f; memcpy(zbest, r.x, sizeof(double) * (size_t)nf); }
    free(pool);
    rng_t g;
    rng_seed(&g, c->o->seed ^ 0x1a);
    double start[OPT_MAX_N];
    memcpy(start, zbest, sizeof start);
    for (int round = 0, fails = 0; c->evals < budget && fails <= LM_RESTARTS; round++) {
        double before = *fbest;
        left = budget - c->evals;
        polish(c, start, left < POLISH_EVALS ? left : POLISH_EVALS, zbest, fbest);
        fails = *fbest < before * (1 - 1e-9) ? 0 : fails + 1;
        /* Restart near the best (basin hopping): a kick in every coordinate,
         * cycling from a nudge to a tenth of the range. */
        static const double kicks[4] = {0.005, 0.02, 0.05, 0.1};
        double kick = kicks[round % 4];
        for (int j = 0; j < nf; j++) start[j] = opt_gauss_in(&p, &g, j, zbest[j], kick * (c->hi[j] - c->lo[j]));
    }
}

void fit_model_start(model_t *m, const model_kind_t *kind, const pulse_t *p)
{
    m->kind = kind;
    for (int i = 0; i < kind->n_params; i++) m->p[i] = kind->params[i].flags & MP_OPTIONAL ? kind->params[i].lo : NAN;
    fit_inputs_from_pulse(m, p);
}

uint64_t fit_free_mask(model_t *m, uint64_t fixed, char *err, size_t errlen)
{
    const model_kind_t *k = m->kind;
    uint64_t mask = 0;
    for (int i = 0; i < k->n_params; i++) {
        if (!(k->params[i].flags & MP_INPUT) && !(fixed >> i & 1)) mask |= 1ull << i;
        else if (isnan(m->p[i])) {
            snprintf(err, errlen, "input %s unknown (give --set %s=VALUE)", k->params[i].name, k->params[i].name);
            return 0;
        }
    }
    for (int i = 0; i < k->n_params; i++)
        if (isnan(m->p[i])) m->p[i] = k->params[i].lo; /* free: the search sets it */
    if (!mask) snprintf(err, errlen, "every parameter of %s is fixed", k->name);
    return mask;
}

int fit_run(const fit_opts_t *o, fit_result_t *res, char *err, size_t errlen)
{
    clock_t t0 = clock();
    ctx_t *c = malloc(sizeof *c);
    if (!c) { snprintf(err, errlen, "fit: out of memory"); return -1; }
    if (setup(c, o, err, errlen)) { free(c); return -1; }
    int max = MAX_SEEDS + o->n_seeds + 1;
    double *zs = malloc(sizeof(double) * (size_t)max * c->nf);
    int ns = collect_seeds(c, zs, max);
    double zbest[OPT_MAX_N], fbest;
    if (o->method == FIT_DEFAULT) {
        run_default(c, zs, ns, zbest, &fbest);
    } else {
        static const opt_method_fn fn[] = {NULL, opt_ga, opt_de, opt_cmaes, opt_nm, opt_lm};
        if (o->method < FIT_GA || o->method > FIT_LM || (o->method == FIT_LM && c->l1)) {
            snprintf(err, errlen, "fit: method %d not available%s", o->method, c->l1 ? " for the L1 objective" : "");
            free(zs); free(c);
            return -1;
        }
        opt_problem_t p;
        opt_result_t r;
        problem(c, &p, zs, ns, o->max_evals);
        fn[o->method](&p, &r);
        memcpy(zbest, r.x, sizeof zbest);
        fbest = r.f;
    }
    if (!isfinite(fbest)) {
        snprintf(err, errlen, "fit: no parameter vector in the search box gives a finite %s", c->n_ch == 2 ? "two-channel fit (one mass only?)" : "fit");
        free(zs); free(c);
        return -1;
    }
    memset(res, 0, sizeof *res);
    res->model.kind = c->k;
    to_params(c, zbest, res->model.p);
    res->cost = fbest;
    res->evals = c->evals;
    res->n_free = c->nf;
    res->n_ch = c->n_ch;
    for (int i = 0; i < c->k->n_params; i++) res->lo[i] = res->hi[i] = NAN;
    for (int j = 0; j < c->nf; j++) {
        res->lo[c->idx[j]] = c->logp[j] ? pow(10, c->lo[j]) : c->lo[j];
        res->hi[c->idx[j]] = c->logp[j] ? pow(10, c->hi[j]) : c->hi[j];
    }
    for (int ch = 0; ch < c->n_ch; ch++) {
        const pulse_t *p = o->ch[ch];
        size_t n = c->n;
        double *a = malloc(sizeof(double) * p->n * 3), *v = a + p->n, *x = v + p->n;
        fit_curves(&res->model, p, ch == 0 ? -1 : c->mass[1], c->sign[ch], c->substeps, a, v, x);
        metrics_compare(&res->metrics[ch], p->a_g, a, p->v_ms, v, p->x_m, x, n);
        free(a);
    }
    res->seconds = (double)(clock() - t0) / CLOCKS_PER_SEC;
    free(zs);
    free(c);
    return 0;
}
