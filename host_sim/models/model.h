/* model.h - crash models as named parameter vectors (host analysis).
 *
 * A model kind (msd1, cubic, pwlpm, msd2, occupant, vtv, and the diagnosis's
 * augmented kinds) is a list of named parameters with physical bounds and a
 * builder that turns a parameter vector into an lpm_model_t for the firmware
 * integrator (firmware/lpm.h). Model files are `key = value` lines whose keys
 * are exactly these parameter names (models/model_file.h); fitting searches
 * the parameters not flagged MP_INPUT within [lo, hi].
 */
#ifndef MODEL_H
#define MODEL_H

#include "cs_real.h"
#include "lpm.h"
#include "io/limits.h"

#define MODEL_MAX_PARAMS 40

enum {
    MP_INPUT = 1u << 0,  /* set from the test (mass, impact speed, knots), not fitted */
    MP_LOG   = 1u << 1,  /* search on a log scale (stiffness, damping) */
    MP_OPTIONAL = 1u << 2, /* a model file may omit the key; it then takes the value lo */
    MP_LIMIT_LO = 1u << 3  /* the lower bound a fit uses is a physical limit, not a range's edge:
                              a fit may rest on it (the diagnosis's bound check) */
};

typedef struct {
    const char *name;    /* model-file key, e.g. "k1", "mass_kg", "v0_kmh" */
    double lo, hi;       /* physical range; fitting stays inside */
    unsigned flags;      /* MP_* */
} model_param_t;

/* What a built model integrates and what its sensor sees. */
typedef struct {
    lpm_model_t lpm;
    double v0_ms[LPM_MAX_MASS];   /* initial velocity of each mass */
    const char *mass_name[LPM_MAX_MASS]; /* "vehicle", "compartment", "occupant", ... */
    int sensor;                   /* mass whose acceleration is the recorded channel */
    double offset_g;              /* accelerometer zero shift from t = 0 (sensor_offset) */
} model_sys_t;

typedef struct model_kind {
    const char *name;
    const char *summary;                 /* one line for help and README */
    int n_params;
    const model_param_t *params;
    /* Build the system from p[n_params]; returns 0, or -1 with a message in
     * err when the parameters are inconsistent (e.g. knots out of order).
     * The message starts with the offending key and a colon ("x2_m: ...")
     * so that a model file can point at that key's line.
     * Conventions: elem[0] is the contact (barrier or vehicle-vehicle) whose
     * force is reported as contact_force_n; mass 0 is the vehicle (bullet). */
    int (*build)(const double *p, model_sys_t *sys, char *err, unsigned long errlen);
} model_kind_t;

typedef struct {
    const model_kind_t *kind;
    double p[MODEL_MAX_PARAMS];
} model_t;

/* The kind named `name`, or NULL. */
const model_kind_t *model_kind(const char *name);

/* Index of parameter `name` in kind k, or -1. */
int model_param_index(const model_kind_t *k, const char *name);

/* The registered kinds, for listing: the i-th (0-based), NULL past the end.
 * The base kinds (model.c's MODEL_KINDS), then the diagnosis catalogue's. */
const model_kind_t *model_kind_at(int i);

/* The i-th kind of the diagnosis catalogue, NULL past the end. Declared
 * here and defined by the catalogue (diagnose/ext.c) from its one list
 * (diagnose/ext/catalogue.h): the registry learns the augmented kinds
 * without a second registration and without models/ including a room above
 * it; the linker joins the two. */
const model_kind_t *model_catalogue_kind(int i);

/* Build m's system: m->kind->build(m->p, ...). */
int model_build(const model_t *m, model_sys_t *sys, char *err, unsigned long errlen);

/* Set m's impact speed parameter ("v0_kmh") if the kind has one; returns 0,
 * or -1 when it has none. */
int model_set_v0(model_t *m, double v0_kmh);

/* ---- Helpers for the kinds' builders ------------------------------------ */

/* Number of parameters in a piecewise (F.5) block, in this order:
 * k1 k2 k3 k4 (N/m) x1_m x2_m cm_m (knots of k over deflection, m)
 * c1 c2 c3 c4 (Ns/m) v1_ms v2_ms (knots of c over rate, m/s); the top rate
 * knot (the impact speed of calibration) is passed apart. */
#define MODEL_PWL_BLOCK 13   /* the pwlpm's PWLPM_K1 .. PWLPM_V2_MS (models/pwlpm.h) */

/* Fill e's k and c curves from blk[MODEL_PWL_BLOCK] and the top rate knot
 * vtop_ms. Checks 0 < x1 < x2 < cm, 0 < v1 < v2 < vtop and k, c >= 0; on
 * failure writes "KEY: what" (KEY = prefix + the block's key name, or
 * vtop_key) to err and returns -1. */
int model_pwl_elem(lpm_elem_t *e, const double *blk, double vtop_ms,
                   const char *prefix, const char *vtop_key, char *err, unsigned long errlen);

/* -1 with "KEY: must be > 0" unless p[0..n) (named by params) are all > 0. */
int model_need_positive(const double *p, const model_param_t *params, int n, char *err, unsigned long errlen);

/* A Kelvin element (constant k and c) from mass a into b. */
void model_kelvin_elem(lpm_elem_t *e, int a, int b, double k, double c, unsigned flags);

/* The F.5 / F.6 choice of an `extrapolate` parameter (-1 auto, 0 F.5 hold,
 * 1 F.6 extrapolate and clamp): auto extrapolates when v0 differs from the
 * calibration speed. Returns LPM_EXTRAPOLATE or 0; -1 for a bad value. */
int model_extrapolate_flag(double extrapolate, double v0_kmh, double vcal_kmh);

/* The same for a model builder: -1 with the error message for a bad value. */
int model_extrapolate_checked(double extrapolate, double v0_kmh, double vcal_kmh, char *err, unsigned long errlen);

/* km/h to m/s as the builders convert a speed parameter: times the
 * reciprocal of CS_KMH_PER_MS (a division rounds differently in the last
 * bit, and the models' figures keep theirs). */
static inline double model_kmh_to_ms(double v_kmh) { return v_kmh * (1.0 / CS_KMH_PER_MS); }

#endif
