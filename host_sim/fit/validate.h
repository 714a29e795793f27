/* validate.h - a fitted model against channels it was not fitted to.
 *
 * A validation channel is a measured curve of the same test that the fit
 * did not see: the barrier's total force (the sum of its load cells' Fx),
 * the engine's acceleration, the other side's crossmember. Each is prepared
 * like the fitted pulse (fit/pulse.h): the pre-impact mean removed, SAE
 * J211 CFC 60 phaseless over the whole record, cut to the pulse's window
 * (t = 0 first contact, the same samples). The model's prediction is
 * integrated at the pulse's step and filtered at the same class:
 *   VAL_FORCE  the barrier's force on the vehicle: the sum of the forces of
 *              every element that bears on the barrier (lpm.h: b =
 *              LPM_GROUND), on the vehicle's axis (J211: negative in
 *              compression); turned to the channel's sign when the channel
 *              reads compression positive (its peak is positive)
 *   VAL_ACCEL  the acceleration of the model's mass of that name (the
 *              engine: mass "engine"); a model without it predicts the
 *              channel by its sensor's mass: one body moves as one
 * Figures (the measured m against the model c, n samples):
 *   peak, t_peak_s  the value of the largest magnitude and its time, of each
 *   sg_m, sg_p, sg_c  Sprague-Geers (fit/metrics.h), fractions
 *   corr            Pearson's correlation of c with m
 */
#ifndef VALIDATE_H
#define VALIDATE_H

#include <stddef.h>
#include <stdio.h>
#include "fit/fit.h"
#include "fit/pulse.h"
#include "io/record.h"
#include "models/model.h"

enum { VAL_FORCE, VAL_ACCEL };

typedef struct {
    char name[96];          /* "barrier force (sum of 174 channels)", "95 ENGN:XG TOP OF ENGINE X" */
    int kind;               /* VAL_FORCE, VAL_ACCEL */
    char mass[24];          /* VAL_ACCEL: the model's mass that carries it ("engine"; "" the sensor's) */
    const char *unit;       /* as reported: "kN" or "g" */
    double scale;           /* reported = scale * held (N to kN: 1e-3) */
    size_t n;
    double dt_s;
    double *meas;           /* CFC 60 on the pulse's grid, N or g */
} val_chan_t;

typedef struct {
    double peak, t_peak_s;              /* measured */
    double peak_model, t_peak_model_s;  /* predicted */
    double sg_m, sg_p, sg_c, corr;      /* fractions */
    int own_mass;                       /* VAL_ACCEL: the model has the mass (else its sensor's) */
} val_fig_t;

/* Channel c from records rec[0..n) of one test (each one channel in its
 * unit, rec.chan.quantity): forces are summed (N), accelerations averaged
 * (g); all must be of that quantity and at the pulse's sampling interval.
 * mass names the model's mass for an acceleration (may be NULL). The
 * window is pulse p's. 0, or -1 with err; free with val_chan_free. */
int val_chan_make(val_chan_t *c, const record_t *rec, int n, int kind, const char *mass, const char *name,
                  const pulse_t *p, char *err, size_t errlen);
void val_chan_free(val_chan_t *c);

/* Predict c with model m (integrated with `substeps` per sample, 0 = 1),
 * filtered at CFC 60, into pred[c->n] (may be NULL), with the figures.
 * 0, or -1 when m does not build. */
int val_predict(const model_t *m, const val_chan_t *c, int substeps, double *pred, val_fig_t *f);

/* The base beside a fitted model: the pwlpm fitted to o's vehicle channel
 * (o->ch[0]) alone, with o's mass, speed, method, seed and budget. 0 or -1. */
int val_base_fit(const fit_opts_t *o, model_t *base, char *err, size_t errlen);

/* The figures as text, one line: "CHANNEL: peak -660 kN at 34.6 ms,
 * predicted -640 kN at 36.1 ms; Sprague-Geers M -3% P 7% C 8%, r 0.93". */
void val_print_text(FILE *out, const val_chan_t *c, const val_fig_t *f, const char *label);

/* The figures as the members of a JSON object (no braces). */
void val_print_json(FILE *out, const val_chan_t *c, const val_fig_t *f);

#endif
