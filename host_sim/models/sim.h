/* sim.h - run a built model (model_sys_t) with the firmware integrator and
 * summarise the crash it makes (host analysis).
 *
 * Integration: firmware/lpm.h's semi-implicit Euler at h = dt_s / substeps
 * (sim_drive, models/sim_drive.h); histories are kept every dt_s (sample i
 * at t = i dt_s, sample 0 the impact). The run ends at t_end_s, or
 * (t_end_s = 0) automatically: when every mass has passed its maximum
 * crush and the contact (elem[0]) has separated after loading, plus 10% (at
 * least 10 ms) of free flight for the histories; at most SIM_T_MAX_S.
 *
 * Summary, per mass, along its own direction of travel:
 *   max_crush_m, t_max_crush_s  the largest displacement and its time. With a
 *       ground (barrier) that is the displacement x itself (crush of the
 *       front, the thesis's C_m, t_m). A system without ground (vehicle to
 *       vehicle) is measured in its centre-of-mass frame: x_i - x_cm, which
 *       is gamma_i * alpha of the effective-mass model (thesis E.14).
 *   rebound_kmh  velocity when the contact ends (end of the run if it never
 *       does), in the same frame; negative = moving back (thesis V_r).
 * asi: EN 1317-1 ASI of the sensor's acceleration (x only, 50 ms moving
 * average: firmware/asi.h) over the run, of the model's unfiltered output.
 */
#ifndef SIM_H
#define SIM_H

#include <stddef.h>
#include "models/model.h"

#define SIM_T_MAX_S 2.0

typedef struct {
    double dt_s;      /* history step (s), > 0 */
    int substeps;     /* integration sub-steps per history step, >= 1 */
    double t_end_s;   /* 0 = automatic */
} sim_opts_t;

typedef struct {
    const char *name;
    double max_crush_m, t_max_crush_s, rebound_kmh;
} sim_mass_t;

typedef struct {
    size_t n;                        /* samples, t = i * dt_s */
    int n_mass;
    double dt_s;
    double *x_m[LPM_MAX_MASS];       /* lpm axis (travel of the vehicle +) */
    double *v_ms[LPM_MAX_MASS];
    double *a_g[LPM_MAX_MASS];       /* acceleration in g (sensor: + offset_g) */
    double *contact_n;               /* force of elem[0], N */
    sim_mass_t mass[LPM_MAX_MASS];
    double asi;
    double t_separation_s;           /* contact end, -1 if none in the run */
} sim_result_t;

/* History step 1e-4 s with 10 sub-steps (h = 10 us), automatic end. */
sim_opts_t sim_opts_default(void);

/* Run sys. Returns 0, or -1 with err (bad options, out of memory); the
 * result then holds nothing. Free with sim_free. */
int sim_run(const model_sys_t *sys, const sim_opts_t *o, sim_result_t *r, char *err, size_t errlen);

void sim_free(sim_result_t *r);

/* The lean loop for fitting: n samples at dt_s of the sensor mass, sample 0
 * at impact: acceleration in g (with offset_g) into a_g, and optionally
 * velocity and displacement (NULL to skip). No allocation. */
void sim_sensor(const model_sys_t *sys, double dt_s, int substeps, size_t n,
                double *a_g, double *v_ms, double *x_m);

/* EN 1317-1 ASI of a single-axis acceleration a_g[n] sampled at dt_s
 * (firmware/asi.h; rates above its capacity are averaged down first). */
double sim_asi(const double *a_g, size_t n, double dt_s);

#endif
