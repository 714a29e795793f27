/* fit.h - calibrate a model kind to prepared recordings (host analysis).
 *
 * The library behind `crashsim fit` and the diagnosis's refits. A fit takes
 * a model (its kind and every parameter: the inputs set, the fitted ones as
 * a possible start), the free parameters, one or two prepared channels
 * (host_sim/pulse.h), and returns the best parameters, the curve metrics,
 * evaluations and CPU seconds. Deterministic for a given seed.
 *
 * Channels: ch[0] is the sensor mass of the built system (the vehicle, the
 * bullet); ch[1], when given, is mass 1 (the occupant, the target). Each
 * channel compares ch_sign * (the mass's acceleration, velocity and
 * displacement on the model axis) with the pulse; ch_sign = -1 turns the
 * target of a head-on vtv into its own frame. The sensor's offset_g (a
 * zero shift from t = 0) is added to the sensor channel.
 *
 * Objective. The model is integrated by the firmware core (lpm.h, double on
 * the host) at the sample step over the pulse window only, and compared
 * sample by sample:
 *   residual  w_accel * (a_model - a_meas) in g
 *           + w_vel * (v_model - v_meas) in km/h, w_disp * (x - x) in cm
 *   FIT_L2    sum of squared residuals (default; what RMSE measures)
 *   FIT_L1    sum of absolute residuals (thesis F.7; the GA's default)
 * Weights default to 1, 0, 0 (acceleration only). A parameter vector the
 * kind's builder rejects (knots out of order) costs +inf.
 *
 * Methods (opts.method):
 *   FIT_DEFAULT  seeds -> DE around the seeds -> Levenberg-Marquardt polish
 *                from the best points, with restarts; pwlpm-like kinds are
 *                seeded by equation-error NNLS (fit_seed.c)
 *   FIT_GA FIT_DE FIT_CMAES FIT_NM FIT_LM  one method alone (opt.h)
 * Search coordinates: log10 for MP_LOG parameters, linear otherwise, inside
 * the kind's [lo, hi] narrowed for knots: x1_m, x2_m below cm_m and v1_ms,
 * v2_ms below vcal_kmh (as m/s), where the kind has those; opts.lo/hi
 * (full parameter vectors, may be NULL) narrow further.
 */
#ifndef FIT_H
#define FIT_H

#include <stddef.h>
#include <stdint.h>
#include "fit/metrics.h"
#include "models/model.h"
#include "fit/pulse.h"

enum { FIT_DEFAULT, FIT_GA, FIT_DE, FIT_CMAES, FIT_NM, FIT_LM };
enum { FIT_L2 = 0, FIT_L1 = 1, FIT_AUTO = -1 };

typedef void (*fit_progress_fn)(void *pctx, const char *stage, long evals, double best);

typedef struct {
    model_t model;            /* kind and all parameters */
    uint64_t free_mask;       /* bit i: fit parameter i; 0 = every non-MP_INPUT one */
    const pulse_t *ch[2];     /* ch[1] may be NULL */
    double ch_sign[2];        /* 0 counts as +1 */
    double ch_weight[2];      /* each channel's residuals times this; 0 counts as 1 */
    int method;               /* FIT_* */
    int objective;            /* FIT_L2, FIT_L1, FIT_AUTO (L1 for GA, else L2) */
    double w_accel, w_vel, w_disp; /* all 0 = 1, 0, 0 */
    uint64_t seed;
    long max_evals;           /* 0 = the method's default */
    int substeps;             /* integration sub-steps per sample; 0 = 1 */
    int eq_seeds;             /* single methods: also start from the NNLS seeds */
    int use_start;            /* model's free values are a starting point */
    const double *seeds;      /* n_seeds full parameter vectors (kind->n_params each) */
    int n_seeds;
    const double *lo, *hi;    /* optional narrower bounds (full vectors) */
    fit_progress_fn progress; /* may be NULL */
    void *pctx;
} fit_opts_t;

typedef struct {
    model_t model;            /* the fitted parameters (inputs as given) */
    double cost;              /* objective at the result */
    metrics_t metrics[2];     /* per channel (acceleration, velocity, displacement) */
    int n_ch;
    long evals;               /* model integrations */
    double seconds;           /* CPU time */
    int n_free;
    double lo[MODEL_MAX_PARAMS], hi[MODEL_MAX_PARAMS];   /* the search's bounds of each free
                                                              parameter; NaN for a fixed one */
} fit_result_t;

/* Set the inputs a single-channel fit takes from the pulse, where the kind
 * has them: mass_kg (when the pulse knows it), v0_kmh, vcal_kmh (= v0), and
 * cm_m (the pulse's maximum crush, the upper knot of F.5). */
void fit_inputs_from_pulse(model_t *m, const pulse_t *p);

/* The start of a fit of `kind` to pulse p: every parameter NaN (unknown;
 * an optional one at its lower bound), then the inputs p gives. */
void fit_model_start(model_t *m, const model_kind_t *kind, const pulse_t *p);

/* The parameters to fit: all but the inputs and those in `fixed` (bit i).
 * A free one still NaN starts at its lower bound. Returns the mask, or 0
 * with err ("input K unknown (give --set K=VALUE)", "every parameter of K
 * is fixed"). */
uint64_t fit_free_mask(model_t *m, uint64_t fixed, char *err, size_t errlen);

/* Fit. Returns 0, or -1 with a message (no free parameter, the start model
 * does not build, a channel missing or of another length). */
int fit_run(const fit_opts_t *opts, fit_result_t *res, char *err, size_t errlen);

/* Curves of model m on pulse p's grid for mass `mass` (-1 = the sensor),
 * times sign, integrated with `substeps` (0 = 1) per sample: a (g, with the
 * sensor's offset), v (m/s), x (m); any output may be NULL. Returns 0, or
 * -1 when m does not build. */
int fit_curves(const model_t *m, const pulse_t *p, int mass, double sign, int substeps,
               double *a_g, double *v_ms, double *x_m);

/* The search box of parameter i of o's kind (fit.h: the kind's range,
 * the knots below their top, o->lo and o->hi), in parameter units. */
void fit_param_box(const fit_opts_t *o, int i, double *lo, double *hi);

/* The method named "default", "ga", "de", "cmaes", "nm", "lm"; -1 if none. */
int fit_method(const char *name);

#endif
