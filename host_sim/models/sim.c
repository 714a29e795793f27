/* sim.c - run a model with the firmware integrator, summarise (sim.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cs_real.h"
#include "asi.h"
#include "cs_config.h"
#include "models/sim.h"
#include "models/sim_drive.h"


sim_opts_t sim_opts_default(void)
{
    sim_opts_t o = {1e-4, 10, 0};
    return o;
}

void sim_free(sim_result_t *r)
{
    for (int i = 0; i < LPM_MAX_MASS; i++) {
        free(r->x_m[i]);
        free(r->v_ms[i]);
        free(r->a_g[i]);
    }
    free(r->contact_n);
    memset(r, 0, sizeof *r);
}

static cs_real sensor_g(const model_sys_t *sys, const lpm_state_t *s)
{
    return (cs_real)(s->acc[sys->sensor] / CS_G + sys->offset_g);
}

typedef struct {
    const model_sys_t *sys;
    double *a_g, *v_ms, *x_m;
} sensor_t;

static int sensor_sample(void *ctx, size_t i, lpm_state_t *s)
{
    sensor_t *c = ctx;
    int k = c->sys->sensor;
    c->a_g[i] = sensor_g(c->sys, s);
    if (c->v_ms) c->v_ms[i] = s->v[k];
    if (c->x_m) c->x_m[i] = s->x[k];
    return 0;
}

void sim_sensor(const model_sys_t *sys, double dt_s, int substeps, size_t n,
                double *a_g, double *v_ms, double *x_m)
{
    sensor_t c = {sys, a_g, v_ms, x_m};
    sim_drive(sys, dt_s, sim_pace_count(substeps), n, sensor_sample, &c);
}

double sim_asi(const double *a_g, size_t n, double dt_s)
{
    asi_t *w = malloc(sizeof *w);
    size_t q = 1;
    double asi;
    if (!w) return NAN;
    /* above the window's capacity: feed block means of q samples */
    while (asi_init(w, 1.0 / (dt_s * (double)q)) != 0 && q < 1000) q++;
    for (size_t i = 0; i + q <= n; i += q) {
        double s = 0;
        for (size_t j = 0; j < q; j++) s += a_g[i + j];
        cs_real a[CS_AXES] = {(cs_real)(s / (double)q), 0, 0};
        asi_step(w, a);
    }
    asi = asi_max(w);
    free(w);
    return asi;
}

/* Frame of the summary: the ground, or the centre of mass of a free system. */
static void frame(const model_sys_t *sys, const lpm_state_t *s, int free_system, double *xc, double *vc)
{
    double m = 0, mx = 0, mv = 0;
    *xc = *vc = 0;
    if (!free_system) return;
    for (int i = 0; i < sys->lpm.n_mass; i++) {
        m += sys->lpm.mass_kg[i];
        mx += sys->lpm.mass_kg[i] * s->x[i];
        mv += sys->lpm.mass_kg[i] * s->v[i];
    }
    *xc = mx / m;
    *vc = mv / m;
}

static int grow(sim_result_t *r, size_t cap)
{
    for (int i = 0; i < r->n_mass; i++) {
        double **a[3] = {&r->x_m[i], &r->v_ms[i], &r->a_g[i]};
        for (int j = 0; j < 3; j++) {
            double *p = realloc(*a[j], cap * sizeof **a[j]);
            if (!p) return -1;
            *a[j] = p;
        }
    }
    double *p = realloc(r->contact_n, cap * sizeof *p);
    if (!p) return -1;
    r->contact_n = p;
    return 0;
}

/* sim_run's bookkeeping while sim_drive integrates. */
typedef struct {
    const model_sys_t *sys;
    const sim_opts_t *o;
    sim_result_t *r;
    double dir[LPM_MAX_MASS], t_done, t_stop;
    int free_system, loaded, passed[LPM_MAX_MASS], oom;
    size_t cap, n_max;
} run_t;

/* Keep sample n's histories and summary; non-zero ends the run (out of
 * memory, or the automatic end). */
static int run_sample(void *ctx, size_t n, lpm_state_t *s)
{
    run_t *c = ctx;
    const model_sys_t *sys = c->sys;
    const lpm_model_t *md = &sys->lpm;
    sim_result_t *r = c->r;
    double t = (double)n * c->o->dt_s, xc, vc;
    if (n == 0) { /* each mass's direction of travel, in the summary's frame */
        frame(sys, s, c->free_system, &xc, &vc);
        for (int i = 0; i < md->n_mass; i++) c->dir[i] = s->v[i] - vc < 0 ? -1 : 1;
    }
    if (n == c->cap) {
        c->cap = c->cap ? 2 * c->cap : 4096;
        if (c->cap > c->n_max) c->cap = c->n_max;
        if (grow(r, c->cap)) { c->oom = 1; return 1; }
    }
    frame(sys, s, c->free_system, &xc, &vc);
    for (int i = 0; i < md->n_mass; i++) {
        double crush = c->dir[i] * (s->x[i] - xc), vel = c->dir[i] * (s->v[i] - vc);
        r->x_m[i][n] = s->x[i];
        r->v_ms[i][n] = s->v[i];
        r->a_g[i][n] = s->acc[i] / CS_G + (i == sys->sensor ? sys->offset_g : 0);
        if (crush > r->mass[i].max_crush_m) {
            r->mass[i].max_crush_m = crush;
            r->mass[i].t_max_crush_s = t;
        }
        if (vel < 0) c->passed[i] = 1;
        if (r->t_separation_s < 0) r->mass[i].rebound_kmh = CS_KMH_PER_MS * vel;
    }
    r->contact_n[n] = md->n_elem ? s->force[0] : 0;
    if (r->contact_n[n] > 0) c->loaded = 1;
    else if (c->loaded && r->t_separation_s < 0) r->t_separation_s = t;
    r->n = n + 1;
    if (c->o->t_end_s == 0) {
        int all = r->t_separation_s >= 0;
        for (int i = 0; i < md->n_mass; i++) all &= c->passed[i];
        if (all && c->t_done < 0) {
            c->t_done = t;
            c->t_stop = t + fmax(0.1 * t, 0.010);
        }
        if (c->t_done >= 0 && t >= c->t_stop - 1e-12) return 1;
    }
    return 0;
}

int sim_run(const model_sys_t *sys, const sim_opts_t *o, sim_result_t *r, char *err, size_t errlen)
{
    const lpm_model_t *md = &sys->lpm;
    run_t c;

    memset(r, 0, sizeof *r);
    if (!(o->dt_s > 0) || o->substeps < 1 || !(o->t_end_s >= 0) || o->t_end_s > 100) {
        snprintf(err, errlen, "bad step (dt %g s, %d sub-steps) or end time %g s", o->dt_s, o->substeps, o->t_end_s);
        return -1;
    }
    memset(&c, 0, sizeof c);
    c.sys = sys;
    c.o = o;
    c.r = r;
    c.t_done = -1;
    c.t_stop = o->t_end_s > 0 ? o->t_end_s : SIM_T_MAX_S;
    c.n_max = (size_t)floor(c.t_stop / o->dt_s + 1e-9) + 1;
    if (c.n_max > 50000000) {
        snprintf(err, errlen, "too many samples (%g s at %g s)", c.t_stop, o->dt_s);
        return -1;
    }
    r->n_mass = md->n_mass;
    r->dt_s = o->dt_s;
    r->t_separation_s = -1;
    c.free_system = 1;
    for (int j = 0; j < md->n_elem; j++)
        if (md->elem[j].b == LPM_GROUND) c.free_system = 0;
    for (int i = 0; i < md->n_mass; i++) r->mass[i].name = sys->mass_name[i] ? sys->mass_name[i] : "mass";
    sim_drive(sys, o->dt_s, sim_pace_count(o->substeps), c.n_max, run_sample, &c);
    if (c.oom) {
        sim_free(r);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    r->asi = sim_asi(r->a_g[sys->sensor], r->n, o->dt_s);
    return 0;
}
