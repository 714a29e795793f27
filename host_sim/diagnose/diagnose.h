/* diagnose.h - find the physics a fitted crash model left out.
 *
 * Pipeline (diagnose.c):
 *   1. prepare the pulse: SAE J211 CFC 60 (phaseless), pre-impact mean
 *      removed, velocity and crush integrated from v0;
 *   2. fit the base model (pwlpm: one mass into a rigid barrier) and every
 *      extension; then every model carries the sensor mount's term
 *      (diag_simulate: a - c a'', c solved in closed form, at most a unit
 *      mount at DIAG_RING_HZ) and is polished with it; with an occupant
 *      channel the vehicle's models also carry its measured belt load from
 *      there on, and the base is fitted afresh with it;
 *   3. estimate the noise: the filtered pre-impact segment and the residual
 *      above DIAG_SPLIT_HZ (what no lumped model of a crash pulse resolves);
 *      N_eff = N * sum(h^2) / (sum h)^2 for the filter's impulse response h
 *      (filtered white noise is correlated over the filter's memory);
 *   4. locate windows where the smoothed residual exceeds the noise, name
 *      each window's crash phase and the quantity it shows most in;
 *   5. refit every catalogue extension (diagnose/ext/, ext.h) with the base
 *      parameters free and score it by BIC on N_eff; a candidate counts only
 *      when the fit improves where its physics acts (after maximum crush,
 *      after the gap closes or, when it never closes, during contact, where
 *      the engine acts through its mounts) and, for an offset, a quarter of
 *      the improvement lies after separation. Improvement elsewhere is expected: with the physics
 *      added, the base parameters stop compensating for it. It must also
 *      improve the band below the structural ringing (delta BIC < 0 on the
 *      residual through a moving average with its null at DIAG_RING_HZ, on
 *      that band's N_eff): ringing is correlated noise a flexible extension
 *      can follow. A parameter on its search bound (a range's edge, not a
 *      physical limit) is no identification. An offset must stand out of
 *      the noise: offset / (batch-means se of the residual's mean after
 *      separation, with the error of the record's zero) beyond Student's t
 *      at DIAG_Z_OFFSET. Friction and offset look alike after separation:
 *      either is named only when it beats the other by |DIAG_DELTA_IC|;
 *   6. name the best valid candidate with delta BIC < DIAG_DELTA_IC; without
 *      one, the finding is `unexplained` when the base residual below
 *      DIAG_SPLIT_HZ exceeds the noise there (the misfit test: chi-square at
 *      1% on that band's own N_eff, about 4 in 0.16 s), else `none`.
 *      (Gating the naming on the misfit test too cost detections of real
 *      effects in the proof without removing a false alarm.)
 *   7. search the named finding's fit further where the catalogue's like
 *      searches miss (diag_refine_ext: a barrier face that moves), and keep
 *      it when it fits better and still passes step 5; which finding is
 *      named does not change.
 * Pure helpers (stats, windows) are separate so they can be tested against
 * hand-derived values.
 */
#ifndef DIAGNOSE_H
#define DIAGNOSE_H

#include <stddef.h>
#include "fit/metrics.h"
#include "models/model.h"
#include "fit/pulse.h"
#include "io/record.h"
#include "numeric/opt.h"

#define DIAG_CFC 60
#define DIAG_SPLIT_HZ 40.0       /* residual above this is noise to a lumped model */
#define DIAG_RING_HZ 150.0       /* lowest structural ringing (sensor mounts, body panels): a moving
                                    average over its period has its first null there */
#define DIAG_MID_HZ 100.0        /* top of the band the noise's level below DIAG_SPLIT_HZ is read from:
                                    the CFC 60's -3 dB */
#define DIAG_DELTA_IC (-6.0)     /* "strong" evidence on the BIC scale (Kass-Raftery) */
#define DIAG_NOISE_FACTOR 1.5    /* residual rms within this many sigma = noise */
#define DIAG_Z_TEST 2.326       /* one-sided 1% normal quantile: the misfit test (chi-square on the
                                    low band's N_eff) */
#define DIAG_Z_OFFSET 3.19      /* the offset's t-test (on batch means): two-sided (either sign) at 1%
                                    shared among the seven effects of the catalogue, 1%/14 per tail */
#define DIAG_BLOCK_S 0.01        /* batch-means block: twice the CFC 60 noise's correlation time */
#define DIAG_PIN_TOL 0.002       /* share of a parameter's range (log range for MP_LOG) that counts as
                                    sitting on its bound */
#define DIAG_MIN_IN_REGION 0.25  /* sensor_offset: least share of the SSR drop after separation */
#define DIAG_MAX_WIN 16
#define DIAG_WIN_SHARE 0.5       /* the finding's window holds this share of its improvement */
#define DIAG_MAX_CAND 12
#define DIAG_MAX_EXT_P 4

/* ---- statistics (diagnose_stats.c) -------------------------------------- */

/* sum(h^2) / (sum h)^2 of an impulse response: the share of samples that are
 * independent after the filter (1/w for a w-point moving average). */
double diag_neff_ratio(const double *h, size_t n);

/* N_eff per sample of white noise through the phaseless CFC filter. */
double diag_neff_ratio_cfc(double fs_hz, int cfc);

/* BIC on the effective sample count: n_eff * ln(ssr / n) + k * ln(n_eff). */
double diag_ic(double ssr, size_t n, double n_eff, int k);

/* Three passes of a w-point moving average: a low-pass whose sidelobes
 * (sinc^3) keep 150-900 Hz ringing out of the band below fs/w. 0 or -1. */
int diag_lowpass(const double *x, size_t n, size_t w, double *out);

/* Rms ratio of white noise through the CFC filter and then diag_lowpass
 * over one period of f_hz, to white noise through the CFC filter alone. */
double diag_low_ratio_cfc(double fs_hz, int cfc, double f_hz);

/* The band between f_lo and f_hi: a moving average over one period of f_hi
 * (its first null there) less diag_lowpass over one period of f_lo, with
 * windows w_lo, w_hi samples. 0 or -1. */
int diag_midpass(const double *x, size_t n, size_t w_lo, size_t w_hi, double *out);

/* Rms ratio of white noise through the CFC filter and then diag_midpass
 * between f_lo and f_hi, to white noise through the CFC filter alone. */
double diag_mid_ratio_cfc(double fs_hz, int cfc, double f_lo, double f_hi);

/* N_eff per sample of white noise through the CFC filter and then
 * diag_lowpass over one period of f_hz: the independent samples of the band
 * the misfit test looks at (~0.56 fs/f_hz of them per second). */
double diag_neff_ratio_low(double fs_hz, int cfc, double f_hz);

/* The same through one moving average over a period of f_hz instead: the
 * band below the structural ringing when f_hz = DIAG_RING_HZ. */
double diag_neff_ratio_band(double fs_hz, int cfc, double f_hz);

/* Quantile of chi-square with nu degrees of freedom at the normal quantile z
 * (Wilson-Hilferty; within 1% for nu >= 3). */
double diag_chi2_quantile(double nu, double z);

/* Quantile of Student's t with nu degrees of freedom at the normal quantile
 * z (Cornish-Fisher to 1/nu^2; 3% low at nu = 5, z = 2.576). */
double diag_t_quantile(double nu, double z);

/* Standard error of the mean of x[0..n) by batch means over blocks of
 * `block` samples (at most 64 blocks); *n_blocks gets their count. NAN with
 * fewer than two blocks. */
double diag_mean_se(const double *x, size_t n, size_t block, int *n_blocks);

/* Centered moving average of width w samples (odd; shrinks at the ends). */
void diag_smooth(const double *x, size_t n, size_t w, double *out);

/* Rms of x minus its moving average over one period of f_hz: the part of a
 * residual above f_hz. */
double diag_rms_above(const double *x, size_t n, double fs_hz, double f_hz);

/* Standard deviation of x[0..n). */
double diag_std(const double *x, size_t n);

/* ---- mismatch windows (diagnose_window.c) ------------------------------- */

enum { PH_LOADING, PH_MAX_CRUSH, PH_UNLOADING, PH_SEPARATED };
enum { Q_ACCEL, Q_VEL, Q_DISP };

typedef struct {
    double t_start_s, t_end_s;
    int phase;      /* PH_* */
    int quantity;   /* Q_* */
} diag_window_t;

const char *diag_phase_name(int phase);
const char *diag_quantity_name(int q);

/* Phase at time t for maximum crush at t_mc and separation at t_sep. */
int diag_phase_at(double t, double t_mc, double t_sep);

/* Windows (at most max) where the residual ra (g), smoothed over 5 ms,
 * exceeds 2.5 sigma_g for at least 3 ms (gaps under 3 ms merged). rv (m/s)
 * and rx (m) are the velocity and crush residuals; a window's quantity is the
 * one with the largest residual relative to its scale (peak g, v0, crush).
 * Returns the count. */
int diag_windows(const double *ra, const double *rv, const double *rx, size_t n, double dt_s,
                 double sigma_g, double t_mc, double t_sep, const double scale[3],
                 diag_window_t *w, int max);

/* The window where a model's improvement over another is concentrated:
 * with rb and ra the two residuals (before and after) smoothed over w
 * samples (the band below the structural ringing), the improvement at each
 * sample is max(rb^2 - ra^2, 0), and the window the shortest run holding
 * `share` of its sum. Times in [t0, t1] (s, sample i at i dt_s). 0, or -1
 * when nothing improves. */
int diag_gain_window(const double *rb, const double *ra, size_t n, double dt_s, size_t w, double share,
                     double *t0, double *t1);

/* ---- the pulse and model fitting (diagnose_fit.c) ----------------------- */

typedef struct {
    size_t n;               /* samples from impact (t_i = i * dt_s) */
    double dt_s;
    double *a_g;            /* CFC 60, pre-impact mean removed */
    double *v_ms, *x_m;     /* integrated from v0 */
    size_t npre;            /* pre-impact samples before the pulse (filter pad for the model) */
    double mass_kg, v0_ms;
    double sigma_pre_g;     /* filtered pre-impact std (0 when too short) */
    double neff_ratio;
    double low_ratio;       /* diag_low_ratio_cfc at DIAG_SPLIT_HZ */
    double mid_ratio;       /* diag_mid_ratio_cfc from DIAG_SPLIT_HZ to DIAG_MID_HZ */
    int mount;              /* models carry the sensor mount's term (diag_simulate) */
    pulse_t cal;            /* the same window prepared for fit.h (fit/pulse.h) */
    int has_cal;
    /* restraint_slack hook (ext_restraint_slack.h): the occupant channel on
     * the same grid, NULL without --occupant */
    double *occ_a_g, occ_sigma_pre_g, occ_kg;
    double *occ_low_g;      /* occ_a_g below DIAG_SPLIT_HZ: the belt's load without
                               the occupant sensor's ringing */
    int occ_load;           /* the vehicle's models carry that load (diag_simulate) */
    const model_t *start;   /* NULL, or one more start for its kind's fit
                               (diag_fit_base, diag_fit_ext; diagnose --start) */
    int rigid_barrier;      /* the test's set-up: a rigid wall (with or without load cells), so an
                               extension that is the barrier's own physics (ext_t.barrier) is not tried */
} diag_pulse_t;

/* Prepare the pulse from channel 0 of r. Returns 0 or -1 with err. */
int diag_pulse_make(diag_pulse_t *p, const record_t *r, double mass_kg, double v0_kmh, char *err, size_t errlen);
void diag_pulse_free(diag_pulse_t *p);

/* What a model predicts on the pulse's grid. */
typedef struct {
    double *a_g, *v_ms, *x_m;   /* sensor mass: CFC-filtered acceleration, velocity, crush */
    double t_mc, t_sep;         /* time of maximum crush, of separation (end if none) */
    double dmax_m;              /* maximum crush */
    double t_event;             /* effect-specific onset (ext_t.event), NAN if none */
    double mount_c;             /* s^2: the sensor mount's a'' coefficient (diag_simulate) */
} diag_sim_t;

int diag_sim_alloc(diag_sim_t *s, size_t n);
void diag_sim_free(diag_sim_t *s);

/* Simulate model m over the pulse (filtered like the record). With
 * p->mount, as the sensor on its mount reads it: a - c a'', 0 <= c <=
 * 1 / (2 pi DIAG_RING_HZ)^2, c fitted in closed form to the record
 * (s->mount_c): a stiff mount's quasi-static response, the slow part of
 * the structural ringing, which every sensor has. With p->occ_load, a
 * model without an occupant of its own carries the measured one's: the
 * occupant's mass leaves the sensor's body, which feels the belt's
 * reaction -occ_kg * occ_low_g * g0 sample by sample (the force that holds
 * the occupant back pushes the body forward). 0 or -1. */
int diag_simulate(const model_t *m, const diag_pulse_t *p, diag_sim_t *s);

/* The same with the mount fitted to channel rec (the occupant's). */
int diag_simulate_channel(const model_t *m, const diag_pulse_t *p, diag_sim_t *s, const double *rec);

/* Sum of squared acceleration residuals (g^2) of m over the pulse. */
double diag_ssr(const model_t *m, const diag_pulse_t *p, diag_sim_t *scratch);

/* May m be a start (diag_pulse_t.start)? Its kind must be the pwlpm or a
 * vehicle-channel extension of the catalogue. 0, or -1 with err. */
int diag_start_check(const model_t *m, char *err, size_t errlen);

/* Fit the base pwlpm to the pulse: the calibration's global fit (fit.h:
 * NNLS seeds, DE, LM) and equation-error NNLS starts on a knot grid, each
 * polished by Levenberg-Marquardt on the filtered objective; the best wins.
 * Fills m. Returns 0 or -1. */
int diag_fit_base(model_t *m, const diag_pulse_t *p);

/* Fit kind k (an extension) starting from the base fit, with every free
 * parameter free, from the extension's own starting values. 0 or -1. */
int diag_fit_ext(model_t *m, const model_kind_t *k, const model_t *base, const diag_pulse_t *p);

/* The named finding's estimate searched further, for an extension whose
 * crush pushes against a moving support (ext_t.support): from each of its
 * starts with the crush law found afresh on that support. m is replaced
 * when one fits better. 1 replaced, 0 not, -1 out of memory. */
int diag_refine_ext(model_t *m, const diag_pulse_t *p);

/* Refit base m starting from the base part of an extension's fit `from`
 * (a second start for the base); keeps the better. Returns its SSR. */
double diag_refit_base(model_t *m, const model_t *from, const diag_pulse_t *p);

/* Levenberg-Marquardt from m's own values (in place); the SSR reached. */
double diag_polish(model_t *m, const diag_pulse_t *p);

/* Number of fitted (non-input) parameters. */
int diag_n_free(const model_kind_t *k);

/* ---- the search space of a fit (diagnose_fit.c) ------------------------- */

/* The bounds the diagnosis searches parameter i of m in for pulse p: the
 * kind's range, the knots' boxes (x1 in 5-45% of cm, x2 in 50-95%; the
 * rate knots likewise over v0), and an extension's own. */
void diag_param_bounds(const model_t *m, const diag_pulse_t *p, int i, double *lo, double *hi);

/* The free parameters of m as a bounded search vector for the optimisers:
 * x[j] = p[idx[j]], or its log for MP_LOG, within diag_param_bounds.
 * MP_INPUT parameters and those with fixed[i] set (fixed may be NULL) stay. */
typedef struct {
    int n, idx[OPT_MAX_N], logp[OPT_MAX_N];
    double lo[OPT_MAX_N], hi[OPT_MAX_N], x0[OPT_MAX_N];
} diag_space_t;

void diag_space(diag_space_t *s, const model_t *m, const diag_pulse_t *p, const unsigned char *fixed);

/* Write the search vector x back into m's parameters. */
void diag_space_apply(const diag_space_t *s, const double *x, model_t *m);

/* A least-squares problem over space s for opt_lm: m residuals, budget
 * evaluations, from s's start; the caller sets f and resid. */
void diag_space_problem(opt_problem_t *pr, const diag_space_t *s, int m, void *ctx, long budget);

/* ---- the diagnosis (diagnose.c) ----------------------------------------- */

typedef struct {
    const char *effect;
    double delta_ic;
    int valid;                         /* passed the range and location checks */
    const char *why_not;               /* reason when not valid */
    int n_p;
    const char *p_name[DIAG_MAX_EXT_P];
    double p_val[DIAG_MAX_EXT_P];
    double ssr, rmse_g;
    double gain_in_region;             /* share of the SSR drop where the physics acts */
    double t_event;                    /* the extension's event (the engine strikes), NAN if never */
    double delta_ic_band;              /* delta BIC of the residual below DIAG_RING_HZ, on that band's N_eff */
    double delta_ic_compared;          /* delta BIC the catalogue was compared on; the finding's own fit may
                                          then be searched further (step 7), and delta_ic is the better */
    model_t model;
} diag_cand_t;

typedef struct {
    const char *finding;               /* catalogue id, "none" or "unexplained" */
    int complete;
    char explanation[1024];
    int n_win;
    diag_window_t win[DIAG_MAX_WIN];
    int n_cand;
    diag_cand_t cand[DIAG_MAX_CAND];   /* best first */
    int best;                          /* index into cand of the finding, -1 */
    model_t base, augmented;           /* augmented = base when none */
    metrics_t before, after;
    double sigma_g, sigma_pre_g, sigma_hf_g, n_eff, rmse_base_g;
    double rms_low_g, noise_low_g;     /* base residual below DIAG_SPLIT_HZ, and the noise's share there */
    double rms_mid_g;                  /* base residual from DIAG_SPLIT_HZ to DIAG_MID_HZ */
    double noise_low_after_g;          /* the noise below DIAG_SPLIT_HZ read from the augmented residual */
    double n_eff_low, low_factor;      /* independent samples below DIAG_SPLIT_HZ, and the rms ratio
                                          white noise exceeds there with 1% chance */
    int misfit;                        /* rms_low_g > low_factor * noise_low_g */
    double excess_explained;           /* share of the excess over noise */
    double rebound_before_kmh, rebound_after_kmh;
    int has_win;                       /* the finding's window: where its improvement is concentrated */
    double win_t0_s, win_t1_s;         /* (the shortest run holding DIAG_WIN_SHARE of it, diag_gain_window) */
    double t_mc, t_sep;
    diag_sim_t sim_base, sim_aug;      /* kept for the report */
    struct diag_occ *occ;              /* restraint_slack hook: two-channel fits, NULL without --occupant */
    double occ_load_kg;                /* the occupant mass whose measured load the vehicle's models carry, 0 if none */
#define DIAG_LOAD_NOTE "the vehicle's models carry the occupant's measured belt load" /* the outputs' words for it */
} diag_result_t;

/* Diagnose pulse p. Returns 0, or -1 when even the base fit fails. */
int diagnose(const diag_pulse_t *p, diag_result_t *res);
void diag_result_free(diag_result_t *res);

/* A table's note on candidate c: "rejected: WHY" when it does not count,
 * "named at D, then its fit searched further" when step 7 improved it, else
 * "". The text is in buf (len bytes). */
const char *diag_cand_note(const diag_cand_t *c, char *buf, size_t len);

/* ---- the set-up and the models' world (diagnose_setup.c) ---------------- */

/* A vehicle-to-vehicle record (set-up test vehicle, the other's mass known)
 * as the effective-mass model sees it (models/model_vtv.c, thesis
 * E.8-E.24): the approach alpha of the two, alpha'' = a_bullet (M1 + M2) /
 * M2, from the closing speed v0 + the other's, mass Me = M1 M2 / (M1 + M2):
 * the base pwlpm on it is the vtv model. Scales r's channel in place and
 * sets *mass_kg, *v0_kmh; note says so. 1 when done, 0 when r is no such
 * record (nothing changed, note ""). */
int diag_vtv_record(record_t *r, double *mass_kg, double *v0_kmh, char *note, size_t n);

/* The record is outside the models' world (fit/world.h, why): the
 * explanation says so first, and a finding that makes the velocity or the
 * crush fit worse is withdrawn (the finding `unexplained`, the augmented
 * model the base). */
void diag_world(diag_result_t *r, const diag_pulse_t *p, const char *why);

/* Put text first in the explanation ("TEXT; the rest"). */
void diag_explain_first(diag_result_t *r, const char *text);

/* The finding's augmented model predicts a channel the fit did not see
 * worse than the base (Sprague-Geers C, fractions): its sentence says so. */
void diag_note_validation(diag_result_t *r, const char *channel, double c_aug, double c_base);

#endif
