/* ext_restraint_slack.h - the catalogue's two-channel extension: belt slack
 * of the vehicle-occupant model, tested only when an occupant channel is
 * given (`crashsim diagnose FILE --occupant FILE`).
 *
 * Model (kind restraint_slack, thesis E.4-E.7 with a Kelvin belt): the pwlpm
 * crush law on the vehicle body (mass_kg - occupant_kg: the test mass holds
 * the occupant), the occupant on a tension-only belt of natural frequency
 * restraint_frequency_hz and damping ratio restraint_zeta that engages once
 * the occupant has moved slack_m forward relative to the vehicle.
 *
 * Base: the same model with slack_m held at 0 (the thesis's vehicle-occupant
 * model without slack), fitted to BOTH channels with every other parameter
 * free. Augmentation: slack_m free in 0-0.3 m. Both fits weight each channel
 * by its own residual rms (one step of the profile likelihood with unknown
 * per-channel noise); the criterion is
 *     IC = sum_ch n_eff ln(ssr_ch / n) + k ln(2 n_eff)
 * (N_eff per channel, diagnose.h). The finding counts only when the
 * improvement sits in the occupant channel around the time the slack is
 * taken up: at least half of the criterion's drop comes from the occupant
 * channel, and at least half of that channel's SSR drop lies between impact
 * and 40 ms after the take-up (before the take-up the base's belt holds an
 * occupant that really flies free; gains long after it are the refit's).
 */
#ifndef EXT_RESTRAINT_SLACK_H
#define EXT_RESTRAINT_SLACK_H

#include <stddef.h>
#include "diagnose/diagnose.h"
#include "io/record.h"

#define OCC_DEFAULT_KG 78.0     /* Hybrid III 50th percentile */
#define OCC_REGION_AFTER_S 0.040
#define OCC_MIN_IN_REGION 0.5

/* What the two-channel fits leave for the report. */
struct diag_occ {
    double rmse_before_g, rmse_after_g;   /* occupant channel, base and augmented */
    double t_taken_s;                     /* slack taken up (augmented model), NAN if never */
    double share_occupant;                /* the occupant channel's share of the criterion's drop */
    double ssr_vehicle_base;              /* g^2, vehicle channel of the two-channel base */
    int k_base;                           /* its free parameters */
    int n_win;
    diag_window_t win[DIAG_MAX_WIN];      /* mismatch windows of the occupant channel (base fit) */
};

/* Attach the occupant channel of r (on p's time grid: same rate, covering
 * p's samples from impact) and its mass to pulse p. 0 or -1 with err. */
int diag_occ_add(diag_pulse_t *p, const record_t *r, double occupant_kg, char *err, size_t errlen);

/* Fit base and augmentation to both channels from the vehicle base fit and
 * fill candidate c (effect restraint_slack); *out gets a new struct diag_occ
 * (free with diag_occ_free). 0, or -1 when no fit could be made. */
int diag_occ_candidate(const diag_pulse_t *p, const model_t *vehicle_base, diag_cand_t *c, struct diag_occ **out);

void diag_occ_free(struct diag_occ *o);

/* With the occupant channel given, the occupant is known physics: the
 * vehicle-channel candidates c[0..n_cand) are scored against the better of
 * the single-mass base (criterion ic0 on the vehicle channel, n samples,
 * n_eff) and the two-channel base's vehicle channel, so that an extension
 * cannot win by imitating the occupant's load on the vehicle. */
void diag_occ_rebase(const struct diag_occ *o, diag_cand_t *c, int n_cand, size_t n, double n_eff, double ic0);

/* The finding in words from o and the candidate's params v (slack_m,
 * restraint_frequency_hz, restraint_zeta, slack_taken_up_s). */
void diag_occ_describe(const struct diag_occ *o, const double *v, char *buf, size_t len);

#endif
