/* report_diagnose.c - the report of `crashsim diagnose` (report.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "cs_real.h"
#include "report/report_util.h"

#define C_REC "#222222"
#define C_BASE "#1f77b4"
#define C_AUG "#d62728"

/* The severity figures a diagnosis is read beside. */
static void severity_brief(page_t *pg, const sev_result_t *s)
{
    const struct {
        const char *name, *unit;
        const sev_fig_t *f;
    } rows[] = {{"ASI", "", &s->asi}, {"delta-V", "km/h", &s->delta_v_kmh}, {"max crush", "m", &s->max_crush_m},
                {"time of max crush", "s", &s->t_max_crush_s}, {"rebound", "km/h", &s->rebound_kmh},
                {"peak (CFC 60)", "g", &s->peak_g}, {"THIV", "km/h", &s->thiv_kmh}};
    page_h2(pg, "Severity of the record");
    page_table(pg, "figure\tvalue\tnote");
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        char c[64];
        rpt_fig_cell(c, sizeof c, rows[i].f, rows[i].unit);
        page_row(pg, "%s\t%s\t%s", rows[i].name, c, rows[i].f->why ? rows[i].f->why : "");
    }
    page_table_end(pg);
}

int report_diagnose(const char *dir, const rpt_id_t *id, const sev_result_t *s, const diag_pulse_t *p,
                    const diag_result_t *r, const rpt_channel_t *val, int nval, char *err, size_t errlen)
{
    size_t n = p->n;
    double *buf = malloc(5 * n * sizeof *buf);
    if (!buf) { snprintf(err, errlen, "%s: out of memory", dir); return -1; }
    double *rb = buf, *rg = buf + n, *v[3] = {buf + 2 * n, buf + 3 * n, buf + 4 * n};
    for (size_t i = 0; i < n; i++) {
        rb[i] = r->sim_base.a_g[i] - p->a_g[i];
        rg[i] = r->sim_aug.a_g[i] - p->a_g[i];
        v[0][i] = p->v_ms[i] * CS_KMH_PER_MS;
        v[1][i] = r->sim_base.v_ms[i] * CS_KMH_PER_MS;
        v[2][i] = r->sim_aug.v_ms[i] * CS_KMH_PER_MS;
    }
    page_t pg;
    if (page_open(&pg, dir, "diagnose", id->source, err, errlen)) { free(buf); return -1; }
    page_p(&pg, "finding: %s%s", r->finding, r->best >= 0 && !r->complete ? " (incomplete)" : "");
    page_p(&pg, "%s", r->explanation);
    const metrics_t *m[2] = {&r->before, &r->after};
    if (r->best >= 0 && m[1]->rmse_vel_kmh > m[0]->rmse_vel_kmh)
        page_warn(&pg, "the finding makes the velocity fit worse: RMSE %.3f -> %.3f km/h.", m[0]->rmse_vel_kmh,
                  m[1]->rmse_vel_kmh);
    if (r->best >= 0 && m[1]->rmse_disp_cm > m[0]->rmse_disp_cm)
        page_warn(&pg, "the finding makes the crush fit worse: RMSE %.3f -> %.3f cm.", m[0]->rmse_disp_cm,
                  m[1]->rmse_disp_cm);
    rpt_identity(&pg, id);
    if (s) severity_brief(&pg, s);
    page_h2(&pg, "Fit before and after");
    page_table(&pg, "\tRMSE a (g)\tRMSE v (km/h)\tRMSE x (cm)\tSG M %\tSG P %\tSG C %\tANOVA mean %\tANOVA std %");
    for (int i = 0; i < 2; i++)
        page_row(&pg, "%s\t%.3f\t%.3f\t%.3f\t%.2f\t%.2f\t%.2f\t%.2f\t%.2f", i ? "after" : "before", m[i]->rmse_accel_g,
                 m[i]->rmse_vel_kmh, m[i]->rmse_disp_cm, m[i]->sg_m, m[i]->sg_p, m[i]->sg_c, m[i]->anova_mean,
                 m[i]->anova_std);
    page_table_end(&pg);
    page_h2(&pg, "Candidates");
    page_table(&pg, "effect\tdelta BIC\tRMSE a (g)\tnote");
    for (int i = 0; i < r->n_cand; i++) {
        char note[160];
        page_row(&pg, "%s\t%.2f\t%.3f\t%s", r->cand[i].effect, r->cand[i].delta_ic, r->cand[i].rmse_g,
                 diag_cand_note(&r->cand[i], note, sizeof note));
    }
    page_table_end(&pg);
    page_p(&pg, "noise %.3f g, N_eff %.0f; sensor mount term c = %.3g s^2 (every model reads a - c a'')", r->sigma_g,
           r->n_eff, r->sim_base.mount_c);
    if (r->occ_load_kg > 0) page_p(&pg, "occupant: %s (%.1f kg on the body)", DIAG_LOAD_NOTE, r->occ_load_kg);
    rpt_params(&pg, "Parameters of the base model", &r->base, NULL, NULL, 0);
    if (r->best >= 0) rpt_params(&pg, "Parameters of the augmented model", &r->augmented, NULL, NULL, 0);

    char aug[96];
    snprintf(aug, sizeof aug, "augmented (%s)", r->finding);
    double dt = p->dt_s * 1e3;
    svg_span_t win[DIAG_MAX_WIN];
    for (int i = 0; i < r->n_win; i++) win[i] = (svg_span_t){r->win[i].t_start_s * 1e3, r->win[i].t_end_s * 1e3};
    svg_series_t sa[3] = {{NULL, p->a_g, n, 0, dt, "record (CFC 60)", C_REC, 0},
                          {NULL, r->sim_base.a_g, n, 0, dt, "base pwlpm", C_BASE, 0},
                          {NULL, r->sim_aug.a_g, n, 0, dt, aug, C_AUG, 0}};
    svg_series_t sr[2] = {{NULL, rb, n, 0, dt, "base - record", C_BASE, 0}, {NULL, rg, n, 0, dt, "augmented - record", C_AUG, 0}};
    svg_series_t sv[3] = {{NULL, v[0], n, 0, dt, "record", C_REC, 0}, {NULL, v[1], n, 0, dt, "base pwlpm", C_BASE, 0},
                          {NULL, v[2], n, 0, dt, aug, C_AUG, 0}};
    svg_series_t sx[3] = {{NULL, p->x_m, n, 0, dt, "record", C_REC, 0}, {NULL, r->sim_base.x_m, n, 0, dt, "base pwlpm", C_BASE, 0},
                          {NULL, r->sim_aug.x_m, n, 0, dt, aug, C_AUG, 0}};
    svg_plot_t pa = {"Acceleration", RPT_TIME_MS, "g", sa, 3, win, r->n_win, "mismatch window", NULL, 0, NULL};
    svg_plot_t pr = {"Residual of acceleration (mismatch windows shaded)", RPT_TIME_MS, "g", sr, 2, win, r->n_win,
                     "mismatch window", NULL, 0, NULL};
    svg_plot_t pv = {"Velocity", RPT_TIME_MS, "km/h", sv, 3, win, r->n_win, "mismatch window", NULL, 0, NULL};
    svg_plot_t px = {"Crush", RPT_TIME_MS, "m", sx, 3, win, r->n_win, "mismatch window", NULL, 0, NULL};
    page_plot(&pg, &pa);
    page_plot(&pg, &pr);
    page_plot(&pg, &pv);
    page_plot(&pg, &px);
    /* validation channels: a measured curve beside the model's */
    for (int k = 0; k < nval; k++) {
        char title[128];
        snprintf(title, sizeof title, "Validation: %s", val[k].name);
        svg_series_t sc[2] = {{NULL, val[k].measured, n, 0, dt, "measured", C_REC, 0},
                              {NULL, val[k].model, n, 0, dt, "augmented model", C_AUG, 0}};
        svg_plot_t pc = {title, RPT_TIME_MS, val[k].unit, sc, 2, win, r->n_win, "mismatch window", NULL, 0, NULL};
        page_plot(&pg, &pc);
    }
    free(buf);
    return page_close(&pg, err, errlen);
}
