/* report_model.c - the reports of a model: fit, simulate, predict
 * (report.h), and the parameter table with bounds. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cs_real.h"
#include "report/report_util.h"

static const char *const colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b", "#e377c2"};
#define C_REC "#222222"

int rpt_on_bound(double v, double lo, double hi, int log_scale)
{
    if (!isfinite(lo) || !isfinite(hi) || !(hi > lo) || !isfinite(v)) return 0;
    if (log_scale && lo > 0 && v > 0) v = log10(v), lo = log10(lo), hi = log10(hi);
    double tol = 1e-3 * (hi - lo);
    return v <= lo + tol ? -1 : v >= hi - tol ? +1 : 0;
}

void rpt_params(page_t *pg, const char *heading, const model_t *m, const double *lo, const double *hi,
                uint64_t free_mask)
{
    const model_kind_t *k = m->kind;
    char on[512] = "";
    page_h2(pg, heading);
    page_table(pg, "parameter\tvalue\tlower bound\tupper bound\tnote");
    for (int i = 0; i < k->n_params; i++) {
        const model_param_t *q = &k->params[i];
        int input = free_mask ? !(free_mask >> i & 1) : (q->flags & MP_INPUT) != 0;
        double a = lo ? lo[i] : q->lo, b = hi ? hi[i] : q->hi;
        int at = input ? 0 : rpt_on_bound(m->p[i], a, b, (q->flags & MP_LOG) != 0);
        const char *note = input ? (q->flags & MP_INPUT ? "input" : "fixed") : at < 0 ? "ON LOWER BOUND"
                                 : at > 0 ? "ON UPPER BOUND" : "";
        if (input && !isfinite(a)) page_row(pg, "%s\t%.6g\t\t\t%s", q->name, m->p[i], note);
        else page_row(pg, "%s\t%.6g\t%.6g\t%.6g\t%s", q->name, m->p[i], a, b, note);
        if (at) snprintf(on + strlen(on), sizeof on - strlen(on), "%s%s (%s)", *on ? ", " : "", q->name,
                         at < 0 ? "lower" : "upper");
    }
    page_table_end(pg);
    if (*on) page_warn(pg, "on a bound of its range: %s. The record does not fix it inside the range.", on);
}

/* Force against crush: F = m |a| (kN) over the crush x (m) of each curve. */
static void force_plot(page_t *pg, const svg_series_t *s, int ns, const char *title)
{
    svg_plot_t p = {title, "crush (m)", "force (kN)", s, ns, NULL, 0, NULL, NULL, 0, NULL};
    page_plot(pg, &p);
}

int report_fit(const char *dir, const rpt_id_t *id, const pulse_t *p, const fit_result_t *res, uint64_t free_mask,
               char *err, size_t errlen)
{
    size_t n = p->n;
    double *a = malloc(6 * n * sizeof *a);
    if (!a) { snprintf(err, errlen, "%s: out of memory", dir); return -1; }
    double *v = a + n, *x = a + 2 * n, *vr = a + 3 * n, *fm = a + 4 * n, *fr = a + 5 * n;
    if (fit_curves(&res->model, p, -1, 1.0, 0, a, v, x) != 0) {
        free(a);
        snprintf(err, errlen, "%s: the fitted model does not build", dir);
        return -1;
    }
    int im = model_param_index(res->model.kind, "mass_kg");
    double mass = im >= 0 ? res->model.p[im] : p->mass_kg;
    for (size_t i = 0; i < n; i++) {
        vr[i] = p->v_ms[i] * CS_KMH_PER_MS;
        v[i] *= CS_KMH_PER_MS;
        fm[i] = -mass * a[i] * CS_G * 1e-3;
        fr[i] = -mass * p->a_ms2[i] * 1e-3;
    }
    page_t pg;
    if (page_open(&pg, dir, "fit", id->source, err, errlen)) { free(a); return -1; }
    rpt_identity(&pg, id);
    const metrics_t *mt = &res->metrics[0];
    page_h2(&pg, "Fit");
    page_table(&pg, NULL);
    page_row(&pg, "model\t%s", res->model.kind->name);
    page_row(&pg, "window\t0 to %.4g s, CFC %d, %zu samples (N_eff %.0f)", p->t_end_s, p->cfc, p->n, p->n_eff);
    page_row(&pg, "RMSE\t%.4g g, %.4g km/h, %.4g cm", mt->rmse_accel_g, mt->rmse_vel_kmh, mt->rmse_disp_cm);
    page_row(&pg, "Sprague-Geers\tM %.3g%%, P %.3g%%, C %.3g%%", mt->sg_m, mt->sg_p, mt->sg_c);
    page_row(&pg, "ANOVA\tmean %.3g%%, std %.3g%%", mt->anova_mean, mt->anova_std);
    page_row(&pg, "search\t%ld evaluations, %d free parameters", res->evals, res->n_free);
    page_table_end(&pg);
    rpt_params(&pg, "Parameters (bounds of the search)", &res->model, res->lo, res->hi, free_mask);
    double dt = p->dt_s * 1e3;
    char cfc_label[32];
    snprintf(cfc_label, sizeof cfc_label, "record (CFC %d)", p->cfc);
    svg_series_t sa[2] = {{NULL, p->a_g, n, 0, dt, cfc_label, C_REC, 0}, {NULL, a, n, 0, dt, "model", colors[1], 0}};
    svg_series_t sv[2] = {{NULL, vr, n, 0, dt, "record", C_REC, 0}, {NULL, v, n, 0, dt, "model", colors[1], 0}};
    svg_series_t sx[2] = {{NULL, p->x_m, n, 0, dt, "record", C_REC, 0}, {NULL, x, n, 0, dt, "model", colors[1], 0}};
    svg_series_t sf[2] = {{p->x_m, fr, n, 0, 0, "record (m a)", C_REC, 0}, {x, fm, n, 0, 0, "model (m a)", colors[1], 0}};
    svg_plot_t pa = {"Acceleration: record and model", RPT_TIME_MS, "g", sa, 2, NULL, 0, NULL, NULL, 0, NULL};
    svg_plot_t pv = {"Velocity", RPT_TIME_MS, "km/h", sv, 2, NULL, 0, NULL, NULL, 0, NULL};
    svg_plot_t px = {"Crush", RPT_TIME_MS, "m", sx, 2, NULL, 0, NULL, NULL, 0, NULL};
    page_plot(&pg, &pa);
    page_plot(&pg, &pv);
    page_plot(&pg, &px);
    force_plot(&pg, sf, 2, "Force against crush");
    free(a);
    return page_close(&pg, err, errlen);
}

int report_simulate(const char *dir, const char *source, const model_t *m, const sim_result_t *r, char *err,
                    size_t errlen)
{
    size_t n = r->n;
    int nm = r->n_mass < SVG_MAX_SERIES ? r->n_mass : SVG_MAX_SERIES;
    double *buf = malloc((size_t)(nm + 1) * n * sizeof *buf);
    if (!buf) { snprintf(err, errlen, "%s: out of memory", dir); return -1; }
    double *f = buf + (size_t)nm * n;
    svg_series_t sa[SVG_MAX_SERIES], sv[SVG_MAX_SERIES], sx[SVG_MAX_SERIES];
    double dt = r->dt_s * 1e3;
    for (int k = 0; k < nm; k++) {
        double *v = buf + (size_t)k * n;
        for (size_t i = 0; i < n; i++) v[i] = r->v_ms[k][i] * CS_KMH_PER_MS;
        sa[k] = (svg_series_t){NULL, r->a_g[k], n, 0, dt, r->mass[k].name, colors[k], 0};
        sv[k] = (svg_series_t){NULL, v, n, 0, dt, r->mass[k].name, colors[k], 0};
        sx[k] = (svg_series_t){NULL, r->x_m[k], n, 0, dt, r->mass[k].name, colors[k], 0};
    }
    for (size_t i = 0; i < n; i++) f[i] = r->contact_n[i] * 1e-3;
    page_t pg;
    if (page_open(&pg, dir, "simulate", source, err, errlen)) { free(buf); return -1; }
    rpt_id_t id = {source, NULL};
    rpt_identity(&pg, &id);
    page_h2(&pg, "Crash summary");
    page_table(&pg, "mass\tmax crush\ttime\trebound");
    for (int k = 0; k < r->n_mass; k++)
        page_row(&pg, "%s\t%.4f m\t%.4f s\t%.3f km/h", r->mass[k].name, r->mass[k].max_crush_m, r->mass[k].t_max_crush_s,
                 r->mass[k].rebound_kmh);
    page_table_end(&pg);
    if (r->t_separation_s >= 0) page_p(&pg, "ASI %.3f; contact ends at %.4f s.", r->asi, r->t_separation_s);
    else page_p(&pg, "ASI %.3f; contact does not end within the run.", r->asi);
    rpt_params(&pg, "Parameters (physical bounds of the kind)", m, NULL, NULL, 0);
    svg_plot_t pa = {"Acceleration", RPT_TIME_MS, "g", sa, nm, NULL, 0, NULL, NULL, 0, NULL};
    svg_plot_t pv = {"Velocity", RPT_TIME_MS, "km/h", sv, nm, NULL, 0, NULL, NULL, 0, NULL};
    svg_plot_t px = {"Crush (travel of each mass)", RPT_TIME_MS, "m", sx, nm, NULL, 0, NULL, NULL, 0, NULL};
    page_plot(&pg, &pa);
    page_plot(&pg, &pv);
    page_plot(&pg, &px);
    svg_series_t sf = {r->x_m[0], f, n, 0, 0, "contact force", colors[0], 0};
    force_plot(&pg, &sf, 1, "Contact force against crush");
    free(buf);
    return page_close(&pg, err, errlen);
}

int report_predict(const char *dir, const char *source, const model_t *m, int n, const double *v0_kmh,
                   const sim_result_t *const *r, char *err, size_t errlen)
{
    double *buf = malloc(3 * (size_t)n * sizeof *buf);
    if (!buf) { snprintf(err, errlen, "%s: out of memory", dir); return -1; }
    double *c = buf, *t = buf + n, *q = buf + 2 * n;
    for (int k = 0; k < n; k++) {
        c[k] = r[k]->mass[0].max_crush_m;
        t[k] = r[k]->mass[0].t_max_crush_s * 1e3;
        q[k] = r[k]->asi;
    }
    page_t pg;
    if (page_open(&pg, dir, "predict", source, err, errlen)) { free(buf); return -1; }
    rpt_id_t id = {source, NULL};
    rpt_identity(&pg, &id);
    page_h2(&pg, "Prediction");
    page_table(&pg, "impact speed\tmax crush\ttime of max crush\tASI");
    for (int k = 0; k < n; k++) page_row(&pg, "%.1f km/h\t%.4f m\t%.1f ms\t%.3f", v0_kmh[k], c[k], t[k], q[k]);
    page_table_end(&pg);
    rpt_params(&pg, "Parameters (physical bounds of the kind)", m, NULL, NULL, 0);
    svg_series_t sc = {v0_kmh, c, (size_t)n, 0, 0, "max crush", colors[0], 1};
    svg_series_t st = {v0_kmh, t, (size_t)n, 0, 0, "time of max crush", colors[1], 1};
    svg_series_t sq = {v0_kmh, q, (size_t)n, 0, 0, "ASI", colors[2], 1};
    svg_plot_t pc = {"Maximum crush against impact speed", "impact speed (km/h)", "m", &sc, 1, NULL, 0, NULL, NULL, 0, NULL};
    svg_plot_t pt = {"Time of maximum crush", "impact speed (km/h)", "ms", &st, 1, NULL, 0, NULL, NULL, 0, NULL};
    svg_plot_t pq = {"ASI against impact speed", "impact speed (km/h)", "ASI", &sq, 1, NULL, 0, NULL, NULL, 0, NULL};
    page_plot(&pg, &pc);
    page_plot(&pg, &pt);
    page_plot(&pg, &pq);
    free(buf);
    return page_close(&pg, err, errlen);
}

int report_batch(const char *dir, const rpt_row_t *rows, int n, char *err, size_t errlen)
{
    double *buf = malloc(6 * (size_t)(n ? n : 1) * sizeof *buf);
    if (!buf) { snprintf(err, errlen, "%s: out of memory", dir); return -1; }
    double *k = buf, *q = buf + n, *dv = buf + 2 * n, *v = buf + 3 * n, *c = buf + 4 * n, *o = buf + 5 * n;
    int failed = 0;
    for (int i = 0; i < n; i++) {
        k[i] = i + 1;
        q[i] = rows[i].asi, dv[i] = rows[i].delta_v_kmh, v[i] = rows[i].v0_kmh;
        c[i] = rows[i].max_crush_m, o[i] = rows[i].olc_g;
        failed += strcmp(rows[i].status, "ok") != 0;
    }
    page_t pg;
    if (page_open(&pg, dir, "batch", "a test series", err, errlen)) { free(buf); return -1; }
    if (failed) page_warn(&pg, "%d of %d rows did not give their figures (their status says why).", failed, n);
    page_h2(&pg, "The series");
    page_table(&pg, "row\tfile\tchannel\tv0\tASI\tdelta-V\tmax crush\tOLC\tstatus");
    for (int i = 0; i < n; i++) {
        char cell[5][32];
        const double val[5] = {v[i], q[i], dv[i], c[i], o[i]};
        for (int j = 0; j < 5; j++)
            if (isfinite(val[j])) snprintf(cell[j], sizeof cell[j], "%.4g", val[j]); else snprintf(cell[j], sizeof cell[j], "-");
        page_row(&pg, "%d\t%s\t%s\t%s km/h\t%s\t%s km/h\t%s m\t%s g\t%s", i + 1, rows[i].file, rows[i].channel, cell[0], cell[1],
                 cell[2], cell[3], cell[4], rows[i].status);
    }
    page_table_end(&pg);
    svg_series_t sq = {k, q, (size_t)n, 0, 0, "ASI", colors[0], 2};
    svg_series_t sd = {k, dv, (size_t)n, 0, 0, "delta-V", colors[1], 2};
    svg_series_t sc = {v, c, (size_t)n, 0, 0, "maximum crush", colors[2], 2};
    svg_series_t so = {v, o, (size_t)n, 0, 0, "OLC", colors[3], 2};
    svg_plot_t pq = {"ASI of each row", "row", "ASI", &sq, 1, NULL, 0, NULL, NULL, 0, "no row has an ASI"};
    svg_plot_t pd = {"Velocity change of each row", "row", "km/h", &sd, 1, NULL, 0, NULL, NULL, 0, "no row has a delta-V"};
    svg_plot_t pc = {"Maximum crush against impact speed", "impact speed (km/h)", "m", &sc, 1, NULL, 0, NULL, NULL, 0,
                     "no row has an impact speed and a crush"};
    svg_plot_t po = {"OLC against impact speed", "impact speed (km/h)", "g", &so, 1, NULL, 0, NULL, NULL, 0,
                     "no row has an OLC"};
    page_plot(&pg, &pq);
    page_plot(&pg, &pd);
    page_plot(&pg, &pc);
    page_plot(&pg, &po);
    free(buf);
    return page_close(&pg, err, errlen);
}
