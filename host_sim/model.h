/* model.h - crash models as named parameter vectors (host analysis).
 *
 * A model kind (msd1, cubic, pwlpm, msd2, occupant, vtv, and the diagnosis's
 * augmented kinds) is a list of named parameters with physical bounds and a
 * builder that turns a parameter vector into an lpm_model_t for the firmware
 * integrator (firmware/lpm.h). Model files are `key = value` lines whose keys
 * are exactly these parameter names (host_sim/model_file.h); fitting searches
 * the parameters not flagged MP_INPUT within [lo, hi].
 */
#ifndef MODEL_H
#define MODEL_H

#include "lpm.h"

#define MODEL_MAX_PARAMS 32

enum {
    MP_INPUT = 1u << 0,  /* set from the test (mass, impact speed, knots), not fitted */
    MP_LOG   = 1u << 1   /* search on a log scale (stiffness, damping) */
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
     * err when the parameters are inconsistent (e.g. knots out of order). */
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

#endif
