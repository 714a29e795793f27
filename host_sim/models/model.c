/* model.c - the registry of model kinds and the helpers their builders share.
 *
 * To add a kind: write models/model_NAME.c defining
 * `const model_kind_t model_NAME` and add X(NAME) to MODEL_KINDS below. The
 * diagnosis catalogue's kinds come from its own list (model_catalogue_kind).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "models/pwlpm.h"

#define MODEL_KINDS(X) X(msd1) X(cubic) X(pwlpm) X(msd2) X(occupant) X(vtv)

#define DECLARE(name) extern const model_kind_t model_##name;
#define ENTRY(name) &model_##name,
MODEL_KINDS(DECLARE)
static const model_kind_t *const kinds[] = {MODEL_KINDS(ENTRY)};
#define N_KINDS ((int)(sizeof kinds / sizeof kinds[0]))

const model_kind_t *model_kind_at(int i)
{
    if (i < 0) return NULL;
    return i < N_KINDS ? kinds[i] : model_catalogue_kind(i - N_KINDS);
}

const model_kind_t *model_kind(const char *name)
{
    for (int i = 0; model_kind_at(i); i++)
        if (!strcmp(model_kind_at(i)->name, name)) return model_kind_at(i);
    return NULL;
}

int model_param_index(const model_kind_t *k, const char *name)
{
    for (int i = 0; i < k->n_params; i++)
        if (!strcmp(k->params[i].name, name)) return i;
    return -1;
}

int model_build(const model_t *m, model_sys_t *sys, char *err, unsigned long errlen)
{
    const model_kind_t *k = m->kind;
    for (int i = 0; i < k->n_params; i++) {
        const model_param_t *q = &k->params[i];
        if (!isfinite(m->p[i]) || (q->lo >= 0 && m->p[i] < 0)) {
            snprintf(err, errlen, "%s: %g is not a valid value%s", q->name, m->p[i],
                     q->lo >= 0 ? " (must be >= 0)" : "");
            return -1;
        }
    }
    memset(sys, 0, sizeof *sys);
    return k->build(m->p, sys, err, errlen);
}

int model_need_positive(const double *p, const model_param_t *params, int n, char *err, unsigned long errlen)
{
    for (int i = 0; i < n; i++)
        if (!(p[i] > 0)) {
            snprintf(err, errlen, "%s: must be > 0", params[i].name);
            return -1;
        }
    return 0;
}

int model_set_v0(model_t *m, double v0_kmh)
{
    int i = model_param_index(m->kind, "v0_kmh");
    if (i < 0) return -1;
    m->p[i] = v0_kmh;
    return 0;
}

static void fill(lpm_pwl_t *p, const double at[4], const double val[4])
{
    for (int i = 0; i < 4; i++) {
        p->at[i] = (cs_real)at[i];
        p->val[i] = (cs_real)val[i];
    }
}

int model_pwl_elem(lpm_elem_t *e, const double *blk, double vtop_ms,
                   const char *prefix, const char *vtop_key, char *err, unsigned long errlen)
{
    const model_param_t *key = model_pwlpm.params + PWLPM_K1; /* the block's names */
    const double xk[4] = {0, blk[4], blk[5], blk[6]};
    const double vk[4] = {0, blk[11], blk[12], vtop_ms};
    const char *bad = NULL, *what = "";

    for (int i = 0; i < MODEL_PWL_BLOCK && !bad; i++)
        if (!isfinite(blk[i]) || blk[i] < 0) { bad = key[i].name; what = "must be finite and >= 0"; }
    for (int i = 1; i < 4 && !bad; i++)
        if (!(xk[i] > xk[i - 1])) { bad = key[3 + i].name; what = i == 1 ? "must be > 0" : "knots out of order (need x1_m < x2_m < cm_m)"; }
    for (int i = 1; i < 4 && !bad; i++)
        if (!(vk[i] > vk[i - 1])) {
            if (i == 3) {
                snprintf(err, errlen, "%s: knots out of order (need v2_ms < %s)", vtop_key, vtop_key);
                return -1;
            }
            bad = key[10 + i].name;
            what = i == 1 ? "must be > 0" : "knots out of order (need v1_ms < v2_ms)";
        }
    if (bad) {
        snprintf(err, errlen, "%s%s: %s", prefix, bad, what);
        return -1;
    }
    fill(&e->k, xk, blk);
    fill(&e->c, vk, blk + 7);
    e->law = LPM_PWL;
    return 0;
}

void model_kelvin_elem(lpm_elem_t *e, int a, int b, double k, double c, unsigned flags)
{
    memset(e, 0, sizeof *e);
    e->a = (int8_t)a;
    e->b = (int8_t)b;
    e->law = LPM_PWL;
    e->flags = (uint8_t)flags;
    for (int i = 0; i < 4; i++) {
        e->k.at[i] = e->c.at[i] = (cs_real)i;
        e->k.val[i] = (cs_real)k;
        e->c.val[i] = (cs_real)c;
    }
}

int model_extrapolate_flag(double extrapolate, double v0_kmh, double vcal_kmh)
{
    if (extrapolate == -1) return fabs(v0_kmh - vcal_kmh) > 1e-9 * fabs(vcal_kmh) ? LPM_EXTRAPOLATE : 0;
    if (extrapolate == 0) return 0;
    if (extrapolate == 1) return LPM_EXTRAPOLATE;
    return -1;
}

int model_extrapolate_checked(double extrapolate, double v0_kmh, double vcal_kmh, char *err, unsigned long errlen)
{
    int ex = model_extrapolate_flag(extrapolate, v0_kmh, vcal_kmh);
    if (ex < 0) snprintf(err, errlen, "extrapolate: must be -1 (auto), 0 (F.5) or 1 (F.6)");
    return ex;
}
