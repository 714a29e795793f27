/* ext_fit.c - a catalogue extension fitted to one or two vehicle channels
 * (ext.h: ext_fit), as `crashsim fit --model NAME` does it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "diagnose/ext.h"

#define STAGE_EVALS 3000   /* each start's fit of the extension's own parameters */
#define N_BEST 3           /* starts carried into the fit of every parameter */

int ext_fit(const ext_t *e, const fit_opts_t *o, fit_result_t *res, char *err, size_t errlen)
{
    const model_kind_t *k = e->kind, *pw = model_kind("pwlpm");
    int np = k->n_params;
    /* 1. the base, to the vehicle's channel alone */
    fit_opts_t b = *o;
    b.model.kind = pw;
    b.ch[1] = NULL;
    b.free_mask = 0;
    for (int i = 0; i < EXT_N_BASE; i++)
        if (o->free_mask >> i & 1 || (!o->free_mask && !(pw->params[i].flags & MP_INPUT))) b.free_mask |= 1ull << i;
    b.seeds = NULL, b.n_seeds = 0, b.lo = b.hi = NULL, b.max_evals = 0;
    fit_result_t base;
    if (fit_run(&b, &base, err, errlen)) return -1;
    double dmax = base.model.p[model_param_index(pw, "cm_m")];
    /* 2. each start with the base held: the extension's own parameters */
    uint64_t own = 0, all = o->free_mask;
    for (int i = EXT_N_BASE; i < np; i++)
        if (!(k->params[i].flags & MP_INPUT)) own |= 1ull << i;
    if (!all)
        for (int i = 0; i < np; i++)
            if (!(k->params[i].flags & MP_INPUT)) all |= 1ull << i;
    own &= all;
    int ns = e->start(0, o->model.p[PWLPM_MASS_KG], dmax, (double[EXT_MAX_P]){0});
    if (ns > EXT_MAX_START) ns = EXT_MAX_START;
    double *got = malloc(sizeof(double) * (size_t)np * (size_t)ns), cost[EXT_MAX_START];
    int order[EXT_MAX_START], ng = 0;
    if (!got) { snprintf(err, errlen, "fit: out of memory"); return -1; }
    for (int s = 0; s < ns; s++) {
        fit_opts_t t = *o;
        memcpy(t.model.p, base.model.p, sizeof(double) * EXT_N_BASE);
        e->start(s, o->model.p[PWLPM_MASS_KG], dmax, t.model.p + EXT_N_BASE);
        for (int i = EXT_N_BASE; i < np; i++) /* the caller's inputs and fixed values stand */
            if (!(all >> i & 1) && isfinite(o->model.p[i])) t.model.p[i] = o->model.p[i];
        if (e->adapt) e->adapt(t.model.p);
        t.free_mask = own;
        t.use_start = 1;
        t.seeds = NULL, t.n_seeds = 0;
        t.max_evals = STAGE_EVALS;
        fit_result_t r;
        if (!own || fit_run(&t, &r, err, errlen)) {
            if (own) continue;
            memcpy(r.model.p, t.model.p, sizeof(double) * (size_t)np); /* nothing of its own to fit */
            r.cost = 0;
        }
        memcpy(got + (size_t)ng * np, r.model.p, sizeof(double) * (size_t)np);
        cost[ng] = r.cost;
        order[ng] = ng;
        ng++;
    }
    if (ng == 0) { free(got); snprintf(err, errlen, "fit: no start of %s builds", k->name); return -1; }
    for (int a = 0; a < ng; a++)
        for (int c = a + 1; c < ng; c++)
            if (cost[order[c]] < cost[order[a]]) { int x = order[a]; order[a] = order[c]; order[c] = x; }
    /* 3. every parameter, from the best starts */
    int nb = ng < N_BEST ? ng : N_BEST;
    double *seeds = malloc(sizeof(double) * (size_t)np * (size_t)nb);
    if (!seeds) { free(got); snprintf(err, errlen, "fit: out of memory"); return -1; }
    for (int s = 0; s < nb; s++) memcpy(seeds + (size_t)s * np, got + (size_t)order[s] * np, sizeof(double) * (size_t)np);
    fit_opts_t f = *o;
    memcpy(f.model.p, seeds, sizeof(double) * (size_t)np);
    f.free_mask = all;
    f.seeds = seeds;
    f.n_seeds = nb;
    f.use_start = 0;
    int rc = fit_run(&f, res, err, errlen);
    free(seeds);
    free(got);
    return rc;
}

void ext_inputs(const ext_t *e, model_t *m)
{
    double own[EXT_MAX_P] = {0};
    int icm = model_param_index(m->kind, "cm_m");
    e->start(0, m->p[PWLPM_MASS_KG], icm >= 0 ? m->p[icm] : 1, own);
    for (int i = EXT_N_BASE; i < m->kind->n_params; i++)
        if (m->kind->params[i].flags & MP_INPUT && isnan(m->p[i])) m->p[i] = own[i - EXT_N_BASE];
}
