/* report.h - the report of every command (`--report DIR`): DIR/index.html,
 * one self-contained page (page.h) with the test's identity, the figures in
 * tables and the plots inline as SVG (svg.h).
 *
 *   replay, severity, filter   raw and filtered acceleration, velocity and
 *                              crush against time, ASI(t) with its maximum
 *                              and its 50 ms window marked; the figures (the
 *                              logger's beside the standard's for replay)
 *   fit                        record and model (acceleration, velocity,
 *                              crush), force against crush; the parameters
 *                              with the search's bounds, those on a bound flagged
 *   simulate                   the model's curves, force against crush; the
 *                              parameters with their physical bounds
 *   predict                    crush, its time and ASI against impact speed
 *   batch                      the series' table; ASI and delta-V per row, crush
 *                              and OLC against impact speed
 *   diagnose                   the fits, the residual, velocity and crush;
 *                              identity, severity, the parameter tables, a
 *                              warning when the finding worsens the velocity
 *                              or crush fit; validation channels when given
 * Each returns 0, or -1 with err (the directory or file and the reason).
 */
#ifndef REPORT_REPORT_H
#define REPORT_REPORT_H

#include <stddef.h>
#include <stdint.h>
#include "diagnose/diagnose.h"
#include "fit/fit.h"
#include "io/record.h"
#include "models/sim.h"
#include "standards/severity.h"

/* What identifies the test: the file given and the record's header. */
typedef struct {
    const char *source;      /* the path as given */
    const record_t *rec;     /* NULL when the command read a model only */
} rpt_id_t;

/* The logger's figures for the replay report (hal/report.h's, in SI). */
typedef struct {
    int triggered;
    double trigger_time_s, asi, asi_time_s, delta_v_kmh, max_crush_m, t_max_crush_s, rebound_kmh, peak_g, t_peak_s;
    const char *asi_class;
    unsigned faults, event_faults;
} rpt_logger_t;

int report_severity(const char *dir, const rpt_id_t *id, const sev_result_t *s, const sev_opts_t *o, char *err,
                    size_t errlen);
int report_replay(const char *dir, const rpt_id_t *id, const rpt_logger_t *lg, char *err, size_t errlen);
/* filtered[c]: channel c of the record at class cfc (NULL when absent). */
int report_filter(const char *dir, const rpt_id_t *id, int cfc, double *const filtered[REC_CHANNELS], char *err,
                  size_t errlen);

/* fit: pulse p (the prepared channel), its result, the fit's free mask. */
int report_fit(const char *dir, const rpt_id_t *id, const pulse_t *p, const fit_result_t *res, uint64_t free_mask,
               char *err, size_t errlen);
int report_simulate(const char *dir, const char *source, const model_t *m, const sim_result_t *r, char *err,
                    size_t errlen);
/* n runs of model m at speeds v0_kmh[k] with results r[k]. */
int report_predict(const char *dir, const char *source, const model_t *m, int n, const double *v0_kmh,
                   const sim_result_t *const *r, char *err, size_t errlen);

/* batch: one row per record and channel. */
typedef struct {
    const char *file, *channel, *status;   /* status "ok" or why not */
    double v0_kmh, asi, delta_v_kmh, max_crush_m, olc_g;   /* NaN: unknown */
} rpt_row_t;
int report_batch(const char *dir, const rpt_row_t *rows, int n, char *err, size_t errlen);

/* A validation channel: a measured curve beside the model's on the pulse's
 * time base (diagnose draws each as one more plot). */
typedef struct {
    const char *name, *unit;
    const double *measured, *model;   /* p->n samples each */
} rpt_channel_t;

/* diagnose: s may be NULL (no severity figures); val[nval] the validation
 * channels (nval 0: none). */
int report_diagnose(const char *dir, const rpt_id_t *id, const sev_result_t *s, const diag_pulse_t *p,
                    const diag_result_t *r, const rpt_channel_t *val, int nval, char *err, size_t errlen);

#endif
