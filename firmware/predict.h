/* predict.h - on-logger severity prediction with the LPM integrator.
 *
 * Given a calibrated vehicle model (lpm.h; mass 0 is the instrumented
 * vehicle) and the impact speed, the logger predicts the final maximum crush,
 * its time and the ASI while the crash is going on: a forecast starts at the
 * trigger and then every PREDICT_EVERY_S after contact (5, 10, 15 ms, ...),
 * each from the measured state at its start, integrating the model forward a
 * bounded number of steps per tick until the model's pulse is over. One
 * forecast at a time: one that is due while another runs waits for it (the
 * next grid point after it finishes), so the work per tick never doubles;
 * one that would still be running when a reported one (below) is due is
 * skipped, its duration estimated from where the previous forecast ended.
 * Forecasts stop once the measured crush has peaked (nothing left to
 * predict) and the reported ones are done, or PREDICT_HORIZON_S after contact.
 * Reported: for each at_s (predict_t.at_s, default 10, 20, 30 ms) the
 * forecast whose start is the first at or after it, the latest completed
 * forecast, and how many were made.
 *
 * Measured state (kin.h, CFC 180 x axis): time since contact t, crush so far
 * x = kin crush_m, closing velocity v = v0 - p*dv. Every mass of the model
 * starts at (x, v) (exact for a single-mass model; for several masses the
 * internal deflections are not measured and start at zero), the deepest
 * deflection so far is the deepest measured crush.
 *
 * Forward: semi-implicit Euler (lpm_step) on a grid of G = round(1 ms * fs)
 * samples (1 ms at 10 kHz), PREDICT_SUBSTEPS steps per grid interval. Work
 * per tick is bounded whatever the model: spt = PREDICT_WORK / n_elem model
 * steps (at least 1; 4 for a one-element PWLPM: 2 grid intervals per tick),
 * raised to SUBSTEPS / G at low rates so that a forecast always outruns the
 * measured history it reads. It ends when the vehicle
 * has passed maximum crush and no element to the barrier carries force (free
 * flight: no later window can raise the ASI, but for the exchange between
 * the model's own masses, which is not followed), or at PREDICT_HORIZON_S.
 * Maximum crush: the largest grid x; its time where v crosses zero,
 * interpolated within the grid interval (as kin.h does).
 *
 * ASI (x axis): the 50 ms moving average of the acceleration equals the
 * velocity change over the window, so on the grid
 *     ASI(t) = |v(t) - v(t - W*G/fs)| / (W*G/fs) / 12 g,   W = round(50 ms / grid)
 * with v measured up to the start and modelled after it (a ring of W + 1
 * grid velocities; before contact v = v0). The predicted ASI is the larger
 * of the ASI measured so far (all axes, asi_max of the logger's window) and
 * the largest forecast window. At 10 kHz the grid windows are exactly the logger's 50 ms windows
 * sampled every 10th sample.
 *
 * A forecast falls due at the first grid point at or after the trigger,
 * then at the first multiple of PREDICT_EVERY_S after its predecessor's
 * start (later if that one is still running): at_s in a result is the time
 * it actually started, so a reported at_s may be later than asked.
 * Per tick: spt model steps; the
 * start of a forecast copies nothing (the window's measured part is read
 * from the history ring); only the trigger tick fills in the grid points
 * since contact (O(W) at most, a few in practice).
 * No heap, no globals: the model is the caller's const data.
 */
#ifndef PREDICT_H
#define PREDICT_H

#include <stdint.h>
#include "cs_real.h"
#include "lpm.h"
#include "kin.h"
#include "asi.h"

#define PREDICT_MAX 3           /* reported predictions: at 10, 20, 30 ms after contact */
#define PREDICT_EVERY_S 0.005   /* a forecast every 5 ms after contact (10 kHz: 5 grid intervals) */
#define PREDICT_WIN_MAX 64      /* most grid intervals in the 50 ms window */
#define PREDICT_SUBSTEPS 2      /* model steps per grid interval */
#define PREDICT_WORK 4          /* element-steps per tick (model steps x elements) */
#define PREDICT_HORIZON_S 0.300 /* longest forecast, s after contact */

typedef struct {
    cs_real at_s;          /* time after contact the prediction was made */
    cs_real max_crush_m;
    cs_real t_max_crush_s; /* after contact */
    cs_real asi;
} predict_result_t;

typedef struct {
    const lpm_model_t *m;      /* NULL: prediction off */
    cs_real v0_ms;             /* impact speed, > 0 */
    cs_real dt;                /* sample step */
    uint32_t grid_n;           /* samples per grid interval (G) */
    cs_real grid_dt;           /* G * dt */
    uint32_t win;              /* W grid intervals per ASI window */
    cs_real h;                 /* model step, grid_dt / PREDICT_SUBSTEPS */
    uint32_t spt;              /* model steps per tick */
    cs_real asi_k;             /* 1 / (W * grid_dt * 12 g) */
    cs_real at_s[PREDICT_MAX]; /* the reported predictions: first forecast at or after */
    uint32_t every_j;          /* grid intervals between forecast starts */
    uint32_t due_j;            /* grid index at or after which the next one starts */
    int over;                  /* no more forecasts in this event */
    cs_real tick_per_model;    /* ticks per second of model time, x dt */
    cs_real end_prev;          /* model time the previous forecast ended */
    /* measured closing velocity on the grid, ring of win + 1, by grid index */
    cs_real hist[PREDICT_WIN_MAX + 1];
    uint32_t hist_next;        /* grid index of the next point to record */
    int started;               /* the event's history is set up */
    /* the forecast in progress */
    int busy;
    int hold;                  /* set by the caller: a busy forecast does not advance this tick
                                * (the logger's second sample of a catching-up tick) */
    lpm_state_t s;
    cs_real fw[PREDICT_WIN_MAX + 1]; /* modelled grid velocities, by grid index */
    uint32_t j0, fj;           /* grid index of the start and of the model now */
    uint32_t sub;              /* model steps done in the current grid interval */
    cs_real t_end;             /* horizon, model time */
    cs_real asi_meas;          /* ASI measured when the forecast started */
    cs_real best_x, best_t, v_prev, asi_max;
    int peaked;                /* passed maximum crush */
    cs_real cur_at;            /* start of the forecast in progress */
    uint32_t feeds;            /* reported slots (bits) it will fill */
    int next;                  /* the next reported slot to assign */
    int n_done;                /* reported slots filled */
    uint32_t n_made;           /* forecasts completed in this event */
    predict_result_t latest;   /* the latest completed forecast */
    predict_result_t res[PREDICT_MAX];
} predict_t;

/* Set up for model m (NULL = off), impact speed v0_ms and sampling rate.
 * Returns 0; -1 (prediction off) when v0_ms <= 0, the model has no mass, or
 * the 50 ms window needs more than PREDICT_WIN_MAX grid intervals. */
int predict_init(predict_t *p, const lpm_model_t *m, cs_real v0_ms, double fs_hz);

/* Forget the event (keep the configuration), e.g. when the logger rearms. */
void predict_reset(predict_t *p);

/* One sample, after kin_step and asi_step: r = the kinematics so far, w = the
 * logger's ASI window, whose maximum (the ASI measured in the event so far)
 * is read only on the tick a forecast starts. Does nothing before the
 * trigger, without v0 (crush unknown), or when forecasting is over. */
void predict_step(predict_t *p, const kin_result_t *r, const asi_t *w);

/* Reported predictions finished so far (0..PREDICT_MAX), in order of at_s. */
int predict_count(const predict_t *p);
const predict_result_t *predict_get(const predict_t *p, int i);

/* Forecasts completed in the event, and the latest of them (NULL: none). */
uint32_t predict_made(const predict_t *p);
const predict_result_t *predict_latest(const predict_t *p);

#endif
