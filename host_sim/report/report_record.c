/* report_record.c - the reports of a recording: replay, severity, filter
 * (report.h), and the identity table every report starts with. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "report/page.h"
#include "report/report.h"
#include "report/report_util.h"

#define C_RAW "#9a9a9a"
#define C_180 "#1f77b4"
#define C_60 "#d62728"

void rpt_identity(page_t *pg, const rpt_id_t *id)
{
    page_h2(pg, "Test");
    page_table(pg, NULL);
    page_row(pg, "file\t%s", id->source);
    const record_t *r = id->rec;
    if (r) {
        char setup[400];
        page_row(pg, "test\t%s", r->name);
        page_row(pg, "set-up\t%s", record_setup_text(r, setup, sizeof setup));
        if (*r->chan.code || *r->chan.what)
            page_row(pg, "channel\t%s %s (%s)%s", r->chan.code, r->chan.what, r->chan.unit,
                     r->axes >= 3 ? " with its y and z" : "");
        page_row(pg, "samples\t%zu at %.6g Hz, t = %.6g to %.6g s", r->n, 1.0 / r->dt_s, r->t0_s,
                 record_time(r, r->n ? r->n - 1 : 0));
        if (r->missing) page_row(pg, "missing samples\t%zu (interpolated)", r->missing);
        if (r->mass_kg > 0) page_row(pg, "vehicle mass\t%.6g kg", r->mass_kg);
        else page_row(pg, "vehicle mass\tunknown");
        if (r->v0_kmh > 0) page_row(pg, "impact speed\t%.6g km/h", r->v0_kmh);
        else page_row(pg, "impact speed\tunknown");
    }
    page_table_end(pg);
    if (r && *r->warn) page_warn(pg, "%s", r->warn);
}

void rpt_fig_cell(char *buf, size_t n, const sev_fig_t *f, const char *unit)
{
    if (f->why) snprintf(buf, n, "-");
    else snprintf(buf, n, "%.5g%s%s", f->v, *unit ? " " : "", unit);
}

/* Acceleration, velocity, crush and ASI(t) of the record (sev_compute_curves). */
static void record_plots(page_t *pg, const record_t *r, const sev_curves_t *cv, const sev_result_t *s,
                         const svg_mark_t *trigger)
{
    double t0 = r->t0_s * 1e3, dt = r->dt_s * 1e3;
    svg_series_t a[3] = {{NULL, cv->raw_g, r->n, t0, dt, "raw", C_RAW, 0},
                         {NULL, cv->a60_g, r->n, t0, dt, "CFC 60", C_60, 0},
                         {NULL, cv->a180_g, r->n, t0, dt, "CFC 180", C_180, 0}};
    svg_plot_t pa = {"Acceleration x (zero level removed)", RPT_TIME_MS, "g", a, 3, NULL, 0, NULL, trigger,
                     trigger ? 1 : 0, NULL};
    page_plot(pg, &pa);

    svg_series_t v = {NULL, cv->v_kmh, r->n, t0, dt, cv->v_known ? "closing speed (CFC 180)" : "velocity change (CFC 180)",
                      C_180, 0};
    svg_plot_t pv = {cv->v_known ? "Closing speed" : "Velocity change (impact speed unknown)", RPT_TIME_MS, "km/h", &v,
                     1, NULL, 0, NULL, NULL, 0, NULL};
    page_plot(pg, &pv);

    svg_series_t c = {NULL, cv->crush_m, r->n, t0, dt, "crush (CFC 180)", C_180, 0};
    char mlabel[96];
    svg_mark_t mc = {NAN, NAN, mlabel};
    if (!s->max_crush_m.why) {
        mc.x = s->t_max_crush_s.v * 1e3, mc.y = s->max_crush_m.v;
        snprintf(mlabel, sizeof mlabel, "max %.3f m at %.1f ms", s->max_crush_m.v, s->t_max_crush_s.v * 1e3);
    }
    svg_plot_t pc = {"Crush", RPT_TIME_MS, "m", &c, 1, NULL, 0, NULL, &mc, 1,
                     "crush needs the impact speed (give --v0 KMH)"};
    page_plot(pg, &pc);

    svg_series_t q = {NULL, cv->asi, r->n, t0, dt, s->asi_method == 2010 ? "ASI (13 Hz Butterworth)" : "ASI (50 ms mean)",
                      C_60, 0};
    char alabel[96];
    svg_mark_t ma = {NAN, NAN, alabel};
    svg_span_t w = {NAN, NAN};
    if (!s->asi.why) {
        int win = !s->asi_end_s.why;
        ma.x = (win ? s->asi_end_s.v : s->asi_time_s.v) * 1e3, ma.y = s->asi.v;
        snprintf(alabel, sizeof alabel, "ASI %.3f (class %s)", s->asi.v, s->asi_class ? s->asi_class : "-");
        if (win) w.x0 = s->asi_time_s.v * 1e3, w.x1 = s->asi_end_s.v * 1e3;
    }
    svg_plot_t pq = {s->asi_method == 2010 ? "ASI(t), EN 1317-1:2010" : "ASI(t) of the 50 ms window ending at t, EN 1317-1:1998",
                     RPT_TIME_MS, "ASI", &q, 1, &w, isfinite(w.x0) ? 1 : 0, "50 ms window of the maximum", &ma, 1,
                     s->asi.why};
    page_plot(pg, &pq);
}

static void severity_table(page_t *pg, const sev_result_t *s)
{
    sev_row_t rows[SEV_MAX_ROWS];
    int n = sev_rows(s, rows);
    page_h2(pg, s->asi_method == 2010 ? "Severity (EN 1317-1:2010 ASI)" : "Severity (EN 1317-1:1998 ASI)");
    page_table(pg, "figure\tvalue\tCFC\tnote");
    for (int i = 0; i < n; i++) {
        char v[64];
        rpt_fig_cell(v, sizeof v, rows[i].fig, rows[i].unit);
        page_row(pg, "%s\t%s\t%d\t%s", rows[i].key, v, rows[i].cfc, rows[i].fig->why ? rows[i].fig->why : "");
        if (i == 0) page_row(pg, "asi_class\t%s\t\t", s->asi_class ? s->asi_class : "-");
    }
    page_table_end(pg);
    if (s->asi_clamped)
        page_warn(pg, "%u samples saturated the 50 ms ASI window (beyond its range): the ASI is a lower bound.",
                  s->asi_clamped);
}

/* The record's curves and figures at the default options (replay, filter). */
static int standard_curves(const record_t *r, const sev_opts_t *o, sev_result_t *s, sev_curves_t *cv, char *err,
                           size_t errlen)
{
    sev_opts_t d;
    sev_opts_default(&d);
    return sev_compute_curves(s, cv, r, o ? o : &d, err, errlen);
}

int report_severity(const char *dir, const rpt_id_t *id, const sev_result_t *s, const sev_opts_t *o, char *err,
                    size_t errlen)
{
    page_t pg;
    sev_result_t s2;
    sev_curves_t cv;
    if (standard_curves(id->rec, o, &s2, &cv, err, errlen)) return -1;
    if (page_open(&pg, dir, "severity", id->source, err, errlen)) {
        sev_curves_free(&cv);
        return -1;
    }
    rpt_identity(&pg, id);
    severity_table(&pg, s);
    record_plots(&pg, id->rec, &cv, s, NULL);
    sev_curves_free(&cv);
    return page_close(&pg, err, errlen);
}

int report_replay(const char *dir, const rpt_id_t *id, const rpt_logger_t *lg, char *err, size_t errlen)
{
    page_t pg;
    sev_result_t s;
    sev_curves_t cv;
    if (standard_curves(id->rec, NULL, &s, &cv, err, errlen)) return -1;
    if (page_open(&pg, dir, "replay", id->source, err, errlen)) {
        sev_curves_free(&cv);
        return -1;
    }
    rpt_identity(&pg, id);
    page_h2(&pg, "The logger's figures beside the standard's");
    if (!lg->triggered) {
        page_warn(&pg, "the logger saw no event in this record.");
    } else {
        char c[64];
        page_table(&pg, "figure\tlogger\tstandard (severity)");
        page_row(&pg, "first contact\t%.4f s\t", lg->trigger_time_s);
        rpt_fig_cell(c, sizeof c, &s.asi, "");
        page_row(&pg, "ASI\t%.4g (class %s)\t%s (class %s)", lg->asi, lg->asi_class, c, s.asi_class ? s.asi_class : "-");
        rpt_fig_cell(c, sizeof c, &s.delta_v_kmh, "km/h");
        page_row(&pg, "delta-V\t%.4g km/h\t%s", lg->delta_v_kmh, c);
        rpt_fig_cell(c, sizeof c, &s.max_crush_m, "m");
        if (isfinite(lg->max_crush_m)) page_row(&pg, "max crush\t%.4g m\t%s", lg->max_crush_m, c);
        else page_row(&pg, "max crush\tunknown (no impact speed)\t%s", c);
        rpt_fig_cell(c, sizeof c, &s.t_max_crush_s, "s");
        if (isfinite(lg->t_max_crush_s)) page_row(&pg, "time of max crush\t%.4f s\t%s", lg->t_max_crush_s, c);
        rpt_fig_cell(c, sizeof c, &s.rebound_kmh, "km/h");
        if (isfinite(lg->rebound_kmh)) page_row(&pg, "rebound\t%.4g km/h\t%s", lg->rebound_kmh, c);
        rpt_fig_cell(c, sizeof c, &s.peak180_g, "g");
        page_row(&pg, "peak (CFC 180)\t%.4g g at %.4f s\t%s", lg->peak_g, lg->t_peak_s, c);
        page_row(&pg, "faulty samples\t%u (%u in the event)\t", lg->faults, lg->event_faults);
        page_table_end(&pg);
    }
    svg_mark_t trig = {lg->trigger_time_s * 1e3, 0.0, "logger's first contact"};
    record_plots(&pg, id->rec, &cv, &s, lg->triggered ? &trig : NULL);
    sev_curves_free(&cv);
    return page_close(&pg, err, errlen);
}

int report_filter(const char *dir, const rpt_id_t *id, int cfc, double *const filtered[REC_CHANNELS], char *err,
                  size_t errlen)
{
    static const char *const names[REC_CHANNELS] = {"Acceleration x", "Acceleration y", "Acceleration z", "Yaw rate"};
    static const char *const units[REC_CHANNELS] = {"g", "g", "g", "deg/s"};
    const record_t *r = id->rec;
    page_t pg;
    if (page_open(&pg, dir, "filter", id->source, err, errlen)) return -1;
    rpt_identity(&pg, id);
    page_h2(&pg, "Filter");
    page_p(&pg, "SAE J211-1 phaseless CFC %d on every channel, on the record's time base.", cfc);
    page_table(&pg, "channel\traw peak\tfiltered peak\ttime of filtered peak");
    double t0 = r->t0_s * 1e3, dt = r->dt_s * 1e3;
    char label[32];
    snprintf(label, sizeof label, "CFC %d", cfc);
    for (int c = 0; c < REC_CHANNELS; c++) {
        if (!filtered[c]) continue;
        size_t ir = 0, jf = 0;
        for (size_t i = 0; i < r->n; i++) {
            if (fabs(r->ch[c][i]) > fabs(r->ch[c][ir])) ir = i;
            if (fabs(filtered[c][i]) > fabs(filtered[c][jf])) jf = i;
        }
        page_row(&pg, "%s\t%.5g %s\t%.5g %s\t%.5f s", names[c], r->ch[c][ir], units[c], filtered[c][jf], units[c],
                 record_time(r, jf));
        svg_series_t s[2] = {{NULL, r->ch[c], r->n, t0, dt, "raw", C_RAW, 0},
                             {NULL, filtered[c], r->n, t0, dt, label, C_180, 0}};
        svg_plot_t p = {names[c], RPT_TIME_MS, units[c], s, 2, NULL, 0, NULL, NULL, 0, NULL};
        page_plot(&pg, &p);
    }
    page_table_end(&pg);
    return page_close(&pg, err, errlen);
}
