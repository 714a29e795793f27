/* lpm.c - fixed-step integrator for lumped-parameter crash models (lpm.h). */
#include "lpm.h"

cs_real lpm_pwl_eval(const lpm_pwl_t *p, cs_real u, int extrapolate)
{
    const cs_real *at = p->at, *val = p->val;
    int i;
    cs_real span, y;

    if (!extrapolate) {
        if (u <= at[0]) return val[0];
        if (u >= at[3]) return val[3];
    }
    i = u < at[1] ? 0 : (u < at[2] ? 1 : 2);
    span = at[i + 1] - at[i];
    /* coincident knots make a step; take the upper value */
    y = span > 0 ? val[i] + (val[i + 1] - val[i]) * (u - at[i]) / span : val[i + 1];
    return (extrapolate && y < 0) ? 0 : y;
}

void lpm_pwl_const(lpm_pwl_t *p, cs_real value)
{
    for (int i = 0; i < 4; i++) {
        p->at[i] = (cs_real)i;
        p->val[i] = value;
    }
}

/* Spring part of the force, before unloading is applied. */
static cs_real spring_force(const lpm_elem_t *e, cs_real d)
{
    if (e->law == LPM_POLY) return e->k.val[0] * d + e->k.val[1] * d * d * d;
    return lpm_pwl_eval(&e->k, d, e->flags & LPM_EXTRAPOLATE) * d;
}

static cs_real damper_force(const lpm_elem_t *e, cs_real dd)
{
    if (e->law == LPM_POLY) return e->c.val[0] * dd + e->c.val[1] * dd * dd * dd;
    return lpm_pwl_eval(&e->c, dd, e->flags & LPM_EXTRAPOLATE) * dd;
}

cs_real lpm_elem_force(const lpm_elem_t *e, cs_real d, cs_real dd, cs_real dmax)
{
    cs_real fk, f;
    int compressive = e->flags & LPM_COMPRESSIVE;

    if (compressive && d <= 0) return 0;
    fk = spring_force(e, d);
    if (e->unload_ratio > 0 && dmax > 0 && d < dmax) {
        /* below the deepest deflection: the unloading line through
         * (dmax, F(dmax)) with slope ratio * F(dmax)/dmax */
        cs_real fmax = spring_force(e, dmax);
        fk = fmax - e->unload_ratio * fmax / dmax * (dmax - d);
    }
    f = fk + damper_force(e, dd);
    if (e->friction_n > 0) {
        cs_real mag = dd < 0 ? -dd : dd;
        f += e->friction_n * dd / (mag + LPM_FRICTION_V0);
    }
    return (compressive && f < 0) ? 0 : f;
}

/* Deflection and rate of element e in state s. */
static void deflection(const lpm_state_t *s, const lpm_elem_t *e, cs_real *d, cs_real *dd)
{
    cs_real xb = e->b == LPM_GROUND ? 0 : s->x[e->b];
    cs_real vb = e->b == LPM_GROUND ? 0 : s->v[e->b];
    *d = s->x[e->a] - xb - e->gap;
    *dd = s->v[e->a] - vb;
}

void lpm_eval(lpm_state_t *s, const lpm_model_t *m)
{
    for (int i = 0; i < m->n_mass; i++) s->acc[i] = s->load_n[i];
    for (int j = 0; j < m->n_elem; j++) {
        const lpm_elem_t *e = &m->elem[j];
        cs_real d, dd, f;
        deflection(s, e, &d, &dd);
        f = lpm_elem_force(e, d, dd, s->dmax[j]);
        s->force[j] = f;
        s->acc[e->a] -= f;
        if (e->b != LPM_GROUND) s->acc[e->b] += f;
    }
    for (int i = 0; i < m->n_mass; i++) s->acc[i] /= m->mass_kg[i];
}

void lpm_init(lpm_state_t *s, const lpm_model_t *m, const cs_real *v0_ms)
{
    s->t = 0;
    for (int i = 0; i < LPM_MAX_MASS; i++) {
        s->x[i] = 0;
        s->v[i] = i < m->n_mass ? v0_ms[i] : 0;
        s->acc[i] = 0;
        s->load_n[i] = 0;
    }
    for (int j = 0; j < LPM_MAX_ELEM; j++) {
        s->dmax[j] = 0;
        s->force[j] = 0;
    }
    lpm_eval(s, m);
}

void lpm_set_load(lpm_state_t *s, const lpm_model_t *m, int i, cs_real force_n)
{
    s->acc[i] += (force_n - s->load_n[i]) / m->mass_kg[i];
    s->load_n[i] = force_n;
}

void lpm_step(lpm_state_t *s, const lpm_model_t *m, cs_real dt, int substeps)
{
    cs_real h = substeps > 1 ? dt / (cs_real)substeps : dt;

    for (int k = 0; k < (substeps > 1 ? substeps : 1); k++) {
        for (int i = 0; i < m->n_mass; i++) {
            s->v[i] += s->acc[i] * h;
            s->x[i] += s->v[i] * h;
        }
        s->t += h;
        for (int j = 0; j < m->n_elem; j++) {
            cs_real d, dd;
            deflection(s, &m->elem[j], &d, &dd);
            if (d > s->dmax[j]) s->dmax[j] = d;
        }
        lpm_eval(s, m);
    }
}
