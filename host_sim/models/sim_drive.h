/* sim_drive.h - the host's one loop that integrates a built model, and its
 * sub-step policy.
 *
 * Every host simulation (simulate and predict through sim_run, fit's
 * objective, the diagnosis's diag_simulate) runs a model_sys_t through
 * sim_drive: lpm_init at the system's initial velocities (sample 0, the
 * impact), then one firmware lpm_step per sample of dt_s, cut into the
 * sub-steps the pace gives. What a caller keeps of each sample (sensor
 * acceleration, residuals, the contact's force) is its visitor's business.
 *
 * The pace is the one thing callers choose differently, so it is a
 * parameter: a count (fit --substeps N; simulate's default 10), or the
 * fewest sub-steps no longer than a longest one (the diagnosis: 20 us for
 * its stiff engine and barrier contacts; simulate --dt: 10 us).
 */
#ifndef SIM_DRIVE_H
#define SIM_DRIVE_H

#include <stddef.h>
#include "models/model.h"

/* How a sample step dt_s is cut into integrator sub-steps. */
typedef struct {
    int count;        /* this many per sample (below 1: 1), when h_max_s is 0 */
    double h_max_s;   /* else ceil(dt_s / h_max_s - tol): the fewest no longer */
    double tol;       /*   than h_max_s, forgiving a ratio tol above an integer */
} sim_pace_t;

/* n sub-steps per sample. */
sim_pace_t sim_pace_count(int n);

/* The fewest sub-steps of at most h_max_s, ceil(dt_s / h_max_s - tol)
 * (tol 0: the plain ceiling). */
sim_pace_t sim_pace_max_h(double h_max_s, double tol);

/* Sub-steps per sample of dt_s under pace (>= 1). */
int sim_substeps(sim_pace_t pace, double dt_s);

/* Called at sample i (t = i dt_s) with the state there; it may set a
 * load for the step that follows (lpm_set_load with sys's lpm). Non-zero
 * stops the run after this sample. */
typedef int (*sim_visit_t)(void *ctx, size_t i, lpm_state_t *s);

/* Integrate sys over samples 0 .. n-1 at dt_s in pace's sub-steps, calling
 * visit at each. Returns the samples visited: n, or i + 1 when visit
 * stopped the run at sample i. */
size_t sim_drive(const model_sys_t *sys, double dt_s, sim_pace_t pace, size_t n, sim_visit_t visit, void *ctx);

#endif
