/* validate.c - a fitted model against channels it was not fitted to (validate.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cs_real.h"
#include "fit/fit.h"
#include "fit/metrics.h"
#include "fit/validate.h"
#include "models/sim_drive.h"
#include "io/json_out.h"
#include "lpm.h"
#include "standards/j211.h"

#define VAL_CFC 60
#define PRE_MIN_S 0.005   /* pre-impact record that sets the zero (as fit/pulse.c) */

void val_chan_free(val_chan_t *c)
{
    free(c->meas);
    memset(c, 0, sizeof *c);
}

int val_chan_make(val_chan_t *c, const record_t *rec, int n, int kind, const char *mass, const char *name,
                  const pulse_t *p, char *err, size_t errlen)
{
    memset(c, 0, sizeof *c);
    int want = kind == VAL_FORCE ? REC_Q_FORCE : REC_Q_ACCEL;
    if (n < 1) { snprintf(err, errlen, "%s: no channel", name); return -1; }
    for (int k = 0; k < n; k++) {
        const record_t *r = &rec[k];
        if (r->chan.quantity != want) {
            snprintf(err, errlen, "%s: channel %d (%s) is in %s, not %s", name, r->chan.number, r->chan.code,
                     r->chan.unit, want == REC_Q_FORCE ? "a force" : "an acceleration");
            return -1;
        }
        if (fabs(r->dt_s - p->dt_s) > 1e-6 * p->dt_s) {
            snprintf(err, errlen, "%s: channel %d is sampled at %.6g s, the fitted channel at %.6g s", name,
                     r->chan.number, r->dt_s, p->dt_s);
            return -1;
        }
        if (record_index(r, 0.0) + p->n > r->n) {
            snprintf(err, errlen, "%s: channel %d ends before the fitted window (%.4g s)", name, r->chan.number,
                     p->t_end_s);
            return -1;
        }
    }
    c->meas = calloc(p->n, sizeof *c->meas);
    double *y = NULL;
    if (!c->meas) goto oom;
    for (int k = 0; k < n; k++) {
        const record_t *r = &rec[k];
        const double *x = r->ch[REC_AX];
        size_t i0 = record_index(r, 0.0);
        double zero = 0;
        if ((double)i0 * r->dt_s >= PRE_MIN_S) {
            for (size_t i = 0; i < i0; i++) zero += x[i];
            zero /= (double)i0;
        }
        y = malloc(sizeof *y * r->n);
        if (!y) goto oom;
        for (size_t i = 0; i < r->n; i++) y[i] = x[i] - zero;
        if (j211_filter(y, y, r->n, 1 / r->dt_s, VAL_CFC, J211_SAE)) {
            snprintf(err, errlen, "%s: CFC %d needs at least %d Hz", name, VAL_CFC, 10 * VAL_CFC);
            free(y);
            val_chan_free(c);
            return -1;
        }
        double w = kind == VAL_FORCE ? 1 : 1.0 / n; /* forces add up, accelerations average */
        for (size_t i = 0; i < p->n; i++) c->meas[i] += w * y[i0 + i];
        free(y);
        y = NULL;
    }
    snprintf(c->name, sizeof c->name, "%s", name);
    c->kind = kind;
    snprintf(c->mass, sizeof c->mass, "%s", mass ? mass : "");
    c->unit = kind == VAL_FORCE ? "kN" : "g";
    c->scale = kind == VAL_FORCE ? 1e-3 : 1;
    c->n = p->n;
    c->dt_s = p->dt_s;
    return 0;
oom:
    val_chan_free(c);
    snprintf(err, errlen, "%s: out of memory", name);
    return -1;
}

/* Index of the sample of largest magnitude. */
static size_t peak_at(const double *x, size_t n)
{
    size_t k = 0;
    for (size_t i = 1; i < n; i++)
        if (fabs(x[i]) > fabs(x[k])) k = i;
    return k;
}

static double correlation(const double *a, const double *b, size_t n)
{
    double ma = 0, mb = 0, sab = 0, saa = 0, sbb = 0;
    for (size_t i = 0; i < n; i++) { ma += a[i]; mb += b[i]; }
    ma /= (double)n;
    mb /= (double)n;
    for (size_t i = 0; i < n; i++) {
        sab += (a[i] - ma) * (b[i] - mb);
        saa += (a[i] - ma) * (a[i] - ma);
        sbb += (b[i] - mb) * (b[i] - mb);
    }
    return saa > 0 && sbb > 0 ? sab / sqrt(saa * sbb) : NAN;
}

/* sim_drive's visitor: the channel's quantity at each sample into y. */
typedef struct {
    const model_sys_t *sys;
    const val_chan_t *c;
    int mi;
    double *y;
} pred_t;

static int pred_sample(void *ctx, size_t i, lpm_state_t *s)
{
    pred_t *q = ctx;
    const model_sys_t *sys = q->sys;
    if (q->c->kind == VAL_ACCEL) {
        q->y[i] = s->acc[q->mi] / CS_G + (q->mi == sys->sensor ? sys->offset_g : 0);
    } else {
        double on_barrier = 0;
        for (int j = 0; j < sys->lpm.n_elem; j++)
            if (sys->lpm.elem[j].b == LPM_GROUND) on_barrier += s->force[j];
        q->y[i] = -on_barrier; /* on the vehicle, along its travel */
    }
    return 0;
}

int val_predict(const model_t *m, const val_chan_t *c, int substeps, double *pred, val_fig_t *f)
{
    model_sys_t sys;
    char err[128];
    memset(f, 0, sizeof *f);
    if (model_build(m, &sys, err, sizeof err)) return -1;
    int mi = sys.sensor;
    f->own_mass = c->kind == VAL_FORCE || !*c->mass;
    for (int j = 0; c->kind == VAL_ACCEL && *c->mass && j < sys.lpm.n_mass; j++)
        if (sys.mass_name[j] && !strcmp(sys.mass_name[j], c->mass)) { mi = j; f->own_mass = 1; }
    double *y = malloc(sizeof *y * c->n);
    if (!y) return -1;
    pred_t q = {&sys, c, mi, y};
    sim_drive(&sys, c->dt_s, sim_pace_count(substeps), c->n, pred_sample, &q);
    if (j211_filter(y, y, c->n, 1 / c->dt_s, VAL_CFC, J211_SAE)) { free(y); return -1; }
    size_t km = peak_at(c->meas, c->n);
    if (c->kind == VAL_FORCE && c->meas[km] > 0) /* the channel reads compression positive */
        for (size_t i = 0; i < c->n; i++) y[i] = -y[i];
    size_t kp = peak_at(y, c->n);
    f->peak = c->meas[km];
    f->t_peak_s = (double)km * c->dt_s;
    f->peak_model = y[kp];
    f->t_peak_model_s = (double)kp * c->dt_s;
    metrics_sprague_geers(c->meas, y, c->n, &f->sg_m, &f->sg_p, &f->sg_c);
    f->corr = correlation(c->meas, y, c->n);
    if (pred) memcpy(pred, y, sizeof *y * c->n);
    free(y);
    return 0;
}

int val_base_fit(const fit_opts_t *o, model_t *base, char *err, size_t errlen)
{
    fit_opts_t b = *o;
    fit_result_t r;
    const model_kind_t *pw = model_kind("pwlpm");
    b.model.kind = pw;
    for (int i = 0; i < pw->n_params; i++) {
        int j = model_param_index(o->model.kind, pw->params[i].name);
        b.model.p[i] = j >= 0 ? o->model.p[j] : pw->params[i].lo;
    }
    b.ch[1] = NULL;
    b.free_mask = 0;
    b.seeds = NULL, b.n_seeds = 0, b.lo = b.hi = NULL, b.use_start = 0;
    if (fit_run(&b, &r, err, errlen)) return -1;
    *base = r.model;
    return 0;
}

void val_print_text(FILE *out, const val_chan_t *c, const val_fig_t *f, const char *label)
{
    fprintf(out, "  %-8s %s: peak %.4g %s at %.1f ms, predicted %.4g %s at %.1f ms%s; Sprague-Geers M %.3g%% P %.3g%% C %.3g%%, r %.3f\n",
            label, c->name, c->scale * f->peak, c->unit, 1e3 * f->t_peak_s, c->scale * f->peak_model, c->unit,
            1e3 * f->t_peak_model_s, f->own_mass ? "" : " (by the vehicle's one body)", 100 * f->sg_m, 100 * f->sg_p,
            100 * f->sg_c, f->corr);
}

void val_print_json(FILE *out, const val_chan_t *c, const val_fig_t *f)
{
    fprintf(out, "\"unit\": ");
    json_put_str(out, c->unit);
    fprintf(out, ", \"peak\": ");
    json_put_num(out, c->scale * f->peak);
    fprintf(out, ", \"t_peak_s\": %.5f, \"predicted_peak\": ", f->t_peak_s);
    json_put_num(out, c->scale * f->peak_model);
    fprintf(out, ", \"predicted_t_peak_s\": %.5f, \"sg_m\": ", f->t_peak_model_s);
    json_put_num(out, 100 * f->sg_m);
    fprintf(out, ", \"sg_p\": ");
    json_put_num(out, 100 * f->sg_p);
    fprintf(out, ", \"sg_c\": ");
    json_put_num(out, 100 * f->sg_c);
    fprintf(out, ", \"correlation\": ");
    json_put_num(out, f->corr);
    fprintf(out, ", \"by_own_mass\": %s", f->own_mass ? "true" : "false");
}
