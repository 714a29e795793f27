/* ext.h - the diagnosis catalogue: physics extensions of the base pwlpm.
 *
 * Each extension is one file, diagnose/ext/ext_NAME.c, and one line in the
 * list diagnose/ext/catalogue.h. The file defines a model kind model_NAME
 * whose parameters are the pwlpm's (PWLPM_PARAM_ROWS, models/pwlpm.h)
 * followed by its own; its builder calls the pwlpm's and adds masses and
 * elements for the firmware integrator. Model files name the kind (model =
 * unloading_hysteresis, ...) and carry the extension's keys, so `crashsim
 * simulate` runs augmented models like any other; the kind registry learns
 * the kinds from the list (model_catalogue_kind, defined in ext.c).
 *
 * Beside the kind, the file's descriptor ext_NAME (ext_t) holds all the
 * diagnosis knows of the extension: where its physics acts, where its fit
 * starts and what range it searches, the finding's words, what it derives,
 * what it looks like. No code outside the file names an extension. Each
 * field's contract: diagnose/ext/README.md.
 */
#ifndef EXT_H
#define EXT_H

#include <stddef.h>
#include "diagnose/diagnose.h"
#include "fit/fit.h"
#include "models/pwlpm.h"

#define EXT_N_BASE PWLPM_N   /* the pwlpm's parameters, first in every extension (models/pwlpm.h) */
#define EXT_MAX_START 18
#define EXT_MAX_P 16     /* own parameters of an extension, at most */

/* Where an extension's physics acts, on the augmented model's time line. */
enum {
    EXT_ALL,            /* from impact on */
    EXT_AFTER_MC,       /* after maximum crush */
    EXT_AFTER_SEP,      /* after separation (whole record if it has none); the first parameter is a
                           level (g) that must stand out of the record's noise (diagnose.c) */
    EXT_CONTACT,        /* while in contact, and 10 ms after */
    EXT_AFTER_EVENT     /* after the extension's own event (a gap closing) */
};

/* Look-alike classes: extensions a record cannot tell apart where both act.
 * Within a class each is named only when it beats every other by
 * |DIAG_DELTA_IC| (diagnose.c). */
enum {
    EXT_ALIKE_NONE,
    EXT_ALIKE_CONSTANT  /* a constant acceleration after separation: a friction
                           while the car moves back, a zero shift */
};

typedef struct ext {
    const model_kind_t *kind;   /* name = catalogue id */
    int region;                 /* EXT_* */
    /* Starting values of the extension parameters (the last kind->n_params -
     * EXT_N_BASE) for start i (< EXT_MAX_START), from the test mass and the
     * base fit's maximum crush; returns the number of starts. */
    int (*start)(int i, double mass_kg, double dmax_m, double *ext);
    /* The finding in the explanation's words, from candidate c's values
     * (c->p_val: the extension's parameters, then its derived ones) and the
     * result r: "a friction force mu*m*g with mu = 0.41". */
    void (*describe)(const diag_cand_t *c, const diag_result_t *r, char *buf, size_t len);
    /* Optional: narrow the search range [lo, hi] (the kind's, on entry) of
     * the extension's parameter j (0 = the first after the pwlpm's) for
     * parameters p (the test mass p[PWLPM_MASS_KG]). A bound a fit may rest
     * on is flagged MP_LIMIT_LO in the kind's table. NULL: the kind's. */
    void (*bounds)(int j, const double *p, double *lo, double *hi);
    /* Optional: quantities reported beside the fitted ones (the permanent
     * crush of unloading_hysteresis), from parameters p and the maximum
     * crush: fills up to max names and values, returns how many. */
    int (*derived)(const double *p, double dmax_m, const char **name, double *val, int max);
    int alike;                  /* EXT_ALIKE_* */
    const char *alike_note;     /* with a class: why a look-alike is rejected when this one explains
                                   the record nearly as well ("a friction explains it nearly as well") */
    /* Non-zero once the extension's event (a gap closing) has happened in
     * positions x of the built system; NULL when it has none. */
    int (*event)(const model_sys_t *sys, const double *x);
    int needs_occupant;         /* two channels, its own fits (ext_restraint_slack.h): only with an
                                   occupant channel; its model holds the occupant */
    /* Optional: bend the base fit's crush law in start p (the whole
     * parameter vector: base fit, then a start's extension values) back to
     * what it would be with the extension's physics present, where the base
     * fit had bent it to imitate that physics. With it, every start is tried
     * twice, as is and bent back; NULL when the base's crush law serves. */
    void (*adapt)(double *p);
    /* Optional: the crush pushes against a body that moves. For the
     * extension's values ext and the crush force force_n on it (N, n
     * samples at step dt_s, from the record), subtract that body's position
     * and velocity from x and v (the car's), leaving the crush and its
     * rate. Used once the extension is the finding (diag_refine_ext): its
     * starts are tried again with the crush law found afresh on the crush
     * left; NULL when the crush is the car's travel. */
    void (*support)(const double *ext, const double *force_n, size_t n, double dt_s, double *x, double *v);
    int needs_engine;           /* two channels, the vehicle's and its engine's (mass 1): fitted by
                                   `crashsim fit --engine`, not offered to the one-channel diagnosis */
    int barrier;                /* the physics is the barrier's own: not tried on a rigid barrier
                                   (diag_pulse_t.rigid_barrier, the test's set-up) */
} ext_t;

/* Fit extension e (not one that needs the occupant) to the channels of o as
 * fit_run would (o->ch[0] the vehicle, o->ch[1] mass 1 or NULL; o->model
 * with the inputs set, an own input NAN takes the starts' value): the base
 * pwlpm to the vehicle's channel first; then each of e's starts, bent back
 * by e->adapt, with only the extension's own parameters free; then every
 * free parameter from the best three. 0, or -1 with err. */
int ext_fit(const ext_t *e, const fit_opts_t *o, fit_result_t *res, char *err, size_t errlen);

/* The inputs among e's own parameters that m leaves NAN take the value of
 * e's first start (for m's mass and crush): the extension's prior. */
void ext_inputs(const ext_t *e, model_t *m);

/* The catalogue in a fixed order; NULL past the end. */
const ext_t *ext_at(int i);

/* The catalogue's extension of model kind k; NULL when k is none. */
const ext_t *ext_of(const model_kind_t *k);

/* Start i of a grid over a mass (a share of the car) and a frequency, the
 * shares slowest: ext[0] = share[i / nf] * mass_kg, ext[1] = f[i % nf].
 * For two-parameter elements whose mass and stiffness trade against each
 * other (barrier face, compartment). Returns the grid's size. */
int ext_grid_start(int i, const double *share, int n_share, const double *f, int nf, double mass_kg, double *ext);

#endif
