/* synth.h - synthetic crash recordings with known, concealed physics.
 *
 * The proof of `crashsim diagnose` needs recordings whose truth is known.
 * This generator shares NO code with the code under test: it has its own
 * force laws (every catalogue effect on a crush law of its own), its own
 * integrator (classical RK4 at 5 us, against the core's semi-implicit Euler
 * at the sample step), its own noise and quantisation. A bug in the core or
 * the fitted models therefore cannot hide itself in the proof.
 *
 * Configurations. The records come from several generator configurations,
 * so that no convention of the product's base model is built into the
 * proof (syn_config):
 *   pwlpm     the crush law of thesis F.5 (four stiffness and four damping
 *             knots, ends held), damping held at c1 for negative rates,
 *             contact that resumes whenever the force turns positive again;
 *             white noise plus pulse-driven ringing.
 *   rebound   the same family under the other conventions: damping on the
 *             speed in rebound, c(|v|) v; the knots' calibrated range ends
 *             before the deepest crush (at 75-90% of it) and the end
 *             segments are extrapolated beyond it, clamped at zero;
 *             separation sticky (once the contact has let go it stays
 *             open); coloured noise.
 *   measured  a crush law built from a measured shape (a cubic fitted to
 *             the force against crush of NHTSA test 10146's crossmember,
 *             SYN_SHAPE in synth_truth.c) with a smooth random perturbation
 *             of at most 5%: its
 *             stiffness varies smoothly, so no piecewise-linear law fits it
 *             exactly; the rebound law, the knots' convention and the
 *             separation drawn per case; white or coloured noise,
 *             alternating.
 * Noise models (syn_noise_t.model):
 *   white     a constant bias, white noise, structural ringing (two
 *             sensor-mount modes at 150-900 Hz driven by the pulse).
 *   coloured  a constant bias; white noise through a one-pole low-pass at
 *             300-1500 Hz; a slow sensor-mount mode (40-120 Hz, lightly
 *             damped) shaken by random vibration through the whole record,
 *             impact or not; ringing bursts (2-4 decaying modes at 150-900
 *             Hz) starting at random times during the pulse.
 * Both end with clipping at the channel range and 16-bit quantisation.
 *
 * A set (one configuration, one seed base) holds N_CONTROL controls, then
 * PER_EFFECT cases of each vehicle-channel effect (tiers edge, moderate,
 * moderate, clear), then the occupant block: slack cases and occupant
 * controls (synth_case.c). A case is drawn from its seed: mass 800-2200
 * kg, 30-64 km/h, 10 or 20 kHz, 10-20 ms of pre-impact record; one effect
 * (or none) whose contribution max|a_effect - a_base| is a target share of
 * the pulse peak (below 20%).
 *
 * Occupant cases (restraint_slack and its controls) add a second body: an
 * occupant on a tension-only Kelvin belt (natural frequency, damping ratio)
 * that engages after slack_m (0 in the controls), and a second recording,
 * the occupant's acceleration with its own noise of the same kind
 * (FILE.occ.csv). The body that carries the crush law is the test mass less
 * the occupant. The strength of a slack is measured on the occupant channel,
 * as a share of the occupant pulse's peak.
 */
#ifndef SYNTH_H
#define SYNTH_H

#include <stddef.h>

enum {
    SYN_NONE, SYN_HYSTERESIS, SYN_SECONDARY, SYN_OFFSET, SYN_BARRIER,
    SYN_COMPARTMENT, SYN_FRICTION, SYN_SLACK, SYN_EFFECTS
};

enum { SYN_LAW_PWL, SYN_LAW_MEASURED };           /* crush law family */
enum { SYN_REB_HOLD, SYN_REB_SPEED };             /* damping at negative rates: c(0) (or the knots'
                                                     extrapolation), or c(|v|) */
enum { SYN_NOISE_WHITE, SYN_NOISE_COLOURED };
enum { SYN_CONFIG_PWLPM, SYN_CONFIG_REBOUND, SYN_CONFIG_MEASURED, SYN_CONFIGS };

#define SYN_MAX_P 4
#define SYN_MAX_BURST 4

typedef struct {
    int effect;                 /* SYN_* */
    double mass_kg, v0_ms;
    int law;                    /* SYN_LAW_* */
    double kx[4], kval[4];      /* pwl: stiffness knots (m) and values (N/m), F.5a */
    double cx[4], cval[4];      /* damping knots (m/s) and values (Ns/m), F.5b (measured: collinear) */
    double shape_d, shape_f;    /* measured: crush scale (m) and force scale (N) of SYN_SHAPE */
    double wig_amp, wig_cycles, wig_phase; /* measured: smooth relative perturbation of the shape */
    int rebound;                /* SYN_REB_* */
    double knot_share;          /* rebound: the last knot's share of the deepest crush */
    int extrapolate;            /* beyond the last knot (and, with SYN_REB_HOLD, below rate 0):
                                   the end segments continued, clamped at zero; else ends held */
    int sticky;                 /* separation: once the contact force has fallen to zero after
                                   loading, the contact stays open; else it resumes whenever the
                                   force turns positive again */
    double p[SYN_MAX_P];        /* effect parameters, named by syn_param_name */
    double aux;                 /* engine-barrier stiffness, N/m (secondary) */
    double hyst_w;              /* hysteresis on the measured law: weight of the unloading line */
    double aux_gap_hi;          /* secondary: the largest gap tried (no contact) */
    int occupant;               /* an occupant body and channel (slack = p[0] for SYN_SLACK, else 0) */
    double occ_kg, occ_hz, occ_zeta; /* occupant mass, belt natural frequency, damping ratio */
} syn_truth_t;

typedef struct {
    int model;                  /* SYN_NOISE_* */
    double fs_hz, pre_s, dur_s; /* rate, pre-impact record, record after impact */
    double bias_g, white_g;     /* logger zero error (whole record), white noise rms */
    double ring_share;          /* white: ringing rms over the pulse / pulse peak */
    double ring_hz[2], ring_zeta[2];
    double lp_hz;               /* coloured: the white noise's one-pole low-pass */
    double mount_hz, mount_zeta, mount_g; /* coloured: slow mount mode, its rms (g) */
    int n_burst;                /* coloured: ringing bursts */
    double burst_t[SYN_MAX_BURST], burst_hz[SYN_MAX_BURST], burst_zeta[SYN_MAX_BURST];
    double burst_share[SYN_MAX_BURST]; /* a burst's first amplitude / pulse peak */
    double range_g;             /* channel full scale (+-), 16-bit over it */
} syn_noise_t;

typedef struct {
    int index, config;
    unsigned long seed;
    syn_truth_t truth;
    syn_noise_t noise;
    double target_share;        /* strength aimed at */
    double strength;            /* achieved max|a_eff - a_base| / max|a_base| */
    double t_active[2];         /* s: where the effect's contribution (smoothed) exceeds 10% of its peak */
    double peak_g;              /* peak |a| of the base pulse (unsmoothed) */
    double occ_peak_g;          /* occupant cases: peak |a| of the occupant's base pulse */
    double dmax_m;              /* maximum crush of the base pulse */
    int redraws;                /* cars drawn again to conceal the effect (synth_case.c) */
    const char *tier;           /* "control", "edge", "moderate", "clear" */
} syn_case_t;

/* Catalogue id of an effect ("none" for SYN_NONE). */
const char *syn_effect_id(int effect);
/* Number and names of an effect's parameters (catalogue names). */
int syn_n_params(int effect);
const char *syn_param_name(int effect, int i);

/* Name of configuration i ("pwlpm", ...), NULL past the end; and the
 * index of a name, -1 if none. */
const char *syn_config_name(int config);
int syn_config_index(const char *name);

/* Noiseless sensor acceleration (m/s^2, J211 signs) at n samples t_i = i/fs
 * from impact, for the truth `t`; with `effect_off` the effect is removed
 * (the base pulse). Returns the time of maximum crush; *dmax_m (may be NULL)
 * gets the maximum crush. */
double syn_truth_run(const syn_truth_t *t, int effect_off, double fs_hz, size_t n, double *acc,
                     double *dmax_m);
/* The same, with the occupant's acceleration in occ (may be NULL; zeros
 * without an occupant). */
double syn_truth_run2(const syn_truth_t *t, int effect_off, double fs_hz, size_t n, double *acc, double *occ,
                      double *dmax_m);

/* Integral of the measured shape (SYN_SHAPE) from 0 to u <= 1, in units of
 * its crush and force scales. */
double syn_shape_integral(double u);

/* Draw case `index` of configuration `config` from a seed family:
 * seed_base 0 is the fixed set (regression), any other value gives another
 * set of the same design (same effect and tier per index): held-out sets
 * and development sets. */
void syn_case_make(syn_case_t *c, int config, int index, unsigned long seed_base);

/* The same case recorded differently (the stability checks): change 0 the
 * record cut 10 ms shorter, 1 10 ms longer, 2 10 ms before impact, 3 20 ms
 * before impact, 4 at the other of 10 and 20 kHz. */
void syn_case_vary(syn_case_t *c, int change);

/* Cases in a set, and the first occupant case (the ones before it are the
 * vehicle-channel block). */
int syn_case_count(void);
int syn_occupant_first(void);

/* The recording (g, t from -pre_s), n = samples. Caller frees *accel_g. */
int syn_case_record(const syn_case_t *c, double **accel_g, size_t *n);

/* The occupant's recording, like syn_case_record (occupant cases only). */
int syn_case_record_occupant(const syn_case_t *c, double **accel_g, size_t *n);

/* Write FILE (time_s,accel_g) and FILE.truth, for occupant cases
 * FILE.occ.csv, and for a vehicle-channel effect on the pwl family
 * FILE.model (the truth as a crashsim model file); returns 0 or -1. */
int syn_case_write(const syn_case_t *c, const char *path);

#endif
