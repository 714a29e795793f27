/* sim_drive.c - the host's one integration loop (sim_drive.h). */
#include <math.h>
#include "models/sim_drive.h"

sim_pace_t sim_pace_count(int n)
{
    sim_pace_t p = {n, 0, 0};
    return p;
}

sim_pace_t sim_pace_max_h(double h_max_s, double tol)
{
    sim_pace_t p = {0, h_max_s, tol};
    return p;
}

int sim_substeps(sim_pace_t pace, double dt_s)
{
    int n = pace.h_max_s > 0 ? (int)ceil(dt_s / pace.h_max_s - pace.tol) : pace.count;
    return n > 1 ? n : 1;
}

size_t sim_drive(const model_sys_t *sys, double dt_s, sim_pace_t pace, size_t n, sim_visit_t visit, void *ctx)
{
    lpm_state_t s;
    cs_real v0[LPM_MAX_MASS];
    int sub = sim_substeps(pace, dt_s);
    for (int i = 0; i < LPM_MAX_MASS; i++) v0[i] = (cs_real)sys->v0_ms[i];
    lpm_init(&s, &sys->lpm, v0);
    for (size_t i = 0; i < n; i++) {
        if (i) lpm_step(&s, &sys->lpm, (cs_real)dt_s, sub);
        if (visit(ctx, i, &s)) return i + 1;
    }
    return n;
}
